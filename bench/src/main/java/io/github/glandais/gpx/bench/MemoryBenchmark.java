package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.AuxCounters;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.openjdk.jol.info.GraphLayout;

/**
 * Retained heap per point of a loaded 1 M-point path (target: the path in ≤ 200 MB), measured with
 * JOL's {@link GraphLayout}: the size of the whole object graph reachable from the document.
 * Reported as the auxiliary counters {@code bytesPerPoint} and {@code totalMB} of a single-shot run
 * (the time is that of JOL's graph walk: ignore it).
 *
 * <ul>
 *   <li>{@code loadedOurs}: a 1 M-point GPX file (lat, lon, ele, time: a 1 Hz ride of 11.6 days,
 *       written once into the temporary folder and kept) read by our reader (with its computed
 *       columns: distance, elapsed, grade, bearing, speed);
 *   <li>{@code loadedOurs100k} / {@code loadedJpx100k}: its first 100 k points, read by ours and by
 *       jpx 3.2.1 (jpx does not load the 1 M-point file in 8 GB of heap);
 *   <li>{@code builtOurs}: a 1 M-point path built in memory with 8 recorded columns (adds hr, power,
 *       cadence, temperature) and the computed ones;
 *   <li>{@code analysisHeap}: for each analysis ({@code climbs}, {@code perDistance}, {@code
 *       perSecond}, {@code smooth}, {@code fit} writing, and {@code path} alone), the heap it needs
 *       on a 1 M-point ride, found as the smallest {@code -Xmx} of a child JVM that runs it ({@link
 *       AnalysisHeap}): {@code bytesPerPoint} is that heap per point, {@code totalMB} the heap.
 * </ul>
 */
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 0)
@Measurement(iterations = 1)
@Fork(
        value = 1,
        jvmArgsAppend = {"-Xmx8g", "-Djdk.attach.allowAttachSelf=true"})
public class MemoryBenchmark {

    /** 1 M points. */
    static final int POINTS = 1_000_000;

    /** The counters JMH reports beside the time. */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.EVENTS)
    public static class Footprint {
        /** Retained bytes per point. */
        public double bytesPerPoint;
        /** Retained megabytes for the whole document. */
        public double totalMB;

        long set(Object root, long points) {
            long bytes = GraphLayout.parseInstance(root).totalSize();
            bytesPerPoint = (double) bytes / points;
            totalMB = bytes / 1e6;
            return bytes;
        }

        @Setup(Level.Iteration)
        public void reset() {
            bytesPerPoint = 0;
            totalMB = 0;
        }
    }

    /**
     * A GPX file of {@code points} points (lat, lon, ele, time), generated once into the temporary
     * folder and kept between runs.
     */
    static Path gpxFile(int points) {
        Path file = Path.of(System.getProperty("java.io.tmpdir"), "gpx2web-bench-" + points + "-v1.gpx");
        if (Files.exists(file)) {
            return file;
        }
        GPXPath path = new GPXPath(points + " points", PathType.TRACK);
        GPXPath ride = BenchData.syntheticRide(points, 6.0);
        for (int i = 0; i < points; i++) {
            int k = path.addPoint(ride.get(PropertyKeys.lat, i), ride.get(PropertyKeys.lon, i));
            path.set(PropertyKeys.ele, k, ride.get(PropertyKeys.ele, i));
            path.set(PropertyKeys.time, k, 1_700_000_000.0 + i);
        }
        path.computeArrays();
        try {
            Path part = file.resolveSibling(
                    file.getFileName() + "." + ProcessHandle.current().pid() + ".part");
            new GPXFileWriter().write(new GPX(points + " points", List.of(path), List.of()), part);
            Files.move(part, file, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return file;
    }

    /** The 1 M-point file. */
    @State(Scope.Benchmark)
    public static class File1M {
        Path file;

        @Setup
        public void setup() {
            file = gpxFile(POINTS);
        }
    }

    /** The same ride cut at 100 k points, for jpx (which needs more than 8 GB for the 1 M one). */
    @State(Scope.Benchmark)
    public static class File100k {
        Path file;

        @Setup
        public void setup() {
            file = gpxFile(100_000);
        }
    }

    /** A 1 M-point path built in memory. */
    @State(Scope.Benchmark)
    public static class Built {
        GPXPath path;

        @Setup
        public void setup() {
            path = BenchData.syntheticRide(POINTS, 6.0);
        }
    }

    @Benchmark
    public long loadedOurs(File1M f, Footprint footprint) throws IOException {
        GPX gpx = new GPXFileReader().read(f.file);
        return footprint.set(gpx, gpx.getPointCount());
    }

    @Benchmark
    public long loadedOurs100k(File100k f, Footprint footprint) throws IOException {
        GPX gpx = new GPXFileReader().read(f.file);
        return footprint.set(gpx, gpx.getPointCount());
    }

    @Benchmark
    public long loadedJpx100k(File100k f, Footprint footprint) throws IOException {
        io.jenetics.jpx.GPX gpx = io.jenetics.jpx.GPX.Reader.DEFAULT.read(f.file);
        long points = gpx.tracks()
                .flatMap(io.jenetics.jpx.Track::segments)
                .mapToLong(s -> s.getPoints().size())
                .sum();
        return footprint.set(gpx, points);
    }

    @Benchmark
    public long builtOurs(Built b, Footprint footprint) {
        return footprint.set(b.path, b.path.size());
    }

    /** The analysis whose heap {@link #analysisHeap} measures. */
    @State(Scope.Benchmark)
    public static class Analysis {
        /** One of {@link AnalysisHeap#OPERATIONS}. */
        @Param({"path", "climbs", "perDistance", "perSecond", "smooth", "fit"})
        public String op;
    }

    @Benchmark
    public long analysisHeap(Analysis a, Footprint footprint) {
        int mb = AnalysisHeap.minimalHeapMb(a.op);
        footprint.bytesPerPoint = mb * 1048576.0 / AnalysisHeap.POINTS;
        footprint.totalMB = mb * 1.048576;
        return mb;
    }
}
