package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;

/**
 * The benchmarks' inputs: the shared corpus file (the 10.8 MB BWR ride), located as the tests do,
 * and synthetic paths generated here, deterministically, so that every run measures the same work.
 */
public final class BenchData {

    /** The 200 km, 32 k-point BWR ride of the shared corpus, relative to its root. */
    public static final String BWR = "gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx";

    /** The same ride as recorded (FIT, 1.5 MB), relative to the corpus root. */
    public static final String BWR_FIT = "fit/hr_power/bwr_San_Diego_Waffle_Ride.fit";

    private BenchData() {}

    /**
     * The corpus root: the system property {@code gpx2web.testdata}, else {@code shared/testdata}
     * found beside the working directory or one of its parents.
     *
     * @return the root, when present
     */
    public static Optional<Path> corpus() {
        String prop = System.getProperty("gpx2web.testdata");
        if (prop != null && !prop.isBlank()) {
            Path p = Path.of(prop);
            return Files.isDirectory(p) ? Optional.of(p) : Optional.empty();
        }
        Path dir = Path.of("").toAbsolutePath();
        while (dir != null) {
            for (String candidate : new String[] {"../shared/testdata", "shared/testdata"}) {
                Path p = dir.resolve(candidate).normalize();
                if (Files.isRegularFile(p.resolve(BWR))) {
                    return Optional.of(p);
                }
            }
            dir = dir.getParent();
        }
        return Optional.empty();
    }

    /** @return whether the BWR files (GPX and FIT) are available */
    public static boolean hasBwr() {
        return corpus().map(c -> Files.isRegularFile(c.resolve(BWR)) && Files.isRegularFile(c.resolve(BWR_FIT)))
                .orElse(false);
    }

    /**
     * @return the BWR GPX file
     * @throws IllegalStateException when the corpus is absent (the benchmark main skips these
     *     benchmarks then, with a message)
     */
    public static Path bwr() {
        return corpusFile(BWR);
    }

    /**
     * @return the BWR FIT file
     * @throws IllegalStateException when the corpus is absent
     */
    public static Path bwrFit() {
        return corpusFile(BWR_FIT);
    }

    private static Path corpusFile(String relative) {
        Optional<Path> c = corpus();
        if (c.isEmpty() || !Files.isRegularFile(c.get().resolve(relative))) {
            throw new IllegalStateException("corpus file " + relative + " not found (set -Dgpx2web.testdata=DIR):"
                    + " this benchmark needs the shared corpus");
        }
        return c.get().resolve(relative);
    }

