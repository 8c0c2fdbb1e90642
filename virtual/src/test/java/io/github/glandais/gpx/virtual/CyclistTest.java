package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class CyclistTest {

    @Test
    void defaultsAreTheSpecificationTable() {
        Cyclist c = Cyclist.getDefault();
        assertEquals(80, c.getMKg());
        assertEquals(280, c.getPowerW());
        assertEquals(0.6, c.getMaxBrakeG());
        assertEquals(0.6 * 9.8, c.getMaxBrakeMs2(), 1e-12);
        assertEquals(0.7, c.getCd());
        assertEquals(0.5, c.getA());
        assertEquals(Math.tan(Math.toRadians(35)), c.getTanMaxAngle(), 1e-15);
        assertEquals(100 / 3.6, c.getMaxSpeedMs(), 1e-12);
        assertEquals(250, c.withPowerW(250).powerW());
        assertEquals(70, c.withMassKg(70).massKg());
    }

    @Test
    void rejectsImpossibleValuesNamingThem() {
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> new Cyclist(-1, 280, 0.6, 0.7, 0.5, 35, 100));
        assertTrue(e.getMessage().contains("massKg") && e.getMessage().contains("-1"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, Double.NaN, 0.6, 0.7, 0.5, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, -5, 0.6, 0.7, 0.5, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 0, 0.7, 0.5, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 0.6, 0, 0.5, 35, 100));
        assertThrows(
                IllegalArgumentException.class,
                () -> new Cyclist(80, 280, 0.6, 0.7, Double.POSITIVE_INFINITY, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 0.6, 0.7, 0.5, 90, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 0.6, 0.7, 0.5, 35, 0));
        assertEquals(0, new Cyclist(80, 0, 0.6, 0.7, 0.5, 35, 100).powerW());
    }

    @Test
    void absurdValuesOfIssue19AreRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(1e308, 280, 0.6, 0.7, 0.5, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 1e9, 0.6, 0.7, 0.5, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 1e9, 0.7, 0.5, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 0.6, 1e300, 0.5, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 0.6, 0.7, 1e300, 35, 100));
        assertThrows(IllegalArgumentException.class, () -> new Cyclist(80, 280, 0.6, 0.7, 0.5, 35, 1e9));
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> new Cyclist(1e308, 280, 0.6, 0.7, 0.5, 35, 100));
        assertTrue(e.getMessage().contains("massKg"), e.getMessage());
        // the bounds themselves are rideable
        new Cyclist(
                Cyclist.MAX_MASS_KG,
                Cyclist.MAX_POWER_W,
                Cyclist.MAX_BRAKE_G,
                Cyclist.MAX_CD,
                Cyclist.MAX_AREA_M2,
                Cyclist.MAX_LEAN_DEG,
                Cyclist.MAX_SPEED_KMH);
        new Cyclist(Cyclist.MIN_MASS_KG, 0, 0.1, 0.1, 0.1, 1, 1);
    }
}
