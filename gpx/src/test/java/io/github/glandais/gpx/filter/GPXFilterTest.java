package io.github.glandais.gpx.filter;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.SyntheticPaths;
import io.github.glandais.gpx.testsupport.TestData;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class GPXFilterTest {

    static List<GPXPath> read(java.nio.file.Path file) {
        try {
            return new GPXFileReader().read(file).getPaths();
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    private static int count(boolean[] keep) {
        int c = 0;
        for (boolean k : keep) {
            c += k ? 1 : 0;
        }
        return c;
    }

    private static GPXPath randomRide(Random random, int n) {
        GPXPath path = new GPXPath("ride", PathType.TRACK);
        double lat = 44.5;
        double lon = 5.2;
        double ele = 600;
        double heading = 0;
        for (int i = 0; i < n; i++) {
            heading += random.nextGaussian() * 0.2;
            lat += 8 * Math.cos(heading) / SyntheticPaths.M_PER_DEG;
            lon += 8 * Math.sin(heading) / (SyntheticPaths.M_PER_DEG * Math.cos(Math.toRadians(lat)));
            ele += random.nextGaussian();
            int k = path.addPoint(lat, lon);
            path.set(PropertyKeys.ele, k, ele);
            path.set(PropertyKeys.heartRate, k, 100 + i % 50);
            if (i > 0 && random.nextInt(300) == 0) {
                path.setSegment(k, path.getSegment(k - 1) + 1);
            } else if (i > 0) {
                path.setSegment(k, path.getSegment(k - 1));
            }
        }
        path.computeArrays();
        return path;
    }

    @Test
    void droppedPointsAreWithinToleranceInEcefWithElevationTimesThree() {
        Random random = new Random(4);
        for (int trial = 0; trial < 30; trial++) {
            GPXPath path = randomRide(random, 50 + random.nextInt(2000));
            double tol = 1 + random.nextDouble() * 10;
            boolean[] keep = GPXFilter.douglasPeucker(path, tol);
            double[][] c = GPXFilter.ecef(path);
            DouglasPeuckerTest.assertValidSimplification(c[0], c[1], c[2], keep, tol);
            for (int i = 0; i < path.size(); i++) {
                boolean segmentEnd = i == 0
                        || i == path.size() - 1
                        || path.getSegment(i) != path.getSegment(i - 1)
                        || path.getSegment(i) != path.getSegment(i + 1);
                assertTrue(!segmentEnd || keep[i], "segment ends are kept");
            }
            GPXPath simplified = path.copy();
            GPXFilter.filterPointsDouglasPeucker(simplified, tol);
            assertEquals(count(keep), simplified.size());
            assertEquals(path.getSegmentCount(), simplified.getSegmentCount());
            int j = 0;
            for (int i = 0; i < path.size(); i++) {
                if (keep[i]) {
                    assertEquals(path.getPoint(i).getLatDeg(), simplified.get(PropertyKeys.lat, j));
                    assertEquals(path.get(PropertyKeys.heartRate, i), simplified.get(PropertyKeys.heartRate, j));
                    j++;
                }
            }
            assertEquals(simplified.getTotalDistanceM(), simplified.get(PropertyKeys.dist, simplified.size() - 1));
        }
    }

    @Test
    void elevationWeighsThreeTimesTheHorizontalError() {
        // a straight flat line with a 2 m bump: 6 m once multiplied, above the 3 m default tolerance
        GPXPath bump = SyntheticPaths.regular(101, 10, d -> d == 500 ? 102 : 100);
        GPXFilter.filterPointsDouglasPeucker(bump);
        // the peak, then its two neighbours (1.96 m × 3 below the chords to the peak)
        assertEquals(5, bump.size());
        assertEquals(490, bump.get(PropertyKeys.dist, 1), 1e-6);
        assertEquals(102, bump.get(PropertyKeys.ele, 2), 1e-9);
        assertEquals(510, bump.get(PropertyKeys.dist, 3), 1e-6);
        GPXPath small = SyntheticPaths.regular(101, 10, d -> d == 500 ? 100.9 : 100);
        GPXFilter.filterPointsDouglasPeucker(small);
        assertEquals(2, small.size(), "0.9 m × 3 = 2.7 m < 3 m");
        GPXPath horizontal = SyntheticPaths.regular(101, 10, d -> d == 500 ? 102 : 100);
        GPXFilter.filterPointsDouglasPeucker(horizontal, 3, 0);
        assertEquals(2, horizontal.size());
    }

    @Test
    void missingElevationsUseThePreviousOne() {
        GPXPath path = SyntheticPaths.regular(101, 10, d -> d > 300 && d < 700 ? Double.NaN : 100);
        GPXFilter.filterPointsDouglasPeucker(path);
        assertEquals(2, path.size(), "NaN is not 0 m: no 300 m dip");
        GPXPath none = SyntheticPaths.regular(101, 10, d -> Double.NaN);
        GPXFilter.filterPointsDouglasPeucker(none);
        assertEquals(2, none.size());
    }

    @Test
    void edgeCases() {
        GPXPath empty = new GPXPath("e", PathType.TRACK);
        GPXFilter.filterPointsDouglasPeucker(empty);
        assertEquals(0, empty.size());
        GPXPath one = SyntheticPaths.regular(1, 10, d -> 1);
        GPXFilter.filterPointsDouglasPeucker(one);
        assertEquals(1, one.size());
        GPXPath same = SyntheticPaths.alongMeridian(new double[] {0, 0, 0, 0, 0}, d -> 1);
        GPXFilter.filterPointsDouglasPeucker(same);
        assertEquals(2, same.size());
        assertThrows(IllegalArgumentException.class, () -> GPXFilter.filterPointsDouglasPeucker(one, -3));
        assertThrows(IllegalArgumentException.class, () -> GPXFilter.filterPointsDouglasPeucker(one, 3, Double.NaN));
    }

    @Test
    void pointCountsCloseToGpsBabelCrossTrackSimplification() {
        // EXPECTED.md §2: gpsbabel -x simplify,error=2m,crosstrack keeps 365 of the 1286 points of this file
        // (its 8 segments kept). GPSBabel does not run Douglas-Peucker: it removes, bottom-up, the point of
        // smallest cross-track error (measured horizontally on the sphere against its current neighbours)
        // while that error is below 2 m. Douglas-Peucker splits top-down and keeps a few more points for the
        // same bound. Measured here, horizontally (elevation factor 0) at 2 m: 380 points (+4 %); with the
        // library's default elevation weight (×3) the elevation noise keeps 472. GPSBabel's "length" mode
        // (error = change of path length, 20.34 m -> 333 points) bounds another quantity and has no
        // Douglas-Peucker counterpart; our 20.34 m cross-track run keeps ~106 points.
        GPXPath path = read(TestData.file("gpx/cycling/gpsbabel_garmin-edge-800-output.gpx"))
                .get(0);
        assertEquals(1286, path.size());
        assertEquals(8, path.getSegmentCount());
        int horizontal = count(GPXFilter.douglasPeucker(path, 2.0, 0.0));
        assertTrue(horizontal >= 365 && horizontal <= 365 * 1.10, "horizontal DP at 2 m kept " + horizontal);
        int withEle = count(GPXFilter.douglasPeucker(path, 2.0));
        assertTrue(withEle > horizontal, "elevation adds points: " + withEle);
        List<GPXPath> expected = read(TestData.file("expected/gpsbabel-simplify/simplify_error_crosstrack.gpx"));
        assertEquals(365, expected.get(0).size());
        assertEquals(8, expected.get(0).getSegmentCount());
        GPXPath simplified = path.copy();
        GPXFilter.filterPointsDouglasPeucker(simplified, 2.0, 0.0);
        assertEquals(8, simplified.getSegmentCount(), "segments survive, as in GPSBabel's output");
    }
}
