package io.github.glandais.gpx.elevation.fix;

import static io.github.glandais.gpx.elevation.fix.TestTiles.lat;
import static io.github.glandais.gpx.elevation.fix.TestTiles.lon;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TerrariumFixtures.Surface;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class GPXElevationFixerTest {

    private static final double I0 = TerrariumFixtures.X0 * 512.0;
    private static final double J0 = TerrariumFixtures.Y0 * 512.0;
    private static final double CI = I0 + 512;
    private static final ElevationFixOptions NO_SMOOTH =
            ElevationFixOptions.defaults().withSmooth(false);

    private LocalTileServer server;

    @TempDir
    Path cache;

    @BeforeEach
    void startServer() {
        server = TestTiles.serverWithFixtures();
    }

    @AfterEach
    void stopServer() {
        server.close();
    }

    private GPXElevationFixer fixer(Surface s, ElevationFixOptions options) {
        return new GPXElevationFixer(TestTiles.config(server, s, cache), options);
    }

    /** A path through global pixel positions {px, py}, elevation 1 m everywhere (to be replaced). */
    private static GPXPath path(double[][] pixels) {
        GPXPath path = new GPXPath("test", PathType.TRACK);
        for (double[] p : pixels) {
            int i = path.addPoint(lat(p[1]), lon(p[0]));
            path.set(PropertyKeys.ele, i, 1.0);
        }
        path.computeArrays();
        return path;
    }

    /** A random walk of n points inside the 2 × 2 block of fixture tiles. */
    private static GPXPath walk(long seed, int n) {
        Random random = new Random(seed);
        double[][] px = new double[n][];
        double x = I0 + 200 + random.nextInt(600);
        double y = J0 + 200 + random.nextInt(600);
        for (int i = 0; i < n; i++) {
            x = Math.max(I0 + 2, Math.min(I0 + 1022, x + random.nextGaussian() * 3));
            y = Math.max(J0 + 2, Math.min(J0 + 1022, y + random.nextGaussian() * 3));
            px[i] = new double[] {x, y};
        }
        return path(px);
    }

    @Test
    void setsEveryPointFromTheTerrainAndRecomputesGrades() {
        GPXPath path = walk(1, 2000);
        fixer(Surface.PLANE, NO_SMOOTH).fixElevation(path);
        assertEquals(2000, path.size());
        double[] dist = path.values(PropertyKeys.dist);
        for (int i = 0; i < path.size(); i++) {
            double px = (path.get(PropertyKeys.lon, i) + 180) / 360 * TestTiles.W;
            double s = Math.sin(Math.toRadians(path.get(PropertyKeys.lat, i)));
            double py = (0.5 - Math.log((1 + s) / (1 - s)) / (4 * Math.PI)) * TestTiles.W;
            assertEquals(1000 + 0.25 * (px - 0.5 - I0) + 0.125 * (py - 0.5 - J0), path.get(PropertyKeys.ele, i), 1e-6);
        }
        int i = 10;
        double expectedGrade =
                (path.get(PropertyKeys.ele, i + 1) - path.get(PropertyKeys.ele, i)) / (dist[i + 1] - dist[i]);
        assertEquals(expectedGrade, path.get(PropertyKeys.grade, i), 1e-9, "grades follow the new profile");
    }

    @Test
    void smoothsOver150MetresByDefault() {
        GPXPath smoothed = walk(2, 1500);
        GPXPath raw = smoothed.copy();
        fixer(Surface.PARABOLOID, ElevationFixOptions.defaults()).fixElevation(smoothed);
        fixer(Surface.PARABOLOID, NO_SMOOTH).fixElevation(raw);
        new SmoothService().smoothEle(raw, 150);
        assertArrayEquals(raw.values(PropertyKeys.ele), smoothed.values(PropertyKeys.ele), 1e-9);
        assertArrayEquals(raw.values(PropertyKeys.grade), smoothed.values(PropertyKeys.grade), 1e-9);
    }

    @Test
    void smoothingFlattensTheRidgeCrest() {
        double[][] px = new double[401][];
        for (int k = 0; k <= 400; k++) {
            px[k] = new double[] {CI - 200 + k, J0 + 250};
        }
        GPXPath raw = path(px);
        GPXPath smoothed = raw.copy();
        fixer(Surface.RIDGE, NO_SMOOTH).fixElevation(raw);
        fixer(Surface.RIDGE, ElevationFixOptions.defaults()).fixElevation(smoothed);
        double rawMax = max(raw.values(PropertyKeys.ele));
        double smoothMax = max(smoothed.values(PropertyKeys.ele));
        assertEquals(754, rawMax, 1e-6);
        assertTrue(smoothMax < rawMax - 5 && smoothMax > 700, "smoothed crest " + smoothMax);
    }

    /** Two points on either side of the ridge: the straight segment crosses it only when densified. */
    @Test
    void densificationFollowsARidgeBetweenDistantPoints() {
        GPXPath sparse = path(new double[][] {{CI - 150, J0 + 250}, {CI + 150, J0 + 250}});
        GPXPath dense = sparse.copy();
        fixer(Surface.RIDGE, NO_SMOOTH).fixElevation(sparse);
        assertEquals(2, sparse.size());
        assertEquals(500, max(sparse.values(PropertyKeys.ele)), 1e-6, "the crest is missed");

        double lengthM = dense.getTotalDistanceM();
        fixer(Surface.RIDGE, NO_SMOOTH.withDensifyMaxStepM(10)).fixElevation(dense);
        assertEquals((int) Math.ceil(lengthM / 10) + 1, dense.size());
        double[] dist = dense.values(PropertyKeys.dist);
        for (int i = 1; i < dist.length; i++) {
            assertTrue(dist[i] - dist[i - 1] <= 10 + 1e-6);
        }
        assertEquals(lengthM, dense.getTotalDistanceM(), 1e-3);
        assertEquals(sparse.get(PropertyKeys.lat, 1), dense.get(PropertyKeys.lat, dense.size() - 1), 0);
        // 10 m steps are under a pixel (13.3 m here): the crest is found to within a pixel's slope
        assertTrue(max(dense.values(PropertyKeys.ele)) > 750, "crest " + max(dense.values(PropertyKeys.ele)));
    }

    @Test
    void densificationKeepsSegmentBreaks() {
        GPXPath path = path(new double[][] {{I0 + 100, J0 + 100}, {I0 + 110, J0 + 100}, {I0 + 200, J0 + 100}});
        path.setSegment(2, 1);
        GPXElevationFixer.densify(path, 20);
        // 10 px ≈ 133 m → 7 steps of ≤ 20 m in segment 0; nothing across the break
        assertEquals(8 + 1, path.size());
        assertEquals(2, path.getSegmentCount());
        assertEquals(1, path.getSegment(path.size() - 1));
        assertEquals(0, path.getSegment(path.size() - 2));
    }

    @Test
    void emptyAndSinglePointPaths() {
        GPXElevationFixer fixer = fixer(Surface.PLANE, ElevationFixOptions.defaults());
        GPXPath empty = new GPXPath("empty", PathType.ROUTE);
        fixer.fixElevation(empty);
        assertEquals(0, empty.size());
        assertEquals(0, server.totalRequests());
        GPXPath one = path(new double[][] {{I0 + 100.5, J0 + 100.5}});
        fixer.fixElevation(one);
        assertEquals(1000 + 25 + 12.5, one.get(PropertyKeys.ele, 0), 1e-6);
    }

    @Test
    void aMissingTileFailsAndLeavesTheElevationsUnchanged() {
        GPXPath path = path(new double[][] {{I0 + 100, J0 + 100}, {I0 + 300, J0 + 300}, {I0 - 300, J0 + 300}});
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> fixer(Surface.PLANE, NO_SMOOTH)
                .fixElevation(path));
        assertTrue(e.getMessage().contains("12/2099/1460") && e.getMessage().contains("404"), e.getMessage());
        assertArrayEquals(new double[] {1, 1, 1}, path.values(PropertyKeys.ele), 0, "never a silent 0 m");
    }

    @Test
    void anInvalidPointIsNamed() {
        GPXPath path = path(new double[][] {{I0 + 100, J0 + 100}});
        path.addPoint(Double.NaN, 4.6);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> fixer(Surface.PLANE, NO_SMOOTH)
                .fixElevation(path));
        assertTrue(e.getMessage().contains("point 1"), e.getMessage());
    }

    @Test
    void eightThreadsOverTheSameTilesFetchEachTileOnceAndAgree() throws Exception {
        server.setDelay(Duration.ofMillis(100));
        GPXElevationFixer fixer = fixer(Surface.PARABOLOID, ElevationFixOptions.defaults());
        GPXPath template = walk(3, 3000);
        ExecutorService pool = Executors.newFixedThreadPool(8);
        CountDownLatch start = new CountDownLatch(1);
        List<Future<GPXPath>> futures = new ArrayList<>();
        try {
            for (int t = 0; t < 8; t++) {
                GPXPath copy = template.copy();
                futures.add(pool.submit(() -> {
                    start.await();
                    fixer.fixElevation(copy);
                    return copy;
                }));
            }
            start.countDown();
            double[] first = futures.get(0).get().values(PropertyKeys.ele);
            for (Future<GPXPath> f : futures) {
                assertArrayEquals(first, f.get().values(PropertyKeys.ele), 0);
            }
        } finally {
            pool.shutdownNow();
        }
        assertTrue(server.totalRequests() > 0);
        server.requestCounts().forEach((p, n) -> assertEquals(1, n, p + " fetched " + n + " times"));
        assertEquals(server.totalRequests(), fixer.getTileSource().getFetchCount());
    }

    @Test
    void fixesEveryPathOfADocumentInParallel() {
        List<GPXPath> paths = List.of(walk(10, 800), walk(11, 900), walk(12, 700), walk(13, 10));
        double wpx = I0 + 300.5;
        double wpy = J0 + 700.5;
        GPX gpx = new GPX("doc", new ArrayList<>(), List.of(new GPXWaypoint("wpt", lat(wpy), lon(wpx))));
        List<GPXPath> expected = new ArrayList<>();
        for (GPXPath p : paths) {
            gpx.getPaths().add(p.copy());
            GPXPath e = p.copy();
            fixer(Surface.PARABOLOID, ElevationFixOptions.defaults()).fixElevation(e);
            expected.add(e);
        }
        fixer(Surface.PARABOLOID, ElevationFixOptions.defaults()).fixElevation(gpx);
        for (int k = 0; k < paths.size(); k++) {
            assertArrayEquals(
                    expected.get(k).values(PropertyKeys.ele),
                    gpx.getPaths().get(k).values(PropertyKeys.ele),
                    0);
        }
        assertEquals(1, gpx.getWaypoints().size());
        GPXWaypoint w = gpx.getWaypoints().get(0);
        assertEquals("wpt", w.name());
        assertEquals(
                TestTiles.bilinear(Surface.PARABOLOID, wpx, wpy),
                w.eleM(),
                1e-6,
                "waypoints get the terrain, unsmoothed");
    }

    @Test
    void aFailingPathInADocumentIsReported() {
        GPX gpx = new GPX(
                "doc", List.of(walk(20, 100), path(new double[][] {{I0 - 300, J0 + 300}}), walk(21, 100)), List.of());
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> fixer(Surface.PLANE, NO_SMOOTH)
                .fixElevation(gpx));
        assertTrue(e.getMessage().contains("12/2099/1460"), e.getMessage());
    }

    @Test
    void aSecondFixerReadsTheDiskCacheAndOfflineWorks() {
        GPXPath a = walk(30, 1000);
        GPXPath b = a.copy();
        GPXPath c = a.copy();
        fixer(Surface.PARABOLOID, ElevationFixOptions.defaults()).fixElevation(a);
        int requests = server.totalRequests();
        GPXElevationFixer second = fixer(Surface.PARABOLOID, ElevationFixOptions.defaults());
        second.fixElevation(b);
        assertEquals(requests, server.totalRequests(), "no HTTP request with a filled disk cache");
        assertEquals(0, second.getTileSource().getFetchCount());
        server.close();
        new GPXElevationFixer(
                        TestTiles.config(server, Surface.PARABOLOID, cache).withOffline(true),
                        ElevationFixOptions.defaults())
                .fixElevation(c);
        assertArrayEquals(a.values(PropertyKeys.ele), b.values(PropertyKeys.ele), 0);
        assertArrayEquals(a.values(PropertyKeys.ele), c.values(PropertyKeys.ele), 0);
    }

    @Test
    void fixersCanShareOneTileSource() {
        MapterhornTileSource source = new MapterhornTileSource(TestTiles.config(server, Surface.PLANE, cache));
        GPXElevationFixer smooth = new GPXElevationFixer(source, ElevationFixOptions.defaults());
        GPXElevationFixer raw = new GPXElevationFixer(source, NO_SMOOTH);
        smooth.fixElevation(walk(40, 300));
        int requests = server.totalRequests();
        raw.fixElevation(walk(40, 300));
        assertEquals(requests, server.totalRequests());
        assertEquals(source, raw.getTileSource());
    }

    private static double max(double[] v) {
        double m = Double.NEGATIVE_INFINITY;
        for (double x : v) {
            m = Math.max(m, x);
        }
        return m;
    }
}
