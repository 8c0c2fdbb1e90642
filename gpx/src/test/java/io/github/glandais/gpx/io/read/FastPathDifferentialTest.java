package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.fuzz.FuzzCorpus;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The fast path ({@link FastGpxScanner}) against the full parser: on every file of the corpus,
 * every stored fuzz input, the fuzzers' seeds and thousands of deterministic mutations of them, the
 * strict and the lenient reader give the same document, warnings, errors (line and column) and
 * refusals with the fast path on and off.
 */
class FastPathDifferentialTest {

    private static final ReadLimits DEFAULTS = ReadLimits.defaults();

    @Test
    void everyCorpusFileReadsTheSameWithAndWithoutTheFastPath() throws IOException {
        Path root = TestData.corpus();
        List<Path> files;
        try (Stream<Path> s = Files.walk(root)) {
            files = s.filter(Files::isRegularFile)
                    .filter(p -> {
                        try {
                            return Files.size(p) <= GPXFileReader.FAST_PATH_MAX_BYTES;
                        } catch (IOException e) {
                            return false;
                        }
                    })
                    .sorted()
                    .collect(Collectors.toList());
        }
        List<String> differences = new ArrayList<>();
        int gpx = 0;
        int fast = 0;
        for (Path f : files) {
            byte[] bytes = Files.readAllBytes(f);
            String d = FastPathDifferential.difference(bytes, DEFAULTS);
            if (d != null) {
                differences.add(root.relativize(f) + " " + d);
            }
            if (f.toString().endsWith(".gpx")) {
                gpx++;
                if (FastPathDifferential.fast(bytes, DEFAULTS)) {
                    fast++;
                }
            }
        }
        assertEquals(List.of(), differences);
        // the comparison means something: most GPX files of the corpus take the fast path
        assertTrue(fast * 2 > gpx, fast + " of " + gpx + " corpus GPX files took the fast path");
    }

    @Test
    void theFileReadTakesTheFastPathAndMatchesTheStreamRead() throws IOException {
        Path bwr = TestData.file("gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx");
        byte[] bytes = Files.readAllBytes(bwr);
        assertTrue(FastPathDifferential.fast(bytes, DEFAULTS));
        String viaPath = FastPathDifferential.describe(new GPXFileReader().readDetailed(bwr));
        String viaFull = FastPathDifferential.describe(
                new GPXFileReader().withFastPath(false).readDetailed(bwr));
        assertEquals(viaFull, viaPath);
        assertTrue(viaPath.contains("size=32408"), viaPath.substring(0, 200));
    }

    @Test
    void everyStoredFuzzInputAndSeedReadsTheSame() throws IOException {
        List<byte[]> inputs = new ArrayList<>(storedFuzzInputs());
        inputs.addAll(FuzzCorpus.gpx(16 * 1024));
        List<String> differences = new ArrayList<>();
        for (byte[] in : inputs) {
            String d = FastPathDifferential.difference(in, DEFAULTS);
            if (d != null) {
                differences.add(d);
            }
        }
        assertEquals(List.of(), differences);
        assertTrue(inputs.size() > 10, inputs.size() + " inputs");
    }

    /** Deterministic mutations aimed at what the scanner decides: markup, references, bytes, limits. */
    @Test
    void mutationsOfTheSeedsReadTheSame() {
        // whole documents (the fuzzers' seeds are cut): the small files of the corpus and the generated ones
        List<byte[]> seeds = FuzzCorpus.gpx(1 << 20).stream()
                .filter(b -> b.length <= 16 * 1024)
                .collect(Collectors.toList());
        Random random = new Random(22);
        List<String> differences = new ArrayList<>();
        int fast = 0;
        int runs = 0;
        ReadLimits small =
                DEFAULTS.withMaxTextChars(64).withMaxAttributeBytes(256).withMaxElementDepth(8);
        for (byte[] seed : seeds) {
            for (int k = 0; k < 25 && differences.size() < 5; k++) {
                byte[] m = mutate(seed, random);
                ReadLimits limits = k % 5 == 4 ? small : DEFAULTS;
                String d = FastPathDifferential.difference(m, limits);
                runs++;
                if (d != null) {
                    differences.add("mutation " + k + " of a " + seed.length + "-byte seed:\n"
                            + new String(m, StandardCharsets.UTF_8) + "\n" + d);
                } else if (FastPathDifferential.fast(m, limits)) {
                    fast++;
                }
            }
        }
        assertEquals(List.of(), differences);
        assertTrue(fast > runs / 40, fast + " of " + runs + " mutations took the fast path");
    }

