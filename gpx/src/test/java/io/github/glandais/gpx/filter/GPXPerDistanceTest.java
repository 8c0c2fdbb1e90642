package io.github.glandais.gpx.filter;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.testsupport.SyntheticPaths;
import java.util.Random;
import org.junit.jupiter.api.Test;

class GPXPerDistanceTest {

    private final GPXPerDistance perDistance = new GPXPerDistance();

    private static double spacing(GPXPath p, int i) {
        return Geo.distanceM(
                p.get(PropertyKeys.lat, i - 1),
                p.get(PropertyKeys.lon, i - 1),
                p.get(PropertyKeys.lat, i),
                p.get(PropertyKeys.lon, i));
    }

    @Test
    void splitsLongGapsEvenlyAndInterpolatesEveryProperty() {
        GPXPath path = SyntheticPaths.regular(11, 100.0, d -> 100 + d / 10); // 1 km, 10 % grade
        for (int i = 0; i < path.size(); i++) {
            path.set(PropertyKeys.time, i, 1_000_000.0 + 20 * i);
            path.set(PropertyKeys.heartRate, i, 100 + i);
            path.set(PropertyKeys.power, i, 200 + 10 * i);
            path.set(PropertyKeys.cadence, i, 80);
            path.set(PropertyKeys.temperature, i, 20 + 0.5 * i);
        }
        path.computeArrays();
        perDistance.computeOnePointPerDistance(path, 10.0);
        assertEquals(101, path.size());
        assertEquals(1000.0, path.getTotalDistanceM(), 1e-6);
        for (int i = 0; i < path.size(); i++) {
            double f = i / 10.0; // position in original gaps
            assertEquals(10.0 * i, path.get(PropertyKeys.dist, i), 1e-6);
            assertEquals(100 + path.get(PropertyKeys.dist, i) / 10, path.get(PropertyKeys.ele, i), 1e-6);
            assertEquals(1_000_000.0 + 20 * f, path.get(PropertyKeys.time, i), 1e-6);
            assertEquals(100 + f, path.get(PropertyKeys.heartRate, i), 1e-9);
            assertEquals(200 + 10 * f, path.get(PropertyKeys.power, i), 1e-9);
            assertEquals(80, path.get(PropertyKeys.cadence, i), 1e-9);
            assertEquals(20 + 0.5 * f, path.get(PropertyKeys.temperature, i), 1e-9);
            assertEquals(0.1, path.get(PropertyKeys.grade, i), 1e-6);
            assertEquals(5.0, path.get(PropertyKeys.speed, i), 1e-6);
        }
    }

    @Test
    void dropsPointsWithinHalfAMetreButKeepsTheLast() {
        GPXPath path = SyntheticPaths.alongMeridian(new double[] {0, 0.2, 0.4, 5, 5.3, 9, 9.2}, d -> d);
        perDistance.computeOnePointPerDistance(path, 10.0);
        // kept: 0, 5, 9 (replaced by 9.2, the last point)
        assertEquals(3, path.size());
        assertEquals(0.0, path.get(PropertyKeys.ele, 0), 1e-9);
        assertEquals(5.0, path.get(PropertyKeys.ele, 1), 1e-9);
        assertEquals(9.2, path.get(PropertyKeys.ele, 2), 1e-9);
    }

    @Test
    void spacingNeverExceedsTheStepAndOriginalEndsAreKept() {
        Random random = new Random(42);
        for (int trial = 0; trial < 200; trial++) {
            int n = 2 + random.nextInt(60);
            GPXPath path = new GPXPath("r", PathType.TRACK);
            double lat = 45;
            double lon = 6;
            for (int i = 0; i < n; i++) {
                // some duplicates, some short, some long steps, in random directions
                double step = random.nextInt(5) == 0 ? random.nextDouble() * 0.6 : random.nextDouble() * 80;
                double bearing = random.nextDouble() * 2 * Math.PI;
                lat += step * Math.cos(bearing) / SyntheticPaths.M_PER_DEG;
                lon += step * Math.sin(bearing) / (SyntheticPaths.M_PER_DEG * Math.cos(Math.toRadians(lat)));
                int k = path.addPoint(lat, lon);
                path.set(PropertyKeys.ele, k, random.nextDouble() * 1000);
            }
            path.computeArrays();
            GPXPath before = path.copy();
            double stepM = 1 + random.nextDouble() * 20;
            perDistance.computeOnePointPerDistance(path, stepM);
            assertTrue(path.size() >= 2);
            for (int i = 1; i < path.size(); i++) {
                assertTrue(spacing(path, i) <= stepM + 1e-6, "spacing " + spacing(path, i) + " > " + stepM);
            }
            assertEquals(before.get(PropertyKeys.lat, 0), path.get(PropertyKeys.lat, 0));
            assertEquals(before.get(PropertyKeys.ele, 0), path.get(PropertyKeys.ele, 0));
            int last = path.size() - 1;
            assertEquals(before.get(PropertyKeys.lat, n - 1), path.get(PropertyKeys.lat, last));
            assertEquals(before.get(PropertyKeys.lon, n - 1), path.get(PropertyKeys.lon, last));
            assertEquals(before.get(PropertyKeys.ele, n - 1), path.get(PropertyKeys.ele, last));
        }
    }

