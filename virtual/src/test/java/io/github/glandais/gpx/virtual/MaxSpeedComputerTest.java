package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class MaxSpeedComputerTest {

    private static final double TAN35 = Math.tan(Math.toRadians(35));
    private static final double VMAX = 100 / 3.6;

    private final MaxSpeedComputer computer = new MaxSpeedComputer();

    @Test
    void radiusOfThreePointsOnAKnownCircle() {
        for (double r : new double[] {5, 20, 150}) {
            GPXPath c = TestPaths.circle(r, 1, 36);
            for (int i = 1; i < c.size() - 1; i++) {
                double radius = MaxSpeedComputer.getRadiusM(
                        c.get(PropertyKeys.lat, i - 1), c.get(PropertyKeys.lon, i - 1),
                        c.get(PropertyKeys.lat, i), c.get(PropertyKeys.lon, i),
                        c.get(PropertyKeys.lat, i + 1), c.get(PropertyKeys.lon, i + 1));
                assertEquals(r, radius, 1e-4 * r, "r=" + r + " at " + i);
            }
        }
    }

    @Test
    void collinearPointsAreStraightAndAReversalIsTheTightestTurn() {
        assertEquals(Double.POSITIVE_INFINITY, MaxSpeedComputer.getRadiusM(45, 6, 45.0001, 6, 45.0002, 6));
        assertEquals(Double.POSITIVE_INFINITY, MaxSpeedComputer.getRadiusM(45, 6, 45, 6, 45.0002, 6));
        assertEquals(0.0, MaxSpeedComputer.getRadiusM(45, 6, 45.0001, 6, 45, 6));
    }

    @Test
    void leanAngleLimit() {
        assertEquals(Math.sqrt(9.8 * 12 * TAN35), MaxSpeedComputer.computeMaxSpeedByIncline(10, TAN35, VMAX), 1e-12);
        assertEquals(VMAX, MaxSpeedComputer.computeMaxSpeedByIncline(1e6, TAN35, VMAX));
        assertEquals(VMAX, MaxSpeedComputer.computeMaxSpeedByIncline(Double.POSITIVE_INFINITY, TAN35, VMAX));
    }

    @Test
    void brakingLimitIsKinematic() {
        double a = -0.6 * 9.8;
        // from 20 to 5 m/s needs (400 - 25) / (2 * 5.88) = 31.9 m: 10 m is not enough
        assertEquals(Math.sqrt(25 - 2 * a * 10), MaxSpeedComputer.computeMaxSpeedByBraking(20, 5, 10, a), 1e-12);
        // 40 m is enough
        assertEquals(20.0, MaxSpeedComputer.computeMaxSpeedByBraking(20, 5, 40, a));
        // accelerating is never limited here
        assertEquals(3.0, MaxSpeedComputer.computeMaxSpeedByBraking(3, 5, 1, a));
    }

    @Test
    void straightRoadFirstMaxLastTwoAndBrakingCurve() {
        GPXPath path = TestPaths.straight(1_000, 10, 0, true);
        computer.computeMaxSpeeds(Course.getDefault(path, Instant.EPOCH));
        int n = path.size();
        assertEquals(VMAX, path.get(PropertyKeys.speedMax, 0));
        assertEquals(2.0, path.get(PropertyKeys.speedMax, n - 1));
        double end = path.get(PropertyKeys.dist, n - 1);
        for (int i = 0; i < n; i++) {
            double d = end - path.get(PropertyKeys.dist, i);
            double expected = Math.min(VMAX, Math.sqrt(4 + 2 * 0.6 * 9.8 * d));
            assertEquals(expected, path.get(PropertyKeys.speedMax, i), 1e-9, "at " + d + " m from the end");
        }
    }

    @Test
    void hairpinApexBrakingCurveBefore() {
        GPXPath path = TestPaths.hairpin(500, 500, 10, 2);
        computer.computeMaxSpeeds(Course.getDefault(path, Instant.EPOCH));
        int apex = 50;
        double area = 10 * 2 / 2.0;
        double radius = 10 * Math.hypot(10, 2) * 2 / (4 * area);
        double vApex = Math.sqrt(9.8 * (radius + 2) * TAN35);
        assertEquals(vApex, path.get(PropertyKeys.speedMax, apex), 1e-3 * vApex);
        double apexDist = path.get(PropertyKeys.dist, apex);
        for (int i = 0; i < apex; i++) {
            double d = apexDist - path.get(PropertyKeys.dist, i);
            double expected = Math.min(VMAX, Math.sqrt(vApex * vApex + 2 * 0.6 * 9.8 * d));
            double got = path.get(PropertyKeys.speedMax, i);
            assertEquals(expected, got, 1e-3 * expected, "at " + d + " m before the apex");
        }
        assertTrue(path.get(PropertyKeys.speedMax, apex + 5) > 2 * vApex);
    }

    @Test
    void emptyAndSinglePointPaths() {
        GPXPath empty = new GPXPath("e", PathType.TRACK);
        computer.computeMaxSpeeds(Course.getDefault(empty, Instant.EPOCH));
        assertEquals(0, empty.size());
        GPXPath one = new GPXPath("o", PathType.TRACK);
        one.addPoint(45, 6);
        computer.computeMaxSpeeds(Course.getDefault(one, Instant.EPOCH));
        assertEquals(2.0, one.get(PropertyKeys.speedMax, 0));
    }
}
