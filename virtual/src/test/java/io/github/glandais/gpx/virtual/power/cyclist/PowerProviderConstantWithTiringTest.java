package io.github.glandais.gpx.virtual.power.cyclist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.Course;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class PowerProviderConstantWithTiringTest {

    @Test
    void decaysLinearlyToHalf() {
        PowerProviderConstantWithTiring t = new PowerProviderConstantWithTiring(300, 3600);
        assertEquals(300, t.getTiredPowerW(300, 0), 1e-12);
        assertEquals(300 * 0.7, t.getTiredPowerW(300, 1800), 1e-9);
        assertEquals(150, t.getTiredPowerW(300, 3600), 1e-9);
        assertEquals(150, t.getTiredPowerW(300, 36_000), 1e-9);
        assertEquals(300, t.getTiredPowerW(300, Double.NaN), 1e-12);
        assertThrows(IllegalArgumentException.class, () -> new PowerProviderConstantWithTiring(0));
    }

    @Test
    void atTheTiredOptimalSpeedGivesTheTiredPower() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        Point at = new Point(45, 6);
        at.setGrade(0.0);
        at.setBearing(0);
        at.set(PropertyKeys.elapsed, 1800.0);
        double tired = 280 * 0.7;
        at.setSpeed(c.getOptimalSpeeds().getOptimalSpeedMs(at, tired));
        assertEquals(tired * 0.976, new PowerProviderConstantWithTiring(3600).getPowerW(c, at), 1e-9);
    }
}
