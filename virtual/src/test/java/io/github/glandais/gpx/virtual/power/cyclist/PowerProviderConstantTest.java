package io.github.glandais.gpx.virtual.power.cyclist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class PowerProviderConstantTest {

    @Test
    void bandAroundTheOptimalSpeed() {
        double p = 280;
        double vs = 10;
        assertEquals(3 * p, PowerProviderConstant.bandPowerW(p, 0, vs), 1e-9);
        assertEquals(2 * p, PowerProviderConstant.bandPowerW(p, 0.475 * vs, vs), 1e-9);
        assertEquals(p, PowerProviderConstant.bandPowerW(p, 0.95 * vs, vs), 1e-9);
        assertEquals(p, PowerProviderConstant.bandPowerW(p, vs, vs), 0.0);
        assertEquals(p, PowerProviderConstant.bandPowerW(p, 1.05 * vs, vs), 1e-9);
        assertEquals(p / 2, PowerProviderConstant.bandPowerW(p, 1.575 * vs, vs), 1e-9);
        assertEquals(0, PowerProviderConstant.bandPowerW(p, 2.1 * vs, vs), 1e-9);
        assertEquals(0, PowerProviderConstant.bandPowerW(p, 3 * vs, vs), 0.0);
        assertEquals(0, PowerProviderConstant.bandPowerW(0, 1, 0), 0.0);
    }

    @Test
    void wheelPowerIsBandTimesEfficiencyAtTheCourseOptimalSpeed() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        Point at = new Point(45, 6);
        at.setGrade(0.06);
        at.setBearing(0);
        double vStar = c.getOptimalSpeeds().getOptimalSpeedMs(at, 280);
        at.setSpeed(vStar);
        assertEquals(280 * 0.976, new PowerProviderConstant().getPowerW(c, at), 1e-9);
        at.setSpeed(vStar / 2);
        assertEquals(
                PowerProviderConstant.bandPowerW(
                                200, vStar / 2, c.getOptimalSpeeds().getOptimalSpeedMs(at, 200))
                        * 0.976,
                new PowerProviderConstant(200).getPowerW(c, at),
                1e-9);
        assertEquals(280, new PowerProviderConstant().getOptimalPowerW(c));
        assertThrows(IllegalArgumentException.class, () -> new PowerProviderConstant(-1));
    }
}
