package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The reader against published numbers: {@code ../shared/testdata/EXPECTED.md} §4 (jpx, gpxpy,
 * gpx.studio, fastgpx test suites) and §7 (togeojson's expected GeoJSON), plus the point counts of
 * INDEX.md for every file.
 */
class GPXFileReaderCorpusTest {

    private static GPX read(String relative) throws IOException {
        return new GPXFileReader().read(TestData.file(relative));
    }

    private static GPX readLenient(String relative) throws IOException {
        return GPXFileReader.lenient().read(TestData.file(relative));
    }

    private static double epoch(String iso) {
        Instant i = Instant.parse(iso);
        return i.getEpochSecond() + i.getNano() / 1e9;
    }

    private static long ms(double epochSeconds) {
        return Math.round(epochSeconds * 1000);
    }

    // ------------------------------------------------------------- jpx (GPXTest.java)

    @Test
    void jpxFullSample() throws IOException {
        GPX gpx = read("gpx/gpx10/jpx_Gpx-full-sample.gpx");
        GPXPath p = gpx.getPaths().get(0);
        assertEquals(2747, gpx.getPointCount());
        assertEquals(55.753572, p.get(PropertyKeys.lat, 0));
        assertEquals(37.808250, p.get(PropertyKeys.lon, 0));
        assertEquals(135, p.get(PropertyKeys.ele, 0));
        assertEquals(epoch("2009-05-19T04:00:30Z"), p.get(PropertyKeys.time, 0));
    }

    @Test
    void jpxAustria() throws IOException {
        GPX gpx = read("gpx/routes/jpx_Austria.gpx");
        assertEquals("Jenetics TSP", gpx.getCreator());
        assertEquals(82, gpx.getWaypoints().size());
    }

    @Test
    void jpxIssue49StrictFailsLenientReadsOneWaypointAnd26Points() throws IOException {
        Path file = TestData.file("gpx/edge/jpx_ISSUE-49_invalid.gpx");
        GPXParseException e = assertThrows(GPXParseException.class, () -> new GPXFileReader().read(file));
        assertTrue(e.getReason().contains("unexpected element <foo>"), e.getMessage());
        assertTrue(e.getLine() > 0 && e.getColumn() > 0);
        GPX gpx = readLenient("gpx/edge/jpx_ISSUE-49_invalid.gpx");
        assertEquals(1, gpx.getWaypoints().size());
        GPXWaypoint w = gpx.getWaypoints().get(0);
        assertEquals(51.39709, w.latDeg());
        assertEquals(4.501519, w.lonDeg());
        assertEquals("START", w.name());
        assertEquals(26, gpx.getPointCount());
    }

    @Test
    void jpxIssue51CommentsAreIgnored() throws IOException {
        GPX gpx = read("gpx/edge/jpx_ISSUE-51_xml-comment.gpx");
        assertNull(gpx.getName(), "the commented-out name is not read");
        assertEquals(3, gpx.getWaypoints().size());
    }

    @Test
    void jpxIssue77And78() throws IOException {
        assertEquals(
                "09-OKT-18 15:12:08",
                read("gpx/edge/jpx_ISSUE-77_xml-comment.gpx").getPaths().get(0).getName());
        assertEquals(
                "Wien",
                read("gpx/edge/jpx_ISSUE-78_no-namespace.gpx")
                        .getWaypoints()
                        .get(0)
                        .name());
    }

    @Test
    void jpxIssue82EveryPointHasItsCadenceExtension() throws IOException {
        GPXPath p = read("gpx/tracks/jpx_ISSUE-82_etrex10.gpx").getPaths().get(0);
        assertEquals(479, p.size());
        assertEquals(479, p.count(PropertyKeys.cadence));
    }

    @Test
    void jpxIssue86WhitespaceInTextReadsAsTheFullFile() throws IOException {
        GPX a = read("gpx/edge/jpx_ISSUE-86_whitespace.gpx");
        GPX b = read("gpx/edge/jpx_GPX-full.gpx");
        assertEquals(b.getName(), a.getName());
        assertEquals(b.getCreator(), a.getCreator());
        assertEquals(b.getWaypoints(), a.getWaypoints());
        assertEquals(b.getPaths().size(), a.getPaths().size());
        for (int k = 0; k < a.getPaths().size(); k++) {
            GPXPath x = a.getPaths().get(k);
            GPXPath y = b.getPaths().get(k);
            assertEquals(y.getName(), x.getName());
            assertEquals(y.getType(), x.getType());
            assertEquals(y.getPoints().toString(), x.getPoints().toString());
        }
    }

    @Test
    void jpxIssue170BadVersionIsReadEvenStrictly() throws IOException {
        GPX gpx = read("gpx/edge/jpx_ISSUE-170_bad-version.gpx");
        assertEquals("Zepp App", gpx.getCreator());
        assertEquals(1, gpx.getPaths().size());
        GPXPath p = gpx.getPaths().get(0);
        assertEquals("20230507 mile iles", p.getName());
        assertEquals(1, p.getSegmentCount());
        assertEquals(2, p.size());
        assertEquals(72, p.get(PropertyKeys.heartRate, 0), "ns3: prefix for TrackPointExtension");
    }

    @Test
    void jpxIssue186NoCreatorIsReadEvenStrictly() throws IOException {
        // jpx's strict mode is schema validation and rejects the missing creator; ours reads data
        // strictly but does not require attributes many real files omit (see GPXFileReader)
        GPX gpx = read("gpx/edge/jpx_ISSUE-186_no-creator.gpx");
        assertNull(gpx.getCreator());
        assertEquals(1, gpx.getPaths().size());
        assertEquals(1, gpx.getPaths().get(0).getSegmentCount());
        assertEquals(9, gpx.getPointCount());
    }

    // ------------------------------------------------------------- gpxpy (test.py)

    @Test
    void gpxpyKoritaZbevnicaTimesPerTrack() throws IOException {
        GPX gpx = read("gpx/multi/gpxpy_korita-zbevnica.gpx");
        assertEquals(4, gpx.getPaths().size());
        GPXPath t1 = gpx.getPaths().get(1);
        assertTrue(t1.size() > 0);
        assertFalse(t1.has(PropertyKeys.time), "track 1 has no times");
        for (int k : new int[] {2, 3}) {
            GPXPath t = gpx.getPaths().get(k);
            assertEquals(t.size(), t.count(PropertyKeys.time), "track " + k + " timed");
        }
    }

    @Test
    void gpxpyCerknickoWithoutTimes() throws IOException {
        GPX gpx = read("gpx/edge/gpxpy_cerknicko-without-times.gpx");
        assertEquals(296, gpx.getPointCount());
        int timed = 0;
        for (GPXPath p : gpx.getPaths()) {
            timed += p.count(PropertyKeys.time);
        }
        assertEquals(5, timed, "INDEX.md: time(5/296); never a 1970 default");
    }

    @Test
    void gpxpyMojstrovkaFirstPoint() throws IOException {
        GPXPath p = read("gpx/gpx10/gpxpy_Mojstrovka.gpx").getPaths().get(0);
        assertEquals(1614.678, p.get(PropertyKeys.ele, 0));
        // 1901-12-13T20:45:52.2073437Z: the fraction is kept (to the microsecond in a double)
        assertEquals(epoch("1901-12-13T20:45:52Z") + 0.2073437, p.get(PropertyKeys.time, 0), 1e-6);
        assertEquals(ms(epoch("1901-12-13T20:45:52.207Z")), ms(p.get(PropertyKeys.time, 1)));
    }

    @Test
    void gpxpyElevationsZeroAndWithout() throws IOException {
        for (GPXPath p :
                read("gpx/edge/gpxpy_cerknicko-jezero-with-elevations-zero.gpx").getPaths()) {
            for (int i = 0; i < p.size(); i++) {
                assertEquals(0.0, p.get(PropertyKeys.ele, i), 0.0, "min = max = 0 (\"-0.\" included)");
            }
        }
        for (GPXPath p :
                read("gpx/edge/gpxpy_cerknicko-jezero-without-elevations.gpx").getPaths()) {
            assertFalse(p.has(PropertyKeys.ele), "no elevation, not 0");
        }
    }

    // ------------------------------------------------------------- gpx.studio (io.test.ts)

    @Test
    void gpxStudioSimple() throws IOException {
        GPX gpx = read("gpx/extensions/gpxstudio_simple.gpx");
        assertEquals("https://gpx.studio", gpx.getCreator());
        assertEquals("simple", gpx.getName());
        assertEquals(1, gpx.getPaths().size());
        GPXPath p = gpx.getPaths().get(0);
        assertEquals("simple", p.getName());
        assertEquals("Cycling", p.getActivityType());
        assertEquals(1, p.getSegmentCount());
        assertEquals(80, p.size());
        assertEquals(50.790867, p.get(PropertyKeys.lat, 0));
        assertEquals(4.404968, p.get(PropertyKeys.lon, 0));
        assertEquals(109.0, p.get(PropertyKeys.ele, 0));
    }

    @Test
    void gpxStudioTracksSegmentsWaypointAndTime() throws IOException {
        GPX tracks = read("gpx/multi/gpxstudio_with_tracks.gpx");
        assertEquals(2, tracks.getPaths().size());
        assertEquals(49, tracks.getPaths().get(0).size());
        assertEquals(28, tracks.getPaths().get(1).size());
        GPX segments = read("gpx/multi/gpxstudio_with_segments.gpx");
        assertEquals(1, segments.getPaths().size());
        GPXPath s = segments.getPaths().get(0);
        assertEquals(2, s.getSegmentCount());
        assertEquals(0, s.getSegment(48));
        assertEquals(1, s.getSegment(49));
        assertEquals(77, s.size());
        GPX wpt = read("gpx/routes/gpxstudio_with_waypoint.gpx");
        assertEquals(1, wpt.getWaypoints().size());
        assertEquals(122.0, wpt.getWaypoints().get(0).eleM());
        GPXPath t = read("gpx/extensions/gpxstudio_with_time.gpx").getPaths().get(0);
        assertEquals(ms(epoch("2023-12-31T23:00:00.000Z")), ms(t.get(PropertyKeys.time, 0)));
        assertEquals(ms(epoch("2023-12-31T23:06:40.567Z")), ms(t.get(PropertyKeys.time, t.size() - 1)));
    }

    @ParameterizedTest
    @ValueSource(strings = {"hr", "cad", "temp", "power_1"})
    void gpxStudioExtensionsFirstAndLast(String kind) throws IOException {
        GPXPath p = read("gpx/extensions/gpxstudio_with_" + kind + ".gpx")
                .getPaths()
                .get(0);
        PropertyKeys key;
        double first;
        double last;
        switch (kind) {
            case "hr":
                key = PropertyKeys.heartRate;
                first = 150;
                last = 160;
                break;
            case "cad":
                key = PropertyKeys.cadence;
                first = 80;
                last = 90;
                break;
            case "temp":
                key = PropertyKeys.temperature;
                first = 21;
                last = 22;
                break;
            default:
                key = PropertyKeys.power;
                first = 200;
                last = 210;
        }
        assertEquals(80, p.size());
        assertEquals(first, p.get(key, 0));
        assertEquals(last, p.get(key, 79));
    }

    @Test
    void gpxStudioPowerExtensionWithUndeclaredPrefix() throws IOException {
        // the file never declares its gpxpx prefix: not namespace-well-formed XML
        Path file = TestData.file("gpx/extensions/gpxstudio_with_power_2.gpx");
        GPXParseException e = assertThrows(GPXParseException.class, () -> new GPXFileReader().read(file));
        assertTrue(e.getReason().contains("gpxpx"), e.getMessage());
        GPXReadResult r =
                GPXFileReader.lenient().readDetailed(TestData.file("gpx/extensions/gpxstudio_with_power_2.gpx"));
        GPXPath p = r.gpx().getPaths().get(0);
        assertFalse(r.truncated());
        assertEquals(80, p.size());
        assertEquals(200, p.get(PropertyKeys.power, 0));
        assertEquals(210, p.get(PropertyKeys.power, 79));
    }

    // ------------------------------------------------------------- fastgpx (test_fastgpx.py)

    @Test
    void fastgpxConnected() throws IOException {
        GPX gpx = read("gpx/big/fastgpx_Connected_20240518_094959.gpx");
        assertEquals(1, gpx.getPaths().size());
        GPXPath p = gpx.getPaths().get(0);
        assertEquals(9, p.getSegmentCount());
        int firstSegment = 0;
        while (firstSegment < p.size() && p.getSegment(firstSegment) == p.getSegment(0)) {
            firstSegment++;
        }
        assertEquals(1326, firstSegment);
        assertEquals(1716018600L, p.getStartTime().orElseThrow().getEpochSecond());
        assertEquals(1716050778L, p.getEndTime().orElseThrow().getEpochSecond());
        double minLat = 90;
        double maxLat = -90;
        double minLon = 180;
        double maxLon = -180;
        for (int i = 0; i < p.size(); i++) {
            minLat = Math.min(minLat, p.get(PropertyKeys.lat, i));
            maxLat = Math.max(maxLat, p.get(PropertyKeys.lat, i));
            minLon = Math.min(minLon, p.get(PropertyKeys.lon, i));
            maxLon = Math.max(maxLon, p.get(PropertyKeys.lon, i));
        }
        assertEquals(61.410713, minLat, 1e-9);
        assertEquals(63.441189, maxLat, 1e-9);
        assertEquals(10.427408, minLon, 1e-9);
        assertEquals(13.142774, maxLon, 1e-9);
    }

    // ------------------------------------------------------------- togeojson (§7)

    @ParameterizedTest
    @ValueSource(
            strings = {
                "tracks/togeojson_run", "tracks/togeojson_run_gpxtpx", "edge/togeojson_missing_hr",
                "edge/togeojson_zero_elevation", "edge/togeojson_empty_ele", "routes/togeojson_trek"
            })
    void togeojsonCoordinatesTimesAndHeartRates(String name) throws IOException {
        String base = name.substring(name.indexOf("togeojson_") + "togeojson_".length());
        JsonNode geo = new ObjectMapper()
                .readTree(TestData.file("expected/togeojson/" + base + ".gpx.geojson")
                        .toFile());
        JsonNode feature = geo.get("features").get(0);
        GPX gpx = read("gpx/" + name + ".gpx");
        List<GPXPath> lines = new ArrayList<>();
        for (GPXPath p : gpx.getPaths()) {
            if (p.size() > 1) {
                lines.add(p);
            }
        }
        assertEquals(1, lines.size());
        GPXPath p = lines.get(0);
        JsonNode geometry = feature.get("geometry");
        boolean multi = "MultiLineString".equals(geometry.get("type").asText());
        List<JsonNode> coords = new ArrayList<>();
        List<JsonNode> times = new ArrayList<>();
        List<JsonNode> hrs = new ArrayList<>();
        JsonNode props = feature.get("properties");
        for (int s = 0; s < (multi ? geometry.get("coordinates").size() : 1); s++) {
            JsonNode line = multi ? geometry.get("coordinates").get(s) : geometry.get("coordinates");
            line.forEach(coords::add);
            if (props.has("coordTimes")) {
                (multi ? props.get("coordTimes").get(s) : props.get("coordTimes")).forEach(times::add);
            }
            if (props.has("heartRates")) {
                (multi ? props.get("heartRates").get(s) : props.get("heartRates")).forEach(hrs::add);
            }
        }
        assertEquals(coords.size(), p.size());
        if (multi) {
            assertEquals(geometry.get("coordinates").size(), p.getSegmentCount());
        }
        for (int i = 0; i < p.size(); i++) {
            JsonNode c = coords.get(i);
            assertEquals(c.get(0).asDouble(), p.get(PropertyKeys.lon, i), 1e-12, "lon " + i);
            assertEquals(c.get(1).asDouble(), p.get(PropertyKeys.lat, i), 1e-12, "lat " + i);
            if (c.size() > 2) {
                assertEquals(c.get(2).asDouble(), p.get(PropertyKeys.ele, i), 1e-9, "ele " + i);
            } else {
                assertTrue(Double.isNaN(p.get(PropertyKeys.ele, i)), "no ele " + i);
            }
            if (!times.isEmpty()) {
                assertEquals(
                        Instant.parse(times.get(i).asText()).toEpochMilli(),
                        ms(p.get(PropertyKeys.time, i)),
                        "time " + i);
            }
            if (!hrs.isEmpty()) {
                JsonNode hr = hrs.get(i);
                if (hr.isNull()) {
                    assertTrue(Double.isNaN(p.get(PropertyKeys.heartRate, i)), "no hr " + i);
                } else {
                    assertEquals(hr.asDouble(), p.get(PropertyKeys.heartRate, i), "hr " + i);
                }
            }
        }
    }

    @Test
    void togeojsonWaypoints() throws IOException {
        JsonNode geo = new ObjectMapper()
                .readTree(TestData.file("expected/togeojson/wpt.gpx.geojson").toFile());
        GPX gpx = read("gpx/routes/togeojson_wpt.gpx");
        assertEquals(geo.get("features").size(), gpx.getWaypoints().size());
        for (int i = 0; i < gpx.getWaypoints().size(); i++) {
            JsonNode c = geo.get("features").get(i).get("geometry").get("coordinates");
            assertEquals(c.get(0).asDouble(), gpx.getWaypoints().get(i).lonDeg(), 1e-12);
            assertEquals(c.get(1).asDouble(), gpx.getWaypoints().get(i).latDeg(), 1e-12);
        }
    }

    @Test
    void togeojsonEmptyFiles() throws IOException {
        assertEquals(0, read("gpx/edge/togeojson_empty_trk.gpx").getPointCount());
        GPX rte = read("gpx/edge/togeojson_trek_no_rtept.gpx");
        assertEquals(1, rte.getPaths().size());
        assertEquals(PathType.ROUTE, rte.getPaths().get(0).getType());
        assertTrue(rte.getPaths().get(0).isEmpty());
        assertEquals(1, read("gpx/edge/togeojson_unique_trkpt.gpx").getPointCount());
    }

    // ------------------------------------------------------------- INDEX.md point counts

    static List<Path> corpusGpx() {
        return TestData.files("gpx", "gpx");
    }

    /** Files INDEX.md marks as not well-formed or that are invalid data by design. */
    private static final List<String> INVALID = List.of(
            "jpx_GPX_invalid_extensions.gpx",
            "jpx_ISSUE-49_invalid.gpx",
            "jpx_empty-waypoint.gpx",
            "jpx_invalid-latlon.gpx",
            "gpxstudio_with_power_2.gpx");

    @ParameterizedTest(name = "{0}")
    @MethodSource("corpusGpx")
    void everyFileReadsStrictlyUnlessInvalidByDesign(Path file) throws IOException {
        String name = file.getFileName().toString();
        if (INVALID.contains(name)) {
            GPXParseException e = assertThrows(GPXParseException.class, () -> new GPXFileReader().read(file));
            assertTrue(e.getLine() > 0, e.getMessage());
            GPXReadResult r = GPXFileReader.lenient().readDetailed(file);
            assertFalse(r.isComplete() && r.warnings().isEmpty(), "lenient reports what it left out");
            return;
        }
        GPX gpx = new GPXFileReader().read(file);
        for (GPXPath p : gpx.getPaths()) {
            for (int i = 0; i < p.size(); i++) {
                double t = p.get(PropertyKeys.time, i);
                assertTrue(Double.isNaN(t) || t != 0, "never 1970");
            }
        }
    }

    @Test
    void countsOfIndexMd() throws IOException {
        assertEquals(
                32408,
                read("gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx").getPointCount());
        GPXPath bwr = read("gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx")
                .getPaths()
                .get(0);
        assertEquals(32324, bwr.count(PropertyKeys.heartRate));
        assertEquals(32210, bwr.count(PropertyKeys.cadence));
        assertEquals(32372, bwr.count(PropertyKeys.power));
        assertEquals(32408, bwr.count(PropertyKeys.temperature));
        GPXPath urban =
                read("gpx/cycling/gc_UrbanBiker2019-04-18.gpx").getPaths().get(0);
        assertEquals(2870, urban.size());
        assertEquals(2844, urban.count(PropertyKeys.ele));
        assertEquals(2736, urban.count(PropertyKeys.heartRate));
        assertEquals(2869, urban.count(PropertyKeys.cadence));
        assertEquals(2847, urban.count(PropertyKeys.power), "PowerInWatts bound to a wrong namespace URI");
        assertEquals(2869, urban.count(PropertyKeys.temperature));
        GPXPath ev6 =
                read("gpx/big/gpstouring_EV6_Basel_St-Brevin.gpx").getPaths().get(0);
        assertEquals(21240, ev6.size());
        assertEquals(21238, ev6.count(PropertyKeys.ele));
        assertEquals(406, ev6.count(PropertyKeys.time));
        GPX blueHills = read("gpx/multi/togeojson_blue_hills.gpx");
        assertEquals(1243, blueHills.getPointCount());
        assertEquals(46, blueHills.getWaypoints().size());
        assertEquals(3, blueHills.getPaths().size());
        GPX gdb = read("gpx/routes/gpsbabel_gdb-sample.gpx");
        assertEquals(747 + 9, gdb.getPointCount(), "9 tracks and a 9-point route");
        assertEquals(9, gdb.getWaypoints().size());
        GPXPath sub =
                read("gpx/edge/gpsbabel_gpx_subsecond-sample.gpx").getPaths().get(0);
        assertEquals(5, sub.size());
        assertTrue(
                ms(sub.get(PropertyKeys.time, 0)) % 1000 != 0 || ms(sub.get(PropertyKeys.time, 1)) % 1000 != 0,
                "sub-second times kept");
        GPX big = read("gpx/edge/gpsbabel_bigtime.gpx");
        assertEquals(2, big.getWaypoints().size());
        assertEquals(
                1234,
                big.getWaypoints()
                        .get(0)
                        .time()
                        .atZone(java.time.ZoneOffset.UTC)
                        .getYear());
    }
}
