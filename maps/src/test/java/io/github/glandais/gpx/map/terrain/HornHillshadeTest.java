package io.github.glandais.gpx.map.terrain;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

class HornHillshadeTest {

    /** A (w+2) × (h+2) grid of the plane z = ax·col + ay·row (metres, cell = 1 m). */
    static double[] plane(int w, int h, double ax, double ay) {
        double[] g = new double[(w + 2) * (h + 2)];
        for (int r = 0; r < h + 2; r++) {
            for (int c = 0; c < w + 2; c++) {
                g[r * (w + 2) + c] = ax * c + ay * r;
            }
        }
        return g;
    }

    static double[] ones(int n) {
        double[] a = new double[n];
        Arrays.fill(a, 1.0);
        return a;
    }

    @Test
    void flatGroundGetsTheCosineOfTheZenith() {
        double[] s = HornHillshade.northWest().shade(plane(4, 3, 0, 0), 4, 3, ones(3));
        for (double v : s) {
            assertEquals(Math.cos(Math.toRadians(45)), v, 1e-12);
        }
        double[] low = new HornHillshade(315, 30, 1).shade(plane(2, 2, 0, 0), 2, 2, ones(2));
        assertEquals(Math.cos(Math.toRadians(60)), low[0], 1e-12);
    }

    @Test
    void aSlopeFacingTheNorthWestLightAtItsZenithAngleIsFullyLit() {
        // rising to the south-east (columns east, rows south) so it faces north-west; |gradient| = 1
        double k = 1 / Math.sqrt(2);
        double[] s = HornHillshade.northWest().shade(plane(3, 3, k, k), 3, 3, ones(3));
        for (double v : s) {
            assertEquals(1.0, v, 1e-12);
        }
    }

    @Test
    void theSameSlopeFacingAwayIsInShadow() {
        double k = 1 / Math.sqrt(2);
        double[] s = HornHillshade.northWest().shade(plane(3, 3, -k, -k), 3, 3, ones(3));
        for (double v : s) {
            assertEquals(0.0, v, 1e-12);
        }
    }

    @Test
    void aSlopeAcrossTheLightFollowsTheClosedForm() {
        // facing north (rising southwards) with slope s: cos z cos s + sin z sin s cos(45°)
        double slope = Math.toRadians(20);
        double[] s = HornHillshade.northWest().shade(plane(2, 2, 0, Math.tan(slope)), 2, 2, ones(2));
        double z = Math.toRadians(45);
        double expected = Math.cos(z) * Math.cos(slope) + Math.sin(z) * Math.sin(slope) * Math.cos(Math.toRadians(45));
        assertEquals(expected, s[0], 1e-12);
        // the cell size scales the gradient: the same numbers over 2 m cells are half as steep
        double[] wide = HornHillshade.northWest().shade(plane(2, 2, 0, 2 * Math.tan(slope)), 2, 2, new double[] {2, 2});
        assertEquals(expected, wide[0], 1e-12);
        // vertical exaggeration
        double[] z2 = new HornHillshade(315, 45, 2).shade(plane(2, 2, 0, Math.tan(slope) / 2), 2, 2, ones(2));
        assertEquals(expected, z2[0], 1e-12);
    }

    @Test
    void missingDataStaysMissingAndDoesNotPoisonItsNeighbours() {
        double[] g = plane(3, 3, 0, 0);
        g[2 * 5 + 2] = Double.NaN; // the centre cell of the 3 × 3 inner block
        double[] s = HornHillshade.northWest().shade(g, 3, 3, ones(3));
        assertTrue(Double.isNaN(s[4]));
        assertEquals(Math.cos(Math.toRadians(45)), s[0], 1e-12);
        assertEquals(Math.cos(Math.toRadians(45)), s[3], 1e-12);
    }

    @Test
    void misuseIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new HornHillshade(315, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new HornHillshade(315, 45, 0));
        assertThrows(
                IllegalArgumentException.class, () -> HornHillshade.northWest().shade(new double[3], 1, 1, ones(1)));
    }
}
