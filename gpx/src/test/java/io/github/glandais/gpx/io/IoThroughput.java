package io.github.glandais.gpx.io;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * A quick throughput check of {@link GPXFileReader} and {@link GPXFileWriter} (not a test, not a
 * JMH benchmark): reads a GPX from memory and writes it to a counting stream in loops of 2 s of
 * thread CPU time, printing MB/s of GPX bytes per CPU second and per wall second.
 *
 * <pre>{@code
 * mvn -q -pl gpx test-compile
 * java -cp gpx/target/classes:gpx/target/test-classes:$(cat cp.txt) io.github.glandais.gpx.io.IoThroughput \
 *     ../shared/testdata/gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx
 * }</pre>
 */
public final class IoThroughput {

    private IoThroughput() {}

    /** Counts bytes and drops them. */
    private static final class Counting extends OutputStream {
        long bytes;

        @Override
        public void write(int b) {
            bytes++;
        }

        @Override
        public void write(byte[] b, int off, int len) {
            bytes += len;
        }
    }

    /**
     * @param args the GPX file, and optionally the number of rounds (default 10)
     * @throws IOException if the file cannot be read
     */
    public static void main(String[] args) throws IOException {
        Path file = Path.of(args[0]);
        int rounds = args.length > 1 ? Integer.parseInt(args[1]) : 10;
        byte[] bytes = Files.readAllBytes(file);
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        GPXFileReader reader = new GPXFileReader();
        GPXFileWriter writer = new GPXFileWriter();
        GPX gpx = reader.read(file);
        for (int round = 0; round < rounds; round++) {
            long cpu0 = mx.getCurrentThreadCpuTime();
            long wall0 = System.nanoTime();
            long read = 0;
            while (mx.getCurrentThreadCpuTime() - cpu0 < 2_000_000_000L) {
                reader.read(new ByteArrayInputStream(bytes), file.toString());
                read += bytes.length;
            }
            report("read ", read, mx.getCurrentThreadCpuTime() - cpu0, System.nanoTime() - wall0);
            cpu0 = mx.getCurrentThreadCpuTime();
            wall0 = System.nanoTime();
            Counting out = new Counting();
            while (mx.getCurrentThreadCpuTime() - cpu0 < 2_000_000_000L) {
                writer.write(gpx, out);
            }
            report("write", out.bytes, mx.getCurrentThreadCpuTime() - cpu0, System.nanoTime() - wall0);
        }
    }

    private static void report(String what, long bytes, long cpuNs, long wallNs) {
        System.out.println(String.format(
                Locale.ROOT,
                "%s %7.1f MB/s CPU  %7.1f MB/s wall",
                what,
                bytes / 1e6 / (cpuNs / 1e9),
                bytes / 1e6 / (wallNs / 1e9)));
    }
}
