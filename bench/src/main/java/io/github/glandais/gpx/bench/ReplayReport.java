package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.virtual.MovingTime;
import io.github.glandais.gpx.virtual.RideSummary;
import io.github.glandais.gpx.virtual.rider.AirDensityRule;
import io.github.glandais.gpx.virtual.rider.RiderCalibration;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * The replay and calibration figures of issue 21 ({@code docs/virtual.md}, "Your own rider"):
 *
 * <ol>
 *   <li>every ride with power replayed with its own power by the default rider ({@code virtualize
 *       --power-from-data --no-elevation-fix}): the error against its real moving time ({@link
 *       MovingTime}), with the air density fixed at 1.225 kg/m³ and from the file;
 *   <li>each ride cut in two halves written as GPX (time, elevation, power, temperature, as a user
 *       would cut it) and read back; calibrated ({@code calibrate --method timematch}) on one, the
 *       other replayed with the profile, both ways. The virtual moving time is {@link RideSummary}'s
 *       (time inside segments, what {@code virtualize --json} prints); the next column scores the
 *       same output by {@link MovingTime}, the real moving time's own definition, and the last gives
 *       the other half's power dropouts while riding ({@link RiderCalibration#dropouts}).
 * </ol>
 *
 * Rides with power on fewer than half of their points, without positions or with less than 10
 * minutes of moving time are listed as skipped. Reproduce:
 *
 * <pre>
 * mvn -q -Pbench -pl bench -am package -DskipTests
 * java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.ReplayReport \
 *      ../shared/testdata/fit/hr_power ../shared/testdata/gpx/cycling
 * </pre>
 */
public final class ReplayReport {

    private ReplayReport() {}

    /**
     * Prints the two tables (markdown) on stdout, progress on stderr.
     *
     * @param args GPX/FIT files and folders
     * @throws IOException if a file cannot be read or a half written
     */
    public static void main(String[] args) throws IOException {
        if (args.length == 0) {
            throw new IllegalArgumentException("usage: ReplayReport FILE|DIR...");
        }
        PrintStream out = System.out;
        PrintStream err = System.err;
        List<Path> files = new ArrayList<>();
        for (String a : args) {
            Path p = Path.of(a);
            if (Files.isDirectory(p)) {
                try (Stream<Path> s = Files.walk(p)) {
                    s.filter(f -> f.toString().endsWith(".fit") || f.toString().endsWith(".gpx"))
                            .sorted()
                            .forEach(files::add);
                }
            } else {
                files.add(p);
            }
        }
        RiderCalibration calibration = new RiderCalibration();
        RiderProfile fixed = RiderProfile.defaults().withAirDensity(AirDensityRule.fixed(1.225), "bench");
        RiderProfile file = RiderProfile.defaults();
        List<GPXPath> rides = new ArrayList<>();
        List<String> names = new ArrayList<>();
        out.println("| ride | real moving | replay, ρ 1.225 | replay, ρ from file |");
        out.println("|---|---|---|---|");
        List<Double> errors = new ArrayList<>();
        for (Path f : files) {
            String name = f.getFileName().toString();
            GPXPath path;
            try {
                GPX gpx = TrackFiles.read(f);
                path = gpx.getPaths().stream()
                        .filter(p -> !p.isEmpty())
                        .findFirst()
                        .orElse(null);
            } catch (IOException | RuntimeException e) {
                err.println("skipped " + name + ": " + e.getMessage());
                continue;
            }
            if (path == null) {
                err.println("skipped " + name + ": no points");
                continue;
            }
            try {
                RiderCalibration.checkRide(path, name);
            } catch (IllegalArgumentException e) {
                err.println("skipped " + e.getMessage());
                continue;
            }
            double real = MovingTime.movingTimeS(path);
            double a = calibration.replayMovingTimeS(path, fixed);
            double b = calibration.replayMovingTimeS(path, file);
            double eb = 100 * (b - real) / real;
            errors.add(Math.abs(eb));
            out.printf(
                    Locale.ROOT, "| %s | %s | %+.1f %% | %+.1f %% |%n", name, hms(real), 100 * (a - real) / real, eb);
            rides.add(path);
            names.add(name);
        }
        out.printf(Locale.ROOT, "%nmedian |error| (ρ from file): %.1f %%%n%n", median(errors));
        out.println("| ride | calibrated on | factor | other half, default rider | other half, calibrated |"
                + " (output scored by MovingTime) | other half's power dropouts |");
        out.println("|---|---|---|---|---|---|---|");
        Path dir = Files.createTempDirectory("replay-report");
        List<Double> halfErrors = new ArrayList<>();
        int within = 0;
        for (int r = 0; r < rides.size(); r++) {
            GPXPath[] half = halves(rides.get(r), names.get(r), dir);
            for (int h = 0; h < 2; h++) {
                String label = names.get(r) + " half " + (h + 1);
                RiderProfile p;
                try {
                    p = calibration.calibrate(
                            half[h], label, RiderProfile.defaults(), RiderCalibration.Method.TIMEMATCH);
                    RiderCalibration.checkRide(half[1 - h], label);
                } catch (IllegalArgumentException e) {
                    err.println("skipped " + e.getMessage());
                    continue;
                }
                GPXPath other = half[1 - h];
                double real = MovingTime.movingTimeS(other);
                double before = 100 * (calibration.replayMovingTimeS(other, RiderProfile.defaults()) - real) / real;
                GPXPath virtual = calibration.replay(other, p);
                double after = 100 * (RideSummary.of(virtual).movingTimeS() - real) / real;
                // the same output scored by the definition of the real moving time
                double scored = 100 * (MovingTime.movingTimeS(virtual) - real) / real;
                RiderCalibration.PowerDropouts dropouts = RiderCalibration.dropouts(other);
                halfErrors.add(Math.abs(after));
                if (Math.abs(after) <= 5) {
                    within++;
                }
                out.printf(
                        Locale.ROOT,
                        "| %s | half %d | %.3f | %+.1f %% | %+.1f %% | %+.1f %% | %d (%.0f s) |%n",
                        names.get(r),
                        h + 1,
                        p.resistanceFactor(),
                        before,
                        after,
                        scored,
                        dropouts.runs(),
                        dropouts.seconds());
            }
        }
        out.printf(
                Locale.ROOT,
                "%n%d of %d halves within ±5 %%, median |error| %.1f %%%n",
                within,
                halfErrors.size(),
                median(halfErrors));
    }

    /** The two halves of a ride (by points), each written as GPX and read back. */
    static GPXPath[] halves(GPXPath path, String name, Path dir) throws IOException {
        int n = path.size();
        GPXPath[] out = new GPXPath[2];
        for (int h = 0; h < 2; h++) {
            GPXPath c = path.copy();
            boolean[] keep = new boolean[n];
            Arrays.fill(keep, h == 0 ? 0 : n / 2, h == 0 ? n / 2 : n, true);
            c.retain(keep);
            Path gpx = dir.resolve(name + "." + (h + 1) + ".gpx");
            new GPXFileWriter().write(c, gpx);
            out[h] = TrackFiles.read(gpx).getPaths().get(0);
            if (!out[h].has(PropertyKeys.power)) {
                throw new IllegalStateException(gpx + " lost its power");
            }
        }
        return out;
    }

    private static double median(List<Double> values) {
        if (values.isEmpty()) {
            return Double.NaN;
        }
        double[] v = values.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return v.length % 2 == 1 ? v[v.length / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
    }

    private static String hms(double s) {
        long t = Math.round(s);
        return String.format(Locale.ROOT, "%d:%02d:%02d", t / 3600, (t / 60) % 60, t % 60);
    }
}
