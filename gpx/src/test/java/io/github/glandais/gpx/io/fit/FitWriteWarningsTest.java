package io.github.glandais.gpx.io.fit;

import static io.github.glandais.gpx.io.fit.FitTestSupport.START_S;
import static io.github.glandais.gpx.io.fit.FitTestSupport.assertTimestampsAscending;
import static io.github.glandais.gpx.io.fit.FitTestSupport.decodeChecked;
import static io.github.glandais.gpx.io.fit.FitTestSupport.records;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.CourseMesg;
import com.garmin.fit.CoursePoint;
import com.garmin.fit.CoursePointMesg;
import com.garmin.fit.LapMesg;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** What the FIT writer changes is said in its result: moved clocks, retimed courses, far waypoints, stops. */
class FitWriteWarningsTest {

    private final FitFileWriter writer = new FitFileWriter();

    /** The log: 21 points 10 s apart whose clock steps back 12 minutes at point 6. */
    static GPXPath clockStepsBack() {
        GPXPath p = new GPXPath("Clock steps back", PathType.TRACK);
        for (int i = 0; i < 21; i++) {
            int k = p.addPoint(45.0 + i * 5e-4, 6.0);
            p.set(PropertyKeys.time, k, START_S + i * 10 - (i >= 6 ? 720 + 10 : 0));
        }
        p.computeArrays();
        return p;
    }

    /** A route whose rtept times are the waypoints' creation time (gpsbabel's gdb sample): 9 points, one instant. */
    static GPXPath oneInstantRoute() {
        GPXPath p = new GPXPath("Waypoint creation times", PathType.ROUTE);
        for (int i = 0; i < 9; i++) {
            int k = p.addPoint(45.0 + i * 0.1, 6.0);
            p.set(PropertyKeys.time, k, START_S);
        }
        p.computeArrays();
        return p;
    }

