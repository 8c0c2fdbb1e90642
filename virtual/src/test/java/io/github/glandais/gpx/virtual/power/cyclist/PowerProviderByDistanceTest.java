package io.github.glandais.gpx.virtual.power.cyclist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class PowerProviderByDistanceTest {

    @Test
    void piecewiseLinearByDistance() {
        PowerProviderByDistance curve =
                new PowerProviderByDistance(new double[] {0, 1000, 3000}, new double[] {200, 300, 100});
        assertEquals(200, curve.getPedalPowerW(-5), 0.0);
        assertEquals(250, curve.getPedalPowerW(500), 1e-12);
        assertEquals(300, curve.getPedalPowerW(1000), 0.0);
        assertEquals(200, curve.getPedalPowerW(2000), 1e-12);
        assertEquals(100, curve.getPedalPowerW(5000), 0.0);
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        Point p = new Point(45, 6);
        p.setDist(500);
        assertEquals(250 * 0.976, curve.getPowerW(c, p), 1e-12);
    }

    @Test
    void rejectsBadCurves() {
        assertThrows(IllegalArgumentException.class, () -> new PowerProviderByDistance(new double[0], new double[0]));
        assertThrows(
                IllegalArgumentException.class,
                () -> new PowerProviderByDistance(new double[] {0, 0}, new double[] {1, 2}));
        assertThrows(
                IllegalArgumentException.class, () -> new PowerProviderByDistance(new double[] {0}, new double[] {-1}));
        assertThrows(
                IllegalArgumentException.class,
                () -> new PowerProviderByDistance(new double[] {0, 1}, new double[] {1}));
    }
}
