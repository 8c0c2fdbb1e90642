package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import javax.xml.stream.XMLStreamReader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The full GPX and TCX parsers on Aalto (the default) and on the JDK's parser (what an embedder who
 * excludes Aalto gets) give the same outcome — the same document, warnings, skipped points, errors
 * with their line and column, refusals — on every GPX and TCX of the corpus ({@code
 * ../shared/testdata}), every bundled test file and the hostile and broken documents below; strict
 * and lenient, fast path off (the full parser on every document) and on.
 *
 * <p>One exception, by design: the text of a well-formedness error ("malformed XML: ...") is the
 * parser's own, and the two parsers notice some of them at different places (Aalto at the end of a
 * mismatched end tag, the JDK at its name). There the outcome must be the same error class, the same
 * line, and a {@code malformed XML} reason with both; {@link #malformedXmlDiffersOnlyInItsWording}
 * checks that this relaxation is needed and not hiding anything else.
 */
class XmlParserDifferentialTest {

    private static final String HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            + "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";
    private static final String PT =
            "<trkpt lat=\"45.1\" lon=\"6.2\"><ele>100.5</ele><time>2024-05-01T10:00:00Z</time></trkpt>\n";

    static Stream<Path> corpus() {
        List<Path> files = new ArrayList<>(TestData.files("gpx", "gpx"));
        files.addAll(TestData.files("tcx", "tcx"));
        files.addAll(TestData.files("expected", "gpx"));
        return files.stream();
    }

    static Stream<String> bundled() throws IOException {
        List<String> names = new ArrayList<>();
        for (String dir : new String[] {"/corpus/gpx", "/tcx"}) {
            java.net.URL url = XmlParserDifferentialTest.class.getResource(dir);
            if (url == null || !"file".equals(url.getProtocol())) {
                continue;
            }
            try (Stream<Path> s = Files.walk(Path.of(java.net.URI.create(url.toString())))) {
                s.filter(Files::isRegularFile)
                        .filter(p ->
                                p.toString().endsWith(".gpx") || p.toString().endsWith(".tcx"))
                        .forEach(p -> names.add(p.toString()));
            }
        }
        assertTrue(names.size() > 5, "bundled test files found: " + names);
        return names.stream().sorted();
    }

    /** Hostile, broken and unusual documents, by name. */
    static Stream<Object[]> crafted() {
        List<Object[]> docs = new ArrayList<>();
        String track = "<trk><name>n</name><trkseg>\n" + PT + PT.replace("10:00:00", "10:00:05") + "</trkseg></trk>\n";
        add(docs, "plain", HEAD + track + "</gpx>");
        add(
                docs,
                "xxe",
                "<?xml version=\"1.0\"?>\n<!DOCTYPE gpx [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>\n"
                        + HEAD.substring(22) + "<trk><name>&x;</name></trk></gpx>");
        add(
                docs,
                "entity expansion",
                "<?xml version=\"1.0\"?>\n<!DOCTYPE gpx [<!ENTITY a \"aaaaaaaa\">"
                        + "<!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;\">]>\n" + HEAD.substring(22)
                        + "<trk><name>&b;</name></trk></gpx>");
        add(docs, "truncated doctype", "<!DOCTYPE gpx [");
        add(docs, "undeclared entity", HEAD + "<trk><name>a&nbsp;b</name></trk></gpx>");
        add(
                docs,
                "predefined and numeric references",
                HEAD + "<trk><name>a&amp;b&#233;&#x20AC;&lt;&gt;&quot;&apos;</name>"
                        + "<desc><![CDATA[x < y]]> and more</desc><trkseg>" + PT + "</trkseg></trk></gpx>");
        add(docs, "comment and pi", HEAD + "<!-- c --><?pi x?>" + track + "<!-- end --></gpx>");
        add(docs, "bad number", HEAD + "<trk><trkseg>\n" + PT.replace("100.5", "abc") + "</trkseg></trk></gpx>");
        add(docs, "bad latitude", HEAD + "<trk><trkseg>\n" + PT.replace("45.1", "95.1") + "</trkseg></trk></gpx>");
        add(docs, "missing lon", HEAD + "<wpt lat=\"1\"/>\n</gpx>");
        add(
                docs,
                "bad time",
                HEAD + "<trk><trkseg>\n" + PT.replace("2024-05-01T10", "2024-13-01T10") + "</trkseg></trk></gpx>");
        add(docs, "unknown element", HEAD + "<trk><foo>x</foo><trkseg>" + PT + "</trkseg></trk></gpx>");
        add(
                docs,
                "unbound prefix",
                HEAD + "<trk><trkseg>\n" + PT.replace("<ele>", "<x:hr>1</x:hr><ele>") + "</trkseg></trk></gpx>");
        add(
                docs,
                "namespace below the root",
                HEAD + "<trk><extensions><e:x xmlns:e=\"urn:e\">1</e:x></extensions>" + "<trkseg>" + PT
                        + "</trkseg></trk></gpx>");
        add(docs, "mismatched end tag", HEAD + "<trk><name>ab</nam></trk>\n</gpx>");
        add(docs, "truncated", HEAD + track.substring(0, track.length() / 2));
        add(docs, "content after root", HEAD + track + "</gpx><gpx/>");
        add(docs, "duplicate attribute", HEAD + "<wpt lat=\"1\" lat=\"2\" lon=\"3\"/></gpx>");
        add(docs, "illegal character reference", HEAD + "<trk><name>a&#1;b</name></trk></gpx>");
        add(docs, "control character", HEAD + "<trk><name>a\u0001b</name></trk></gpx>");
        add(docs, "not xml", "hello");
        add(docs, "empty", "");
        add(docs, "wrong root", "<?xml version=\"1.0\"?>\n<kml><x/></kml>");
        add(docs, "too deep", HEAD + "<extensions>" + "<a>".repeat(1100) + "</a>".repeat(1100) + "</extensions></gpx>");
        add(docs, "long text", HEAD + "<trk><name>" + "x".repeat((1 << 20) + 10) + "</name></trk></gpx>");
        add(docs, "long comment", HEAD + "<!--" + "x".repeat(1 << 17) + "--></gpx>");
        add(docs, "crlf", (HEAD + track + "</gpx>").replace("\n", "\r\n"));
        docs.add(new Object[] {
            "invalid utf-8", concat(HEAD + "<trk><name>a", new byte[] {(byte) 0xC3, 0x28}, "</name></trk></gpx>")
        });
        docs.add(new Object[] {
            "utf-8 bom", concat("", new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF}, HEAD + track + "</gpx>")
        });
        String latin = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + HEAD.substring(39)
                + "<trk><name>Col de l'Isèran</name><trkseg>" + PT + "</trkseg></trk></gpx>";
        docs.add(new Object[] {"iso-8859-1", latin.getBytes(StandardCharsets.ISO_8859_1)});
        docs.add(new Object[] {
            "iso-8859-1 undeclared",
            latin.replace(" encoding=\"ISO-8859-1\"", "").getBytes(StandardCharsets.ISO_8859_1)
        });
        String utf16 = latin.replace("ISO-8859-1", "UTF-16");
        docs.add(new Object[] {"utf-16 bom", utf16.getBytes(StandardCharsets.UTF_16)});
        docs.add(new Object[] {"utf-16le", utf16.replace("UTF-16", "UTF-16LE").getBytes(StandardCharsets.UTF_16LE)});
        docs.add(new Object[] {
            "windows-1252",
            latin.replace("ISO-8859-1", "windows-1252").replace("è", "€").getBytes(Charset.forName("windows-1252"))
        });
        String tcx =
                "<?xml version=\"1.0\"?>\n<TrainingCenterDatabase xmlns=\"http://www.garmin.com/xmlschemas/TrainingCenterDatabase/v2\">"
                        + "<Activities><Activity Sport=\"Biking\"><Id>2024-05-01T10:00:00Z</Id><Lap StartTime=\"2024-05-01T10:00:00Z\"><Track>\n"
                        + "<Trackpoint><Time>2024-05-01T10:00:00Z</Time><Position><LatitudeDegrees>45.1</LatitudeDegrees>"
                        + "<LongitudeDegrees>6.2</LongitudeDegrees></Position><AltitudeMeters>100</AltitudeMeters></Trackpoint>\n"
                        + "</Track></Lap></Activity></Activities></TrainingCenterDatabase>";
        add(docs, "tcx", tcx);
        add(docs, "tcx bad number", tcx.replace(">100<", ">1x0<"));
        add(docs, "tcx mismatched", tcx.replace("</Track>", "</Trak>"));
        return docs.stream();
    }

    private static void add(List<Object[]> docs, String name, String xml) {
        docs.add(new Object[] {name, xml.getBytes(StandardCharsets.UTF_8)});
    }

    private static byte[] concat(String a, byte[] mid, String b) {
        byte[] x = a.getBytes(StandardCharsets.UTF_8);
        byte[] y = b.getBytes(StandardCharsets.UTF_8);
        byte[] out = new byte[x.length + mid.length + y.length];
        System.arraycopy(x, 0, out, 0, x.length);
        System.arraycopy(mid, 0, out, x.length, mid.length);
        System.arraycopy(y, 0, out, x.length + mid.length, y.length);
        return out;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("corpus")
    void corpusFilesReadTheSameWithBothParsers(Path file) throws IOException {
        assertSame(file.getFileName().toString(), Files.readAllBytes(file));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("bundled")
    void bundledFilesReadTheSameWithBothParsers(String file) throws IOException {
        assertSame(file, Files.readAllBytes(Path.of(file)));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("crafted")
    void craftedDocumentsReadTheSameWithBothParsers(String name, byte[] bytes) {
        assertSame(name, bytes);
    }

    @Test
    void fuzzSeedsReadTheSameWithBothParsers() throws IOException {
        java.net.URL url = getClass().getResource("FastPathJazzerFuzzTestInputs");
        assertTrue(url != null && "file".equals(url.getProtocol()), "fuzz seeds found");
        List<Path> seeds;
        try (Stream<Path> s = Files.walk(Path.of(java.net.URI.create(url.toString())))) {
            seeds = s.filter(Files::isRegularFile).sorted().toList();
        }
        assertTrue(seeds.size() >= 3, seeds.toString());
        for (Path seed : seeds) {
            assertSame(seed.toString(), Files.readAllBytes(seed));
        }
    }

    /**
     * The relaxation of {@link #normalised} is needed (the parsers word a mismatched end tag
     * differently) and keeps the line, and the reader's own errors are compared in full.
     */
    @Test
    void malformedXmlDiffersOnlyInItsWording() throws Exception {
        byte[] doc = (HEAD + "<trk><name>ab</nam></trk>\n</gpx>").getBytes(StandardCharsets.UTF_8);
        GPXFileReader reader = new GPXFileReader().withFastPath(false);
        String jdk = XmlParsers.using(XmlParsers.Kind.JDK, () -> outcome(reader, "f.gpx", doc));
        String aalto = XmlParsers.using(XmlParsers.Kind.AALTO, () -> outcome(reader, "f.gpx", doc));
        assertNotEquals(jdk, aalto);
        assertTrue(
                jdk.contains("f.gpx: line 3, column ") && aalto.contains("f.gpx: line 3, column "), jdk + "\n" + aalto);
        assertEquals(normalised(jdk), normalised(aalto));
        byte[] bad = (HEAD + "<wpt lat=\"1\" lon=\"x\"/></gpx>").getBytes(StandardCharsets.UTF_8);
        String ours = XmlParsers.using(XmlParsers.Kind.AALTO, () -> outcome(reader, "f.gpx", bad));
        assertEquals(ours, normalised(ours), "our own errors are not normalised");
        assertEquals(XmlParsers.using(XmlParsers.Kind.JDK, () -> outcome(reader, "f.gpx", bad)), ours);
    }

    /** The parser the reader picks by default is Aalto (it is on the test class path). */
    @Test
    void aaltoIsTheDefaultAndTheJdkTheFallback() throws Exception {
        assertEquals(XmlParsers.Kind.AALTO, XmlParsers.kind());
        XMLStreamReader a = XmlParsers.factory(true, ReadLimits.defaults())
                .createXMLStreamReader(new ByteArrayInputStream("<a/>".getBytes(StandardCharsets.UTF_8)));
        assertTrue(
                a.getClass().getName().startsWith("com.fasterxml.aalto."),
                a.getClass().getName());
        XMLStreamReader j = XmlParsers.using(XmlParsers.Kind.JDK, () -> XmlParsers.factory(true, ReadLimits.defaults())
                .createXMLStreamReader(new ByteArrayInputStream("<a/>".getBytes(StandardCharsets.UTF_8))));
        assertTrue(
                j.getClass().getName().startsWith("com.sun.org.apache.xerces."),
                j.getClass().getName());
        // without namespace processing (the lenient second pass) always the JDK's
        XMLStreamReader plain = XmlParsers.factory(false, ReadLimits.defaults())
                .createXMLStreamReader(new ByteArrayInputStream("<a/>".getBytes(StandardCharsets.UTF_8)));
        assertTrue(
                plain.getClass().getName().startsWith("com.sun.org.apache.xerces."),
                plain.getClass().getName());
    }

    private static void assertSame(String name, byte[] bytes) {
        boolean tcx = name.toLowerCase(Locale.ROOT).endsWith(".tcx") || name.startsWith("tcx");
        for (boolean lenient : new boolean[] {false, true}) {
            List<Object> readers = new ArrayList<>();
            if (tcx) {
                readers.add(lenient ? TcxFileReader.lenient() : new TcxFileReader());
            } else {
                GPXFileReader base = lenient ? GPXFileReader.lenient() : new GPXFileReader();
                readers.add(base.withFastPath(false));
                readers.add(base.withFastPath(true));
            }
            for (Object reader : readers) {
                try {
                    String jdk = XmlParsers.using(XmlParsers.Kind.JDK, () -> outcome(reader, "f", bytes));
                    String aalto = XmlParsers.using(XmlParsers.Kind.AALTO, () -> outcome(reader, "f", bytes));
                    if (!jdk.equals(aalto)) {
                        assertEquals(
                                normalised(jdk),
                                normalised(aalto),
                                name + (lenient ? " lenient" : " strict") + ": JDK\n" + jdk + "\nAalto\n" + aalto);
                    }
                } catch (Exception e) {
                    throw new AssertionError(name, e);
                }
            }
        }
    }

    private static String outcome(Object reader, String source, byte[] bytes) {
        try (InputStream in = new ByteArrayInputStream(bytes)) {
            GPXReadResult r = reader instanceof TcxFileReader t
                    ? t.readDetailed(in, source)
                    : ((GPXFileReader) reader).readDetailed(in, source);
            return FastPathDifferential.describe(r);
        } catch (IOException | RuntimeException e) {
            return "throws " + e.getClass().getName() + ": " + e.getMessage();
        } catch (StackOverflowError e) {
            return "throws " + e.getClass().getName();
        }
    }

    /**
     * @param outcome an outcome
     * @return it with the column and wording of each well-formedness error left out (its line kept)
     */
    static String normalised(String outcome) {
        return outcome.replaceAll(
                "(line \\d+), column \\d+: malformed XML: [^\\]\\n]*?(?=( \\((reading|document re-read)|]|\\n|$))",
                "$1: malformed XML");
    }
}
