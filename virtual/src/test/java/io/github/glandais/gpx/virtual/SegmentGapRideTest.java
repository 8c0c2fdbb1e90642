package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.time.Instant;
import org.junit.jupiter.api.Test;

/** The virtual ride pauses at a segment break and goes on from the next segment (DESIGN §3). */
class SegmentGapRideTest {

    private static final Instant START = Instant.parse("2024-06-01T08:00:00Z");
    private static final double M_PER_DEG = Geo.EARTH_RADIUS_M * Math.PI / 180;

    /**
     * Two flat 2 km segments along a meridian, the second {@code gapM} north of the first one's end,
     * recorded from 10:00, each segment in 400 s, the second starting {@code pauseS} after the first
     * ends ({@code pauseS} NaN: untimed).
     */
    static GPXPath twoSegments(double gapM, double pauseS) {
        GPXPath path = new GPXPath("gaps", PathType.TRACK);
        double t0 = GPXPath.toEpochSeconds(Instant.parse("2020-01-01T10:00:00Z"));
        for (int seg = 0; seg < 2; seg++) {
            double base = seg == 0 ? 0 : 2000 + gapM;
            for (int k = 0; k <= 200; k++) {
                int i = path.addPoint(45 + (base + 10.0 * k) / M_PER_DEG, 6);
                path.setSegment(i, seg);
                path.set(PropertyKeys.ele, i, 100);
                if (!Double.isNaN(pauseS)) {
                    path.set(PropertyKeys.time, i, t0 + 2 * k + (seg == 0 ? 0 : 400 + pauseS));
                }
            }
        }
        path.computeArrays();
        return path;
    }

    @Test
    void travelDistanceLeavesTheGapOut() {
        GPXPath path = twoSegments(226_000, 7200);
        assertEquals(4000, path.getTotalDistanceM(), 0.5);
        assertEquals(1, path.getGapCount());
        assertEquals(226_000, path.getGapDistanceM(), 1);
        // unchanged across the gap
        assertEquals(path.get(PropertyKeys.dist, 200), path.get(PropertyKeys.dist, 201), 0.0);
    }

    @Test
    void theRidePausesForTheRecordedGapAndStartsAgainFromTheNextSegment() {
        GPXPath path = twoSegments(226_000, 7200);
        Course course = Course.getDefault(path, START);
        new VirtualizeService().virtualizeTrack(course);
        int breakAt = -1;
        for (int i = 1; i < path.size(); i++) {
            if (path.isSegmentStart(i)) {
                assertEquals(-1, breakAt, "one break");
                breakAt = i;
            }
        }
        assertTrue(breakAt > 0, "the ride keeps the segment break");
        double before = path.get(PropertyKeys.time, breakAt - 1);
        double after = path.get(PropertyKeys.time, breakAt);
        assertEquals(7200, after - before, 1e-6, "the pause lasts the recorded gap");
        assertEquals(Constants.MINIMAL_SPEED, path.get(PropertyKeys.speed, breakAt), 1e-9, "starts again");
        assertTrue(path.get(PropertyKeys.speed, breakAt - 1) <= Constants.FINAL_SPEED_MS + 1e-6, "stops");
        assertEquals(0.0, path.get(PropertyKeys.power, breakAt - 1), 0.0, "no power over the pause");
        assertEquals(4000, path.getTotalDistanceM(), 0.5, "the gap is not ridden");
        // no point on the straight line of the gap
        for (int i = 0; i < path.size(); i++) {
            double north = (path.get(PropertyKeys.lat, i) - 45) * M_PER_DEG;
            assertTrue(north <= 2000.001 || north >= 227_999.999, "point " + i + " in the gap at " + north);
        }
        RideSummary s = RideSummary.of(path);
        assertEquals(s.totalTimeS() - 7200, s.movingTimeS(), 1e-6);
        assertTrue(s.movingTimeS() > 200 && s.movingTimeS() < 800, "moving " + s.movingTimeS());
        assertEquals(4000 / s.movingTimeS(), s.avgSpeedMs(), 1e-9, "average over the moving time");
        assertTrue(s.avgPowerW() > 200, "power averaged over the moving time: " + s.avgPowerW());
    }

    @Test
    void anUntimedGapIsAPauseOfTheMinimumLength() {
        GPXPath path = twoSegments(5_000, Double.NaN);
        new VirtualizeService().virtualizeTrack(Course.getDefault(path, START));
        for (int i = 1; i < path.size(); i++) {
            if (path.isSegmentStart(i)) {
                assertEquals(
                        VirtualizeService.MIN_PAUSE_S,
                        path.get(PropertyKeys.time, i) - path.get(PropertyKeys.time, i - 1),
                        1e-6);
                return;
            }
        }
        throw new AssertionError("no segment break in the ride");
    }

    @Test
    void thePipelineRidesAShortGapAndPausesAtALongOneWithoutPointsInIt() {
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        // 100 m in 60 s: shorter than the spike filter's 500 m jump, at 6 km/h: ridden
        GPXPath shortGap = twoSegments(100, 60);
        enhancer.virtualize(Course.getDefault(shortGap, START), false);
        assertEquals(0, shortGap.getGapCount());
        assertEquals(4100, shortGap.getTotalDistanceM(), 1);

        // 226 km: a pause, and one point per second inside each segment only
        GPXPath longGap = twoSegments(226_000, 7200);
        enhancer.virtualize(Course.getDefault(longGap, START), false);
        assertEquals(1, longGap.getGapCount());
        assertEquals(4000, longGap.getTotalDistanceM(), 1);
        RideSummary s = RideSummary.of(longGap);
        assertEquals(7200, s.totalTimeS() - s.movingTimeS(), 1.0);
        assertTrue(longGap.size() < s.movingTimeS() + 10, longGap.size() + " points for " + s.movingTimeS() + " s");

        // a short gap crossed too fast (100 m in 1 s) is a recording gap: paused at
        GPXPath jump = twoSegments(100, 1);
        enhancer.virtualize(Course.getDefault(jump, START), false);
        assertEquals(1, jump.getGapCount());
    }

    @Test
    void aPathAtOnePositionCannotBeRidden() {
        GPXPath still = new GPXPath("still", PathType.TRACK);
        for (int k = 0; k < 1000; k++) {
            int i = still.addPoint(45, 6);
            still.set(PropertyKeys.time, i, 1_600_000_000.0 + k);
        }
        still.computeArrays();
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class, () -> enhancer.virtualize(Course.getDefault(still, START), false));
        assertEquals(
                "path 1 'still': cannot be ridden: its 1000 points cover 0.0 m (all at one position)", e.getMessage());

        GPXPath one = new GPXPath("one", PathType.TRACK);
        one.addPoint(45, 6);
        one.computeArrays();
        e = assertThrows(
                IllegalArgumentException.class, () -> enhancer.virtualize(Course.getDefault(one, START), false));
        assertEquals("path 1 'one': cannot be ridden: it has a single point", e.getMessage());
    }
}
