package io.github.glandais.gpx.map.terrain;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ElevationColorRampTest {

    @Test
    void rampsRunFromLowToHighAndClamp() {
        assertEquals(0x5E9A5A, ElevationColorRamp.ground(0));
        assertEquals(0xF4F2F0, ElevationColorRamp.ground(1));
        assertEquals(ElevationColorRamp.ground(0), ElevationColorRamp.ground(-3));
        assertEquals(ElevationColorRamp.ground(1), ElevationColorRamp.ground(7));
        assertEquals(0x1F4FD6, ElevationColorRamp.track(0));
        assertEquals(0xE3141B, ElevationColorRamp.track(1));
        assertEquals(0xA8209E, ElevationColorRamp.track(0.5));
        // halfway between blue and magenta
        int q = ElevationColorRamp.track(0.25);
        assertEquals((0x1F + 0xA8 + 1) / 2, (q >> 16) & 0xFF);
        // the track gets redder as it climbs
        int prev = -1;
        for (double t = 0; t <= 1; t += 0.05) {
            int red = (ElevationColorRamp.track(t) >> 16) & 0xFF;
            assertTrue(red >= prev);
            prev = red;
        }
    }

    @Test
    void scaleMultipliesAndClamps() {
        assertEquals(0x402010, ElevationColorRamp.scale(0x804020, 0.5));
        assertEquals(0xFFFFFF, ElevationColorRamp.scale(0xC0C0C0, 2));
    }
}