    private static final String[] TOKENS = {
        "<",
        ">",
        "&",
        "&amp;",
        "&#65;",
        "&#x1F600;",
        "&#0;",
        "&bogus;",
        "]]>",
        "<!-- c -->",
        "<?pi x?>",
        "<![CDATA[1]]>",
        "<!DOCTYPE gpx>",
        "\r\n",
        "\r",
        "\t",
        "\u00e9",
        "\u20ac",
        "\uD83D\uDE00",
        "\"",
        "'",
        "/>",
        "</trkpt>",
        "<trkpt lat=\"1\" lon=\"2\">",
        "<ele>1</ele>",
        "<foo>",
        "xmlns:x=\"urn:x\" ",
        "x:",
        "gpxtpx:",
        " lat=\"3\"",
        "<extensions><hr>120</hr></extensions>",
        "<time>2020-01-01T00:00:00Z</time>",
        "<time>bad</time>",
        "<ele></ele>",
        "<ele/>",
        "<wpt lat=\"1\" lon=\"1\"><name>w</name></wpt>",
        "<type>x</type>",
        "<speed>3</speed>",
        "<rte><rtept lat=\"1\" lon=\"1\"/></rte>",
        "1e999",
        "NaN",
        "-",
        "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>"
    };

    static byte[] mutate(byte[] seed, Random random) {
        byte[] m = seed.clone();
        int ops = 1 + random.nextInt(3);
        for (int o = 0; o < ops; o++) {
            int at = m.length == 0 ? 0 : random.nextInt(m.length);
            switch (random.nextInt(6)) {
                case 0 -> {
                    if (m.length > 0) {
                        m[at] = (byte) random.nextInt(256);
                    }
                }
                case 1 -> m = java.util.Arrays.copyOf(m, at); // truncate
                case 2 -> {
                    if (m.length > 0) { // delete a few bytes
                        int n = Math.min(m.length - at, 1 + random.nextInt(8));
                        byte[] r = new byte[m.length - n];
                        System.arraycopy(m, 0, r, 0, at);
                        System.arraycopy(m, at + n, r, at, m.length - at - n);
                        m = r;
                    }
                }
                default -> {
                    byte[] t = TOKENS[random.nextInt(TOKENS.length)].getBytes(StandardCharsets.UTF_8);
                    byte[] r = new byte[m.length + t.length];
                    System.arraycopy(m, 0, r, 0, at);
                    System.arraycopy(t, 0, r, at, t.length);
                    System.arraycopy(m, at, r, at + t.length, m.length - at);
                    m = r;
                }
            }
        }
        return m;
    }

    static List<byte[]> storedFuzzInputs() throws IOException {
        Path dir =
                Path.of("src/test/resources/io/github/glandais/gpx/fuzz/JazzerFuzzTestInputs/gpxReadersThenAnalytics");
        List<byte[]> out = new ArrayList<>();
        if (Files.isDirectory(dir)) {
            try (Stream<Path> s = Files.list(dir)) {
                for (Path p : s.sorted().collect(Collectors.toList())) {
                    out.add(Files.readAllBytes(p));
                }
            }
        }
        Path mine = Path.of("src/test/resources/io/github/glandais/gpx/io/read/FastPathJazzerFuzzTestInputs");
        if (Files.isDirectory(mine)) {
            try (Stream<Path> s = Files.walk(mine)) {
                for (Path p : s.filter(Files::isRegularFile).sorted().collect(Collectors.toList())) {
                    out.add(Files.readAllBytes(p));
                }
            }
        }
        return out;
    }

    @Test
    void theFlagTurnsTheFastPathOff() {
        assertTrue(new GPXFileReader().isFastPath());
        assertFalse(new GPXFileReader().withFastPath(false).isFastPath());
        assertFalse(GPXFileReader.lenient()
                .withFastPath(false)
                .withReadLimits(DEFAULTS)
                .isFastPath());
        assertTrue(
                GPXFileReader.lenient().withFastPath(false).withFastPath(true).isFastPath());
    }