    private FitWriteResult write(GPXPath path, FitFileType type, FitWriteOptions options, List<Mesg> decoded)
            throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        FitWriteResult r = writer.write(path, out, type, options);
        byte[] fit = out.toByteArray();
        FitValidator.assertValid(fit, path.getName());
        decoded.addAll(decodeChecked(fit));
        assertTimestampsAscending(decoded);
        return r;
    }

    @Test
    void aClockSteppingBackIsCountedWithItsLargestShift() throws IOException {
        List<Mesg> m = new ArrayList<>();
        FitWriteResult r = write(clockStepsBack(), FitFileType.ACTIVITY, FitWriteOptions.defaults(), m);
        assertEquals(15, r.movedTimes());
        assertEquals(720, r.largestTimeShiftS());
        assertEquals(
                List.of("15 of 21 record times moved forward to keep them ascending (largest 12 min 0 s)"),
                r.warnings());
        assertEquals(21, records(m).size());
        assertTrue(PathTimes.of(clockStepsBack()).disordered());
    }

    @Test
    void aPathInOrderHasNoWarning() throws IOException {
        FitWriteResult r =
                write(FitTestSupport.ride(60), FitFileType.ACTIVITY, FitWriteOptions.defaults(), new ArrayList<>());
        assertEquals(List.of(), r.warnings());
        assertEquals(0, r.movedTimes());
        // a lone glitch behind, the next point in order, is repaired without calling the times untimed
        GPXPath glitch = FitTestSupport.ride(60);
        glitch.set(PropertyKeys.time, 5, START_S - 100);
        assertFalse(PathTimes.of(glitch).saysUntimed());
    }

    @Test
    void aRouteAtOneInstantIsACourseAtTheCourseSpeed() throws IOException {
        GPXPath route = oneInstantRoute();
        PathTimes times = PathTimes.of(route);
        assertTrue(times.oneInstant());
        assertTrue(times.saysUntimed());
        List<Mesg> m = new ArrayList<>();
        FitWriteResult r =
                write(route, FitFileType.COURSE, FitWriteOptions.defaults().withCourseSpeedMs(10), m);
        assertEquals(1, r.warnings().size(), r.warnings().toString());
        assertTrue(
                r.warnings().get(0).startsWith("its times say it is untimed: all at 2024-05-01T08:00:00Z"),
                r.warnings().get(0));
        List<RecordMesg> rec = records(m);
        double lengthM = rec.get(8).getDistance();
        long elapsed = rec.get(8).getTimestamp().getTimestamp()
                - rec.get(0).getTimestamp().getTimestamp();
        assertEquals(lengthM / 10, elapsed, 1.0, "timed at 10 m/s");
        for (Mesg x : m) {
            if (x.getNum() == MesgNum.LAP) {
                assertEquals(elapsed, new LapMesg(x).getTotalElapsedTime(), 1.0);
            }
        }
    }

    @Test
    void anActivityOverFitsLimitNamesThePathAndItsRealTimes() {
        GPXPath p = new GPXPath("Bad clock", PathType.TRACK);
        double[] t = {START_S, START_S + 60 * 86_400, START_S + 60 * 86_400 + 1, START_S - 1};
        for (int i = 0; i < t.length; i++) {
            int k = p.addPoint(45 + i * 1e-3, 6);
            p.set(PropertyKeys.time, k, t[i]);
        }
        p.computeArrays();
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> writer.toBytes(p, FitFileType.ACTIVITY));
        String msg = e.getMessage();
        assertTrue(msg.startsWith("track \"Bad clock\": an activity cannot last longer"), msg);
        assertTrue(msg.contains("from 2024-05-01T08:00:00Z to 2024-05-01T07:59:59Z"), msg);
        assertTrue(msg.contains("earliest 2024-05-01T07:59:59Z, latest 2024-06-30T08:00:01Z"), msg);
        // as a course, its times say it is untimed
        assertTrue(PathTimes.of(p).disordered());
        FitValidator.assertValid(writer.toBytes(p, FitFileType.COURSE), "bad clock as a course");
    }

    @Test
    void farWaypointsAreNotPinnedAndTypesMapToCoursePointTypes() throws IOException {
        GPXPath route = FitTestSupport.ride(100);
        List<GPXWaypoint> wpts = List.of(
                new GPXWaypoint("Rest", 45.0 + 20 * 5e-5, 6.0 + 20 * 7e-5, Double.NaN, null, null, null, "rest_area"),
                new GPXWaypoint(
                        "Fontaine", 45.0 + 40 * 5e-5, 6.0 + 40 * 7e-5, Double.NaN, null, null, "Drinking Water"),
                new GPXWaypoint("Far away", 45.1, 6.0));
        List<Mesg> m = new ArrayList<>();
        FitWriteOptions recorded = FitWriteOptions.defaults().withCourseTiming(FitWriteOptions.CourseTiming.RECORDED);
        FitWriteResult r = write(route, FitFileType.COURSE, recorded.withWaypoints(wpts), m);
        assertEquals(
                List.of("1 of 3 waypoints farther than 200 m from the route not made course points"
                        + " (farthest 10.6 km: \"Far away\")"),
                r.warnings());
        List<CoursePointMesg> cps = new ArrayList<>();
        for (Mesg x : m) {
            if (x.getNum() == MesgNum.COURSE_POINT) {
                cps.add(new CoursePointMesg(x));
            }
        }
        assertEquals(2, cps.size());
        assertEquals(CoursePoint.REST_AREA, cps.get(0).getType());
        assertEquals(CoursePoint.WATER, cps.get(1).getType());
        // an unlimited distance pins every one
        FitWriteResult all = write(
                route,
                FitFileType.COURSE,
                recorded.withWaypoints(wpts).withCoursePointMaxDistanceM(Double.POSITIVE_INFINITY),
                new ArrayList<>());
        assertEquals(List.of(), all.warnings());
    }

    @Test
    void typeAndSymbolTable() {
        assertEquals(CoursePoint.REST_AREA, FitFileWriter.coursePointType("rest_area", null));
        assertEquals(CoursePoint.SUMMIT, FitFileWriter.coursePointType(null, "Summit"));
        assertEquals(CoursePoint.SUMMIT, FitFileWriter.coursePointType("Col", "Flag, Blue"));
        assertEquals(CoursePoint.VALLEY, FitFileWriter.coursePointType("valley", null));
        assertEquals(CoursePoint.FOOD, FitFileWriter.coursePointType("Cafe", null));
        assertEquals(CoursePoint.FIRST_AID, FitFileWriter.coursePointType("First Aid", null));
        assertEquals(CoursePoint.SPRINT, FitFileWriter.coursePointType(null, "sprint"));
        assertEquals(CoursePoint.STRAIGHT, FitFileWriter.coursePointType(null, "Straight"));
        assertEquals(CoursePoint.DANGER, FitFileWriter.coursePointType("unknown type", "Danger Area"));
        assertEquals(CoursePoint.GENERIC, FitFileWriter.coursePointType("Residence", "Flag, Blue"));
    }

    @Test
    void anUnnamedCourseTakesTheGivenName() throws IOException {
        GPXPath route = oneInstantRoute();
        route.setName(null);
        List<Mesg> m = new ArrayList<>();
        write(route, FitFileType.COURSE, FitWriteOptions.defaults().withCourseName("ventoux"), m);
        String name = null;
        for (Mesg x : m) {
            if (x.getNum() == MesgNum.COURSE) {
                name = new CourseMesg(x).getName();
            }
        }
        assertEquals("ventoux", name);
    }

    @Test
    void aCourseFromARecordedTrackLeavesItsStopsOut() throws IOException {
        // 200 s at 8 m/s, a 562 s stop at one place, 200 s more
        GPXPath p = new GPXPath("Ride with a stop", PathType.TRACK);
        double t = START_S;
        double lat = 45;
        for (int i = 0; i < 400; i++) {
            if (i == 200) {
                for (int s = 0; s < 562; s++) {
                    int k = p.addPoint(lat, 6.0);
                    p.set(PropertyKeys.time, k, ++t);
                }
            }
            lat += 8 / 111_195.0;
            int k = p.addPoint(lat, 6.0);
            p.set(PropertyKeys.time, k, ++t);
        }
        p.computeArrays();
        List<Mesg> m = new ArrayList<>();
        FitWriteResult r = write(p, FitFileType.COURSE, FitWriteOptions.defaults(), m);
        assertEquals(1, r.warnings().size(), r.warnings().toString());
        assertTrue(
                r.warnings().get(0).startsWith("1 stop (9 min 22 s in all) taken out"),
                r.warnings().get(0));
        List<RecordMesg> rec = records(m);
        long elapsed = rec.get(rec.size() - 1).getTimestamp().getTimestamp()
                - rec.get(0).getTimestamp().getTimestamp();
        assertEquals(400, elapsed, 2, "the partner rides on at 8 m/s");
        // as recorded, the partner waits
        List<Mesg> recorded = new ArrayList<>();
        FitWriteResult kept = write(
                p,
                FitFileType.COURSE,
                FitWriteOptions.defaults().withCourseTiming(FitWriteOptions.CourseTiming.RECORDED),
                recorded);
        assertEquals(List.of(), kept.warnings());
        List<RecordMesg> rr = records(recorded);
        assertEquals(
                961,
                rr.get(rr.size() - 1).getTimestamp().getTimestamp()
                        - rr.get(0).getTimestamp().getTimestamp());
        // at the course speed
        FitWriteResult speed = write(
                p,
                FitFileType.COURSE,
                FitWriteOptions.defaults()
                        .withCourseTiming(FitWriteOptions.CourseTiming.SPEED)
                        .withCourseStart(Instant.ofEpochSecond((long) START_S))
                        .withCourseSpeedMs(4),
                new ArrayList<>());
        assertTrue(
                speed.warnings().get(0).startsWith("its times are replaced"),
                speed.warnings().toString());
    }

    @Test
    void partlyTimedCourseSaysWhatWasInterpolated() throws IOException {
        GPXPath p = FitTestSupport.ride(20);
        p.set(PropertyKeys.time, 7, Double.NaN);
        FitWriteResult r = write(p, FitFileType.COURSE, FitWriteOptions.defaults(), new ArrayList<>());
        assertTrue(
                r.warnings()
                        .contains("1 of 20 record times interpolated along the distance (those points had no time)"),
                r.warnings().toString());
    }
}
