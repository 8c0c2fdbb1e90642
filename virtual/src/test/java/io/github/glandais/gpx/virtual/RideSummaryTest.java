package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import org.junit.jupiter.api.Test;

class RideSummaryTest {

    @Test
    void timeWeightedFigures() {
        GPXPath path = TestPaths.straight(100, 10, 0, true);
        for (int i = 0; i < path.size(); i++) {
            path.set(PropertyKeys.time, i, 1_000 + 2 * i);
            path.set(PropertyKeys.power, i, i < 5 ? 100 : 200);
            path.set(PropertyKeys.speed, i, 5 + (i == 3 ? 1 : 0));
        }
        path.computeArrays();
        RideSummary s = RideSummary.of(path);
        assertEquals(20, s.totalTimeS(), 1e-9);
        assertEquals(100, s.distanceM(), 1e-6);
        assertEquals(5, s.avgSpeedMs(), 1e-6);
        assertEquals(6, s.maxSpeedMs(), 0.0);
        // 100 W for 8 s, ramp 100 -> 200 over 2 s, 200 W for 10 s
        assertEquals((800 + 300 + 2000) / 20.0, s.avgPowerW(), 1e-9);
        assertTrue(Double.isNaN(s.avgHrBpm()));
    }

    @Test
    void untimedIsRefused() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        path.addPoint(45, 6);
        assertThrows(IllegalArgumentException.class, () -> RideSummary.of(path));
    }
}