    /** The byte versions of the number and time parsers the fast path uses agree with the char ones. */
    @Test
    void theByteParsersAgreeWithTheCharParsers() {
        Random random = new Random(7);
        String[] fixed = {
            "0",
            "-0",
            "+1",
            "45.1234567",
            " 190.4 ",
            "1e3",
            "1E-3",
            ".5",
            "5.",
            "-",
            "",
            " ",
            "1e",
            "0x10",
            "NaN",
            "Infinity",
            "1d",
            "12345678901234567890.5",
            "0.1234567890123456789012345",
            "2022-04-30T14:23:46Z",
            "2022-04-30T14:23:46.123456789+02:00",
            "2022-02-30T00:00:00Z",
            "2020-01-01T24:00:00Z",
            "2020-01-01",
            "2020-01-01T00:00:00",
            "2020-01-01T00:00:00.Z",
            "+2020-01-01T00:00:00Z",
            "2020-01-01t00:00:00z"
        };
        List<String> inputs = new ArrayList<>(List.of(fixed));
        for (int i = 0; i < 20_000; i++) {
            inputs.add(
                    i % 2 == 0
                            ? Double.toString((random.nextDouble() - 0.5) * Math.pow(10, random.nextInt(12) - 4))
                            : String.format(java.util.Locale.ROOT, "%.7f", (random.nextDouble() - 0.5) * 360));
        }
        IsoTimeParser chars = new IsoTimeParser();
        IsoTimeParser bytes = new IsoTimeParser();
        for (String s : inputs) {
            char[] c = s.toCharArray();
            byte[] b = s.getBytes(StandardCharsets.ISO_8859_1);
            assertEquals(
                    Double.doubleToRawLongBits(NumberParser.parse(c, 0, c.length)),
                    Double.doubleToRawLongBits(NumberParser.parse(b, 0, b.length)),
                    s);
            assertEquals(NumberParser.isBlank(c, 0, c.length), NumberParser.isBlank(b, 0, b.length), s);
            boolean okc = chars.parse(c, 0, c.length);
            boolean okb = bytes.parse(b, 0, b.length);
            assertEquals(okc, okb, s);
            if (okc) {
                assertEquals(chars.epochSecond, bytes.epochSecond, s);
                assertEquals(chars.nanos, bytes.nanos, s);
            }
        }
    }

    // ---------------------------------------------------------------- the track point templates

    private static final String GPX_HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            + "<gpx creator=\"t\" version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\""
            + " xmlns:gpxtpx=\"http://www.garmin.com/xmlschemas/TrackPointExtension/v1\">\n"
            + " <trk>\n  <name>n</name>\n  <trkseg>\n";
    private static final String GPX_TAIL = "  </trkseg>\n </trk>\n</gpx>\n";

    /** A track point as devices write it, in one of a few layouts (power missing, cadence added). */
    private static String point(Random r, int i) {
        String lat = String.format(java.util.Locale.ROOT, "%.7f", 33 + r.nextDouble() / 10);
        String lon = String.format(java.util.Locale.ROOT, "%." + (3 + r.nextInt(5)) + "f", -117 - r.nextDouble() / 10);
        String time = String.format(java.util.Locale.ROOT, "2022-04-30T14:%02d:%02dZ", (i / 60) % 60, i % 60);
        StringBuilder p = new StringBuilder();
        p.append("   <trkpt lat=\"").append(lat).append("\" lon=\"").append(lon).append("\">\n");
        p.append("    <ele>")
                .append(100 + r.nextInt(900))
                .append('.')
                .append(r.nextInt(10))
                .append("</ele>\n");
        p.append("    <time>").append(time).append("</time>\n");
        p.append("    <extensions>\n");
        if (r.nextInt(4) != 0) {
            p.append("     <power>").append(r.nextInt(400)).append("</power>\n");
        }
        p.append("     <gpxtpx:TrackPointExtension>\n");
        p.append("      <gpxtpx:atemp>").append(15 + r.nextInt(10)).append("</gpxtpx:atemp>\n");
        p.append("      <gpxtpx:hr>").append(60 + r.nextInt(120)).append("</gpxtpx:hr>\n");
        if (r.nextInt(3) == 0) {
            p.append("      <gpxtpx:cad>").append(r.nextInt(110)).append("</gpxtpx:cad>\n");
        }
        p.append("     </gpxtpx:TrackPointExtension>\n    </extensions>\n   </trkpt>\n");
        return p.toString();
    }

