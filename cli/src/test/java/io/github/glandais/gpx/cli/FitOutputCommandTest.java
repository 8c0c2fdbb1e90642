package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.ActivityMesg;
import com.garmin.fit.CoursePointMesg;
import com.garmin.fit.Decode;
import com.garmin.fit.DeviceInfoMesg;
import com.garmin.fit.EventMesg;
import com.garmin.fit.EventType;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.SessionMesg;
import com.garmin.fit.SubSport;
import io.github.glandais.gpx.io.fit.FitValidator;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The FIT files the commands write: valid for the SDK, labelled, timed, with their pauses. */
class FitOutputCommandTest {

    static List<Mesg> decode(Path fit) throws IOException {
        List<Mesg> all = new ArrayList<>();
        new Decode().read(new ByteArrayInputStream(Files.readAllBytes(fit)), all::add);
        return all;
    }

    static <T> List<T> of(List<Mesg> m, int num, java.util.function.Function<Mesg, T> wrap) {
        List<T> out = new ArrayList<>();
        for (Mesg x : m) {
            if (x.getNum() == num) {
                out.add(wrap.apply(x));
            }
        }
        return out;
    }

    @Test
    void virtualRideIsLabelledValidAndInTheStartsTimeZone(@TempDir Path dir) throws IOException {
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                "2025-07-14T10:00:00+02:00");
        assertEquals(0, run.exitCode(), run.err());
        Path fit = dir.resolve("col-de-l-exemple.fit");
        FitValidator.assertValid(Files.readAllBytes(fit), "virtual activity");
        List<Mesg> m = decode(fit);
        SessionMesg session = of(m, MesgNum.SESSION, SessionMesg::new).get(0);
        assertEquals(SubSport.VIRTUAL_ACTIVITY, session.getSubSport());
        ActivityMesg activity = of(m, MesgNum.ACTIVITY, ActivityMesg::new).get(0);
        assertEquals(
                7200, activity.getLocalTimestamp() - activity.getTimestamp().getTimestamp(), "+02:00");
        assertNotNull(session.getTotalCalories(), "calories from the simulated power");
        String gpx = Files.readString(dir.resolve("col-de-l-exemple.gpx"));
        assertTrue(gpx.contains("<type>VirtualRide</type>"), "the GPX track is labelled too");

