package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import java.time.Clock;
import java.time.Instant;
import java.time.ZoneId;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class GPXEnhancerTest {

    private static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    /** A route of 3 km with 100 m spacing (so step 1 has work to do), a bend and a climb. */
    private static GPXPath route(String name) {
        GPXPath path = new GPXPath(name, PathType.ROUTE);
        double lat = 45;
        double lon = 6;
        for (int i = 0; i <= 30; i++) {
            int k = path.addPoint(lat, lon);
            path.set(PropertyKeys.ele, k, 300 + (i < 15 ? 0 : 6 * (i - 15)));
            if (i < 15) {
                lat += Math.toDegrees(100 / TestPaths.R);
            } else {
                lon += Math.toDegrees(100 / (TestPaths.R * Math.cos(Math.toRadians(lat))));
            }
        }
        path.computeArrays();
        return path;
    }

    /** Records what the heart-rate step sees and sets a heart rate from the power. */
    private static final class RecordingHeartRate implements HeartRateModel {
        final List<String> calls = new ArrayList<>();

        @Override
        public void simulate(GPXPath path) {
            assertTrue(path.has(PropertyKeys.power), "heart rate comes after the ride");
            assertTrue(path.getStartTime().isPresent());
            boolean wholeSeconds = true;
            for (int i = 0; i < path.size(); i++) {
                double t = path.get(PropertyKeys.time, i);
                wholeSeconds &= t == Math.rint(t);
                path.set(PropertyKeys.heartRate, i, 100 + path.get(PropertyKeys.power, i) / 10);
            }
            assertFalse(wholeSeconds, "heart rate comes before the per-second resampling");
            calls.add(path.getName());
        }
    }

    @Test
    void sevenStepsGiveAPerSecondRideWithPowerAndHeartRate() {
        GPXPath path = route("r");
        RecordingHeartRate hr = new RecordingHeartRate();
        List<String> steps = new ArrayList<>();
        ElevationStep elevation = p -> {
            // step 2 runs on the 10 m resampled path
            double maxGap = 0;
            for (int i = 1; i < p.size(); i++) {
                maxGap = Math.max(maxGap, p.get(PropertyKeys.dist, i) - p.get(PropertyKeys.dist, i - 1));
            }
            assertTrue(maxGap <= 10 + 1e-6, "resampled to 10 m before the elevation step: " + maxGap);
            steps.add("elevation");
            ElevationStep.smoothFileElevations().fixElevation(p);
        };
        GPXEnhancer enhancer = new GPXEnhancer(elevation, hr);
        enhancer.virtualize(Course.getDefault(path, START), false);
        assertEquals(List.of("elevation"), steps);
        assertEquals(List.of("r"), hr.calls);
        assertEquals(START, path.getStartTime().orElseThrow());
        for (int i = 0; i < path.size(); i++) {
            double t = path.get(PropertyKeys.time, i);
            if (i < path.size() - 1) {
                // whole seconds, plus the arrival itself (GPXPerSecond keeps the last point)
                assertEquals(Math.rint(t), t, 0.0, "whole seconds");
            }
            assertFalse(Double.isNaN(path.get(PropertyKeys.power, i)));
            assertFalse(Double.isNaN(path.get(PropertyKeys.heartRate, i)));
        }
        RideSummary summary = RideSummary.of(path);
        assertEquals(3000, summary.distanceM(), 5);
        assertTrue(summary.totalTimeS() > 300 && summary.totalTimeS() < 900, "time " + summary.totalTimeS());
        assertEquals(280, summary.avgPowerW(), 40);
    }

    @Test
    void filterSimplifiesAndSameInputGivesSameOutput() {
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        GPXPath a = route("a");
        GPXPath b = route("b");
        GPXPath c = route("c");
        enhancer.virtualize(Course.getDefault(a, START), false);
        enhancer.virtualize(Course.getDefault(b, START), false);
        enhancer.virtualize(Course.getDefault(c, START), true);
        assertEquals(a.size(), b.size());
        for (PropertyKeys key : PropertyKeys.values()) {
            assertArrayEquals(a.values(key), b.values(key), key.name());
        }
        assertTrue(c.size() < a.size() / 4, c.size() + " < " + a.size());
        assertEquals(a.getEndTime(), c.getEndTime());
        assertFalse(a.has(PropertyKeys.heartRate));
    }

    private static GPX stages() {
        return new GPX(
                "stages",
                List.of(route("d1"), new GPXPath("empty", PathType.TRACK), route("d3")),
                List.of(new GPXWaypoint("col", 45.01, 6.01)));
    }

    @Test
    void byDefaultEachPathStartsWhenThePreviousRideEnded() {
        GPX gpx = stages();
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        assertEquals(PathStart.SEQUENTIAL, enhancer.getPathStart());
        enhancer.virtualize(gpx, START, Course::getDefault, false);
        Instant firstEnd = gpx.getPaths().get(0).getEndTime().orElseThrow();
        assertTrue(firstEnd.isAfter(START.plusSeconds(60)), firstEnd.toString());
        assertEquals(firstEnd, gpx.getPaths().get(2).getStartTime().orElseThrow());
    }

    @Test
    void samePathStartRidesEveryPathAtTheStart() {
        GPX gpx = stages();
        new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .withPathStart(PathStart.SAME)
                .virtualize(gpx, START, Course::getDefault, false);
        assertEquals(START, gpx.getPaths().get(0).getStartTime().orElseThrow());
        assertEquals(START, gpx.getPaths().get(2).getStartTime().orElseThrow());
    }

    @Test
    void moreNonEmptyPathsThanTheOutputLimitAreRefusedBeforeAnyRide() {
        List<GPXPath> paths = new ArrayList<>();
        for (int i = 0; i < 4; i++) {
            paths.add(route("p" + i));
        }
        GPX gpx = new GPX("many", paths, List.of());
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .withOutputLimits(new OutputLimits(3));
        LimitExceededException e = assertThrows(
                LimitExceededException.class, () -> enhancer.virtualize(gpx, START, Course::getDefault, false));
        assertTrue(e.getMessage().contains("4 paths, more than the limit of 3"), e.getMessage());
        assertTrue(e.getMessage().contains("OutputLimits.maxPathsPerDocument"), e.getMessage());
        // nothing was ridden
        assertFalse(gpx.getPaths().get(0).has(PropertyKeys.time));
    }

    @Test
    void aStartWhoseRidesWouldPassYear9999IsRefusedBeforeAnyRide() {
        GPX gpx = stages();
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        Instant late = Instant.parse("9999-12-31T23:59:59Z");
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class, () -> enhancer.virtualize(gpx, late, Course::getDefault, false));
        assertTrue(e.getMessage().contains("a GPX document holds times from"), e.getMessage());
        assertFalse(gpx.getPaths().get(0).has(PropertyKeys.time));
        // FIT's range, as the command line and the batch operation check it
        assertThrows(
                IllegalArgumentException.class,
                () -> enhancer.checkTimeRange(
                        Instant.parse("2130-01-01T08:00:00Z"),
                        1,
                        FitFileWriter.MIN_TIME,
                        FitFileWriter.MAX_TIME,
                        "a FIT file"));
        enhancer.checkTimeRange(START, 100, FitFileWriter.MIN_TIME, FitFileWriter.MAX_TIME, "a FIT file");
    }

    @Test
    void dailyPathStartKeepsOnePathPerDayAndEmptyPathsKept() {
        GPX gpx = stages();
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .withPathStart(PathStart.DAILY);
        List<Course> courses = enhancer.virtualize(gpx, START, Course::getDefault, false);
        assertEquals(2, courses.size());
        assertEquals(START, gpx.getPaths().get(0).getStartTime().orElseThrow());
        assertEquals(0, gpx.getPaths().get(1).size());
        assertEquals(
                START.plusSeconds(2 * 86_400),
                gpx.getPaths().get(2).getStartTime().orElseThrow());
        assertEquals(1, gpx.getWaypoints().size());
    }

    @Test
    void aRecordedTrackBecomesOurRideWithItsOwnSpeed() {
        GPXPath recorded = route("rec").copy();
        GPXPath track = new GPXPath("rec", PathType.TRACK);
        for (int i = 0; i < recorded.size(); i++) {
            int k = track.addPoint(recorded.get(PropertyKeys.lat, i), recorded.get(PropertyKeys.lon, i));
            track.set(PropertyKeys.ele, k, recorded.get(PropertyKeys.ele, i));
            track.set(PropertyKeys.time, k, 1_600_000_000 + 20.0 * i);
        }
        track.computeArrays();
        assertTrue(track.isDerived(PropertyKeys.speed), "the recorded speed is computed from the times");
        GPX gpx = new GPX("rec", List.of(track), List.of());
        gpx.setCreator("Device X");
        gpx.setDescription("morning ride");
        gpx.setTime(Instant.parse("2020-09-13T12:26:40Z"));
        new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .virtualize(gpx, START, Course::getDefault, false);
        GPXPath ride = gpx.getPaths().get(0);
        assertTrue(ride.has(PropertyKeys.speed));
        assertFalse(ride.isDerived(PropertyKeys.speed), "the simulated speed is the ride's own (written)");
        assertFalse(ride.isDerived(PropertyKeys.power));
        assertEquals("gpx2web", gpx.getCreator());
        assertEquals(START, gpx.getTime());
        assertEquals("morning ride", gpx.getDescription());
    }

    @Test
    void defaultStartIsTodayAtEightUtc() {
        Clock clock = Clock.fixed(Instant.parse("2025-03-02T23:30:00Z"), ZoneId.of("Europe/Paris"));
        assertEquals(Instant.parse("2025-03-02T08:00:00Z"), GPXEnhancer.defaultStart(clock));
    }

    @Test
    void emptyPathIsRefused() {
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        assertThrows(
                IllegalArgumentException.class,
                () -> enhancer.virtualize(Course.getDefault(new GPXPath("e", PathType.TRACK), START), false));
    }
}
