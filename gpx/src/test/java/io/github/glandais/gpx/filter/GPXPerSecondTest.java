package io.github.glandais.gpx.filter;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.testsupport.SyntheticPaths;
import java.util.Random;
import org.junit.jupiter.api.Test;

class GPXPerSecondTest {

    private final GPXPerSecond perSecond = new GPXPerSecond();

    @Test
    void interpolatesEveryPropertyOnWholeSeconds() {
        GPXPath path = SyntheticPaths.alongMeridian(new double[] {0, 40, 100}, d -> d / 2);
        double t0 = 1_700_000_000.0;
        double[] times = {t0, t0 + 4, t0 + 10};
        double[] hr = {120, 140, 110};
        for (int i = 0; i < 3; i++) {
            path.set(PropertyKeys.time, i, times[i]);
            path.set(PropertyKeys.heartRate, i, hr[i]);
            path.set(PropertyKeys.power, i, 100 * i);
        }
        path.computeArrays();
        perSecond.computeOnePointPerSecond(path);
        assertEquals(11, path.size());
        for (int s = 0; s <= 10; s++) {
            assertEquals(t0 + s, path.get(PropertyKeys.time, s));
            double expectedDist = s <= 4 ? 10.0 * s : 40 + 10.0 * (s - 4);
            assertEquals(expectedDist, path.get(PropertyKeys.dist, s), 1e-6);
            assertEquals(expectedDist / 2, path.get(PropertyKeys.ele, s), 1e-6);
            double expectedHr = s <= 4 ? 120 + 5.0 * s : 140 - 5.0 * (s - 4);
            assertEquals(expectedHr, path.get(PropertyKeys.heartRate, s), 1e-9);
            assertEquals(s, path.get(PropertyKeys.elapsed, s), 1e-9);
        }
        assertEquals(50.0, path.get(PropertyKeys.power, 2), 1e-9);
    }

    @Test
    void onePointPerWholeSecondAndTheEndsAreKept() {
        Random random = new Random(7);
        for (int trial = 0; trial < 100; trial++) {
            int n = 1 + random.nextInt(40);
            double[] d = new double[n];
            for (int i = 1; i < n; i++) {
                d[i] = d[i - 1] + random.nextDouble() * 30;
            }
            GPXPath path = SyntheticPaths.alongMeridian(d, x -> 100 + x);
            double t = 1_600_000_000 + random.nextDouble() * 10;
            for (int i = 0; i < n; i++) {
                path.set(PropertyKeys.time, i, t);
                t += random.nextInt(4) == 0 ? 0 : random.nextDouble() * 7;
            }
            path.computeArrays();
            GPXPath before = path.copy();
            perSecond.computeOnePointPerSecond(path);
            int m = path.size();
            double first = before.get(PropertyKeys.time, 0);
            double last = before.get(PropertyKeys.time, n - 1);
            assertEquals(first, path.get(PropertyKeys.time, 0));
            assertEquals(last, path.get(PropertyKeys.time, m - 1));
            assertEquals(before.get(PropertyKeys.lat, n - 1), path.get(PropertyKeys.lat, m - 1), 1e-12);
            long whole = (long) Math.floor(last) - (long) Math.ceil(first) + 1;
            int interior = 0;
            for (int i = 0; i < m; i++) {
                double ti = path.get(PropertyKeys.time, i);
                if (ti == Math.rint(ti)) {
                    interior++;
                    if (i > 0 && path.get(PropertyKeys.time, i - 1) == Math.rint(path.get(PropertyKeys.time, i - 1))) {
                        assertEquals(1.0, ti - path.get(PropertyKeys.time, i - 1));
                    }
                } else {
                    assertTrue(i == 0 || i == m - 1, "only the ends may be off the whole second");
                }
            }
            assertEquals(Math.max(0, whole), interior);
            // elevation is linear in distance, and distance linear in time between points
            for (int i = 0; i < m; i++) {
                assertTrue(path.get(PropertyKeys.ele, i) >= 100 - 1e-9);
            }
        }
    }

    @Test
    void untimedPathIsRefusedWithAClearMessage() {
        GPXPath path = SyntheticPaths.regular(5, 10, d -> d);
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> perSecond.computeOnePointPerSecond(path));
        assertTrue(e.getMessage().contains("none has a time"), e.getMessage());
        assertEquals(5, path.size(), "the path is left unchanged");
    }

    @Test
    void untimedAndBackwardPointsAreDropped() {
        GPXPath path = SyntheticPaths.regular(4, 10, d -> d);
        path.set(PropertyKeys.time, 0, 100);
        path.set(PropertyKeys.time, 2, 99); // backwards
        path.set(PropertyKeys.time, 3, 102);
        path.computeArrays();
        perSecond.computeOnePointPerSecond(path);
        assertEquals(3, path.size());
        assertEquals(15.0, path.get(PropertyKeys.ele, 1), 1e-9);
    }

    @Test
    void edgeCases() {
        GPXPath empty = new GPXPath("e", PathType.TRACK);
        perSecond.computeOnePointPerSecond(empty);
        assertEquals(0, empty.size());

        GPXPath one = SyntheticPaths.regular(1, 10, d -> 1);
        one.set(PropertyKeys.time, 0, 10.5);
        perSecond.computeOnePointPerSecond(one);
        assertEquals(1, one.size());
        assertEquals(10.5, one.get(PropertyKeys.time, 0));

        GPXPath still = SyntheticPaths.alongMeridian(new double[] {0, 0, 0}, d -> 1);
        still.set(PropertyKeys.time, 0, 0);
        still.set(PropertyKeys.time, 1, 0);
        still.set(PropertyKeys.time, 2, 3);
        perSecond.computeOnePointPerSecond(still);
        assertEquals(4, still.size());
    }
}
