package io.github.glandais.gpx.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class GPXPathTest {

    /** Samples (0 s, 10), (10 s, 20), (15 s, 30) of heart rate, the worked example. */
    private static GPXPath workedExample() {
        GPXPath path = new GPXPath("avg", PathType.TRACK);
        double[][] samples = {{0, 10}, {10, 20}, {15, 30}};
        for (double[] s : samples) {
            int i = path.addPoint(45.0, 6.0 + s[0] * 1e-4);
            path.set(PropertyKeys.time, i, 1_700_000_000 + s[0]);
            path.set(PropertyKeys.heartRate, i, s[1]);
        }
        path.computeArrays();
        return path;
    }

    @Test
    void getAverageIsTheTrapezoidalMeanOfTheInterpolatedValues() {
        GPXPath path = workedExample();
        // [5, 12]: 5 s from 15 to 20 (mean 17.5) then 2 s from 20 to 24 (mean 22) -> 131.5 / 7
        assertEquals(131.5 / 7, path.getAverage(5, 12, PropertyKeys.heartRate), 1e-12);
        assertEquals(18.79, path.getAverage(5, 12, PropertyKeys.heartRate), 0.005);
        assertEquals(15.0, path.getAverage(0, 10, PropertyKeys.heartRate), 1e-12);
        // [0, 15]: 150 + 125 over 15 s
        assertEquals(275.0 / 15, path.getAverage(0, 15, PropertyKeys.heartRate), 1e-12);
        assertEquals(18.33, path.getAverage(0, 15, PropertyKeys.heartRate), 0.005);
    }

    @Test
    void getAverageOfAnInstantIsTheInterpolatedValue() {
        GPXPath path = workedExample();
        assertEquals(17.0, path.getAverage(7, 7, PropertyKeys.heartRate), 1e-12);
        assertEquals(24.0, path.getAverage(12, 12, PropertyKeys.heartRate), 1e-12);
        assertEquals(10.0, path.getAverage(0, 0, PropertyKeys.heartRate), 1e-12);
        assertEquals(30.0, path.getAverage(15, 15, PropertyKeys.heartRate), 1e-12);
    }

    @Test
    void getAverageIsOrderInsensitiveAndClampedToTheEnds() {
        GPXPath path = workedExample();
        assertEquals(path.getAverage(5, 12, PropertyKeys.heartRate), path.getAverage(12, 5, PropertyKeys.heartRate), 0);
        // before the first sample: clamped to it
        assertEquals(15.0, path.getAverage(-20, 10, PropertyKeys.heartRate), 1e-12);
        assertEquals(10.0, path.getAverage(-30, -5, PropertyKeys.heartRate), 1e-12);
        // after the last one
        assertEquals(30.0, path.getAverage(20, 40, PropertyKeys.heartRate), 1e-12);
        assertEquals(275.0 / 15, path.getAverage(0, 100, PropertyKeys.heartRate), 1e-12);
    }

    @Test
    void getAverageSkipsMissingValuesAndFollowsChanges() {
        GPXPath path = workedExample();
        assertTrue(Double.isNaN(path.getAverage(0, 10, PropertyKeys.power)));
        path.set(PropertyKeys.heartRate, 1, Double.NaN);
        // (0, 10) - (15, 30): the value at 10 s is now 10 + 20 * 10 / 15
        assertEquals((10 + 10 + 20.0 * 10 / 15) / 2, path.getAverage(0, 10, PropertyKeys.heartRate), 1e-12);
        path.set(PropertyKeys.heartRate, 1, 40);
        assertEquals(25.0, path.getAverage(0, 10, PropertyKeys.heartRate), 1e-12);
    }

    @Test
    void ensureCapacityKeepsTheValuesAndMissingStaysNaN() {
        GPXPath reserved = new GPXPath("r", PathType.TRACK);
        GPXPath grown = new GPXPath("g", PathType.TRACK);
        reserved.addPoint(1, 2);
        reserved.set(PropertyKeys.ele, 0, 10);
        grown.addPoint(1, 2);
        grown.set(PropertyKeys.ele, 0, 10);
        reserved.ensureCapacity(5_000);
        reserved.ensureCapacity(10); // already has the room: nothing changes
        for (int i = 1; i < 4_000; i++) {
            for (GPXPath p : new GPXPath[] {reserved, grown}) {
                int k = p.addPoint(1 + i * 1e-5, 2);
                if (i % 3 == 0) {
                    p.set(PropertyKeys.heartRate, k, 100 + i % 50);
                }
                p.setSegment(k, i / 1000);
            }
        }
        reserved.trimToSize();
        reserved.computeArrays();
        grown.computeArrays();
        assertEquals(grown.size(), reserved.size());
        for (PropertyKeys key : PropertyKeys.all()) {
            assertEquals(grown.hasColumn(key), reserved.hasColumn(key), "" + key);
            assertTrue(java.util.Arrays.equals(grown.values(key), reserved.values(key)), "" + key);
        }
        assertTrue(Double.isNaN(reserved.get(PropertyKeys.ele, 3_999)));
        assertEquals(4, reserved.getSegmentCount());
        org.junit.jupiter.api.Assertions.assertThrows(
                IllegalArgumentException.class, () -> reserved.ensureCapacity(-1));
    }
}