    @Test
    void missingValuesStayMissingOnlyInTheirGaps() {
        GPXPath path = SyntheticPaths.alongMeridian(new double[] {0, 30, 60}, d -> d == 30 ? Double.NaN : d);
        perDistance.computeOnePointPerDistance(path, 10.0);
        assertEquals(7, path.size());
        assertEquals(0.0, path.get(PropertyKeys.ele, 0));
        for (int i = 1; i < 6; i++) {
            assertTrue(Double.isNaN(path.get(PropertyKeys.ele, i)), "point " + i);
        }
        assertEquals(60.0, path.get(PropertyKeys.ele, 6), 1e-9);
        assertTrue(Double.isNaN(path.get(PropertyKeys.time, 3)), "untimed stays untimed");
    }

    @Test
    void insertedPointsBelongToTheirSegmentAndNoneFillsTheGapBetweenSegments() {
        GPXPath path = SyntheticPaths.alongMeridian(new double[] {0, 20, 40, 60}, d -> 0);
        path.setSegment(2, 1);
        path.setSegment(3, 1);
        path.computeArrays();
        perDistance.computeOnePointPerDistance(path, 10.0);
        // 0, 10, 20 | 40, 50, 60: the 20 m gap from 20 to 40 gets no point
        assertEquals(6, path.size());
        int[] expected = {0, 0, 0, 1, 1, 1};
        for (int i = 0; i < 6; i++) {
            assertEquals(expected[i], path.getSegment(i), "point " + i);
        }
        assertEquals(40.0, path.getTotalDistanceM(), 1e-3, "travel distance: the gap is not distance");
    }

    @Test
    void aLongGapCostsNoPointAndEachSegmentKeepsItsEnds() {
        GPXPath path = SyntheticPaths.alongMeridian(new double[] {0, 0.2, 226_000, 226_005}, d -> 0);
        path.setSegment(2, 1);
        path.setSegment(3, 1);
        path.computeArrays();
        perDistance.computeOnePointPerDistance(path, 10.0);
        // segment 0: 0 and its last point 0.2 m (replacing nothing: the first point stays); segment 1: 2 points
        assertEquals(4, path.size());
        assertEquals(1, path.getGapCount());
    }

    @Test
    void interpolatesLongitudeTheShortWayAcrossTheAntimeridian() {
        GPXPath path = new GPXPath("dateline", PathType.TRACK);
        path.addPoint(0.0, 179.9999);
        path.addPoint(0.0, -179.9999);
        path.computeArrays();
        double gap = path.getTotalDistanceM();
        perDistance.computeOnePointPerDistance(path, 5.0);
        assertEquals((int) Math.ceil(gap / 5.0) + 1, path.size());
        for (int i = 0; i < path.size(); i++) {
            assertTrue(Math.abs(path.get(PropertyKeys.lon, i)) > 179.99, "lon " + path.get(PropertyKeys.lon, i));
        }
        assertEquals(gap, path.getTotalDistanceM(), 1e-6);
    }

    @Test
    void edgeCases() {
        GPXPath empty = new GPXPath("e", PathType.TRACK);
        perDistance.computeOnePointPerDistance(empty, 10);
        assertEquals(0, empty.size());

        GPXPath one = SyntheticPaths.alongMeridian(new double[] {0}, d -> 5);
        perDistance.computeOnePointPerDistance(one, 10);
        assertEquals(1, one.size());
        assertEquals(5.0, one.get(PropertyKeys.ele, 0));

        GPXPath same = SyntheticPaths.alongMeridian(new double[] {0, 0, 0, 0}, d -> 5);
        perDistance.computeOnePointPerDistance(same, 10);
        assertEquals(2, same.size(), "first and last are kept");
        assertEquals(0.0, same.getTotalDistanceM());

        assertThrows(IllegalArgumentException.class, () -> perDistance.computeOnePointPerDistance(one, 0));
        assertThrows(IllegalArgumentException.class, () -> perDistance.computeOnePointPerDistance(one, Double.NaN));
        assertThrows(
                IllegalArgumentException.class,
                () -> perDistance.computeOnePointPerDistance(one, Double.POSITIVE_INFINITY));
    }
}
