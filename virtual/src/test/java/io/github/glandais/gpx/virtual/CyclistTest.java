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
}