        CliRun plain = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.resolve("plain").toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--activity-type",
                "cycling");
        assertEquals(0, plain.exitCode(), plain.err());
        SessionMesg s2 = of(decode(dir.resolve("plain/col-de-l-exemple.fit")), MesgNum.SESSION, SessionMesg::new)
                .get(0);
        assertEquals(SubSport.GENERIC, s2.getSubSport());
    }

    @Test
    void virtualizeWritesTheCourseTheOriginalDid(@TempDir Path dir) throws IOException {
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--fit-type",
                "course",
                "--climb-points");
        assertEquals(0, run.exitCode(), run.err());
        Path fit = dir.resolve("col-de-l-exemple.fit");
        FitValidator.assertValid(Files.readAllBytes(fit), "virtual course");
        List<Mesg> m = decode(fit);
        for (RecordMesg r : of(m, MesgNum.RECORD, RecordMesg::new)) {
            assertNotNull(r.getTimestamp(), "the virtual ride's times");
        }
        List<EventType> events = new ArrayList<>();
        for (EventMesg e : of(m, MesgNum.EVENT, EventMesg::new)) {
            events.add(e.getEventType());
        }
        assertEquals(EventType.START, events.get(0));
        assertEquals(EventType.STOP_DISABLE_ALL, events.get(events.size() - 1));
        List<CoursePointMesg> points = of(m, MesgNum.COURSE_POINT, CoursePointMesg::new);
        assertTrue(points.size() >= 2 + 2, "2 waypoints and a climb's start and summit: " + points.size());
    }

    @Test
    void fitToFitKeepsTheDevicesTimerAndDevices(@TempDir Path dir) throws IOException {
        Path in = TestData.file("fit/hr/gc_edge500_2013-04-11.fit");
        Path out = dir.resolve("edge.fit");
        CliRun run = CliRun.of("convert", in.toString(), out.toString());
        assertEquals(0, run.exitCode(), run.err());
        // an edit keeps the device's messages: the validator finds what it finds in the source
        // (no local_timestamp, records out of order after the Edge 500's 2-year time glitch), no more
        FitValidator.assertNoNewFailures(Files.readAllBytes(in), Files.readAllBytes(out), "FIT -> FIT");
        List<Mesg> m = decode(out);
        SessionMesg session = of(m, MesgNum.SESSION, SessionMesg::new).get(0);
        assertEquals(6799, session.getTotalTimerTime(), 2.0, "the device's 6 799 s");
        List<DeviceInfoMesg> devices = of(m, MesgNum.DEVICE_INFO, DeviceInfoMesg::new);
        assertEquals(4, devices.size(), "the source's device_info messages");
    }

    @Test
    void edge1000LocalTimeSurvivesFitToFit(@TempDir Path dir) throws IOException {
        Path in = TestData.file("fit/hr_power/gc_Garmin1000_withFirstbeat.fit");
        Path out = dir.resolve("e1000.fit");
        assertEquals(0, CliRun.of("convert", in.toString(), out.toString()).exitCode());
        ActivityMesg a = of(decode(out), MesgNum.ACTIVITY, ActivityMesg::new).get(0);
        assertEquals(3600, a.getLocalTimestamp() - a.getTimestamp().getTimestamp(), "+1 h");
    }

    @Test
    void routeToCourseWithItsWaypoint(@TempDir Path dir) throws IOException {
        Path in = TestData.file("gpx/routes/gpxstudio_with_waypoint.gpx");
        Path out = dir.resolve("course.fit");
        // the file's waypoint lies 231 m from the track: not a course point by default (200 m), said on stderr
        CliRun run = CliRun.of("convert", in.toString(), out.toString(), "--fit-type", "course");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(
                run.err()
                        .contains("1 of 1 waypoints farther than 200 m from the route not made course points"
                                + " (farthest 231 m: \"Waypoint\")"),
                run.err());
        FitValidator.assertValid(Files.readAllBytes(out), "course");
        assertEquals(
                0, of(decode(out), MesgNum.COURSE_POINT, CoursePointMesg::new).size());
        run = CliRun.of(
                "convert", in.toString(), out.toString(), "--fit-type", "course", "--course-point-max-distance", "300");
        assertEquals(0, run.exitCode(), run.err());
        FitValidator.assertValid(Files.readAllBytes(out), "course");
        assertEquals(
                1, of(decode(out), MesgNum.COURSE_POINT, CoursePointMesg::new).size());
    }

    @Test
    void badFitOptionsAreUsageErrors(@TempDir Path dir) {
        CliRun run = CliRun.of(
                "convert",
                InfoCommandTest.SAMPLE.toString(),
                dir.resolve("x.fit").toString(),
                "--time-zone",
                "Mars/Olympus");
        assertEquals(2, run.exitCode());
        assertTrue(run.err().contains("--time-zone"), run.err());
    }

    @Test
    void ftpGivesThresholdIfAndTssAndPowerSpikesAreDroppedOnRequest(@TempDir Path dir) throws IOException {
        Path src = TestData.file("fit/hr_power/gc_osynce_20130717_143733.fit");
        Path gpx = dir.resolve("o.gpx");
        assertEquals(0, CliRun.of("convert", src.toString(), gpx.toString()).exitCode());
        String text = Files.readString(gpx);
        assertTrue(text.contains("<gpxpx:PowerInWatts>21733</gpxpx:PowerInWatts></extensions>"), "kept as recorded");

        Path fit = dir.resolve("o.fit");
        CliRun run = CliRun.of("convert", gpx.toString(), fit.toString(), "--ftp", "250");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().contains("4 power spikes (first at point 1877: 21733 W at 11 rpm), kept"), run.err());
        FitValidator.assertValid(Files.readAllBytes(fit), "GPX -> FIT with --ftp");
        SessionMesg s = of(decode(fit), MesgNum.SESSION, SessionMesg::new).get(0);
        assertEquals(446, (int) s.getMaxPower(), "the spikes are left out");
        assertEquals(250, (int) s.getThresholdPower());
        assertNotNull(s.getNormalizedPower());
        assertEquals(s.getNormalizedPower() / 250.0, s.getIntensityFactor(), 0.005);
        assertTrue(s.getTrainingStressScore() > 0);

        Path dropped = dir.resolve("d.gpx");
        run = CliRun.of("convert", src.toString(), dropped.toString(), "--drop-spikes");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(
                run.err().contains("4 power spikes (first at point 1877: 21733 W at 11 rpm), power dropped"),
                run.err());
        assertTrue(!Files.readString(dropped).contains(">21733<"));

        run = CliRun.of("convert", gpx.toString(), dir.resolve("x.fit").toString(), "--ftp", "0");
        assertEquals(2, run.exitCode());
        assertTrue(run.err().contains("--ftp 0: out of range, must be in (0, 2500] W"), run.err());
        assertTrue(!Files.exists(dir.resolve("x.fit")));
    }
}
