package io.github.glandais.gpx.elevation.fix;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ElevationFixOptionsTest {

    @Test
    void defaultsSmoothOver150MetresWithoutDensifying() {
        ElevationFixOptions o = ElevationFixOptions.defaults();
        assertTrue(o.smooth());
        assertEquals(150, o.smoothHalfWidthM());
        assertEquals(0, o.densifyMaxStepM());
        assertFalse(o.withSmooth(false).smooth());
        assertEquals(50, o.withSmoothHalfWidthM(50).smoothHalfWidthM());
        assertEquals(10, o.withDensifyMaxStepM(10).densifyMaxStepM());
    }

    @Test
    void rejectsInvalidDistances() {
        ElevationFixOptions o = ElevationFixOptions.defaults();
        assertThrows(IllegalArgumentException.class, () -> o.withSmoothHalfWidthM(0));
        assertThrows(IllegalArgumentException.class, () -> o.withSmoothHalfWidthM(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> o.withSmoothHalfWidthM(Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> o.withDensifyMaxStepM(-1));
        assertThrows(IllegalArgumentException.class, () -> o.withDensifyMaxStepM(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> o.withDensifyMaxStepM(0.1));
    }
}
