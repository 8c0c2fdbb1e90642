package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.NormalizedPower;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.ElevationStep;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.HeartRateModel;
import io.github.glandais.gpx.virtual.power.cyclist.PacingPlanner;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The pacing saving of {@code virtualize --pacing np} (docs/virtual.md, "Pacing"): per route the
 * constant rider's time and NP, the paced rider's, the saving, and the warm wall time of the
 * pipeline with and without pacing (file elevations smoothed, no heart rate; median of 7 runs after
 * 3 warm-up runs). Routes: the bundled sample (when {@code samples/col-de-l-exemple.gpx} is found
 * from the working directory, or given as the first argument), a steady 6 % climb of 8 km, and the
 * synthetic 100 km route of {@link PipelineBenchmark}:
 * {@code java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.PacingReport}.
 */
public final class PacingReport {

    private static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    private PacingReport() {}

    /**
     * @param args optionally the sample route's path
     * @throws IOException when the sample cannot be read
     */
    public static void main(String[] args) throws IOException {
        Path sample = Path.of(args.length > 0 ? args[0] : "samples/col-de-l-exemple.gpx");
        System.out.println("| route | constant | NP | paced | NP | saving | pipeline constant | paced |");
        System.out.println("|---|---|---|---|---|---|---|---|");
        if (Files.exists(sample)) {
            report(
                    "sample route (col-de-l-exemple, --no-elevation-fix)",
                    TrackFiles.read(sample).getPaths().get(0));
        } else {
            System.err.println("gpx2web bench: " + sample + " not found: skipping the sample route");
        }
        report("steady climb, 8 km at 6 %", steadyClimb(8_000, 10, 0.06));
        report("synthetic 100 km route", BenchData.syntheticRoute(100_000, 25));
    }

    /** A straight road due north at a constant grade, a point every {@code stepM} metres. */
    static GPXPath steadyClimb(double lengthM, double stepM, double grade) {
        GPXPath path = new GPXPath("steady climb", PathType.ROUTE);
        int n = (int) Math.round(lengthM / stepM) + 1;
        for (int i = 0; i < n; i++) {
            double d = i * stepM;
            int k = path.addPoint(45 + Math.toDegrees(d / Geo.EARTH_RADIUS_M), 6);
            path.set(PropertyKeys.ele, k, 500 + grade * d);
        }
        path.computeArrays();
        return path;
    }

    private static void report(String name, GPXPath route) {
        GPXEnhancer constant = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        GPXEnhancer paced = constant.withPacing(new PacingPlanner());
        GPXPath c = ride(constant, route);
        GPXPath p = ride(paced, route);
        double tc = c.get(PropertyKeys.elapsed, c.size() - 1);
        double tp = p.get(PropertyKeys.elapsed, p.size() - 1);
        System.out.printf(
                Locale.ROOT,
                "| %s | %s | %.1f W | %s | %.1f W | %.2f %% | %.0f ms | %.0f ms |%n",
                name,
                hms(tc),
                NormalizedPower.ofPath(c),
                hms(tp),
                NormalizedPower.ofPath(p),
                100 * (1 - tp / tc),
                wallMs(constant, route),
                wallMs(paced, route));
    }

    private static GPXPath ride(GPXEnhancer enhancer, GPXPath route) {
        GPXPath path = route.copy();
        enhancer.virtualize(new GPX(null, List.of(path), List.of()), START, Course::getDefault, false);
        return path;
    }

    private static double wallMs(GPXEnhancer enhancer, GPXPath route) {
        for (int i = 0; i < 3; i++) {
            ride(enhancer, route);
        }
        double[] ms = new double[7];
        for (int i = 0; i < ms.length; i++) {
            GPXPath path = route.copy();
            GPX gpx = new GPX(null, List.of(path), List.of());
            long t0 = System.nanoTime();
            enhancer.virtualize(gpx, START, Course::getDefault, false);
            ms[i] = (System.nanoTime() - t0) / 1e6;
        }
        Arrays.sort(ms);
        return ms[ms.length / 2];
    }

    private static String hms(double seconds) {
        long s = Math.round(seconds);
        return String.format(Locale.ROOT, "%d:%02d:%02d", s / 3600, (s / 60) % 60, s % 60);
    }
}
