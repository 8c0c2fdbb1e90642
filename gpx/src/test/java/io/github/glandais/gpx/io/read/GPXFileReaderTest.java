package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.InetSocketAddress;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.Arrays;
import java.util.Random;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class GPXFileReaderTest {

    private static final String GPX11 =
            "<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\"";
    private static final String TPX1 = "http://www.garmin.com/xmlschemas/TrackPointExtension/v1";

    private static GPX read(String xml) throws IOException {
        return new GPXFileReader().read(stream(xml), "test.gpx");
    }

    private static GPXReadResult readLenient(String xml) throws IOException {
        return GPXFileReader.lenient().readDetailed(stream(xml), "test.gpx");
    }

    private static InputStream stream(String xml) {
        return new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8));
    }

    private static GPXParseException strictError(String xml) {
        return assertThrows(GPXParseException.class, () -> read(xml));
    }

    private static String track(String points) {
        return "<?xml version=\"1.0\"?>\n" + GPX11 + ">\n<trk><trkseg>\n" + points + "\n</trkseg></trk>\n</gpx>\n";
    }

    // ---------------------------------------------------------------- structure

    @Test
    void readsGpx11TracksSegmentsMetadataAndExtensions() throws IOException {
        String xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                + GPX11 + " xmlns:t=\"" + TPX1 + "\" xmlns:p=\"http://www.garmin.com/xmlschemas/PowerExtension/v1\">\n"
                + "<metadata><name>Doc name</name><time>2020-01-01T00:00:00Z</time></metadata>\n"
                + "<trk><name>Morning ride</name><type>cycling</type>\n"
                + "<trkseg>\n"
                + "<trkpt lat=\"45.0\" lon=\"6.0\"><ele>1000.5</ele><time>2020-01-01T08:00:00Z</time>"
                + "<extensions><t:TrackPointExtension><t:atemp>12.5</t:atemp><t:hr>120</t:hr><t:cad>85</t:cad>"
                + "</t:TrackPointExtension><p:PowerExtension><p:PowerInWatts>250</p:PowerInWatts></p:PowerExtension>"
                + "</extensions></trkpt>\n"
                + "<trkpt lat=\"45.001\" lon=\"6.0\"><ele>1001</ele><time>2020-01-01T08:00:10Z</time></trkpt>\n"
                + "</trkseg>\n<trkseg>\n"
                + "<trkpt lat=\"45.002\" lon=\"6.0\"><time>2020-01-01T08:01:00Z</time></trkpt>\n"
                + "</trkseg></trk>\n</gpx>\n";
        GPX gpx = read(xml);
        assertEquals("Doc name", gpx.getName());
        assertEquals("test", gpx.getCreator());
        assertEquals(1, gpx.getPaths().size());
        GPXPath p = gpx.getPaths().get(0);
        assertEquals("Morning ride", p.getName());
        assertEquals("cycling", p.getActivityType());
        assertEquals(PathType.TRACK, p.getType());
        assertEquals(3, p.size());
        assertEquals(2, p.getSegmentCount());
        assertEquals(0, p.getSegment(0));
        assertEquals(0, p.getSegment(1));
        assertEquals(1, p.getSegment(2));
        assertEquals(45.0, p.get(PropertyKeys.lat, 0));
        assertEquals(6.0, p.get(PropertyKeys.lon, 0));
        assertEquals(1000.5, p.get(PropertyKeys.ele, 0));
        assertEquals(Instant.parse("2020-01-01T08:00:00Z").getEpochSecond(), p.get(PropertyKeys.time, 0));
        assertEquals(12.5, p.get(PropertyKeys.temperature, 0));
        assertEquals(120, p.get(PropertyKeys.heartRate, 0));
        assertEquals(85, p.get(PropertyKeys.cadence, 0));
        assertEquals(250, p.get(PropertyKeys.power, 0));
        assertTrue(Double.isNaN(p.get(PropertyKeys.heartRate, 1)));
        assertTrue(Double.isNaN(p.get(PropertyKeys.ele, 2)), "missing ele stays missing");
        // computeArrays was called: travel distance, unchanged across the gap between the segments
        assertEquals(111.2, p.get(PropertyKeys.dist, 1), 0.5);
        assertEquals(111.2, p.get(PropertyKeys.dist, 2), 0.5);
        assertEquals(1, p.getGapCount());
        assertEquals(111.2, p.getGapDistanceM(), 0.5);
        assertEquals(60, p.get(PropertyKeys.elapsed, 2));
        assertEquals(11.1, p.get(PropertyKeys.speed, 0), 0.1);
    }

    @Test
    void readsGpx10RoutesWaypointsAndRootName() throws IOException {
        String xml = "<?xml version=\"1.0\"?>\n"
                + "<gpx version=\"1.0\" creator=\"old\" xmlns=\"http://www.topografix.com/GPX/1/0\""
                + " xmlns:gd=\"http://www.cluetrust.com/XML/GPXDATA/1/0\">\n"
                + "<name>Old doc</name><time>2004-01-01T00:00:00Z</time>"
                + "<bounds minlat=\"1\" minlon=\"1\" maxlat=\"2\" maxlon=\"2\"/>\n"
                + "<wpt lat=\"1.5\" lon=\"1.25\"><ele>-11</ele><time>2004-01-01T10:00:00.5Z</time><name>Start</name>"
                + "<desc>the start</desc><sym>Flag</sym></wpt>\n"
                + "<wpt lat=\"1.6\" lon=\"1.35\"/>\n"
                + "<rte><name>R1</name><rtept lat=\"1\" lon=\"1\"><ele>5</ele></rtept>"
                + "<rtept lat=\"1.1\" lon=\"1.1\"/></rte>\n"
                + "<trk><name>T1</name><trkseg><trkpt lat=\"2\" lon=\"2\"><ele>3</ele><time>2004-01-01T10:00:00Z</time>"
                + "<course>12</course><speed>4.5</speed><gd:hr>99</gd:hr><fix>3d</fix><sat>7</sat></trkpt></trkseg></trk>\n"
                + "</gpx>";
        GPX gpx = read(xml);
        assertEquals("Old doc", gpx.getName());
        assertEquals(2, gpx.getWaypoints().size());
        GPXWaypoint w = gpx.getWaypoints().get(0);
        assertEquals("Start", w.name());
        assertEquals(1.5, w.latDeg());
        assertEquals(1.25, w.lonDeg());
        assertEquals(-11, w.eleM());
        assertEquals(Instant.parse("2004-01-01T10:00:00.500Z"), w.time());
        assertEquals("the start", w.description());
        assertEquals("Flag", w.symbol());
        GPXWaypoint bare = gpx.getWaypoints().get(1);
        assertNull(bare.name());
        assertTrue(Double.isNaN(bare.eleM()));
        assertNull(bare.time());
        assertEquals(2, gpx.getPaths().size());
        GPXPath rte = gpx.getPaths().get(0);
        assertEquals(PathType.ROUTE, rte.getType());
        assertEquals("R1", rte.getName());
        assertEquals(2, rte.size());
        assertEquals(5, rte.get(PropertyKeys.ele, 0));
        assertFalse(rte.has(PropertyKeys.time));
        GPXPath trk = gpx.getPaths().get(1);
        assertEquals(PathType.TRACK, trk.getType());
        assertEquals(4.5, trk.get(PropertyKeys.speed, 0), "GPX 1.0 <speed> is read");
        assertEquals(99, trk.get(PropertyKeys.heartRate, 0), "foreign element directly in a GPX 1.0 point");
    }

    @Test
    void extensionsAreMatchedByLocalNameAndNamespaceWhateverThePrefix() throws IOException {
        String xml = "<gpx version=\"1.1\" creator=\"x\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n<trk><trkseg>\n"
                // TrackPointExtension v2 under an odd prefix, declared on the element
                + "<trkpt lat=\"1\" lon=\"1\"><extensions><zz:TrackPointExtension"
                + " xmlns:zz=\"http://www.garmin.com/xmlschemas/TrackPointExtension/v2\">"
                + "<zz:atemp>-3.5</zz:atemp><zz:hr>101</zz:hr><zz:cad>70</zz:cad><zz:speed>5.25</zz:speed>"
                + "</zz:TrackPointExtension></extensions></trkpt>\n"
                // Strava: bare <power> in the GPX namespace
                + "<trkpt lat=\"1\" lon=\"1.001\"><extensions><power>310</power></extensions></trkpt>\n"
                // ClueTrust gpxdata
                + "<trkpt lat=\"1\" lon=\"1.002\"><extensions><g:hr xmlns:g=\"http://www.cluetrust.com/XML/GPXDATA/1/0\">"
                + "102</g:hr><g:cadence xmlns:g=\"http://www.cluetrust.com/XML/GPXDATA/1/0\">71</g:cadence>"
                + "<g:temp xmlns:g=\"http://www.cluetrust.com/XML/GPXDATA/1/0\">20</g:temp></extensions></trkpt>\n"
                // GpxExtensions v3 Temperature, heartrate without namespace, PowerInWatts bound to the wrong URI
                + "<trkpt lat=\"1\" lon=\"1.003\"><extensions>"
                + "<x:TrackPointExtension xmlns:x=\"http://www.garmin.com/xmlschemas/GpxExtensions/v3\">"
                + "<x:Temperature>18</x:Temperature></x:TrackPointExtension><heartrate xmlns=\"\">103</heartrate>"
                + "<q:PowerInWatts xmlns:q=\"http://www.garmin.com/xmlschemas/PowerExtensionv1.xsd\">205</q:PowerInWatts>"
                + "</extensions></trkpt>\n"
                // an unknown namespace's hr, and unknown extensions, are ignored
                + "<trkpt lat=\"1\" lon=\"1.004\"><extensions><o:hr xmlns:o=\"urn:other\">55</o:hr>"
                + "<o:surface xmlns:o=\"urn:other\">asphalt</o:surface><o:deep xmlns:o=\"urn:other\"><o:deeper>"
                + "<o:x>1</o:x></o:deeper></o:deep></extensions></trkpt>\n"
                + "</trkseg></trk></gpx>";
        GPXPath p = read(xml).getPaths().get(0);
        assertEquals(5, p.size());
        assertEquals(-3.5, p.get(PropertyKeys.temperature, 0));
        assertEquals(101, p.get(PropertyKeys.heartRate, 0));
        assertEquals(70, p.get(PropertyKeys.cadence, 0));
        assertEquals(5.25, p.get(PropertyKeys.speed, 0));
        assertEquals(310, p.get(PropertyKeys.power, 1));
        assertEquals(102, p.get(PropertyKeys.heartRate, 2));
        assertEquals(71, p.get(PropertyKeys.cadence, 2));
        assertEquals(20, p.get(PropertyKeys.temperature, 2));
        assertEquals(18, p.get(PropertyKeys.temperature, 3));
        assertEquals(103, p.get(PropertyKeys.heartRate, 3));
        assertEquals(205, p.get(PropertyKeys.power, 3));
        assertTrue(Double.isNaN(p.get(PropertyKeys.heartRate, 4)));
    }

    @Test
    void timesAreNormalisedToUtcAndKeepFractions() throws IOException {
        GPXPath p = read(track("<trkpt lat=\"0\" lon=\"0\"><time>2015-12-11T15:43:13.000+01:00</time></trkpt>"
                        + "<trkpt lat=\"0\" lon=\"0\"><time>1901-12-13T20:45:52.2073437Z</time></trkpt>"
                        + "<trkpt lat=\"0\" lon=\"0\"><time>2023-12-31T23:06:40.567Z</time></trkpt>"
                        + "<trkpt lat=\"0\" lon=\"0\"><time>2009-05-19T04:00:30</time></trkpt>"
                        + "<trkpt lat=\"0\" lon=\"0\"><time>  </time></trkpt>"))
                .getPaths()
                .get(0);
        assertEquals(Instant.parse("2015-12-11T14:43:13Z").getEpochSecond(), p.get(PropertyKeys.time, 0));
        double t = p.get(PropertyKeys.time, 1);
        assertEquals(Instant.parse("1901-12-13T20:45:52Z").getEpochSecond() + 0.2073437, t, 1e-6);
        assertEquals(
                Instant.parse("2023-12-31T23:06:40.567Z").toEpochMilli(),
                Math.round(p.get(PropertyKeys.time, 2) * 1000));
        assertEquals(
                Instant.parse("2009-05-19T04:00:30Z").getEpochSecond(), p.get(PropertyKeys.time, 3), "no zone = UTC");
        assertTrue(Double.isNaN(p.get(PropertyKeys.time, 4)), "blank time is missing, not 1970");
    }

    @Test
    void emptyElementsAreMissingValues() throws IOException {
        GPXPath p = read(track(
                        "<trkpt lat=\"1\" lon=\"2\"><ele/><time></time><extensions><power/></extensions></trkpt>"))
                .getPaths()
                .get(0);
        assertEquals(1, p.size());
        assertFalse(p.has(PropertyKeys.ele));
        assertFalse(p.has(PropertyKeys.time));
        assertFalse(p.has(PropertyKeys.power));
    }

    @Test
    void whitespaceCdataCommentsAndEntitiesInText() throws IOException {
        String xml =
                "<?xml version=\"1.0\"?>\n" + GPX11 + ">\n<trk><name>\n  <![CDATA[A & B]]> &amp; <!-- c --> C\n</name>"
                        + "<trkseg><trkpt lat=\" 1.5\n\" lon=\"\t2\"><ele>\n 100.25 \n</ele></trkpt></trkseg></trk></gpx>";
        GPXPath p = read(xml).getPaths().get(0);
        assertEquals("A & B &amp;  C".replace("&amp;", "&"), p.getName());
        assertEquals(1.5, p.get(PropertyKeys.lat, 0));
        assertEquals(2.0, p.get(PropertyKeys.lon, 0));
        assertEquals(100.25, p.get(PropertyKeys.ele, 0));
    }

    @Test
    void noNamespaceDocumentsAreRead() throws IOException {
        GPX gpx = read("<gpx><wpt lat=\"48.2\" lon=\"16.3\"><name>Wien</name><ele>171.0</ele>"
                + "<extensions><foo>asdf</foo></extensions></wpt><trk><trkseg><trkpt lat=\"1\" lon=\"1\">"
                + "<speed>2</speed></trkpt></trkseg></trk></gpx>");
        assertEquals("Wien", gpx.getWaypoints().get(0).name());
        assertEquals(171.0, gpx.getWaypoints().get(0).eleM());
        assertEquals(2, gpx.getPaths().get(0).get(PropertyKeys.speed, 0));
    }

    // ---------------------------------------------------------------- encodings

    @Test
    void declaredIso88591EncodingIsHonoured() throws IOException {
        String xml = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + GPX11
                + "><metadata><name>Col de l'Iséran – été".replace(" – ", " - ") + "</name></metadata></gpx>";
        byte[] bytes = xml.getBytes(StandardCharsets.ISO_8859_1);
        assertEquals(3, countByte(bytes, (byte) 0xE9), "é as single Latin-1 bytes");
        assertEquals(0, countByte(bytes, (byte) 0xC3), "no UTF-8 sequence");
        GPX gpx = new GPXFileReader().read(new ByteArrayInputStream(bytes), "latin1.gpx");
        assertEquals("Col de l'Iséran - été", gpx.getName());
    }

    @Test
    void utf16WithBomAndUtf8WithBomAreRead() throws IOException {
        String xml = "<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n" + GPX11 + "><metadata><name>Škofja Loka 日本</name>"
                + "</metadata></gpx>";
        byte[] utf16 = xml.getBytes(StandardCharsets.UTF_16); // big-endian with BOM
        assertEquals(
                "Škofja Loka 日本",
                new GPXFileReader().read(new ByteArrayInputStream(utf16), "u16").getName());
        byte[] utf8 = xml.replace("UTF-16", "UTF-8").getBytes(StandardCharsets.UTF_8);
        byte[] bom = new byte[utf8.length + 3];
        bom[0] = (byte) 0xEF;
        bom[1] = (byte) 0xBB;
        bom[2] = (byte) 0xBF;
        System.arraycopy(utf8, 0, bom, 3, utf8.length);
        assertEquals(
                "Škofja Loka 日本",
                new GPXFileReader().read(new ByteArrayInputStream(bom), "bom").getName());
        assertTrue(Charset.isSupported("windows-1252"));
    }

    private static int countByte(byte[] bytes, byte b) {
        int n = 0;
        for (byte x : bytes) {
            if (x == b) {
                n++;
            }
        }
        return n;
    }

    // ---------------------------------------------------------------- hostile input

    @Test
    void xxeFileEntityIsRefused(@TempDir Path dir) throws IOException {
        Path secret = dir.resolve("secret.txt");
        Files.writeString(secret, "TOP-SECRET-CONTENT");
        String xml = "<?xml version=\"1.0\"?>\n<!DOCTYPE gpx [<!ENTITY xxe SYSTEM \"" + secret.toUri() + "\">]>\n"
                + GPX11 + "><metadata><name>&xxe;</name></metadata></gpx>";
        GPXParseException e = strictError(xml);
        assertTrue(e.getMessage().contains("DOCTYPE"), e.getMessage());
        assertFalse(e.getMessage().contains("TOP-SECRET"));
        assertEquals("test.gpx", e.getSourceName());
        assertEquals(2, e.getLine());
        GPXParseException lenient = assertThrows(GPXParseException.class, () -> readLenient(xml));
        assertFalse(lenient.getMessage().contains("TOP-SECRET"));
    }

    @Test
    void xxeUrlEntityAndExternalDtdAreNeverFetched() throws IOException {
        HttpServer server = HttpServer.create(new InetSocketAddress("127.0.0.1", 0), 0);
        AtomicInteger hits = new AtomicInteger();
        server.createContext("/", exchange -> {
            hits.incrementAndGet();
            byte[] body = "<!ENTITY leak \"LEAKED\">".getBytes(StandardCharsets.UTF_8);
            exchange.sendResponseHeaders(200, body.length);
            exchange.getResponseBody().write(body);
            exchange.close();
        });
        server.start();
        try {
            String base = "http://127.0.0.1:" + server.getAddress().getPort();
            String entity = "<?xml version=\"1.0\"?><!DOCTYPE gpx [<!ENTITY xxe SYSTEM \"" + base + "/e\">]>" + GPX11
                    + "><metadata><name>&xxe;</name></metadata></gpx>";
            String parameterEntity = "<?xml version=\"1.0\"?><!DOCTYPE gpx [<!ENTITY % p SYSTEM \"" + base
                    + "/p\"> %p;]>" + GPX11 + "><metadata><name>&leak;</name></metadata></gpx>";
            String externalDtd = "<?xml version=\"1.0\"?><!DOCTYPE gpx SYSTEM \"" + base + "/gpx.dtd\">" + GPX11 + "/>";
            for (String xml : new String[] {entity, parameterEntity, externalDtd}) {
                GPXParseException e = strictError(xml);
                assertTrue(e.getMessage().contains("DOCTYPE"), e.getMessage());
                assertFalse(e.getMessage().contains("LEAKED"));
                assertThrows(GPXParseException.class, () -> readLenient(xml));
            }
            assertEquals(0, hits.get(), "no request may reach the server");
        } finally {
            server.stop(0);
        }
    }

    @Test
    void billionLaughsIsRefusedQuickly() {
        StringBuilder sb = new StringBuilder("<?xml version=\"1.0\"?>\n<!DOCTYPE gpx [\n<!ENTITY lol \"lol\">\n");
        for (int i = 1; i <= 9; i++) {
            sb.append("<!ENTITY lol").append(i).append(" \"");
            for (int j = 0; j < 10; j++) {
                sb.append("&lol").append(i == 1 ? "" : Integer.toString(i - 1)).append(';');
            }
            sb.append("\">\n");
        }
        sb.append("]>\n").append(GPX11).append("><metadata><name>&lol9;</name></metadata></gpx>");
        GPXParseException e = strictError(sb.toString());
        assertTrue(e.getMessage().contains("DOCTYPE"), e.getMessage());
        assertThrows(GPXParseException.class, () -> readLenient(sb.toString()));
    }

    @Test
    void truncatedFileFailsStrictAndKeepsCompletedPointsLeniently() throws IOException {
        StringBuilder points = new StringBuilder();
        for (int i = 0; i < 50; i++) {
            points.append("<trkpt lat=\"45.")
                    .append(i)
                    .append("\" lon=\"6\"><ele>")
                    .append(i)
                    .append("</ele></trkpt>\n");
        }
        String full = track(points.toString());
        String cut = full.substring(0, full.indexOf("<trkpt lat=\"45.30\"") + 20);
        GPXParseException e = strictError(cut);
        assertTrue(e.getLine() > 30, "line " + e.getLine());
        assertTrue(e.getColumn() > 0);
        assertTrue(e.getMessage().startsWith("test.gpx: line "), e.getMessage());
        GPXReadResult r = readLenient(cut);
        assertTrue(r.truncated());
        assertFalse(r.isComplete());
        assertEquals(30, r.gpx().getPaths().get(0).size());
        assertEquals(29, r.gpx().getPaths().get(0).get(PropertyKeys.ele, 29));
        assertFalse(r.warnings().isEmpty());
    }

    @Test
    void wrongRootIsRefused() {
        GPXParseException e = strictError("<?xml version=\"1.0\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\"/>");
        assertTrue(e.getMessage().contains("root element is <kml>, expected <gpx>"), e.getMessage());
        assertEquals(2, e.getLine());
        assertThrows(GPXParseException.class, () -> readLenient("<html><body/></html>"));
    }

    @Test
    void latitudeOutOfRangeIsReportedWithItsLocation() throws IOException {
        String xml =
                track("<trkpt lat=\"45\" lon=\"6\"/>\n<trkpt lat=\"95\" lon=\"6\"/>\n<trkpt lat=\"46\" lon=\"6\"/>");
        GPXParseException e = strictError(xml);
        assertEquals(5, e.getLine());
        assertTrue(e.getColumn() > 0);
        assertTrue(e.getReason().contains("lat=\"95\" is out of [-90, 90]"), e.getReason());
        GPXReadResult r = readLenient(xml);
        assertEquals(1, r.skippedPoints());
        assertEquals(2, r.gpx().getPaths().get(0).size());
        assertTrue(r.warnings().get(0).contains("line 5"), r.warnings().get(0));
        assertFalse(r.truncated());
    }

    @Test
    void unparsableLongitudeIsReported() throws IOException {
        String xml = track("<trkpt lat=\"48.199352264\" lon=\"16.dfd\" />");
        GPXParseException e = strictError(xml);
        assertTrue(e.getReason().contains("lon=\"16.dfd\" is not a number"), e.getReason());
        assertEquals(4, e.getLine());
        assertEquals(1, readLenient(xml).skippedPoints());
    }

    @Test
    void missingCoordinatesAndBadValuesAreReported() throws IOException {
        assertTrue(strictError(track("<trkpt></trkpt>")).getReason().contains("without a lat attribute"));
        assertTrue(strictError(track("<trkpt lat=\"1\"/>")).getReason().contains("without a lon attribute"));
        assertTrue(strictError(track("<trkpt lat=\"1\" lon=\"1\"><ele>12,5</ele></trkpt>"))
                .getReason()
                .contains("<ele> value \"12,5\" is not a number"));
        assertTrue(strictError(track("<trkpt lat=\"1\" lon=\"1\"><time>yesterday</time></trkpt>"))
                .getReason()
                .contains("not an ISO-8601 date-time"));
        assertTrue(strictError(track("<trkpt lat=\"1\" lon=\"1\"><extensions><power>lots</power></extensions></trkpt>"))
                .getReason()
                .contains("<power> value \"lots\""));
        assertTrue(strictError(track("<trkpt lat=\"1\" lon=\"1\"><ele>1e999</ele></trkpt>"))
                .getReason()
                .contains("out of range"));
        assertTrue(strictError("<gpx><wpt lon=\"1\"/></gpx>").getReason().contains("<wpt> without a lat"));
        GPXReadResult r = readLenient(track("<trkpt></trkpt><trkpt lat=\"1\" lon=\"1\"><ele>x</ele><extensions><power>"
                + "<nested>1</nested></power></extensions></trkpt><trkpt lat=\"2\" lon=\"2\"/>"));
        assertEquals(2, r.skippedPoints());
        assertEquals(1, r.gpx().getPaths().get(0).size());
        assertEquals(2, r.gpx().getPaths().get(0).get(PropertyKeys.lat, 0));
    }

    @Test
    void unknownGpxElementsFailStrictAndAreSkippedLeniently() throws IOException {
        String xml = "<gpx version=\"1.0\" xmlns=\"http://www.topografix.com/GPX/1/0\">\n<foo><bar>1</bar></foo>\n"
                + "<wpt lat=\"1\" lon=\"2\"><name>START</name></wpt><trk><trkseg><trkpt lat=\"1\" lon=\"1\"/></trkseg></trk>"
                + "</gpx>";
        GPXParseException e = strictError(xml);
        assertTrue(e.getReason().contains("unexpected element <foo> in <gpx>"), e.getReason());
        assertEquals(2, e.getLine());
        GPXReadResult r = readLenient(xml);
        assertEquals(0, r.skippedPoints());
        assertEquals(1, r.gpx().getWaypoints().size());
        assertEquals(1, r.gpx().getPointCount());
        assertEquals(1, r.warnings().size());
        // foreign namespaces are allowed anywhere
        GPX gpx = read("<gpx xmlns=\"http://www.topografix.com/GPX/1/0\"><x:foo xmlns:x=\"urn:x\"><x:bar/></x:foo>"
                + "<trk><x:color xmlns:x=\"urn:x\">red</x:color><trkseg><x:q xmlns:x=\"urn:x\"/></trkseg></trk></gpx>");
        assertEquals(1, gpx.getPaths().size());
    }

    @Test
    void emptyTrackAndSinglePointTrack() throws IOException {
        GPX empty = read("<?xml version=\"1.0\"?>" + GPX11 + "><trk/><rte></rte></gpx>");
        assertEquals(2, empty.getPaths().size());
        assertTrue(empty.getPaths().get(0).isEmpty());
        assertEquals(0, empty.getPaths().get(0).getTotalDistanceM());
        GPXPath one = read(track("<trkpt lat=\"45\" lon=\"6\"><ele>100</ele><time>2020-01-01T00:00:00Z</time></trkpt>"))
                .getPaths()
                .get(0);
        assertEquals(1, one.size());
        assertEquals(0, one.get(PropertyKeys.dist, 0));
        assertEquals(0, one.get(PropertyKeys.elapsed, 0));
        assertEquals(0, one.get(PropertyKeys.grade, 0));
    }

    @Test
    void emptyInputAndGarbageFailCleanly() {
        for (byte[] bytes : new byte[][] {
            new byte[0], "   \n".getBytes(StandardCharsets.UTF_8), "not xml".getBytes(StandardCharsets.UTF_8)
        }) {
            GPXParseException e = assertThrows(GPXParseException.class, () -> new GPXFileReader()
                    .read(new ByteArrayInputStream(bytes), "empty.gpx"));
            assertEquals("empty.gpx", e.getSourceName());
            assertThrows(GPXParseException.class, () -> GPXFileReader.lenient()
                    .read(new ByteArrayInputStream(bytes), "empty.gpx"));
        }
        Random random = new Random(1234);
        for (int i = 0; i < 200; i++) {
            byte[] garbage = new byte[random.nextInt(1, 4096)];
            random.nextBytes(garbage);
            if (i % 3 == 0) {
                // garbage after a valid start
                byte[] start =
                        track("<trkpt lat=\"1\" lon=\"1\"/>").substring(0, 90).getBytes(StandardCharsets.UTF_8);
                System.arraycopy(start, 0, garbage, 0, Math.min(start.length, garbage.length));
            }
            byte[] input = garbage;
            assertThrows(GPXParseException.class, () -> new GPXFileReader().read(new ByteArrayInputStream(input), "g"));
            try {
                GPXReadResult r = GPXFileReader.lenient().readDetailed(new ByteArrayInputStream(input), "g");
                assertTrue(r.truncated());
            } catch (GPXParseException expected) {
                // no root: lenient mode fails too
            } catch (IOException e) {
                throw new AssertionError("unexpected " + e, e);
            }
        }
    }

    @Test
    void invalidUtf8IsAParseError() {
        byte[] head = ("<?xml version=\"1.0\" encoding=\"UTF-8\"?>" + GPX11 + "><metadata><name>")
                .getBytes(StandardCharsets.UTF_8);
        byte[] bytes = Arrays.copyOf(head, head.length + 3);
        bytes[head.length] = (byte) 0xC3;
        bytes[head.length + 1] = (byte) 0x28;
        bytes[head.length + 2] = (byte) 0xFF;
        GPXParseException e = assertThrows(GPXParseException.class, () -> new GPXFileReader()
                .read(new ByteArrayInputStream(bytes), "bad-utf8.gpx"));
        assertTrue(e.getMessage().startsWith("bad-utf8.gpx"), e.getMessage());
    }

    @Test
    void deepNestingIsRefused() {
        StringBuilder sb = new StringBuilder(GPX11 + "><extensions>");
        for (int i = 0; i < 5000; i++) {
            sb.append("<a>");
        }
        LimitExceededException e = assertThrows(LimitExceededException.class, () -> read(sb.toString()));
        assertTrue(e.getMessage().contains("ReadLimits.maxElementDepth"), e.getMessage());
        assertTrue(e.getWhere().startsWith("line 1, column "), e.getWhere());
    }

    @Test
    void hugeTextIsRefusedWithoutBufferingIt() {
        String digits = "1".repeat(ReadLimits.DEFAULT_MAX_TEXT_CHARS + 10);
        String xml = track("<trkpt lat=\"1\" lon=\"1\"><ele>" + digits + "</ele></trkpt><trkpt lat=\"2\" lon=\"2\"/>");
        LimitExceededException e = assertThrows(LimitExceededException.class, () -> read(xml));
        assertTrue(e.getMessage().contains("characters in the text of one element"), e.getMessage());
        // a limit is not an unreadable point: the lenient reader refuses the document too
        assertThrows(LimitExceededException.class, () -> readLenient(xml));
    }

    @Test
    void unboundPrefixFailsStrictAndIsToleratedLeniently() throws IOException {
        String xml = track("<trkpt lat=\"1\" lon=\"1\"><extensions><gpxpx:PowerExtension><gpxpx:PowerInWatts>200"
                + "</gpxpx:PowerInWatts></gpxpx:PowerExtension></extensions></trkpt>");
        GPXParseException e = strictError(xml);
        assertTrue(e.getReason().contains("prefix \"gpxpx\""), e.getReason());
        GPXReadResult r = readLenient(xml);
        assertFalse(r.truncated());
        assertEquals(200, r.gpx().getPaths().get(0).get(PropertyKeys.power, 0));
        assertEquals(1, r.warnings().size());
    }

    @Test
    void strictResultIsComplete() throws IOException {
        GPXReadResult r = new GPXFileReader().readDetailed(stream(track("<trkpt lat=\"1\" lon=\"1\"/>")), "x");
        assertTrue(r.isComplete());
        assertTrue(r.warnings().isEmpty());
        assertFalse(new GPXFileReader().isLenient());
        assertTrue(GPXFileReader.lenient().isLenient());
    }

    @Test
    void readsFilesAndReportsMissingOnes(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("a.gpx");
        Files.writeString(f, track("<trkpt lat=\"1\" lon=\"1\"/>\n<trkpt lat=\"91\" lon=\"1\"/>"));
        GPXParseException e = assertThrows(GPXParseException.class, () -> new GPXFileReader().read(f));
        assertEquals(f.toString(), e.getSourceName());
        assertEquals(1, GPXFileReader.lenient().read(f).getPointCount());
        assertThrows(NoSuchFileException.class, () -> new GPXFileReader().read(dir.resolve("missing.gpx")));
    }
}
