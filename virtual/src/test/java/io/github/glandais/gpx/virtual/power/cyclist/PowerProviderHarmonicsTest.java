package io.github.glandais.gpx.virtual.power.cyclist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import org.junit.jupiter.api.Test;

class PowerProviderHarmonicsTest {

    @Test
    void boundedSeededAndAveragingOne() {
        PowerProviderHarmonics h = new PowerProviderHarmonics((c, p) -> 250.0, 0.1, 7);
        PowerProviderHarmonics same = new PowerProviderHarmonics((c, p) -> 250.0, 0.1, 7);
        PowerProviderHarmonics other = new PowerProviderHarmonics((c, p) -> 250.0, 0.1, 8);
        double sum = 0;
        int n = 36_000;
        for (int t = 0; t < n; t++) {
            double f = h.factor(t);
            assertTrue(f >= 0.9 - 1e-12 && f <= 1.1 + 1e-12, "factor " + f);
            assertEquals(f, same.factor(t), 0.0);
            sum += f;
        }
        assertEquals(1.0, sum / n, 1e-3);
        assertNotEquals(h.factor(10), other.factor(10));
        Point p = new Point(45, 6);
        p.set(PropertyKeys.elapsed, 33.0);
        assertEquals(250 * h.factor(33), h.getPowerW(null, p), 1e-12);
        assertEquals(1.0, h.factor(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new PowerProviderHarmonics((c, q) -> 1.0, 1.0, 1));
    }
}
