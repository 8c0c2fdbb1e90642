package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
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
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Our full GPX parser (fast path off, {@code GPXFileReader.withFastPath(false)}) on the BWR GPX from
 * memory, on each StAX parser the reader can use ({@code -Dgpx2web.xml.parser}): Aalto (the
 * default), the JDK's (the fallback without Aalto) and Woodstox 7 (for the comparison only). Beside
 * {@code GpxReadBenchmark.staxScan*}, the bare scans of the same bytes, this is the reader's own
 * work on top of each parser. Throughput in files/s; the {@code bytes} counter gives bytes/s.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 2)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class XmlParserBenchmark {

    private static final String PROPERTY = "gpx2web.xml.parser";

    byte[] bwr;
    private final GPXFileReader full = new GPXFileReader().withFastPath(false);

    @Setup
    public void setup() {
        bwr = BenchData.bytes(BenchData.bwr());
    }

    @TearDown
    public void tearDown() {
        System.clearProperty(PROPERTY);
    }

    private Object read(String parser, Counters.Bytes b) throws IOException {
        System.setProperty(PROPERTY, parser); // read at each document's opening
        b.bytes += bwr.length;
        return full.read(new ByteArrayInputStream(bwr), "bwr.gpx");
    }

    /** The full parser on Aalto 1.3.3 (what {@code GpxReadBenchmark.oursFullParser} measures). */
    @Benchmark
    public Object fullParserAalto(Counters.Bytes b) throws IOException {
        return read("aalto", b);
    }

    /** The full parser on the JDK's StAX parser (what an embedder without Aalto gets). */
    @Benchmark
    public Object fullParserJdk(Counters.Bytes b) throws IOException {
        return read("jdk", b);
    }

    /** The full parser on Woodstox 7.3.0 (the other candidate; a bench dependency only). */
    @Benchmark
    public Object fullParserWoodstox(Counters.Bytes b) throws IOException {
        return read("woodstox", b);
    }
}
