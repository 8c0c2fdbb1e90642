package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.climb.ClimbAnalysis;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;

/**
 * The heap an analysis needs on a path of {@value #POINTS} points (the point limit): the smallest
 * {@code -Xmx}, in steps of {@value #STEP_MB} MB, at which a child JVM builds a valid timed ride of
 * that size (880 km, 0.8 s apart: lat, lon, ele, time and the computed columns) and runs the
 * analysis without an {@link OutOfMemoryError}. {@code path} is the path alone; heap per point is
 * that smallest heap divided by the points, and the analysis's own share is the difference with
 * {@code path}.
 *
 * <p>{@code java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.AnalysisHeap report}
 * prints the table of docs/benchmarks.md.
 */
public final class AnalysisHeap {

    /** The path's points: the default point limit. */
    static final int POINTS = 1_000_000;

    /** The resolution of the search, MB. */
    static final int STEP_MB = 8;

    /** The analyses measured. */
    static final List<String> OPERATIONS = List.of("path", "climbs", "perDistance", "perSecond", "smooth", "fit");

    private AnalysisHeap() {}

    /** A valid timed ride: 0.88 m and 0.8 s between points, rolling hills. */
    static GPXPath ride(int n) {
        GPXPath path = new GPXPath("long ride", PathType.TRACK);
        double mPerDegLon = 111_319.49 * Math.cos(Math.toRadians(45));
        for (int i = 0; i < n; i++) {
            double d = i * 0.88;
            int k = path.addPoint(45.0, 5.0 + d / mPerDegLon);
            path.set(PropertyKeys.ele, k, 500 + 400 * Math.sin(d / 7000.0) + 50 * Math.sin(d / 900.0));
            path.set(PropertyKeys.time, k, 1_717_200_000.0 + i * 0.8);
        }
        path.trimToSize();
        path.computeArrays();
        return path;
    }

    static void run(String op, int n) throws IOException {
        GPXPath path = ride(n);
        switch (op) {
            case "path" -> {}
            case "climbs" -> ClimbAnalysis.analyse(path);
            case "perDistance" -> new GPXPerDistance().computeOnePointPerDistance(path, 10.0);
            case "perSecond" -> new GPXPerSecond().computeOnePointPerSecond(path);
            case "smooth" -> new SmoothService().smoothEle(path, 150.0);
            case "fit" -> {
                Path file = Files.createTempFile("analysis-heap-", ".fit");
                try {
                    new FitFileWriter().writeActivity(path, file);
                } finally {
                    Files.deleteIfExists(file);
                }
            }
            default -> throw new IllegalArgumentException("unknown analysis " + op);
        }
    }

    /** @return whether {@code op} succeeds in a child JVM with {@code -Xmx<mb>m} */
    static boolean fits(String op, int mb) {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        try {
            Process p = new ProcessBuilder(
                            java,
                            "-Xmx" + mb + "m",
                            "-XX:+UseSerialGC",
                            "-cp",
                            System.getProperty("java.class.path"),
                            AnalysisHeap.class.getName(),
                            "run",
                            op,
                            Integer.toString(POINTS))
                    .redirectErrorStream(true)
                    .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                    .start();
            if (!p.waitFor(600, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                return false;
            }
            return p.exitValue() == 0;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    /** @return the smallest heap, MB (multiple of {@link #STEP_MB}), at which {@code op} succeeds */
    static int minimalHeapMb(String op) {
        int lo = 0; // fails (or untested) at lo
        int hi = 1024 / STEP_MB; // succeeds at hi
        if (!fits(op, hi * STEP_MB)) {
            return -1;
        }
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (fits(op, mid * STEP_MB)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        return hi * STEP_MB;
    }

    /**
     * @param args {@code run OPERATION POINTS} (the child) or {@code report}
     * @throws IOException when the FIT file cannot be written
     */
    public static void main(String[] args) throws IOException {
        if (args.length == 3 && "run".equals(args[0])) {
            run(args[1], Integer.parseInt(args[2]));
            return;
        }
        int base = minimalHeapMb("path");
        System.out.println("| analysis (10^6 points) | smallest -Xmx | heap per point | analysis's own share |");
        System.out.println("|---|---|---|---|");
        for (String op : OPERATIONS) {
            int mb = op.equals("path") ? base : minimalHeapMb(op);
            System.out.printf(
                    Locale.ROOT,
                    "| %s | %d MB | %.0f B | %s |%n",
                    op,
                    mb,
                    mb * 1048576.0 / POINTS,
                    op.equals("path")
                            ? "-"
                            : String.format(Locale.ROOT, "%.0f B/point", (mb - base) * 1048576.0 / POINTS));
        }
    }
}
