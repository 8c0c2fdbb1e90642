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

    @Test
    void theTileBudgetDefaultsTo1200TilesAndFiveMinutes() {
        ElevationFixOptions o = ElevationFixOptions.defaults();
        assertEquals(1200, o.maxTilesPerDocument());
        assertEquals(java.time.Duration.ofMinutes(5), o.documentDeadline());
        assertEquals(1200, new ElevationFixOptions(true, 150, 0).maxTilesPerDocument());
        assertEquals(5000, o.withMaxTilesPerDocument(5000).maxTilesPerDocument());
        assertEquals(
                java.time.Duration.ofSeconds(9),
                o.withDocumentDeadline(java.time.Duration.ofSeconds(9)).documentDeadline());
        assertThrows(IllegalArgumentException.class, () -> o.withMaxTilesPerDocument(0));
        assertThrows(IllegalArgumentException.class, () -> o.withMaxTilesPerDocument(1_000_001));
        assertThrows(IllegalArgumentException.class, () -> o.withDocumentDeadline(java.time.Duration.ZERO));
        assertThrows(NullPointerException.class, () -> o.withDocumentDeadline(null));
    }
}
