package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Writing the BWR ride (32 k points with hr, cadence, power, temperature) to a byte-counting sink
 * (no disk I/O timed), ours against jpx 3.2.1 writing the document jpx read from the same file. The
 * {@code bytes} counter is each writer's own output size per second (they differ: jpx keeps the
 * extensions as it read them and indents).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 2)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class GpxWriteBenchmark {

    GPX oursGpx;
    io.jenetics.jpx.GPX jpxGpx;
    private final GPXFileWriter ours = new GPXFileWriter();

    /** Counts bytes, keeps none. */
    static final class CountingSink extends OutputStream {
        long count;

        @Override
        public void write(int b) {
            count++;
        }

        @Override
        public void write(byte[] b, int off, int len) {
            count += len;
        }
    }

    @Setup
    public void setup() throws IOException {
        byte[] bwr = BenchData.bytes(BenchData.bwr());
        oursGpx = new GPXFileReader().read(new ByteArrayInputStream(bwr), "bwr.gpx");
        jpxGpx = io.jenetics.jpx.GPX.Reader.DEFAULT.read(new ByteArrayInputStream(bwr));
        CountingSink a = new CountingSink();
        ours.write(oursGpx, a);
        CountingSink b = new CountingSink();
        io.jenetics.jpx.GPX.Writer.DEFAULT.write(jpxGpx, b);
        System.out.printf(java.util.Locale.ROOT, "%noutput sizes: ours %d bytes, jpx %d bytes%n", a.count, b.count);
    }

    @Benchmark
    public long ours(Counters.Bytes b) throws IOException {
        CountingSink sink = new CountingSink();
        ours.write(oursGpx, sink);
        b.bytes += sink.count;
        return sink.count;
    }

    @Benchmark
    public long jpx(Counters.Bytes b) throws IOException {
        CountingSink sink = new CountingSink();
        io.jenetics.jpx.GPX.Writer.DEFAULT.write(jpxGpx, sink);
        b.bytes += sink.count;
        return sink.count;
    }
}
