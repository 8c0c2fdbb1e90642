package io.github.glandais.gpx.io.fit;

import static io.github.glandais.gpx.io.fit.FitTestSupport.decodeChecked;
import static io.github.glandais.gpx.io.fit.FitTestSupport.records;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.garmin.fit.CoursePoint;
import com.garmin.fit.CoursePointMesg;
import com.garmin.fit.EventMesg;
import com.garmin.fit.EventType;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.SessionMesg;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Courses a device can ride, and activity pauses, on the corpus; GPSBabel reads the times back. */
class FitCourseCorpusTest {

    private static final Pattern TIME = Pattern.compile("<time>([^<]+)</time>");

    private final FitFileWriter writer = new FitFileWriter();

    static List<EventType> timerEvents(List<Mesg> m) {
        List<EventType> out = new ArrayList<>();
        for (Mesg x : m) {
            if (x.getNum() == MesgNum.EVENT) {
                out.add(new EventMesg(x).getEventType());
            }
        }
        return out;
    }

    @Test
    void untimedRouteBecomesATimedCourse() throws Exception {
        GPX gpx = new GPXFileReader().read(TestData.file("gpx/routes/gpsbabel_bend-input.gpx"));
        GPXPath route = gpx.getPaths().get(0);
        assertEquals(0, route.count(PropertyKeys.time), "the input is an untimed route");
        byte[] fit = writer.toBytes(route, FitFileType.COURSE, FitWriteOptions.defaults());
        FitValidator.assertValid(fit, "bend-input course");
        List<Mesg> m = decodeChecked(fit);
        List<RecordMesg> r = records(m);
        assertEquals(route.size(), r.size());
        for (RecordMesg rec : r) {
            assertNotNull(rec.getTimestamp(), "every record is timestamped");
        }
        assertEquals(List.of(EventType.START, EventType.STOP_DISABLE_ALL), timerEvents(m));
    }

    @Test
    void everyWaypointNearTheRouteIsACoursePoint() throws Exception {
        GPX gpx = new GPXFileReader().read(TestData.file("gpx/routes/gpxstudio_with_waypoint.gpx"));
        assertEquals(1, gpx.getWaypoints().size());
        // the waypoint lies 231 m from the track: beyond the default 200 m it is not pinned, and said
        java.io.ByteArrayOutputStream far = new java.io.ByteArrayOutputStream();
        FitWriteResult farResult = writer.write(
                gpx.getPaths().get(0),
                far,
                FitFileType.COURSE,
                FitWriteOptions.defaults().withWaypoints(gpx.getWaypoints()));
        assertEquals(
                List.of("1 of 1 waypoints farther than 200 m from the route not made course points"
                        + " (farthest 231 m: \"Waypoint\")"),
                farResult.warnings());
        byte[] fit = writer.toBytes(
                gpx.getPaths().get(0),
                FitFileType.COURSE,
                FitWriteOptions.defaults().withWaypoints(gpx.getWaypoints()).withCoursePointMaxDistanceM(300));
        FitValidator.assertValid(fit, "gpxstudio course");
        List<CoursePointMesg> points = new ArrayList<>();
        for (Mesg x : decodeChecked(fit)) {
            if (x.getNum() == MesgNum.COURSE_POINT) {
                points.add(new CoursePointMesg(x));
            }
        }
        assertEquals(1, points.size());
        assertEquals("Waypoint", points.get(0).getName());
        assertEquals(CoursePoint.GENERIC, points.get(0).getType(), "<sym>Bike Trail</sym> is no FIT type");
        assertNotNull(points.get(0).getTimestamp());
        // and the reader gives it back as a waypoint
        GPX back = new FitFileReader().read(new java.io.ByteArrayInputStream(fit), "course.fit");
        assertEquals(1, back.getWaypoints().size());
        assertEquals("Waypoint", back.getWaypoints().get(0).name());
    }

    @Test
    void aStopInsideOneSegmentIsAPause() throws Exception {
        GPX gpx = new GPXFileReader().read(TestData.file("gpx/cycling/gpx2web_strava_power_hr_cad_atemp.gpx"));
        byte[] fit = writer.toBytes(gpx.getPaths().get(0), FitFileType.ACTIVITY);
        FitValidator.assertValid(fit, "Strava ride");
        for (Mesg x : decodeChecked(fit)) {
            if (x.getNum() == MesgNum.SESSION) {
                SessionMesg s = new SessionMesg(x);
                assertEquals(5779, s.getTotalElapsedTime(), 1.0);
                assertEquals(5217, s.getTotalTimerTime(), 1.0, "the 562 s stop is not riding");
                assertTrue(s.getEnhancedMaxSpeed() < 17.5, "3 s max speed: " + s.getEnhancedMaxSpeed());
            }
        }
    }

    @Test
    void gpsbabelReadsTheCourseTimesBack(@TempDir Path dir) throws Exception {
        GPXPath path = new GPXPath("fixture", PathType.ROUTE);
        for (int i = 0; i < 50; i++) {
            path.addPoint(45 + i * 1e-3, 6 + i * 5e-4);
        }
        path.computeArrays();
        Path fit = dir.resolve("course.fit");
        writer.write(path, fit, FitFileType.COURSE, FitWriteOptions.defaults());
        List<String> times = gpsbabelTimes(fit);
        assertEquals(50, times.size(), "one time per point");
        List<RecordMesg> r = records(decodeChecked(Files.readAllBytes(fit)));
        for (int i = 0; i < 50; i++) {
            assertEquals(r.get(i).getTimestamp().getInstant(), java.time.Instant.parse(times.get(i)), "point " + i);
        }
        assertTrue(!times.get(0).startsWith("1989"), "not the FIT epoch");
    }

    @Test
    void gpsbabelReadsTheBendCourseTimesBack(@TempDir Path dir) throws Exception {
        GPX gpx = new GPXFileReader().read(TestData.file("gpx/routes/gpsbabel_bend-input.gpx"));
        Path fit = dir.resolve("bend.fit");
        writer.write(gpx.getPaths().get(0), fit, FitFileType.COURSE, FitWriteOptions.defaults());
        List<String> times = gpsbabelTimes(fit);
        List<RecordMesg> r = records(decodeChecked(Files.readAllBytes(fit)));
        assertEquals(r.size(), times.size(), "a time per record, as GPSBabel reads them");
        for (int i = 0; i < r.size(); i++) {
            assertEquals(r.get(i).getTimestamp().getInstant(), java.time.Instant.parse(times.get(i)), "point " + i);
        }
    }

    /** Runs GPSBabel FIT -> GPX when installed; skips otherwise. */
    static List<String> gpsbabelTimes(Path fit) throws Exception {
        boolean installed = false;
        for (String dir : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
            installed |= Files.isExecutable(Path.of(dir, "gpsbabel"));
        }
        assumeTrue(installed, "gpsbabel not installed: test skipped");
        Process p = new ProcessBuilder("gpsbabel", "-i", "garmin_fit", "-f", fit.toString(), "-o", "gpx", "-F", "-")
                .redirectErrorStream(true)
                .start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "gpsbabel timed out");
        assertEquals(0, p.exitValue(), out);
        List<String> times = new ArrayList<>();
        String trk = out.substring(Math.max(0, out.indexOf("<trk>")));
        Matcher m = TIME.matcher(trk);
        while (m.find()) {
            times.add(m.group(1));
        }
        return times;
    }
}