    /**
     * Ways a point can leave the layout the templates learned: each must be read by the general
     * scanner or handed to the full parser, with the same result. {@code $} stands for the point.
     */
    private static final String[][] POINT_VARIANTS = {
        {"<ele>", "<time>2022-04-30T15:00:00Z</time><ele>"}, // tag order changed (and a second time)
        {"<ele>", "<ele/><ele>"},
        {"<ele>", "<hdop>1.5</hdop><ele>"},
        {"<ele>", "<foo>1</foo><ele>"}, // an unknown GPX element
        {"<ele>", "<!-- c --><ele>"},
        {"<ele>", "<?pi x?><ele>"},
        {"<ele>", "<name>\u00e9t\u00e9</name><ele>"},
        {"<ele>", "<ele><![CDATA[12]]></ele><ele>"},
        {"    <ele>", "\t<ele>"},
        {"\n", "\r\n"},
        {"\n", "\r"},
        {"lat=\"", "lat='"},
        {"\" lon", "' lon"},
        {"lat=", "lat = "},
        {"\">\n", "\" >\n"},
        {"\">\n", "\" x=\"1\">\n"},
        {"\">\n", "\" lat=\"1\">\n"},
        {"\">\n", "\"/>\n"},
        {"<trkpt ", "<trkpt lon=\"2\" "},
        {"</ele>", "</ele >"},
        {"</ele>", "</elf>"},
        {"</trkpt>", "</trkpt >"},
        {"</trkpt>", ""},
        {"<ele>", "<ele> "},
        {"</ele>", " </ele>"},
        {"<ele>", "<ele>&#49;"},
        {"<ele>", "<ele>&amp;"},
        {"<gpxtpx:hr>", "<gpxtpx:hr>1&#48;"},
        {"<ele>", "<ele>abc"},
        {"<ele>", "<ele>1e2"},
        {"<ele>", "<ele>NaN"},
        {"<ele>", "<ele>-"},
        {"<ele>", "<ele>+"},
        {"<ele>", "<ele>1e999"},
        {"<ele>", "<ele>\u00e9"},
        {"<ele>", "<ele></ele><ele>"},
        {"<ele>", "<ele>.5</ele><ele>"},
        {"<ele>", "<ele>5.</ele><ele>"},
        {"<ele>", "<ele>-0</ele><ele>"},
        {"<ele>", "<ele>-.5</ele><ele>"},
        {"<ele>", "<ele>.</ele><ele>"},
        {"<ele>", "<ele>1.2.3</ele><ele>"},
        {"<ele>", "<ele>--1</ele><ele>"},
        {"<ele>", "<ele>0.00000000000001</ele><ele>"},
        {"<ele>", "<ele>0.000000000000001</ele><ele>"},
        {"<ele>", "<ele>123456789012345</ele><ele>"},
        {"<ele>", "<ele>1234567890123456</ele><ele>"},
        {"<ele>", "<ele>9007199254740993</ele><ele>"},
        {"<ele>", "<ele>-12345678901234.5</ele><ele>"},
        {"lat=\"", "lat=\"0.00000000000000"},
        {"lat=\"", "lat=\"-"},
        {"<time>", "<time></time><time>"},
        {"<time>", "<time>2022-13-01T00:00:00Z</time><time>"},
        {"<time>", "<time>x"},
        {"Z</time>", ".123456789+02:00</time>"},
        {"Z</time>", "</time>"},
        {"lat=\"", "lat=\"9"},
        {"lat=\"", "lat=\""},
        {"lat=\"", "lat=\"-1"},
        {"lat=\"33", "lat=\""},
        {"lon=\"", "lon=\"1"},
        {"lat=\"", "lat=\"33.000000000000000000000000000000000000000000000000000000000000000000001"},
        {"<ele>", "<ele>1234567890123456789012345678901234567890123456789012345678901234567890"},
        {"<power>", "<power>12</power><power>"},
        {"<gpxtpx:atemp>", "<gpxtpx:cad>3</gpxtpx:cad><gpxtpx:atemp>"},
        {"<gpxtpx:atemp>", "<gpxtpx:depth>3</gpxtpx:depth><gpxtpx:atemp>"},
        {"<gpxtpx:atemp>", "<x:depth>3</x:depth><gpxtpx:atemp>"},
        {"<gpxtpx:atemp>", "<gpxtpx:speed>3.5</gpxtpx:speed><gpxtpx:atemp>"},
        {"<gpxtpx:atemp>", "<gpxtpx:hr><gpxtpx:hr>1</gpxtpx:hr></gpxtpx:hr><gpxtpx:atemp>"},
        {"<power>", "<power xmlns=\"urn:x\">1</power><power>"},
        {"</extensions>", "<more/></extensions>"},
        {"<extensions>", "<speed>4.2</speed><extensions>"},
        {"</extensions>", "</extensions><extensions><hr>99</hr></extensions>"},
        {"<ele>", "<ele>\u0001"},
        {"<ele>", "<ele>]]>"},
        {"</gpxtpx:TrackPointExtension>", "</gpxtpx:TrackPointExtension\t>"},
        {"<trkpt", "</trkseg><trkseg><trkpt"},
        {"<trkpt", "<trkpt/><trkpt"},
        {"<trkpt", "text<trkpt"},
    };

