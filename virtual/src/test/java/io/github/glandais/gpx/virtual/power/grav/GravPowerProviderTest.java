package io.github.glandais.gpx.virtual.power.grav;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class GravPowerProviderTest {

    @Test
    void slopeComponentOfWeightTimesSpeed() {
        double sin = 0.08 / Math.sqrt(1 + 0.08 * 0.08);
        assertEquals(-80 * 9.8 * 5 * sin, GravPowerProvider.powerW(80, 0.08, 5), 1e-9);
        assertEquals(80 * 9.8 * 5 * sin, GravPowerProvider.powerW(80, -0.08, 5), 1e-9);
        assertEquals(0.0, GravPowerProvider.powerW(80, 0, 5), 0.0);
        assertEquals(0.0, GravPowerProvider.powerW(80, Double.NaN, 5), 0.0);
    }

    @Test
    void readsTheCourse() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        Point p = new Point(45, 6);
        p.setSpeed(4);
        p.setGrade(0.1);
        assertEquals(GravPowerProvider.powerW(80, 0.1, 4), new GravPowerProvider().getPowerW(c, p), 0.0);
    }
}
