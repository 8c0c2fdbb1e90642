package io.github.glandais.gpx.virtual.power.rolling;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.Point;
import org.junit.jupiter.api.Test;

class WheelBearingsPowerProviderTest {

    @Test
    void quadraticInSpeed() {
        assertEquals(-10 * (91 + 87) / 1000.0, WheelBearingsPowerProvider.powerW(10), 1e-12);
        assertEquals(0.0, WheelBearingsPowerProvider.powerW(0), 0.0);
        Point p = new Point(45, 6);
        p.setSpeed(5);
        assertEquals(-5 * (91 + 43.5) / 1000.0, new WheelBearingsPowerProvider().getPowerW(null, p), 1e-12);
    }
}