    private static String track(Random r, int points, int varied) {
        List<String> ps = new ArrayList<>();
        for (int i = 0; i < points; i++) {
            ps.add(point(r, i));
        }
        for (int k = 0; k < varied; k++) {
            int i = 2 + r.nextInt(points - 2);
            String[] v = POINT_VARIANTS[r.nextInt(POINT_VARIANTS.length)];
            String p = ps.get(i);
            int at = p.indexOf(v[0]);
            if (at >= 0) {
                ps.set(i, p.substring(0, at) + v[1] + p.substring(at + v[0].length()));
            }
        }
        return GPX_HEAD + String.join("", ps) + GPX_TAIL;
    }

    @Test
    void pointsTheTemplatesPredictReadTheSame() {
        Random r = new Random(3);
        byte[] plain = track(r, 300, 0).getBytes(StandardCharsets.UTF_8);
        assertEquals(null, FastPathDifferential.difference(plain, DEFAULTS));
        int predicted = FastGpxScanner.templatePoints(plain, DEFAULTS);
        // the first point of each layout is read by the general scanner, the rest are predicted
        assertTrue(predicted > 280, predicted + " of 300 points predicted");
    }

    /** Each variant at each place it can take, after the templates learned the common layouts. */
    @Test
    void everyWayOutOfThePredictionReadsTheSame() {
        List<String> differences = new ArrayList<>();
        int predicted = 0;
        for (int v = 0; v < POINT_VARIANTS.length; v++) {
            Random r = new Random(v);
            List<String> ps = new ArrayList<>();
            for (int i = 0; i < 40; i++) {
                ps.add(point(r, i));
            }
            String[] variant = POINT_VARIANTS[v];
            // the variant in one point after the layouts were learned, then in every later one
            for (int from : new int[] {30, 39, 20}) {
                List<String> q = new ArrayList<>(ps);
                for (int i = from; i < (from == 20 ? 40 : from + 1); i++) {
                    q.set(i, q.get(i).replace(variant[0], variant[1]));
                }
                byte[] doc = (GPX_HEAD + String.join("", q) + GPX_TAIL).getBytes(StandardCharsets.UTF_8);
                for (ReadLimits limits : new ReadLimits[] {
                    DEFAULTS,
                    DEFAULTS.withMaxTextChars(64),
                    DEFAULTS.withMaxPointsPerPath(35),
                    DEFAULTS.withMaxPointsPerDocument(31)
                }) {
                    String d = FastPathDifferential.difference(doc, limits);
                    if (d != null) {
                        differences.add("variant " + v + " " + java.util.Arrays.toString(variant) + " from " + from
                                + " " + limits + ":\n" + d);
                    }
                }
                if (FastGpxScanner.templatePoints(doc, DEFAULTS) > 0) {
                    predicted++;
                }
            }
        }
        assertEquals(List.of(), differences);
        assertTrue(predicted > POINT_VARIANTS.length, predicted + " documents read partly by templates");
    }