    /**
     * @param file a file
     * @return its bytes
     */
    public static byte[] bytes(Path file) {
        try {
            return Files.readAllBytes(file);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** @return whether the {@code cwebp} tool (Debian package webp) is on the PATH */
    public static boolean hasCwebp() {
        String path = System.getenv("PATH");
        if (path == null) {
            return false;
        }
        for (String dir : path.split(java.io.File.pathSeparator)) {
            if (Files.isExecutable(Path.of(dir, "cwebp"))) {
                return true;
            }
        }
        return false;
    }

    /**
     * A synthetic ride, deterministic: points every {@code stepM} metres along a meandering road in
     * the south of France (starting at 44° N, 5° E), an elevation profile of rolling hills and long
     * climbs, one point per second (speed from the grade), and heart rate, power, cadence and
     * temperature on every point, as a power-meter ride would have. {@link GPXPath#computeArrays()}
     * is applied.
     *
     * @param points the number of points, {@code >= 2}
     * @param stepM the spacing, metres
     * @return the path
     */
    public static GPXPath syntheticRide(int points, double stepM) {
        GPXPath path = new GPXPath("synthetic " + points, PathType.TRACK);
        double lat = 44.0;
        double lon = 5.0;
        double heading = 0.3;
        double t = 1_700_000_000.0;
        double mPerDegLat = 111_320.0;
        double prevEle = eleAt(0);
        for (int i = 0; i < points; i++) {
            double d = i * stepM;
            double ele = eleAt(d);
            int k = path.addPoint(lat, lon);
            double grade = i == 0 ? 0 : (ele - prevEle) / stepM;
            double speedMs = Math.max(2.5, 9.0 - 60.0 * grade);
            path.set(PropertyKeys.ele, k, ele);
            path.set(PropertyKeys.time, k, t);
            double power = 180 + 900 * Math.max(0, grade) + 40 * Math.sin(d / 700.0);
            path.set(PropertyKeys.power, k, Math.max(0, power));
            path.set(PropertyKeys.heartRate, k, Math.round(120 + 0.15 * power + 5 * Math.sin(d / 3000.0)));
            path.set(PropertyKeys.cadence, k, Math.round(85 + 5 * Math.sin(d / 500.0)));
            path.set(PropertyKeys.temperature, k, 20 + 5 * Math.sin(d / 50_000.0));
            // meander: the heading turns slowly, with occasional hairpins on the climbs
            heading += 0.02 * Math.sin(d / 900.0) + 0.01 * Math.sin(d / 170.0);
            lat += stepM * Math.cos(heading) / mPerDegLat;
            lon += stepM * Math.sin(heading) / (mPerDegLat * Math.cos(Math.toRadians(lat)));
            t += stepM / speedMs;
            prevEle = ele;
        }
        path.computeArrays();
        return path;
    }

    /**
     * The elevation profile of {@link #syntheticRide}: a 12 km, 900 m climb every 60 km, rolling
     * hills of 40 m, and 0.5 m noise, never below 50 m.
     *
     * @param dM distance along the path, metres
     * @return the elevation, metres
     */
    static double eleAt(double dM) {
        double cycle = dM % 60_000.0;
        double climb;
        if (cycle < 12_000) {
            climb = 900 * cycle / 12_000;
        } else if (cycle < 24_000) {
            climb = 900 * (24_000 - cycle) / 12_000;
        } else {
            climb = 0;
        }
        double hills = 40 * Math.sin(dM / 1_500.0) + 15 * Math.sin(dM / 410.0);
        double noise = 0.5 * Math.sin(dM * 0.37) * Math.cos(dM * 0.071);
        return Math.max(50, 300 + climb + hills + noise);
    }

    /**
     * A synthetic ride recorded once per second, as a head unit does: the profile of {@link
     * #eleAt}, speed from the grade, power 180–300 W rising on the climbs, heart rate, cadence.
     *
     * @param seconds its duration, one point per second
     * @return the path, {@link GPXPath#computeArrays()} applied
     */
    public static GPXPath syntheticRideSeconds(int seconds) {
        GPXPath path = new GPXPath("synthetic " + seconds + " s", PathType.TRACK);
        double d = 0;
        double heading = 0.3;
        double lat = 44.0;
        double lon = 5.0;
        for (int s = 0; s <= seconds; s++) {
            double ele = eleAt(d);
            double slope = (eleAt(d + 5) - ele) / 5;
            double power = Math.max(0, 180 + 1200 * Math.max(0, slope) + 30 * Math.sin(s / 40.0));
            double speedMs = Math.max(2.5, 9.0 - 60.0 * slope);
            int k = path.addPoint(lat, lon);
            path.set(PropertyKeys.ele, k, ele);
            path.set(PropertyKeys.time, k, 1_700_000_000.0 + s);
            path.set(PropertyKeys.power, k, power);
            path.set(PropertyKeys.heartRate, k, Math.round(110 + 0.2 * power));
            path.set(PropertyKeys.cadence, k, 85);
            heading += 0.02 * Math.sin(d / 900.0);
            lat += speedMs * Math.cos(heading) / 111_320.0;
            lon += speedMs * Math.sin(heading) / (111_320.0 * Math.cos(Math.toRadians(lat)));
            d += speedMs;
        }
        path.computeArrays();
        return path;
    }

    /**
     * A route as a route planner exports it: positions and elevations only (no time, no sensors).
     *
     * @param lengthM the length, metres
     * @param stepM the spacing, metres
     * @return the path (type ROUTE), {@link GPXPath#computeArrays()} applied
     */
    public static GPXPath syntheticRoute(double lengthM, double stepM) {
        GPXPath ride = syntheticRide((int) Math.round(lengthM / stepM) + 1, stepM);
        GPXPath route = new GPXPath("synthetic route " + Math.round(lengthM / 1000) + " km", PathType.ROUTE);
        for (int i = 0; i < ride.size(); i++) {
            int k = route.addPoint(ride.get(PropertyKeys.lat, i), ride.get(PropertyKeys.lon, i));
            route.set(PropertyKeys.ele, k, ride.get(PropertyKeys.ele, i));
        }
        route.computeArrays();
        return route;
    }
}
