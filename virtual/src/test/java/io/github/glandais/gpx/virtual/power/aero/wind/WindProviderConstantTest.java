package io.github.glandais.gpx.virtual.power.aero.wind;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class WindProviderConstantTest {

    @Test
    void sameWindEverywhere() {
        WindProviderConstant w = new WindProviderConstant(Wind.fromDegrees(5, 270));
        assertEquals(5, w.getWind(null, null).windSpeed());
        assertEquals(3 * Math.PI / 2, w.getWind(null, null).windDirection(), 1e-12);
        assertSame(w.getWind(null, null), w.getWind(null, null));
        assertSame(Wind.NONE, new WindProviderNone().getWind(null, null));
    }

    @Test
    void rejectsBadWinds() {
        assertThrows(IllegalArgumentException.class, () -> new Wind(-1, 0));
        assertThrows(IllegalArgumentException.class, () -> new Wind(1e6, 0));
        new Wind(Wind.MAX_SPEED_MS, 0);
        assertThrows(IllegalArgumentException.class, () -> new Wind(Double.NaN, 0));
        assertThrows(IllegalArgumentException.class, () -> new Wind(3, Double.POSITIVE_INFINITY));
        assertThrows(NullPointerException.class, () -> new WindProviderConstant(null));
    }
}
