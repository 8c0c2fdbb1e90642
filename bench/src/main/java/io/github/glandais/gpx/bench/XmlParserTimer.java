package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * The comparison of {@code docs/benchmarks.md} "Choice of the XML parser" on a loaded machine: the
 * bare StAX scan (every event pulled, nothing done) and our full GPX parser (fast path off) on the
 * JDK's parser, Aalto and Woodstox, interleaved round by round in one JVM so that every variant
 * sees the same load, each timed by thread CPU time; prints the best of N rounds per variant (ms
 * and MB/s of CPU time, 10⁶ bytes).
 *
 * <pre>
 * java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.XmlParserTimer [FILE.gpx] [ROUNDS]
 * </pre>
 */
public final class XmlParserTimer {

    private static final String PROPERTY = "gpx2web.xml.parser";
    private static final String[] PARSERS = {"jdk", "aalto", "woodstox"};

    private XmlParserTimer() {}

    /**
     * @param args the file (default: the BWR GPX), the number of rounds (default 60)
     * @throws Exception if the file cannot be read or parsed
     */
    public static void main(String[] args) throws Exception {
        Path file = args.length > 0 ? Path.of(args[0]) : BenchData.bwr();
        int rounds = args.length > 1 ? Integer.parseInt(args[1]) : 60;
        byte[] bytes = Files.readAllBytes(file);
        XMLInputFactory[] factories = {
            XMLInputFactory.newDefaultFactory(),
            factory("com.fasterxml.aalto.stax.InputFactoryImpl"),
            factory("com.ctc.wstx.stax.WstxInputFactory")
        };
        for (XMLInputFactory f : factories) {
            f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
            f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
            f.setProperty(XMLInputFactory.IS_COALESCING, false);
        }
        GPXFileReader full = new GPXFileReader().withFastPath(false);
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        long[] bestScan = new long[3];
        long[] bestFull = new long[3];
        java.util.Arrays.fill(bestScan, Long.MAX_VALUE);
        java.util.Arrays.fill(bestFull, Long.MAX_VALUE);
        int warm = Math.max(10, rounds / 3);
        for (int round = 0; round < warm + rounds; round++) {
            for (int p = 0; p < 3; p++) {
                long t = mx.getCurrentThreadCpuTime();
                scan(factories[p], bytes);
                long scanNs = mx.getCurrentThreadCpuTime() - t;
                System.setProperty(PROPERTY, PARSERS[p]);
                t = mx.getCurrentThreadCpuTime();
                read(full, bytes);
                long fullNs = mx.getCurrentThreadCpuTime() - t;
                if (round >= warm) {
                    bestScan[p] = Math.min(bestScan[p], scanNs);
                    bestFull[p] = Math.min(bestFull[p], fullNs);
                }
            }
        }
        System.clearProperty(PROPERTY);
        System.out.printf(
                Locale.ROOT,
                "%s, %d bytes, best of %d interleaved rounds, thread CPU time%n",
                file.getFileName(),
                bytes.length,
                rounds);
        for (int p = 0; p < 3; p++) {
            System.out.printf(
                    Locale.ROOT,
                    "%-9s bare scan %7.1f ms %6.0f MB/s   full parser %7.1f ms %6.0f MB/s   parser share %3.0f %%%n",
                    PARSERS[p],
                    bestScan[p] / 1e6,
                    bytes.length * 1e3 / bestScan[p],
                    bestFull[p] / 1e6,
                    bytes.length * 1e3 / bestFull[p],
                    100.0 * bestScan[p] / bestFull[p]);
        }
    }

    private static XMLInputFactory factory(String className) throws ReflectiveOperationException {
        return (XMLInputFactory)
                Class.forName(className).getDeclaredConstructor().newInstance();
    }

    private static int scan(XMLInputFactory f, byte[] bytes) throws XMLStreamException {
        XMLStreamReader r = f.createXMLStreamReader(new ByteArrayInputStream(bytes));
        int events = 0;
        while (r.hasNext()) {
            events += r.next();
        }
        r.close();
        return events;
    }

    private static Object read(GPXFileReader reader, byte[] bytes) throws IOException {
        return reader.read(new ByteArrayInputStream(bytes), "bwr.gpx");
    }
}
