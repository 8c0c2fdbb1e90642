package io.github.glandais.gpx.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.testsupport.SyntheticPaths;
import java.util.Random;
import org.junit.jupiter.api.Test;

class GPXPathAnalysisTest {

    private final GPXPathAnalysis analysis = new GPXPathAnalysis();

    /** A path from planar metres around (45°N, 6°E). */
    private static GPXPath planar(double[] xy) {
        GPXPath path = new GPXPath("planar", PathType.TRACK);
        for (int i = 0; i < xy.length; i += 2) {
            path.addPoint(
                    45 + xy[i + 1] / SyntheticPaths.M_PER_DEG,
                    6 + xy[i] / (SyntheticPaths.M_PER_DEG * Math.cos(Math.toRadians(45))));
        }
        path.computeArrays();
        return path;
    }

    /** Every pair of non-consecutive segments, on the lat/lon plane (the reference). */
    private static boolean bruteForceCrossing(GPXPath path) {
        int n = path.size();
        double[] x = new double[n];
        double[] y = new double[n];
        int m = 0;
        for (int i = 0; i < n; i++) {
            double px = path.getPoint(i).getLonDeg();
            double py = path.getPoint(i).getLatDeg();
            if (m > 0 && px == x[m - 1] && py == y[m - 1]) {
                continue;
            }
            x[m] = px;
            y[m] = py;
            m++;
        }
        boolean closed = m > 1 && x[0] == x[m - 1] && y[0] == y[m - 1];
        for (int a = 0; a < m - 1; a++) {
            for (int b = a + 2; b < m - 1; b++) {
                if (closed && a == 0 && b == m - 2) {
                    continue;
                }
                if (GPXPathAnalysis.intersects(x[a], y[a], x[a + 1], y[a + 1], x[b], y[b], x[b + 1], y[b + 1])) {
                    return true;
                }
            }
        }
        return false;
    }

    @Test
    void recognisesCrossingsTouchesAndLoops() {
        assertTrue(analysis.isCrossing(planar(new double[] {0, 0, 100, 100, 100, 0, 0, 100})), "figure of eight");
        assertFalse(analysis.isCrossing(planar(new double[] {0, 0, 100, 0, 100, 100, 0, 100})), "U");
        assertFalse(analysis.isCrossing(planar(new double[] {0, 0, 100, 0, 100, 100, 0, 100, 0, 0})), "closed square");
        assertTrue(
                analysis.isCrossing(planar(new double[] {0, 0, 100, 0, 100, 100, 0, 100, 0, 0, 50, -50})),
                "a loop that goes on past its start");
        assertTrue(analysis.isCrossing(planar(new double[] {0, 0, 100, 0, 200, 0, 150, 0, 50, 0})), "out and back");
        assertTrue(
                analysis.isCrossing(planar(new double[] {0, 0, 100, 0, 100, 100, 50, 0, 50, -100})),
                "touches an earlier segment at one point");
        assertFalse(analysis.isCrossing(planar(new double[] {0, 0, 100, 0, 100, 0, 100, 0, 200, 50})), "duplicates");
        assertFalse(analysis.isCrossing(planar(new double[] {0, 0, 100, 0, 200, 0})), "too few points");
        assertFalse(analysis.isCrossing(new GPXPath("e", PathType.TRACK)));
    }

    @Test
    void agreesWithTheExhaustiveTestOnRandomPolylines() {
        Random random = new Random(8);
        int crossing = 0;
        for (int trial = 0; trial < 2000; trial++) {
            int n = 4 + random.nextInt(25);
            double[] xy = new double[2 * n];
            for (int i = 0; i < 2 * n; i++) {
                // a coarse lattice so that touches and overlaps happen
                xy[i] = random.nextInt(random.nextBoolean() ? 6 : 1000) * 20.0;
            }
            GPXPath path = planar(xy);
            boolean expected = bruteForceCrossing(path);
            assertEquals(expected, analysis.isCrossing(path), "trial " + trial);
            crossing += expected ? 1 : 0;
        }
        assertTrue(crossing > 200 && crossing < 1900, "both answers occur: " + crossing);
    }

    @Test
    void aLongSpiralDoesNotCrossUntilItsLastSegmentCutsIn() {
        int n = 200_000;
        double[] xy = new double[2 * n + 2];
        for (int i = 0; i < n; i++) {
            double angle = i * 0.01;
            double radius = 100 + angle * 30; // 30 m between turns
            xy[2 * i] = radius * Math.cos(angle);
            xy[2 * i + 1] = radius * Math.sin(angle);
        }
        double[] open = java.util.Arrays.copyOf(xy, 2 * n);
        assertFalse(analysis.isCrossing(planar(open)));
        xy[2 * n] = 0; // back to the centre, across every turn
        xy[2 * n + 1] = 0;
        assertTrue(analysis.isCrossing(planar(xy)));
    }

    @Test
    void crossesTheAntimeridianWithoutAFalseCrossing() {
        GPXPath path = new GPXPath("dateline", PathType.TRACK);
        path.addPoint(0, 179.999);
        path.addPoint(0.001, -179.999);
        path.addPoint(0.002, 179.999);
        path.addPoint(0.003, -179.999);
        path.computeArrays();
        assertFalse(analysis.isCrossing(path));
    }

    @Test
    void headwindOfStraightAndBentRoutes() {
        Headwind north = analysis.getHeadwind(SyntheticPaths.regular(100, 10, d -> 0));
        assertEquals(0, Math.min(north.directionRad(), 2 * Math.PI - north.directionRad()), 1e-9);
        assertEquals(1, north.exposure(), 1e-9);

        Headwind east = analysis.getHeadwind(planar(new double[] {0, 0, 500, 0, 1000, 0}));
        assertEquals(90, east.directionDeg(), 0.01); // great-circle bearings: 0.002° off the parallel
        assertEquals(1, east.exposure(), 1e-6);

        // 1 km north then 1 km east: the wind from the north-east blows against the rider by cos 45° on average
        Headwind bent = analysis.getHeadwind(planar(new double[] {0, 0, 0, 1000, 1000, 1000}));
        assertEquals(45, bent.directionDeg(), 0.01);
        assertEquals(Math.sqrt(0.5), bent.exposure(), 1e-4);

        // south-west-bound: the wind comes from the south-west
        Headwind sw = analysis.getHeadwind(planar(new double[] {0, 0, -1000, -1000}));
        assertEquals(225, sw.directionDeg(), 0.01);

        Headwind outAndBack = analysis.getHeadwind(planar(new double[] {0, 0, 0, 1000, 0, 0}));
        assertTrue(outAndBack.exposure() < 1e-6, "an out-and-back has no net headwind: " + outAndBack);

        Headwind none = analysis.getHeadwind(SyntheticPaths.regular(1, 10, d -> 0));
        assertTrue(Double.isNaN(none.directionRad()));
        assertEquals(0, none.exposure());
        assertThrows(IllegalArgumentException.class, () -> new Headwind(1, 2));
    }
}
