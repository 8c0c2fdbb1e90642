package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.concurrent.TimeUnit;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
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
 * Reading the 10.8 MB, 32 k-point BWR GPX from memory (and, beside it, the GPS spike filter on the
 * path read, {@code spikeDetect}) (no disk I/O timed), ours against jpx 3.2.1,
 * ours with the fast path off ({@code oursFullParser}), and bare StAX scans of the same bytes with
 * the JDK's parser, Aalto and Woodstox (every event pulled, nothing done with it) as the ceiling of
 * any StAX reader. Throughput in files/s; the {@code bytes} counter gives
 * bytes/s (MB/s = bytes/s ÷ 10⁶). One thread (JMH's default), so "on one core".
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 3, time = 3)
@Measurement(iterations = 3, time = 2)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class GpxReadBenchmark {

    byte[] bwr;
    private final GPXFileReader ours = new GPXFileReader();
    private final GPXFileReader oursFull = new GPXFileReader().withFastPath(false);
    /** The JDK's own parser, whatever else is on the class path. */
    private final XMLInputFactory stax = XMLInputFactory.newDefaultFactory();

    // by name: Woodstox 7's classes carry OSGi annotations that javac warns about when linked
    private final XMLInputFactory aalto = factory("com.fasterxml.aalto.stax.InputFactoryImpl");
    private final XMLInputFactory woodstox = factory("com.ctc.wstx.stax.WstxInputFactory");

    private static XMLInputFactory factory(String className) {
        try {
            return (XMLInputFactory)
                    Class.forName(className).getDeclaredConstructor().newInstance();
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException(className, e);
        }
    }

    private final GpsSpikeFilter spikes = new GpsSpikeFilter();
    private GPXPath bwrPath;

    @Setup
    public void setup() throws IOException {
        bwr = BenchData.bytes(BenchData.bwr());
        bwrPath = ours.read(new ByteArrayInputStream(bwr), "bwr.gpx").getPaths().get(0);
        stax.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        stax.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
        for (XMLInputFactory f : new XMLInputFactory[] {aalto, woodstox}) {
            f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
            f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
            f.setProperty(XMLInputFactory.IS_COALESCING, false);
        }
    }

    @Benchmark
    public Object ours(Counters.Bytes b) throws IOException {
        b.bytes += bwr.length;
        return ours.read(new ByteArrayInputStream(bwr), "bwr.gpx");
    }

    /**
     * {@link GpsSpikeFilter#detect} on the path read from the same bytes (the reader runs it too):
     * its share of reading is this benchmark's files/s over {@link #ours}'s, inverted.
     */
    @Benchmark
    public Object spikeDetect(Counters.Bytes b) {
        b.bytes += bwr.length;
        return spikes.detect(bwrPath);
    }

    /** A 10⁶-point timed path whose every leg is an impossible jump (random points in a 1° square). */
    @State(Scope.Benchmark)
    public static class HostilePath {
        GPXPath path;

        @Setup
        public void setup() {
            java.util.Random random = new java.util.Random(5);
            path = new GPXPath("hostile", io.github.glandais.gpx.data.PathType.TRACK);
            for (int i = 0; i < 1_000_000; i++) {
                int k = path.addPoint(45 + random.nextDouble(), 6 + random.nextDouble());
                path.set(io.github.glandais.gpx.data.PropertyKeys.time, k, 1.7e9 + i);
            }
            path.computeArrays();
        }
    }

    /**
     * {@link GpsSpikeFilter#detect} on {@link HostilePath}: every point opens a suspected block, the
     * worst case of the look-ahead; linear, files/s here is passes over 10⁶ points per second.
     */
    @Benchmark
    public Object spikeDetectHostile(HostilePath h) {
        return spikes.detect(h.path);
    }

    @Benchmark
    public Object jpx(Counters.Bytes b) throws IOException {
        b.bytes += bwr.length;
        return io.jenetics.jpx.GPX.Reader.DEFAULT.read(new ByteArrayInputStream(bwr));
    }

    /**
     * Our reader with its byte-level fast path off ({@code
     * GPXFileReader.withFastPath(false)}): the full StAX parser every time.
     */
    @Benchmark
    public Object oursFullParser(Counters.Bytes b) throws IOException {
        b.bytes += bwr.length;
        return oursFull.read(new ByteArrayInputStream(bwr), "bwr.gpx");
    }

    @Benchmark
    public int staxScanJdk(Counters.Bytes b) throws XMLStreamException {
        return scan(stax, b);
    }

    /** The bare scan with Aalto 1.3.3 (every event pulled, nothing done with it). */
    @Benchmark
    public int staxScanAalto(Counters.Bytes b) throws XMLStreamException {
        return scan(aalto, b);
    }

    /** The bare scan with Woodstox 7.3.0 (every event pulled, nothing done with it). */
    @Benchmark
    public int staxScanWoodstox(Counters.Bytes b) throws XMLStreamException {
        return scan(woodstox, b);
    }

    private int scan(XMLInputFactory factory, Counters.Bytes b) throws XMLStreamException {
        b.bytes += bwr.length;
        XMLStreamReader r = factory.createXMLStreamReader(new ByteArrayInputStream(bwr));
        int events = 0;
        while (r.hasNext()) {
            events += r.next();
        }
        r.close();
        return events;
    }
}
