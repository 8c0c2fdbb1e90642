package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.TrackReadResult;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TcxFileReaderTest {

    static final String ROOT =
            "<TrainingCenterDatabase xmlns=\"http://www.garmin.com/xmlschemas/TrainingCenterDatabase/v2\""
                    + " xmlns:ns3=\"http://www.garmin.com/xmlschemas/ActivityExtension/v2\">";

    static String trackpoint(double lat, double lon, String time) {
        return "<Trackpoint><Time>" + time + "</Time><Position><LatitudeDegrees>" + lat
                + "</LatitudeDegrees><LongitudeDegrees>" + lon + "</LongitudeDegrees></Position></Trackpoint>";
    }

    static String activity(String... trackpoints) {
        return ROOT + "<Activities><Activity Sport=\"Biking\"><Id>2020-01-01T10:00:00Z</Id>"
                + "<Lap StartTime=\"2020-01-01T10:00:00Z\"><Track>" + String.join("\n", trackpoints)
                + "</Track></Lap></Activity></Activities></TrainingCenterDatabase>";
    }

    private static GPXReadResult read(TcxFileReader reader, String xml) throws IOException {
        return reader.readDetailed(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)), "t.tcx");
    }

    private static Path resource(String name) {
        return Path.of("src/test/resources/tcx", name);
    }

    @Test
    void theGpsbabelPowerRideReadsAsGpsbabelReadsIt() throws IOException {
        Path tcx = TestData.file("tcx/gpsbabel_gtrnctr_power.tcx");
        GPXReadResult r = new TcxFileReader().readDetailed(tcx);
        assertTrue(r.isComplete());
        GPX gpx = r.gpx();
        assertEquals(1, gpx.getPaths().size());
        GPXPath p = gpx.getPaths().get(0);
        assertEquals(5109, p.size(), "INDEX.md: 5109 Trackpoint, all with a position");
        assertEquals("2010-05-28T01:16:35.000Z", p.getName());
        assertEquals("biking", p.getActivityType());
        assertEquals(1, p.getSegmentCount());
        assertEquals(5108, count(p, PropertyKeys.heartRate), "5108 HeartRateBpm (GPSBabel: 5108 hr)");
        assertEquals(4606, count(p, PropertyKeys.cadence), "4606 Cadence (GPSBabel drops the 446 zeros: 4160)");
        assertEquals(4606, count(p, PropertyKeys.power), "4606 TPX Watts");
        assertEquals(5109, count(p, PropertyKeys.ele));
        assertEquals(Instant.parse("2010-05-28T01:16:36Z"), p.getStartTime().orElseThrow());
        assertEquals(37.34169093891978, p.get(PropertyKeys.lat, 0), 1e-12);
        assertEquals(65.4000015258789, p.get(PropertyKeys.ele, 0), 1e-9);
        // the file's own last DistanceMeters is 39 683.4 m; ours, recomputed on the sphere, within 1 %
        assertEquals(39_683.4, p.getTotalDistanceM(), 397);

        // GPSBabel's GPX of the same file (gpsbabel -i gtrnctr … -o gpx): same points, same times
        GPXPath theirs = new GPXFileReader()
                .read(TestData.file("gpx/cycling/gpsbabel_gtrnctr_power.gpx"))
                .getPaths()
                .get(0);
        assertEquals(theirs.size(), p.size());
        for (int i = 0; i < p.size(); i++) {
            assertEquals(theirs.get(PropertyKeys.lat, i), p.get(PropertyKeys.lat, i), 1e-6, "lat " + i);
            assertEquals(theirs.get(PropertyKeys.lon, i), p.get(PropertyKeys.lon, i), 1e-6, "lon " + i);
            assertEquals(theirs.get(PropertyKeys.time, i), p.get(PropertyKeys.time, i), 1e-3, "time " + i);
        }
        assertEquals(TrackFiles.Format.TCX, TrackFiles.detect(tcx));
        assertEquals(5109, TrackFiles.read(tcx).getPointCount());
    }

    private static int count(GPXPath p, PropertyKeys k) {
        int n = 0;
        for (int i = 0; i < p.size(); i++) {
            if (!Double.isNaN(p.get(k, i))) {
                n++;
            }
        }
        return n;
    }

    @Test
    void activitiesAndACourseWithItsCoursePoint() throws IOException {
        for (TcxFileReader reader : new TcxFileReader[] {new TcxFileReader(), TcxFileReader.lenient()}) {
            GPXReadResult r = reader.readDetailed(resource("multi-activity-course.tcx"));
            GPX gpx = r.gpx();
            assertEquals(3, gpx.getPaths().size());
            GPXPath a = gpx.getPaths().get(0);
            assertEquals(PathType.TRACK, a.getType());
            assertEquals("2020-01-01T10:00:00Z", a.getName());
            assertEquals(4, a.size(), "the heart-rate-only trackpoint is no point (GPSBabel: 4 too)");
            // lap 1 has two tracks (a pause): a new segment; lap 2 continues it
            assertEquals(List.of(0, 0, 1, 1), segments(a));
            assertEquals(200, a.get(PropertyKeys.power, 3), 0);
            assertEquals(200, a.get(PropertyKeys.ele, 0), 0);
            assertTrue(Double.isNaN(a.get(PropertyKeys.ele, 1)), "a missing altitude stays missing");
            assertEquals("running", gpx.getPaths().get(1).getActivityType());
            assertEquals(1, gpx.getPaths().get(1).size());
            GPXPath course = gpx.getPaths().get(2);
            assertEquals("My course", course.getName());
            assertEquals(2, course.size());
            assertEquals(1, gpx.getWaypoints().size(), "course points are waypoints, laps are not");
            GPXWaypoint top = gpx.getWaypoints().get(0);
            assertEquals("Top", top.name());
            assertEquals(47.001, top.latDeg(), 1e-9);
            assertEquals(300, top.eleM(), 0);
            assertEquals("summit", top.symbol());
            assertEquals("the top", top.description());
            assertEquals(Instant.parse("2020-01-03T10:00:10Z"), top.time());
            assertTrue(
                    r.warnings().stream()
                            .anyMatch(w ->
                                    w.startsWith("path 1 '2020-01-01T10:00:00Z': 1 trackpoint without a position")),
                    r.warnings().toString());
        }
    }

    private static List<Integer> segments(GPXPath p) {
        Integer[] s = new Integer[p.size()];
        for (int i = 0; i < p.size(); i++) {
            s[i] = p.getSegment(i);
        }
        return List.of(s);
    }

    @Test
    void multiLapRunWithActivityExtensions() throws IOException {
        GPXReadResult r = new TcxFileReader().readDetailed(resource("multi-lap.tcx"));
        GPXPath p = r.gpx().getPaths().get(0);
        assertEquals(5, p.size());
        assertEquals(List.of(0, 0, 1, 1, 1), segments(p));
        assertEquals(2, p.getSegmentCount());
        assertEquals(84, p.get(PropertyKeys.cadence, 0), 0, "RunCadence when there is no Cadence");
        assertEquals(3.0, p.get(PropertyKeys.speed, 0), 0);
        assertEquals(120, p.get(PropertyKeys.heartRate, 0), 0);
        assertEquals(35, p.get(PropertyKeys.ele, 0), 0);
        assertEquals("running", p.getActivityType());
    }

    @Test
    void aPositionlessRideHasAnEmptyPathAndSaysSo() throws IOException {
        GPXReadResult r = new TcxFileReader().readDetailed(resource("positionless.tcx"));
        assertEquals(1, r.gpx().getPaths().size());
        assertEquals(0, r.gpx().getPointCount(), "no position is ever invented");
        assertTrue(
                r.warnings().get(0).contains("3 trackpoints without a position"),
                r.warnings().toString());
        assertEquals(0, r.skippedPoints());
    }

    @Test
    void malformedXmlNamesLineAndColumnAndLenientKeepsWhatWasComplete() throws IOException {
        String xml = activity(trackpoint(45, 5, "2020-01-01T10:00:00Z"), trackpoint(45.001, 5, "2020-01-01T10:00:10Z"))
                .replace("</Track></Lap>", "\n<Trackpoint><Time>2020</Tim></Trackpoint></Track></Lap>");
        GPXParseException e = assertThrows(GPXParseException.class, () -> read(new TcxFileReader(), xml));
        assertEquals(3, e.getLine());
        assertTrue(e.getColumn() > 0);
        assertTrue(e.getMessage().startsWith("t.tcx: line 3, column "), e.getMessage());
        assertTrue(e.getReason().startsWith("malformed XML"), e.getReason());

        GPXReadResult r = read(TcxFileReader.lenient(), xml);
        assertTrue(r.truncated());
        assertEquals(2, r.gpx().getPointCount());
        assertTrue(r.warnings().get(0).contains("line 3"), r.warnings().toString());
    }

    @Test
    void anUnreadablePointFailsStrictlyAndIsSkippedLeniently() throws IOException {
        String xml = activity(
                trackpoint(45, 5, "2020-01-01T10:00:00Z"),
                trackpoint(95, 5, "2020-01-01T10:00:05Z"),
                trackpoint(45, 5, "not a time"),
                "<Trackpoint><Position><LatitudeDegrees>45</LatitudeDegrees></Position></Trackpoint>",
                "<Trackpoint><Time>2020-01-01T10:00:07Z</Time><Position><LatitudeDegrees>45.0001</LatitudeDegrees>"
                        + "<LongitudeDegrees>5</LongitudeDegrees></Position><HeartRateBpm><Value>x</Value>"
                        + "</HeartRateBpm></Trackpoint>",
                trackpoint(45.001, 5, "2020-01-01T10:00:10Z"));
        GPXParseException e = assertThrows(GPXParseException.class, () -> read(new TcxFileReader(), xml));
        assertEquals(2, e.getLine());
        assertTrue(e.getReason().contains("out of [-90, 90]"), e.getReason());
        GPXReadResult r = read(TcxFileReader.lenient(), xml);
        assertEquals(4, r.skippedPoints());
        assertFalse(r.truncated());
        assertEquals(2, r.gpx().getPointCount());
        assertTrue(r.warnings().get(1).contains("not an ISO-8601"), r.warnings().toString());
        assertTrue(
                r.warnings().get(2).contains("without <LongitudeDegrees>"),
                r.warnings().toString());
        assertTrue(
                r.warnings().get(3).contains("\"x\" is not a number"),
                r.warnings().toString());
    }

    @Test
    void notATrainingCenterDatabase() {
        GPXParseException e =
                assertThrows(GPXParseException.class, () -> read(new TcxFileReader(), "<gpx version=\"1.1\"></gpx>"));
        assertEquals("root element is <gpx>, expected <TrainingCenterDatabase>", e.getReason());
        assertThrows(GPXParseException.class, () -> read(TcxFileReader.lenient(), ""));
    }

    @Test
    void xxeAndDoctypesAreRefused(@TempDir Path dir) throws IOException {
        Path secret = Files.writeString(dir.resolve("secret.txt"), "SECRET");
        String xxe = "<?xml version=\"1.0\"?>\n<!DOCTYPE TrainingCenterDatabase [<!ENTITY xxe SYSTEM \""
                + secret.toUri() + "\">]>\n"
                + activity(trackpoint(45, 5, "2020-01-01T10:00:00Z")).replace("<Id>2020-01-01T10:00:00Z", "<Id>&xxe;");
        for (TcxFileReader reader : new TcxFileReader[] {new TcxFileReader(), TcxFileReader.lenient()}) {
            GPXParseException e = assertThrows(GPXParseException.class, () -> read(reader, xxe));
            assertEquals(MarkupGuard.MESSAGE, e.getReason());
            assertEquals(2, e.getLine());
            assertFalse(e.getMessage().contains("SECRET"));
        }
        String laughs =
                "<?xml version=\"1.0\"?><!DOCTYPE lolz [<!ENTITY lol \"lol\"><!ENTITY lol2 \"&lol;&lol;&lol;\">]>"
                        + ROOT + "<Activities>&lol2;</Activities></TrainingCenterDatabase>";
        assertThrows(GPXParseException.class, () -> read(new TcxFileReader(), laughs));
    }

    @Test
    void theReadLimitsHold() {
        String three = activity(
                trackpoint(45, 5, "2020-01-01T10:00:00Z"),
                trackpoint(45.0001, 5, "2020-01-01T10:00:01Z"),
                trackpoint(45.0002, 5, "2020-01-01T10:00:02Z"));
        LimitExceededException points = assertThrows(
                LimitExceededException.class,
                () -> read(
                        TcxFileReader.lenient()
                                .withReadLimits(ReadLimits.defaults().withMaxPointsPerPath(2)),
                        three));
        assertTrue(points.getMessage().contains("maxPointsPerPath"), points.getMessage());
        assertTrue(points.getMessage().contains("t.tcx"), points.getMessage());
        String comment = "<!--" + "x".repeat(2000) + "-->" + three;
        LimitExceededException c = assertThrows(
                LimitExceededException.class,
                () -> read(
                        new TcxFileReader().withReadLimits(ReadLimits.defaults().withMaxCommentBytes(1000)), comment));
        assertTrue(c.getMessage().contains("maxCommentBytes"), c.getMessage());
        String deep =
                ROOT + "<Activities>" + "<a>".repeat(50) + "</a>".repeat(50) + "</Activities></TrainingCenterDatabase>";
        assertThrows(
                LimitExceededException.class,
                () -> read(
                        new TcxFileReader().withReadLimits(ReadLimits.defaults().withMaxElementDepth(20)), deep));
        String twoActivities = ROOT + "<Activities>" + "<Activity Sport=\"Biking\"><Id>a</Id></Activity>".repeat(3)
                + "</Activities></TrainingCenterDatabase>";
        LimitExceededException paths = assertThrows(
                LimitExceededException.class,
                () -> read(
                        new TcxFileReader().withReadLimits(ReadLimits.defaults().withMaxPathsPerDocument(2)),
                        twoActivities));
        assertTrue(paths.getMessage().contains("maxPathsPerDocument"), paths.getMessage());
        String coursePoints = ROOT + "<Courses><Course><Name>c</Name>"
                + "<CoursePoint><Name>p</Name><Position><LatitudeDegrees>45</LatitudeDegrees><LongitudeDegrees>5"
                        .concat("</LongitudeDegrees></Position></CoursePoint>")
                        .repeat(3)
                + "</Course></Courses></TrainingCenterDatabase>";
        assertThrows(
                LimitExceededException.class,
                () -> read(
                        new TcxFileReader().withReadLimits(ReadLimits.defaults().withMaxWaypointsPerDocument(2)),
                        coursePoints));
    }

    @Test
    void spikesAreReportedAsInGpx() throws IOException {
        String[] pts = new String[12];
        for (int i = 0; i < pts.length; i++) {
            double lat = i == 6 ? 46 : 45 + i * 1e-4; // 110 km off in one second and back
            pts[i] =
                    trackpoint(lat, 5, Instant.ofEpochSecond(1_600_000_000L + i).toString());
        }
        GPXReadResult r = read(new TcxFileReader(), activity(pts));
        assertEquals(12, r.gpx().getPointCount(), "kept as read");
        assertTrue(
                r.warnings().stream().anyMatch(w -> w.contains("spike")),
                r.warnings().toString());
    }

    @Test
    void contentDecidesBetweenGpxAndTcx(@TempDir Path dir) throws IOException {
        String tcx = activity(trackpoint(45, 5, "2020-01-01T10:00:00Z"), trackpoint(45.001, 5, "2020-01-01T10:00:10Z"));
        String prolog = "\uFEFF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- exported -->\n<?pi x?>\r\n\t ";
        Path named = Files.writeString(dir.resolve("ride.gpx"), prolog + tcx, StandardCharsets.UTF_8);
        assertEquals(TrackFiles.Format.TCX, TrackFiles.detect(named));
        TrackReadResult r = TrackFiles.readDetailed(named, GPXFileReader.lenient());
        assertEquals(TrackFiles.Format.TCX, r.format());
        assertEquals(2, r.gpx().getPointCount());
        assertEquals(
                "named .gpx but its content is TCX (XML root <TrainingCenterDatabase>): read as TCX",
                r.extensionWarning());
        assertEquals(r.extensionWarning(), r.warnings().get(0));

        Path prefixed = Files.writeString(
                dir.resolve("p.tcx"),
                tcx.replace("<TrainingCenterDatabase xmlns=", "<tcd:TrainingCenterDatabase xmlns:tcd=")
                        .replace("</TrainingCenterDatabase>", "</tcd:TrainingCenterDatabase>"));
        assertEquals(TrackFiles.Format.TCX, TrackFiles.detect(prefixed));
        Path utf16 = dir.resolve("u.tcx");
        Files.write(
                utf16, ("\uFEFF<?xml version=\"1.0\" encoding=\"UTF-16\"?>" + tcx).getBytes(StandardCharsets.UTF_16LE));
        assertEquals(TrackFiles.Format.TCX, TrackFiles.detect(utf16));
        assertEquals(2, TrackFiles.read(utf16).getPointCount());
        assertNull(TrackFiles.readDetailed(utf16, new GPXFileReader()).extensionWarning());

        Path gpxNamedTcx = Files.writeString(
                dir.resolve("g.tcx"),
                "<gpx version=\"1.1\"><trk><trkseg><trkpt lat=\"1\" lon=\"2\"/></trkseg></trk></gpx>");
        TrackReadResult g = TrackFiles.readDetailed(gpxNamedTcx, new GPXFileReader());
        assertEquals(TrackFiles.Format.GPX, g.format());
        assertEquals(
                "named .tcx but its content is GPX (XML root not <TrainingCenterDatabase>): read as GPX",
                g.extensionWarning());
        // past the sniffed prefix the reader that says so is the GPX one: a clear error, not a guess
        Path longProlog =
                Files.writeString(dir.resolve("long.tcx"), "<!--" + "x".repeat(TrackFiles.SNIFF_BYTES) + "-->" + tcx);
        assertEquals(TrackFiles.Format.GPX, TrackFiles.detect(longProlog));
        try (InputStream in = Files.newInputStream(named)) {
            byte[] bytes = in.readAllBytes();
            assertEquals(
                    2,
                    TrackFiles.readDetailed(bytes, "mem", new GPXFileReader())
                            .gpx()
                            .getPointCount());
        }
    }
}
