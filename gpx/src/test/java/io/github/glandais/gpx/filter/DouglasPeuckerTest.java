package io.github.glandais.gpx.filter;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class DouglasPeuckerTest {

    /** Checks the guarantees of a simplification of a 3-D polyline (z = 0 for 2-D). */
    static void assertValidSimplification(double[] x, double[] y, double[] z, boolean[] keep, double tolerance) {
        int n = x.length;
        assertEquals(n, keep.length, "one flag per point: never adds points");
        if (n == 0) {
            return;
        }
        assertTrue(keep[0] && keep[n - 1], "endpoints kept");
        int a = 0;
        for (int i = 1; i < n; i++) {
            if (keep[i]) {
                for (int k = a + 1; k < i; k++) {
                    double dist =
                            DouglasPeucker.distanceToSegment(x[k], y[k], z[k], x[a], y[a], z[a], x[i], y[i], z[i]);
                    assertTrue(
                            dist <= tolerance * (1 + 1e-12), "dropped point " + k + " is " + dist + " > " + tolerance);
                }
                a = i;
            }
        }
    }

    @Test
    void randomPolylinesStayWithinToleranceAndSmallerTolerancesKeepSupersets() {
        Random random = new Random(11);
        for (int trial = 0; trial < 300; trial++) {
            int n = random.nextInt(400);
            double[] x = new double[n];
            double[] y = new double[n];
            double[] z = new double[n];
            for (int i = 0; i < n; i++) {
                x[i] = i == 0 ? 0 : x[i - 1] + random.nextGaussian() * 10;
                y[i] = i == 0 ? 0 : y[i - 1] + random.nextGaussian() * 10;
                z[i] = i == 0 ? 0 : z[i - 1] + random.nextGaussian() * 3;
                if (random.nextInt(20) == 0 && i > 0) { // duplicates
                    x[i] = x[i - 1];
                    y[i] = y[i - 1];
                    z[i] = z[i - 1];
                }
            }
            double tol = random.nextDouble() * 30;
            boolean[] keep2 = DouglasPeucker.simplify(x, y, tol);
            assertValidSimplification(x, y, new double[n], keep2, tol);
            boolean[] keep3 = DouglasPeucker.simplify(x, y, z, tol);
            assertValidSimplification(x, y, z, keep3, tol);
            boolean[] finer = DouglasPeucker.simplify(x, y, z, tol / 2);
            for (int i = 0; i < n; i++) {
                assertTrue(!keep3[i] || finer[i], "a smaller tolerance keeps every point a larger one keeps");
            }
        }
    }

    @Test
    void keepsTheCornersOfAPolylineAndDropsAlignedPoints() {
        double[] x = {0, 1, 2, 3, 3, 3, 3};
        double[] y = {0, 0, 0, 0, 1, 2, 3};
        assertArrayEquals(new int[] {0, 3, 6}, DouglasPeucker.simplifyIndexes(x, y, 0.0));
        assertArrayEquals(new int[] {0, 6}, DouglasPeucker.simplifyIndexes(x, y, 2.2));
        assertArrayEquals(new int[] {0, 3, 6}, DouglasPeucker.simplifyIndexes(x, y, 2.1));
    }

    @Test
    void measuresTheDistanceToTheSegmentNotToTheLine() {
        // a point beyond the end of the chord, on its line: 5 from the segment, 0 from the line
        double[] x = {0, 15, 10};
        double[] y = {0, 0, 0};
        assertArrayEquals(new int[] {0, 1, 2}, DouglasPeucker.simplifyIndexes(x, y, 4.9));
        assertArrayEquals(new int[] {0, 2}, DouglasPeucker.simplifyIndexes(x, y, 5.1));
        // closed loop: first = last
        double[] lx = {0, 10, 10, 0, 0};
        double[] ly = {0, 0, 10, 10, 0};
        assertArrayEquals(new int[] {0, 2, 4}, DouglasPeucker.simplifyIndexes(lx, ly, 9));
    }

    @Test
    void deepSplitsDoNotOverflowTheStack() {
        // a zigzag of growing amplitude: every split peels off one point, so a recursive version would
        // nest 20 000 deep
        int n = 20_000;
        double[] x = new double[n];
        double[] y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = i;
            y[i] = (i % 2 == 0 ? 1 : -1) * (double) i;
        }
        boolean[] keep = DouglasPeucker.simplify(x, y, 0.5);
        int kept = 0;
        for (boolean k : keep) {
            kept += k ? 1 : 0;
        }
        assertEquals(n, kept);
    }

    @Test
    void edgeCases() {
        assertEquals(0, DouglasPeucker.simplify(new double[0], new double[0], 1).length);
        assertArrayEquals(new boolean[] {true}, DouglasPeucker.simplify(new double[] {1}, new double[] {2}, 1));
        assertArrayEquals(
                new boolean[] {true, false, false, true},
                DouglasPeucker.simplify(new double[] {1, 1, 1, 1}, new double[] {2, 2, 2, 2}, 0));
        assertThrows(IllegalArgumentException.class, () -> DouglasPeucker.simplify(new double[1], new double[2], 1));
        assertThrows(IllegalArgumentException.class, () -> DouglasPeucker.simplify(new double[1], new double[1], -1));
        assertThrows(
                IllegalArgumentException.class,
                () -> DouglasPeucker.simplify(new double[1], new double[1], Double.NaN));
    }
}