    /** The tag size limit on the point's start tag depends on the lengths of lat and lon. */
    @Test
    void theStartTagLimitIsCheckedOnPredictedPoints() {
        StringBuilder doc = new StringBuilder("<gpx xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>\n");
        for (int i = 0; i < 60; i++) {
            String digits = "1234567890".repeat(6).substring(0, i);
            doc.append("<trkpt lat=\"1.")
                    .append(digits)
                    .append("\" lon=\"2\"><ele>")
                    .append(i)
                    .append("</ele></trkpt>\n");
        }
        doc.append("</trkseg></trk></gpx>");
        byte[] bytes = doc.toString().getBytes(StandardCharsets.UTF_8);
        for (int limit = 64; limit < 90; limit++) {
            ReadLimits limits = DEFAULTS.withMaxAttributeBytes(limit);
            assertEquals(null, FastPathDifferential.difference(bytes, limits), "limit " + limit);
        }
        assertTrue(FastGpxScanner.templatePoints(bytes, DEFAULTS) > 55);
        assertEquals(-1, FastGpxScanner.templatePoints(bytes, DEFAULTS.withMaxAttributeBytes(64)));
    }

    /** Random variants and byte mutations over documents of many points, with tight limits too. */
    @Test
    void mutationsOfLongTracksReadTheSame() {
        Random random = new Random(2222);
        List<String> differences = new ArrayList<>();
        int predicted = 0;
        int runs = 0;
        ReadLimits small = DEFAULTS.withMaxTextChars(64).withMaxPointsPerPath(50);
        for (int k = 0; k < 400 && differences.size() < 5; k++) {
            byte[] doc = track(random, 60, random.nextInt(4)).getBytes(StandardCharsets.UTF_8);
            if (k % 2 == 1) {
                doc = mutate(doc, random);
            }
            ReadLimits limits = k % 7 == 3 ? small : DEFAULTS;
            String d = FastPathDifferential.difference(doc, limits);
            runs++;
            if (d != null) {
                differences.add("run " + k + ":\n" + new String(doc, StandardCharsets.UTF_8) + "\n" + d);
            } else if (FastGpxScanner.templatePoints(doc, limits) > 0) {
                predicted++;
            }
        }
        assertEquals(List.of(), differences);
        assertTrue(predicted > runs / 8, predicted + " of " + runs + " documents read partly by templates");
    }

    /** A prefixed GPX namespace, CRLF line ends and tab indentation are learned like any layout. */
    @Test
    void otherLayoutsAreLearnedToo() {
        Random r = new Random(5);
        StringBuilder doc = new StringBuilder(
                "<g:gpx xmlns:g=\"http://www.topografix.com/GPX/1/1\" version=\"1.1\">" + "<g:trk><g:trkseg>\r\n");
        for (int i = 0; i < 50; i++) {
            doc.append("\t<g:trkpt lon='")
                    .append(r.nextInt(100))
                    .append(".5' lat='")
                    .append(r.nextInt(80))
                    .append("'>\r\n\t\t<g:time>2020-01-01T00:00:")
                    .append(String.format("%02d", i % 60))
                    .append("Z</g:time>\r\n\t\t<g:ele>")
                    .append(r.nextInt(10))
                    .append("</g:ele>\r\n\t</g:trkpt>\r\n");
        }
        doc.append("</g:trkseg></g:trk></g:gpx>");
        byte[] bytes = doc.toString().getBytes(StandardCharsets.UTF_8);
        assertEquals(null, FastPathDifferential.difference(bytes, DEFAULTS));
        assertTrue(FastGpxScanner.templatePoints(bytes, DEFAULTS) >= 49);
    }

    /** Points whose markup differs every time (a value the templates do not read) fill the trie, then stop it. */
    @Test
    void unpredictablePointsReadTheSame() {
        Random r = new Random(9);
        StringBuilder doc = new StringBuilder(GPX_HEAD);
        for (int i = 0; i < 1500; i++) {
            doc.append("<trkpt lat=\"")
                    .append(r.nextInt(80))
                    .append("\" lon=\"")
                    .append(r.nextInt(170))
                    .append("\"><hdop>")
                    .append(r.nextInt(1_000_000))
                    .append("</hdop><ele>")
                    .append(i)
                    .append("</ele></trkpt>\n");
        }
        doc.append(GPX_TAIL);
        byte[] bytes = doc.toString().getBytes(StandardCharsets.UTF_8);
        assertEquals(null, FastPathDifferential.difference(bytes, DEFAULTS));
        assertTrue(FastPathDifferential.fast(bytes, DEFAULTS));
        assertTrue(FastGpxScanner.templatePoints(bytes, DEFAULTS) < 100);
    }
}
