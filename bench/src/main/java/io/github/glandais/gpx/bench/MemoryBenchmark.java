package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.AuxCounters;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.openjdk.jol.info.GraphLayout;

/**
 * Retained heap per point of a loaded 1 M-point path, measured with JOL's {@link GraphLayout} (the
 * whole object graph reachable from the path). Reported as the auxiliary counter {@code
 * bytesPerPoint} of a single-shot run; the time measured is that of the graph walk, not meaningful.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 0)
@Measurement(iterations = 1)
@Fork(value = 1, jvmArgsAppend = {"-Xmx6g", "-Djol.magicFieldOffset=true"})
public class MemoryBenchmark {

    /** 1 M points. */
    static final int POINTS = 1_000_000;

    GPXPath built;

    /** The counters JMH reports beside the time. */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.EVENTS)
    public static class Footprint {
        /** Retained bytes per point. */
        public double bytesPerPoint;
        /** Retained megabytes for the whole path. */
        public double totalMB;

        void set(long bytes, long points) {
            bytesPerPoint = (double) bytes / points;
            totalMB = bytes / 1e6;
        }

        @Setup(Level.Iteration)
        public void reset() {
            bytesPerPoint = 0;
            totalMB = 0;
        }
    }

    @Setup
    public void setup() {
        built = BenchData.syntheticRide(POINTS, 6.0);
    }

    /**
     * A 1 M-point path built in memory with lat, lon, ele, time, hr, power, cadence, temperature and
     * the computed columns.
     */
    @Benchmark
    public long builtPath(Footprint f) {
        long bytes = GraphLayout.parseInstance(built).totalSize();
        f.set(bytes, built.size());
        return bytes;
    }
}
