package io.github.glandais.gpx.io.write;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXLink;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.read.GPXParseException;
import io.github.glandais.gpx.testsupport.GpxSchemas;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

class GPXFileWriterTest {

    private static byte[] write(GPX gpx, GPXFileWriter writer) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        writer.write(gpx, out);
        return out.toByteArray();
    }

    private static GPX read(byte[] bytes) throws IOException {
        return new GPXFileReader().read(new ByteArrayInputStream(bytes), "written.gpx");
    }

    private static String text(byte[] bytes) {
        return new String(bytes, StandardCharsets.UTF_8);
    }

    /** A document using everything the writer knows. */
    static GPX sample() {
        GPXPath track = new GPXPath("Tour <de> \"France\" & été 日本", PathType.TRACK);
        track.setActivityType("cycling");
        double t0 = Instant.parse("2024-05-18T07:50:00Z").getEpochSecond();
        for (int i = 0; i < 6; i++) {
            int k = track.addPoint(45.1234567 + i * 1e-4, -6.7654321 - i * 1e-4);
            track.set(PropertyKeys.ele, k, 1000 + i * 0.25);
            track.set(PropertyKeys.time, k, t0 + i + (i == 3 ? 0.567 : 0));
            track.set(PropertyKeys.heartRate, k, 120 + i);
            track.set(PropertyKeys.cadence, k, 80 + i);
            track.set(PropertyKeys.power, k, 200.4 + i);
            track.set(PropertyKeys.temperature, k, 21.5);
            track.set(PropertyKeys.speed, k, 5.5 + i * 0.125);
            if (i >= 3) {
                track.setSegment(k, 1);
            }
        }
        track.computeArrays();
        GPXPath route = new GPXPath("Planned", PathType.ROUTE);
        route.addPoint(1, 2);
        int r = route.addPoint(1.001, 2.001);
        route.set(PropertyKeys.ele, r, -3.25);
        route.computeArrays();
        GPX gpx = new GPX(
                "Doc ✓",
                List.of(track, route),
                List.of(
                        new GPXWaypoint(
                                "Café",
                                45.5,
                                6.5,
                                1234.5,
                                Instant.parse("2024-05-18T08:00:00.250Z"),
                                "a <b> c",
                                "Flag"),
                        new GPXWaypoint("bare", -45.5, -6.5)));
        gpx.setCreator("me & you");
        gpx.setDescription("desc & more");
        gpx.setAuthor("Ann <A>");
        gpx.getLinks().add(new GPXLink("https://example.org/a?b=1&c=2", "the page", "text/html"));
        gpx.getLinks().add(new GPXLink("https://example.org/bare", null, null));
        gpx.setTime(Instant.parse("2024-05-18T09:00:00.125Z"));
        gpx.setKeywords("bike, test");
        return gpx;
    }

    /** A recorded track as a device writes it: times, elevation, heart rate, no speed. */
    private static GPX recordedWithoutSpeed() throws IOException {
        String gpx = "<?xml version=\"1.0\"?><gpx version=\"1.1\" creator=\"Device X\""
                + " xmlns=\"http://www.topografix.com/GPX/1/1\""
                + " xmlns:t=\"http://www.garmin.com/xmlschemas/TrackPointExtension/v1\">"
                + "<metadata><name>Morning</name><time>2024-05-18T07:49:58Z</time></metadata><trk><trkseg>"
                + "<trkpt lat=\"45.0\" lon=\"6.0\"><ele>100</ele><time>2024-05-18T07:50:00Z</time>"
                + "<extensions><t:TrackPointExtension><t:hr>120</t:hr></t:TrackPointExtension></extensions></trkpt>"
                + "<trkpt lat=\"45.0001\" lon=\"6.0\"><ele>101</ele><time>2024-05-18T07:50:01Z</time></trkpt>"
                + "<trkpt lat=\"45.0002\" lon=\"6.0\"><ele>102</ele><time>2024-05-18T07:50:02Z</time></trkpt>"
                + "</trkseg></trk></gpx>";
        return new GPXFileReader().read(new ByteArrayInputStream(gpx.getBytes(StandardCharsets.UTF_8)), "rec.gpx");
    }

    @Test
    void speedComputedOnReadingIsNotWrittenUnlessAsked() throws IOException {
        GPX gpx = recordedWithoutSpeed();
        GPXPath path = gpx.getPaths().get(0);
        assertTrue(path.has(PropertyKeys.speed), "the reader computes a speed from the times");
        assertTrue(path.isDerived(PropertyKeys.speed));
        String plain = text(write(gpx, new GPXFileWriter()));
        assertFalse(plain.contains("speed"), plain);
        assertTrue(plain.contains("<gpxtpx:hr>120</gpxtpx:hr>"), plain);
        byte[] asked = write(gpx, new GPXFileWriter().withDerivedValues(true));
        assertNull(GpxSchemas.validationError(asked));
        assertEquals(3, text(asked).split("<gpxtpx:speed>", -1).length - 1, text(asked));
        assertTrue(new GPXFileWriter().withDerivedValues(true).writesDerivedValues());
        // a speed set by code is the path's own: written
        path.set(PropertyKeys.speed, 0, 4.25);
        assertFalse(path.isDerived(PropertyKeys.speed));
        assertTrue(text(write(gpx, new GPXFileWriter())).contains("<gpxtpx:speed>4.25</gpxtpx:speed>"));
    }

    @Test
    void speedReadFromTheSourceIsWrittenBack() throws IOException {
        GPX gpx = read(write(sample(), new GPXFileWriter()));
        GPXPath track = gpx.getPaths().stream()
                .filter(p -> p.getType() == PathType.TRACK)
                .findFirst()
                .orElseThrow();
        assertFalse(track.isDerived(PropertyKeys.speed));
        assertEquals(5.5, track.get(PropertyKeys.speed, 0), 1e-9);
        assertTrue(text(write(gpx, new GPXFileWriter())).contains("<gpxtpx:speed>5.5</gpxtpx:speed>"));
    }

    @Test
    void metadataIsKeptAndWrittenInSchemaOrder() throws IOException {
        byte[] bytes = write(sample(), new GPXFileWriter());
        assertNull(GpxSchemas.validationError(bytes), () -> GpxSchemas.validationError(bytes));
        String s = text(bytes);
        assertTrue(
                s.contains(" <metadata><name>Doc ✓</name><desc>desc &amp; more</desc><author><name>Ann &lt;A&gt;</name>"
                        + "</author><link href=\"https://example.org/a?b=1&amp;c=2\"><text>the page</text>"
                        + "<type>text/html</type></link><link href=\"https://example.org/bare\"></link>"
                        + "<time>2024-05-18T09:00:00.125Z</time><keywords>bike, test</keywords></metadata>\n"),
                s);
        GPX back = read(bytes);
        assertEquals("me & you", back.getCreator());
        assertEquals("desc & more", back.getDescription());
        assertEquals("Ann <A>", back.getAuthor());
        assertEquals(Instant.parse("2024-05-18T09:00:00.125Z"), back.getTime());
        assertEquals("bike, test", back.getKeywords());
        assertEquals(sample().getLinks(), back.getLinks());
        // the recorded file: metadata time and creator survive a plain read and write
        GPX rec = read(write(recordedWithoutSpeed(), new GPXFileWriter()));
        assertEquals(Instant.parse("2024-05-18T07:49:58Z"), rec.getTime());
        assertEquals("Device X", rec.getCreator());
        // a document without metadata gets no <metadata>
        GPX none = new GPX();
        assertFalse(text(write(none, new GPXFileWriter())).contains("metadata"));
    }

    @Test
    void gpx10RootMetadataIsRead() throws IOException {
        String gpx = "<gpx version=\"1.0\" creator=\"old\" xmlns=\"http://www.topografix.com/GPX/1/0\">"
                + "<name>N</name><desc>D</desc><author>A</author><email>a@b.c</email><url>http://x.org/</url>"
                + "<urlname>X</urlname><time>2001-02-03T04:05:06Z</time><keywords>K</keywords>"
                + "<trk><trkseg><trkpt lat=\"1\" lon=\"2\"/></trkseg></trk></gpx>";
        GPX g = read(gpx.getBytes(StandardCharsets.UTF_8));
        assertEquals("D", g.getDescription());
        assertEquals("A", g.getAuthor());
        assertEquals(Instant.parse("2001-02-03T04:05:06Z"), g.getTime());
        assertEquals("K", g.getKeywords());
        assertEquals(List.of(new GPXLink("http://x.org/", "X", null)), g.getLinks());
        byte[] out = write(g, new GPXFileWriter());
        assertNull(GpxSchemas.validationError(out));
        assertEquals(g.getLinks(), read(out).getLinks());
    }

    @Test
    void unreadableMetadataTimeFailsStrictAndIsIgnoredLenient() throws IOException {
        String gpx = "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\">"
                + "<metadata><time>yesterday</time></metadata></gpx>";
        byte[] bytes = gpx.getBytes(StandardCharsets.UTF_8);
        GPXParseException e = assertThrows(GPXParseException.class, () -> read(bytes));
        assertTrue(e.getMessage().contains("yesterday"), e.getMessage());
        var r = GPXFileReader.lenient().readDetailed(new ByteArrayInputStream(bytes), "m.gpx");
        assertNull(r.gpx().getTime());
        assertTrue(
                r.warnings().get(0).contains("metadata time ignored"),
                r.warnings().toString());
    }

    /**
     * The BWR ride (a recorded GPX without speed): a plain convert keeps it about its size, writes no
     * speed, and keeps the metadata time and the creator.
     */
    @Test
    void recordedRideConvertsWithoutAddedSpeed() throws IOException {
        Path file = TestData.file("gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx");
        GPX gpx = new GPXFileReader().read(file);
        byte[] bytes = write(gpx, new GPXFileWriter(PowerEncoding.STRAVA_POWER));
        String s = text(bytes);
        long source = Files.size(file);
        assertFalse(s.contains("speed"), "no speed: the source had none");
        assertTrue(s.contains("<metadata><time>2022-04-30T14:23:46Z</time></metadata>"), () -> s.substring(0, 800));
        assertTrue(s.contains("creator=\"fitdecode-conversion\""));
        // same content, less indentation: never larger than the source, and not much smaller
        assertTrue(bytes.length <= source && bytes.length > source * 0.6, bytes.length + " bytes for " + source);
        byte[] asked = write(gpx, new GPXFileWriter(PowerEncoding.STRAVA_POWER).withDerivedValues(true));
        assertTrue(asked.length > bytes.length + 32_000L * "<gpxtpx:speed></gpxtpx:speed>".length(), "" + asked.length);
    }

    @Test
    void writesSchemaValidGpxWithGarminExtensions() throws IOException {
        byte[] bytes = write(sample(), new GPXFileWriter());
        assertNull(GpxSchemas.validationError(bytes), () -> GpxSchemas.validationError(bytes) + "\n" + text(bytes));
        String s = text(bytes);
        assertTrue(s.startsWith(
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gpx version=\"1.1\" creator=\"me &amp; you\""));
        assertTrue(
                s.contains("<gpxtpx:TrackPointExtension><gpxtpx:atemp>21.5</gpxtpx:atemp><gpxtpx:hr>120</gpxtpx:hr>"
                        + "<gpxtpx:cad>80</gpxtpx:cad><gpxtpx:speed>"),
                s);
        assertTrue(
                s.contains("</gpxtpx:TrackPointExtension><gpxpx:PowerInWatts>200</gpxpx:PowerInWatts></extensions>"));
        assertFalse(s.contains("PowerExtension>"), "no wrapper: the schema declares only PowerInWatts");
        assertFalse(s.contains("<power>"));
        assertTrue(
                s.contains("lat=\"45.1234567\" lon=\"-6.7654321\"><ele>1000.0</ele><time>2024-05-18T07:50:00Z</time>"),
                s);
        assertTrue(s.contains("<time>2024-05-18T07:50:03.567Z</time>"));
        assertTrue(s.contains("<ele>1000.3</ele>") || s.contains("<ele>1000.2</ele>"));
        assertTrue(s.contains("<name>Tour &lt;de&gt; \"France\" &amp; été 日本</name>"), "real UTF-8, no references");
        assertFalse(s.contains("&#"));
        assertTrue(s.contains("<metadata><name>Doc ✓</name><desc>"));
        assertTrue(s.indexOf("<rte>") < s.indexOf("<trk>"), "routes before tracks (schema order)");
        assertEquals(2, count(s, "<trkseg>"));
        assertEquals(2, count(s, "<rtept "));
        assertTrue(
                s.contains("<wpt lat=\"45.5000000\" lon=\"6.5000000\"><ele>1234.5</ele><time>2024-05-18T08:00:00.250Z"
                        + "</time><name>Café</name><desc>a &lt;b&gt; c</desc><sym>Flag</sym></wpt>"),
                s);
    }

    private static int count(String s, String what) {
        int n = 0;
        for (int i = s.indexOf(what); i >= 0; i = s.indexOf(what, i + 1)) {
            n++;
        }
        return n;
    }

    @Test
    void writtenDocumentReadsBackToTheSameData() throws IOException {
        GPX original = sample();
        GPX back = read(write(original, new GPXFileWriter()));
        assertEquals("Doc ✓", back.getName());
        assertEquals("me & you", back.getCreator());
        assertEquals(2, back.getWaypoints().size());
        GPXWaypoint w = back.getWaypoints().get(0);
        assertEquals(original.getWaypoints().get(0), w);
        assertEquals(original.getWaypoints().get(1), back.getWaypoints().get(1));
        GPXPath route = back.getPaths().get(0);
        assertEquals(PathType.ROUTE, route.getType());
        assertEquals(-3.3, route.get(PropertyKeys.ele, 1), 1e-9, "1 decimal, half up");
        GPXPath track = back.getPaths().get(1);
        assertEquals(PathType.TRACK, track.getType());
        assertEquals("cycling", track.getActivityType());
        assertEquals(original.getPaths().get(0).getName(), track.getName());
        assertEquals(2, track.getSegmentCount());
        assertEquals(1, track.getSegment(3));
        for (int i = 0; i < 6; i++) {
            assertEquals(120 + i, track.get(PropertyKeys.heartRate, i));
            assertEquals(80 + i, track.get(PropertyKeys.cadence, i));
            assertEquals(200 + i, track.get(PropertyKeys.power, i), "whole watts");
            assertEquals(21.5, track.get(PropertyKeys.temperature, i));
        }
        assertEquals(
                Instant.parse("2024-05-18T07:50:03.567Z").toEpochMilli(),
                Math.round(track.get(PropertyKeys.time, 3) * 1000));
    }

    @Test
    void stravaPowerIsTheBarePowerElementOutsideTheSchema() throws IOException {
        byte[] bytes = write(sample(), new GPXFileWriter(PowerEncoding.STRAVA_POWER));
        String s = text(bytes);
        assertTrue(s.contains("<extensions><power>200</power><gpxtpx:TrackPointExtension>"), s);
        assertFalse(s.contains("gpxpx"));
        String error = GpxSchemas.validationError(bytes);
        assertNotNull(error, "a GPX-namespace element in <extensions> is invalid");
        assertTrue(error.contains("power"), error);
        assertEquals(200, read(bytes).getPaths().get(1).get(PropertyKeys.power, 0));
    }

    @Test
    void invalidExtensionContentFailsValidation() throws IOException {
        String s = text(write(sample(), new GPXFileWriter()));
        assertNull(GpxSchemas.validationError(s.getBytes(StandardCharsets.UTF_8)));
        String[][] breakages = {
            {"<gpxtpx:hr>120</gpxtpx:hr>", "<gpxtpx:hr>0</gpxtpx:hr>"},
            {
                "<gpxtpx:hr>120</gpxtpx:hr><gpxtpx:cad>80</gpxtpx:cad>",
                "<gpxtpx:cad>80</gpxtpx:cad><gpxtpx:hr>120</gpxtpx:hr>"
            },
            {"<gpxtpx:cad>80</gpxtpx:cad>", "<gpxtpx:cad>255</gpxtpx:cad>"},
            {"<gpxtpx:atemp>21.5</gpxtpx:atemp>", "<gpxtpx:atemp>warm</gpxtpx:atemp>"},
            {"<gpxtpx:atemp>21.5</gpxtpx:atemp>", "<gpxtpx:foo>1</gpxtpx:foo>"},
            {"<gpxpx:PowerInWatts>200</gpxpx:PowerInWatts>", "<gpxpx:PowerInWatts>200.5</gpxpx:PowerInWatts>"},
            {"<gpxpx:PowerInWatts>200</gpxpx:PowerInWatts>", "<gpxpx:PowerInWatts>-1</gpxpx:PowerInWatts>"},
            {"<ele>1000.0</ele>", "<ele>-3.1E-4x</ele>"},
        };
        for (String[] b : breakages) {
            assertTrue(s.contains(b[0]), b[0]);
            String broken = s.replaceFirst(java.util.regex.Pattern.quote(b[0]), b[1]);
            assertNotNull(
                    GpxSchemas.validationError(broken.getBytes(StandardCharsets.UTF_8)), "should be invalid: " + b[1]);
        }
    }

    @Test
    void numbersNeverUseExponentsOrCommas() throws IOException {
        GPXPath p = new GPXPath("small", PathType.TRACK);
        int i = p.addPoint(-0.00000001, 0.00031);
        p.set(PropertyKeys.ele, i, -0.00031);
        p.set(PropertyKeys.speed, i, 1e-5);
        p.set(PropertyKeys.temperature, i, -0.001);
        int j = p.addPoint(89.99999999, 179.99999996);
        p.set(PropertyKeys.ele, j, 147573952589676412928.0);
        p.set(PropertyKeys.speed, j, 123456789.0004);
        p.computeArrays();
        String s = text(write(new GPX(null, List.of(p), List.of()), new GPXFileWriter()));
        assertFalse(s.matches("(?s).*\\d[eE][-+]?\\d.*"), s);
        assertTrue(s.contains("lat=\"0.0000000\" lon=\"0.0003100\"><ele>0.0</ele>"), s);
        assertTrue(s.contains("<gpxtpx:atemp>-0.001</gpxtpx:atemp>"), s);
        assertTrue(s.contains("<gpxtpx:speed>0</gpxtpx:speed>"), s);
        assertTrue(s.contains("lat=\"90.0000000\" lon=\"-180.0000000\"><ele>147573952589676412928.0</ele>"), s);
        assertTrue(s.contains("<gpxtpx:speed>123456789</gpxtpx:speed>"), s);
        assertFalse(s.contains(","));
        assertNull(GpxSchemas.validationError(s.getBytes(StandardCharsets.UTF_8)));
    }

    @Test
    void issue151SmallNumbersAreNotWrittenInScientificNotation() throws IOException {
        GPX gpx = new GPXFileReader().read(TestData.file("gpx/edge/jpx_ISSUE-151.gpx"));
        String s = text(write(gpx, new GPXFileWriter()));
        assertFalse(s.contains("E-"), "no scientific notation");
        assertFalse(s.contains("-3.1E-4"));
        GPX small = new GPXFileReader().read(TestData.file("gpx/edge/gpxpy_track-with-small-floats.gpx"));
        String t = text(write(small, new GPXFileWriter()));
        assertFalse(t.matches("(?s).*\\d[eE][-+]?\\d.*"), t);
    }

    @Test
    void outOfSchemaValuesAreLeftOutAndFractionsRounded() throws IOException {
        GPXPath p = new GPXPath(null, PathType.TRACK);
        int a = p.addPoint(1, 1);
        p.set(PropertyKeys.heartRate, a, 0);
        p.set(PropertyKeys.cadence, a, 300);
        p.set(PropertyKeys.power, a, -5);
        int b = p.addPoint(1, 1.001);
        p.set(PropertyKeys.heartRate, b, 143.6);
        p.set(PropertyKeys.cadence, b, 0.2);
        p.set(PropertyKeys.power, b, 65_535.4);
        p.set(PropertyKeys.temperature, b, Double.POSITIVE_INFINITY);
        p.computeArrays();
        byte[] bytes = write(new GPX(null, List.of(p), List.of()), new GPXFileWriter());
        assertNull(GpxSchemas.validationError(bytes));
        GPXPath back = read(bytes).getPaths().get(0);
        assertFalse(Double.isFinite(back.get(PropertyKeys.heartRate, 0)));
        assertFalse(Double.isFinite(back.get(PropertyKeys.cadence, 0)));
        assertFalse(Double.isFinite(back.get(PropertyKeys.power, 0)));
        assertEquals(144, back.get(PropertyKeys.heartRate, 1));
        assertEquals(0, back.get(PropertyKeys.cadence, 1));
        assertEquals(65_535, back.get(PropertyKeys.power, 1));
        assertFalse(back.has(PropertyKeys.temperature));
        String s = text(bytes);
        assertFalse(s.contains("<gpxtpx:TrackPointExtension></gpxtpx:TrackPointExtension>"));
    }

    @Test
    void textThatXmlCannotCarryIsReplaced() throws IOException {
        GPXPath p = new GPXPath("a\u0001b\uD800c\r\nd\te", PathType.TRACK);
        GPX gpx = new GPX("x\uFFFEy 😀", List.of(p), List.of());
        gpx.setCreator("q\"uote\nline");
        byte[] bytes = write(gpx, new GPXFileWriter());
        assertNull(GpxSchemas.validationError(bytes), text(bytes));
        GPX back = read(bytes);
        assertEquals("a\uFFFDb\uFFFDc\r\nd\te", back.getPaths().get(0).getName());
        assertEquals("x\uFFFDy 😀", back.getName());
        assertEquals("q\"uote\nline", back.getCreator());
        assertTrue(back.getPaths().get(0).isEmpty());
    }

    @Test
    void invalidCoordinatesAreMisuse(@TempDir Path dir) throws IOException {
        GPXPath p = new GPXPath("bad", PathType.TRACK);
        p.addPoint(Double.NaN, 1);
        GPX gpx = new GPX(null, List.of(p), List.of());
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> new GPXFileWriter().write(gpx, out));
        assertTrue(e.getMessage().contains("point 0"), e.getMessage());
        assertEquals(0, out.size(), "nothing written");
        Path f = dir.resolve("out.gpx");
        Files.writeString(f, "previous");
        assertThrows(IllegalArgumentException.class, () -> new GPXFileWriter().write(gpx, f));
        assertEquals("previous", Files.readString(f));
    }

    @Test
    void fileWritesAreAtomic(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("ride.gpx");
        Files.writeString(f, "old content");
        new GPXFileWriter().write(sample(), f);
        assertEquals(8, new GPXFileReader().read(f).getPointCount());
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(List.of(f), s.toList(), "no temporary file left");
        }
        // a target that cannot be replaced (a non-empty folder): the write fails, nothing is left
        Path blocked = dir.resolve("blocked.gpx");
        Files.createDirectory(blocked);
        Files.writeString(blocked.resolve("child"), "x");
        assertThrows(IOException.class, () -> new GPXFileWriter().write(sample(), blocked));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(2, s.count(), "only ride.gpx and blocked.gpx");
        }
        new GPXFileWriter().write(sample().getPaths().get(0), dir.resolve("one.gpx"));
        GPX one = new GPXFileReader().read(dir.resolve("one.gpx"));
        assertEquals(sample().getPaths().get(0).getName(), one.getName());
        assertEquals(1, one.getPaths().size());
    }

    // ---------------------------------------------------------------- corpus round trip

    static List<Path> corpusGpx() {
        return TestData.files("gpx", "gpx");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("corpusGpx")
    void corpusRoundTripIsLosslessAndSchemaValid(Path file) throws IOException {
        GPX original;
        try {
            original = new GPXFileReader().read(file);
        } catch (GPXParseException e) {
            // the few invalid files: round-trip what lenient mode recovers
            original = GPXFileReader.lenient().read(file);
        }
        byte[] bytes = write(original, new GPXFileWriter());
        String error = GpxSchemas.validationError(bytes);
        assertNull(error, () -> file + ": " + error);
        assertSameData(original, read(bytes), file.toString());
        byte[] strava = write(original, new GPXFileWriter(PowerEncoding.STRAVA_POWER));
        assertSameData(original, read(strava), file + " (Strava power)");
    }

    static void assertSameData(GPX a, GPX b, String what) {
        assertEquals(a.getName(), b.getName(), what);
        assertEquals(a.getCreator() == null ? GPXFileWriter.DEFAULT_CREATOR : a.getCreator(), b.getCreator(), what);
        assertEquals(a.getDescription(), b.getDescription(), what + " desc");
        assertEquals(a.getAuthor(), b.getAuthor(), what + " author");
        assertEquals(a.getKeywords(), b.getKeywords(), what + " keywords");
        assertEquals(a.getLinks(), b.getLinks(), what + " links");
        assertEquals(
                a.getTime() == null ? null : a.getTime().toEpochMilli(),
                b.getTime() == null ? null : b.getTime().toEpochMilli(),
                what + " metadata time");
        assertEquals(a.getWaypoints().size(), b.getWaypoints().size(), what);
        for (int i = 0; i < a.getWaypoints().size(); i++) {
            GPXWaypoint x = a.getWaypoints().get(i);
            GPXWaypoint y = b.getWaypoints().get(i);
            String at = what + " waypoint " + i;
            assertEquals(x.name(), y.name(), at);
            assertEquals(x.description(), y.description(), at);
            assertEquals(x.symbol(), y.symbol(), at);
            assertEquals(x.latDeg(), y.latDeg(), 1e-7, at);
            assertEquals(x.lonDeg(), y.lonDeg(), 1e-7, at);
            assertClose(x.eleM(), y.eleM(), 0.05 + 1e-9, at);
            assertEquals(
                    x.time() == null ? null : x.time().toEpochMilli(),
                    y.time() == null ? null : y.time().toEpochMilli(),
                    at);
        }
        for (PathType type : PathType.values()) {
            List<GPXPath> pa = ofType(a, type);
            List<GPXPath> pb = ofType(b, type);
            assertEquals(pa.size(), pb.size(), what + " " + type);
            for (int k = 0; k < pa.size(); k++) {
                assertSamePath(pa.get(k), pb.get(k), what + " " + type + " " + k);
            }
        }
    }

    private static List<GPXPath> ofType(GPX gpx, PathType type) {
        List<GPXPath> r = new ArrayList<>();
        for (GPXPath p : gpx.getPaths()) {
            if (p.getType() == type) {
                r.add(p);
            }
        }
        return r;
    }

    private static void assertSamePath(GPXPath a, GPXPath b, String what) {
        assertEquals(a.getName(), b.getName(), what);
        assertEquals(a.getActivityType(), b.getActivityType(), what);
        assertEquals(a.size(), b.size(), what + " size");
        // a speed the reader computed from the times was not read: it is not written, and is
        // computed again on reading (from rounded positions and times, so not compared)
        boolean speedRead = !a.isDerived(PropertyKeys.speed);
        assertEquals(
                speedRead && a.has(PropertyKeys.speed),
                b.has(PropertyKeys.speed) && !b.isDerived(PropertyKeys.speed),
                what + " speed read");
        for (int i = 0; i < a.size(); i++) {
            String at = what + " point " + i;
            assertEquals(a.get(PropertyKeys.lat, i), b.get(PropertyKeys.lat, i), 1e-7, at);
            assertEquals(a.get(PropertyKeys.lon, i), b.get(PropertyKeys.lon, i), 1e-7, at);
            assertClose(a.get(PropertyKeys.ele, i), b.get(PropertyKeys.ele, i), 0.05 + 1e-9, at + " ele");
            double ta = a.get(PropertyKeys.time, i);
            double tb = b.get(PropertyKeys.time, i);
            assertEquals(Double.isNaN(ta), Double.isNaN(tb), at + " time presence");
            if (!Double.isNaN(ta)) {
                assertEquals(Math.round(ta * 1000), Math.round(tb * 1000), at + " time ms");
            }
            // the schema types are whole numbers: a fractional value (Suunto's averaged HR) is rounded
            assertClose(
                    whole(a.get(PropertyKeys.heartRate, i), 1, 255), b.get(PropertyKeys.heartRate, i), 0, at + " hr");
            assertClose(whole(a.get(PropertyKeys.cadence, i), 0, 254), b.get(PropertyKeys.cadence, i), 0, at + " cad");
            assertClose(whole(a.get(PropertyKeys.power, i), 0, 65_535), b.get(PropertyKeys.power, i), 0, at + " power");
            assertClose(a.get(PropertyKeys.temperature, i), b.get(PropertyKeys.temperature, i), 0, at + " temp");
            if (speedRead) {
                assertClose(a.get(PropertyKeys.speed, i), b.get(PropertyKeys.speed, i), 0.0005 + 1e-9, at + " speed");
            }
            if (i > 0) {
                assertEquals(
                        a.getSegment(i) != a.getSegment(i - 1),
                        b.getSegment(i) != b.getSegment(i - 1),
                        at + " segment start");
            }
        }
    }

    private static double whole(double v, int min, int max) {
        double r = Double.isNaN(v) ? Double.NaN : Math.round(v);
        return r >= min && r <= max ? r : Double.NaN;
    }

    private static void assertClose(double x, double y, double tolerance, String what) {
        assertEquals(Double.isNaN(x), Double.isNaN(y), what + " presence: " + x + " vs " + y);
        if (!Double.isNaN(x)) {
            assertEquals(x, y, tolerance, what);
        }
    }

    @Test
    void aTimeOutsideXsDateTimeYearsIsRefusedBeforeWriting() {
        GPXPath path = new GPXPath("late", PathType.TRACK);
        path.addPoint(45, 6);
        path.addPoint(45.001, 6);
        path.set(PropertyKeys.time, 0, GPXFileWriter.MAX_TIME.getEpochSecond());
        // one second later: year 10000, which xs:dateTime as GPX writes it cannot hold
        path.set(PropertyKeys.time, 1, GPXFileWriter.MAX_TIME.getEpochSecond() + 1);
        path.computeArrays();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new GPXFileWriter()
                .write(new GPX("late", List.of(path), List.of()), out));
        assertTrue(e.getMessage().contains("point 1: time +10000-01-01T00:00:00Z cannot be written"), e.getMessage());
        assertEquals(0, out.size());
        GPX metadata = new GPX("early", List.of(), List.of());
        metadata.setTime(Instant.parse("-0001-06-01T00:00:00Z"));
        assertThrows(IllegalArgumentException.class, () -> new GPXFileWriter().write(metadata, out));
    }
}
