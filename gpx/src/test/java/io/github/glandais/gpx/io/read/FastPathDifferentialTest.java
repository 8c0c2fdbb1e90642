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
}
