package io.github.glandais.gpx.bench;

import org.openjdk.jmh.annotations.AuxCounters;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * Work counters reported by JMH beside the score of a throughput benchmark, as rates: bytes/s (for
 * the MB/s of readers and writers) and points/s. A benchmark adds the work of each call.
 */
public final class Counters {

    private Counters() {}

    /** Bytes processed, reported as {@code bytes} in bytes/s. */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.OPERATIONS)
    public static class Bytes {
        /** Bytes read or written. */
        public long bytes;

        /** Clears the counter before each iteration. */
        @Setup(Level.Iteration)
        public void clear() {
            bytes = 0;
        }
    }

    /** Points processed, reported as {@code points} in points/s. */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.OPERATIONS)
    public static class Points {
        /** Points processed. */
        public long points;

        /** Clears the counter before each iteration. */
        @Setup(Level.Iteration)
        public void clear() {
            points = 0;
        }
    }
}
