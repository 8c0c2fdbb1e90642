package io.github.glandais.gpx.virtual.power.rolling;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class RollingResistancePowerProviderTest {

    @Test
    void normalForceTimesSpeedTimesCrr() {
        assertEquals(-80 * 9.8 * 10 * 0.004, RollingResistancePowerProvider.powerW(80, 0.004, 0, 10), 1e-12);
        double cos = 1 / Math.sqrt(1 + 0.1 * 0.1);
        assertEquals(-cos * 80 * 9.8 * 10 * 0.004, RollingResistancePowerProvider.powerW(80, 0.004, 0.1, 10), 1e-12);
        assertEquals(
                RollingResistancePowerProvider.powerW(80, 0.004, -0.1, 10),
                RollingResistancePowerProvider.powerW(80, 0.004, 0.1, 10),
                1e-12);
        assertEquals(
                RollingResistancePowerProvider.powerW(80, 0.004, 0, 10),
                RollingResistancePowerProvider.powerW(80, 0.004, Double.NaN, 10));
    }

    @Test
    void readsTheCourse() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        Point p = new Point(45, 6);
        p.setSpeed(8);
        p.setGrade(0.05);
        assertEquals(
                RollingResistancePowerProvider.powerW(80, 0.004, 0.05, 8),
                new RollingResistancePowerProvider().getPowerW(c, p),
                0.0);
    }
}
