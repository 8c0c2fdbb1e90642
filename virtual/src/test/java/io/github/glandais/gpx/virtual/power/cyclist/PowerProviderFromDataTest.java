package io.github.glandais.gpx.virtual.power.cyclist;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.Course;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class PowerProviderFromDataTest {

    @Test
    void recordedPowerAtTheWheel() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        PowerProviderFromData provider = new PowerProviderFromData();
        Point p = new Point(45, 6);
        assertEquals(0.0, provider.getPowerW(c, p));
        p.setPower(250);
        assertEquals(250 * 0.976, provider.getPowerW(c, p), 1e-12);
        p.set(PropertyKeys.powerRecorded, 300);
        assertEquals(300 * 0.976, provider.getPowerW(c, p), 1e-12);
        p.set(PropertyKeys.powerRecorded, -3);
        assertEquals(0.0, provider.getPowerW(c, p));
    }
}
