package io.github.glandais.gpx.elevation.fix;

import static io.github.glandais.gpx.elevation.fix.TestTiles.bilinear;
import static io.github.glandais.gpx.elevation.fix.TestTiles.lat;
import static io.github.glandais.gpx.elevation.fix.TestTiles.lon;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.LocalTileServer.Fault;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TerrariumFixtures.Surface;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MapterhornTileSourceTest {

    private static final int X0 = TerrariumFixtures.X0;
    private static final int Y0 = TerrariumFixtures.Y0;
    private static final double I0 = X0 * 512.0;
    private static final double J0 = Y0 * 512.0;
    /** The corner shared by the four PLANE / PARABOLOID tiles. */
    private static final double CI = (X0 + 1) * 512.0;

    private static final double CJ = (Y0 + 1) * 512.0;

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

    private MapterhornTileSource source(Surface s) {
        return new MapterhornTileSource(TestTiles.config(server, s, cache));
    }

    private static String path(Surface s, int x, int y) {
        return "/" + s.dir() + "/12/" + x + "/" + y + ".webp";
    }

    private Path cached(int x, int y) {
        return cache.resolve("mapterhorn/12/" + x + "/" + y + ".webp");
    }

    @Nested
    class Bilinear {

        /** Points on the shared corner, on the edges between tiles and at pixel centres: exact. */
        @Test
        void planeIsExactOnTileEdgesAndCorners() {
            MapterhornTileSource src = source(Surface.PLANE);
            double[][] points = {
                {CI, CJ}, // the corner shared by the four tiles
                {CI, J0 + 100.3}, // vertical edge between 2100 and 2101
                {CI, CJ + 300.9},
                {I0 + 200.7, CJ}, // horizontal edge between 1460 and 1461
                {CI + 300.1, CJ},
                {CI - 0.5, CJ - 0.5}, // the centre of the corner pixel of 2100/1460
                {CI + 0.5, CJ + 0.5}, // the centre of the first pixel of 2101/1461
                {CI - 0.25, CJ + 0.25}, // four tiles around
                {CI + 0.01, CJ - 0.49},
                {I0 + 10.5, J0 + 20.5}, // a pixel centre
                {I0 + 0.5, J0 + 0.5}, // the first pixel centre, all its neighbours in the tile
                {I0 + 1023.4, J0 + 1023.4}, // near the last pixel centre of the block
                {I0 + 511.999999, J0 + 511.999999},
            };
            for (double[] p : points) {
                double expected = 1000 + 0.25 * (p[0] - 0.5 - I0) + 0.125 * (p[1] - 0.5 - J0);
                assertEquals(expected, src.getElevationM(lat(p[1]), lon(p[0])), 1e-6, "at pixel " + Arrays.toString(p));
            }
        }

        @Test
        void planeIsExactAtRandomPoints() {
            MapterhornTileSource src = source(Surface.PLANE);
            Random random = new Random(42);
            for (int k = 0; k < 20_000; k++) {
                double px = I0 + 0.5 + random.nextDouble() * 1023;
                double py = J0 + 0.5 + random.nextDouble() * 1023;
                double expected = 1000 + 0.25 * (px - 0.5 - I0) + 0.125 * (py - 0.5 - J0);
                assertEquals(expected, src.getElevationM(lat(py), lon(px)), 1e-6);
            }
        }

        /** Half a pixel inside the block the west neighbour (not served) is needed: proof it is read. */
        @Test
        void outerHalfPixelReadsTheNeighbourTile() {
            MapterhornTileSource src = source(Surface.PLANE);
            UncheckedIOException e =
                    assertThrows(UncheckedIOException.class, () -> src.getElevationM(lat(J0 + 100), lon(I0 + 0.25)));
            assertTrue(e.getMessage().contains("12/2099/1460"), e.getMessage());
            assertTrue(e.getMessage().contains("HTTP status 404"), e.getMessage());
        }

        /** Curved surface: exact at pixel centres, bilinear of the centres between, close to the truth. */
        @Test
        void paraboloid() {
            MapterhornTileSource src = source(Surface.PARABOLOID);
            Random random = new Random(7);
            for (int k = 0; k < 5_000; k++) {
                // not the outermost pixels: their centres round-tripped through degrees may need a tile
                // outside the block with a weight of 1e-9
                long i = (long) I0 + 1 + random.nextInt(1022);
                long j = (long) J0 + 1 + random.nextInt(1022);
                assertEquals(Surface.PARABOLOID.pixelM(i, j), src.getElevationM(lat(j + 0.5), lon(i + 0.5)), 1e-6);
            }
            for (int k = 0; k < 5_000; k++) {
                double px = I0 + 0.5 + random.nextDouble() * 1023;
                double py = J0 + 0.5 + random.nextDouble() * 1023;
                double actual = src.getElevationM(lat(py), lon(px));
                assertEquals(bilinear(Surface.PARABOLOID, px, py), actual, 1e-6);
                double dx = px - CI;
                double dy = py - CJ;
                // bilinear error of f = -r²/128 is at most (1/8)·(2/128)·(1 + 1) m
                assertEquals(8000 - (dx * dx + dy * dy) / 128, actual, 2.0 / 512 + 1e-9);
            }
            assertEquals(8000 - 0.5 / 128, src.getElevationM(lat(CJ), lon(CI)), 1e-6, "summit on the shared corner");
        }

        @Test
        void ridgeAcrossTheTileEdge() {
            MapterhornTileSource src = source(Surface.RIDGE);
            double py = J0 + 200.5;
            assertEquals(754, src.getElevationM(lat(py), lon(CI)), 1e-6, "crest, between two tiles");
            assertEquals(753.2, src.getElevationM(lat(py), lon(CI + 0.7)), 1e-6);
            assertEquals(753.2, src.getElevationM(lat(py), lon(CI - 0.7)), 1e-6);
            assertEquals(500 + 256 - 4 * 10.5, src.getElevationM(lat(py), lon(CI - 10.5)), 1e-6);
            assertEquals(500, src.getElevationM(lat(py), lon(CI + 200)), 1e-6);
            for (double dx = -70; dx <= 70; dx += 0.37) {
                assertEquals(bilinear(Surface.RIDGE, CI + dx, py), src.getElevationM(lat(py), lon(CI + dx)), 1e-6);
            }
        }

        @Test
        void wrapsAcrossTheAntimeridian() {
            MapterhornTileSource src = source(Surface.WRAP);
            double py = J0 + 300.5;
            double wrapI0 = 4095 * 512.0;
            // u: continuous pixel coordinate from the west edge of tile 4095, going east over 180°
            double[][] cases = { // {px, u}
                {TestTiles.W - 0.2, TestTiles.W - 0.2 - wrapI0},
                {TestTiles.W - 0.5, 511.5},
                {0.3, 512.3},
                {0.0, 512.0},
                {0.5, 512.5},
                {TestTiles.W - 100.25, 411.75},
                {300.75, 812.75},
            };
            for (double[] c : cases) {
                double expected = 2000 + 0.5 * (c[1] - 0.5) + 0.25 * (py - 0.5 - J0);
                assertEquals(expected, src.getElevationM(lat(py), lon(c[0])), 1e-6, "px " + c[0]);
            }
            double at180 = src.getElevationM(lat(py), 180.0);
            assertEquals(src.getElevationM(lat(py), -180.0), at180, 1e-9);
            assertEquals(2000 + 0.5 * 511.5 + 0.25 * (py - 0.5 - J0), at180, 1e-6);
            assertEquals(at180, src.getElevationM(lat(py), 540.0), 1e-9, "longitudes are wrapped");
            assertEquals(src.getElevationM(lat(py), lon(0.3)), src.getElevationM(lat(py), lon(0.3) + 360), 1e-6);
        }

        @Test
        void clampsAtThePoles() {
            MapterhornTileSource src = source(Surface.POLES);
            double px = I0 + 100.25;
            double row0 = 3000 + 0.25 * (px - 0.5 - I0);
            double lastRow = row0 + 0.5 * 511;
            for (double latDeg : new double[] {90, 89.5, 85.06, TerrainSampler.MAX_LAT_DEG, lat(0.25), lat(0.5)}) {
                assertEquals(row0, src.getElevationM(latDeg, lon(px)), 1e-6, "lat " + latDeg);
            }
            assertEquals(row0 + 0.5 * 0.25, src.getElevationM(lat(0.75), lon(px)), 1e-6, "between rows 0 and 1");
            for (double latDeg : new double[] {-90, -89.5, -TerrainSampler.MAX_LAT_DEG, lat(TestTiles.W - 0.25)}) {
                assertEquals(lastRow, src.getElevationM(latDeg, lon(px)), 1e-6, "lat " + latDeg);
            }
            // the pole row across the edge between tiles 2100 and 2101
            assertEquals(3000 + 0.25 * (CI - 0.5 - I0), src.getElevationM(90, lon(CI)), 1e-6);
            assertEquals(3000 + 0.25 * (CI - 0.5 - I0) + 0.5 * 511, src.getElevationM(-90, lon(CI)), 1e-6);
        }

        @Test
        void rejectsInvalidCoordinates() {
            MapterhornTileSource src = source(Surface.PLANE);
            assertThrows(IllegalArgumentException.class, () -> src.getElevationM(Double.NaN, 4.6));
            assertThrows(IllegalArgumentException.class, () -> src.getElevationM(90.0001, 4.6));
            assertThrows(IllegalArgumentException.class, () -> src.getElevationM(-91, 4.6));
            assertThrows(IllegalArgumentException.class, () -> src.getElevationM(45, Double.NaN));
            assertThrows(IllegalArgumentException.class, () -> src.getElevationM(45, Double.POSITIVE_INFINITY));
            assertEquals(0, server.totalRequests());
        }
    }

    @Nested
    class Tiles {

        @Test
        void getTileReturnsTheDecodedElevationsAsACopy() {
            MapterhornTileSource src = source(Surface.PARABOLOID);
            float[] tile = src.getTile(12, X0 + 1, Y0);
            assertArrayEquals(TerrariumFixtures.expected(Surface.PARABOLOID, X0 + 1, Y0), tile, 0f);
            tile[0] = -1;
            float[] again = src.getTile(12, X0 + 1, Y0);
            assertNotSame(tile, again);
            assertEquals(TerrariumFixtures.expected(Surface.PARABOLOID, X0 + 1, Y0)[0], again[0], 0f);
            assertEquals(1, server.requestCount(path(Surface.PARABOLOID, X0 + 1, Y0)));
        }

        @Test
        void rejectsOutOfRangeTiles() {
            MapterhornTileSource src = source(Surface.PLANE);
            assertThrows(IllegalArgumentException.class, () -> src.getTile(12, 4096, 0));
            assertThrows(IllegalArgumentException.class, () -> src.getTile(12, 0, -1));
            assertThrows(IllegalArgumentException.class, () -> src.getTile(-1, 0, 0));
            assertThrows(IllegalArgumentException.class, () -> src.getTile(25, 0, 0));
            assertEquals(0, server.totalRequests());
        }

        @Test
        void sendsTheUserAgent() {
            source(Surface.PLANE).getTile(12, X0, Y0);
            assertEquals(List.of("gpx2web-test/1.0"), server.userAgents());
        }

        @Test
        void writesTheDiskCacheLayoutAtomically() throws Exception {
            MapterhornTileSource src = source(Surface.PLANE);
            src.getTile(12, X0, Y0);
            src.getTile(12, X0 + 1, Y0 + 1);
            assertEquals(
                    List.of("mapterhorn/12/2100/1460.webp", "mapterhorn/12/2101/1461.webp"), TestTiles.files(cache));
            assertArrayEquals(TerrariumFixtures.webp(Surface.PLANE, X0, Y0), Files.readAllBytes(cached(X0, Y0)));
            assertEquals(cached(X0, Y0), src.getCacheFile(12, X0, Y0).orElseThrow());
        }

        @Test
        void aSecondSourceWithAFreshMemoryCacheMakesNoRequest() {
            MapterhornTileSource first = source(Surface.PLANE);
            double a = first.getElevationM(lat(CJ), lon(CI));
            int requests = server.totalRequests();
            assertEquals(4, requests);
            MapterhornTileSource second = source(Surface.PLANE);
            assertEquals(a, second.getElevationM(lat(CJ), lon(CI)), 0);
            assertEquals(requests, server.totalRequests());
            assertEquals(0, second.getFetchCount());
        }

        @Test
        void offlineFromAFilledCache() {
            source(Surface.PLANE).getTile(12, X0, Y0);
            server.close();
            MapterhornTileSource offline = new MapterhornTileSource(
                    TestTiles.config(server, Surface.PLANE, cache).withOffline(true));
            assertArrayEquals(TerrariumFixtures.expected(Surface.PLANE, X0, Y0), offline.getTile(12, X0, Y0), 0f);
            assertEquals(1000 + 0.25 * 99.5 + 0.125 * 199.5, offline.getElevationM(lat(J0 + 200), lon(I0 + 100)), 1e-6);
        }

        @Test
        void offlineWithAMissingTileIsAClearError() {
            MapterhornTileSource offline = new MapterhornTileSource(
                    TestTiles.config(server, Surface.PLANE, cache).withOffline(true));
            UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> offline.getTile(12, X0, Y0));
            assertTrue(e.getMessage().contains("12/2100/1460"), e.getMessage());
            assertTrue(e.getMessage().contains("offline"), e.getMessage());
            assertTrue(e.getMessage().contains(server.url(path(Surface.PLANE, X0, Y0))), e.getMessage());
            assertTrue(e.getMessage().contains(cached(X0, Y0).toString()), e.getMessage());
            assertEquals(0, server.totalRequests());
        }

        @Test
        void memoryOnlyWithoutDiskCache() {
            MapterhornTileSource src = new MapterhornTileSource(
                    TestTiles.config(server, Surface.PLANE, cache).withCacheRoot(null));
            src.getTile(12, X0, Y0);
            src.getTile(12, X0, Y0);
            assertEquals(1, server.totalRequests());
            assertEquals(List.of(), TestTiles.files(cache));
            assertTrue(src.getCacheFile(12, X0, Y0).isEmpty());
        }

        @Test
        void theMemoryCacheIsBounded() {
            MapterhornTileSource src = new MapterhornTileSource(TestTiles.config(server, Surface.PLANE, cache)
                    .withCacheRoot(null)
                    .withMemoryCacheTiles(1));
            for (int k = 0; k < 6; k++) {
                float[] t = src.getTile(12, X0 + (k % 2), Y0);
                assertEquals(TerrariumFixtures.expected(Surface.PLANE, X0 + (k % 2), Y0)[5], t[5], 0f);
            }
            assertTrue(server.totalRequests() > 2, "one tile in memory: tiles are fetched again");
        }

        @Test
        void aTileOfTheWrongSizeIsAnError() {
            MapterhornTileSource src = new MapterhornTileSource(
                    TestTiles.config(server, Surface.PLANE, cache).withTileSize(256));
            UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> src.getTile(12, X0, Y0));
            assertTrue(e.getMessage().contains("512×512 px, expected 256×256"), e.getMessage());
            assertEquals(List.of(), TestTiles.files(cache));
        }

        @Test
        void eightThreadsFetchEachTileOnce() throws Exception {
            server.setDelay(Duration.ofMillis(150));
            MapterhornTileSource src = source(Surface.PARABOLOID);
            ExecutorService pool = Executors.newFixedThreadPool(8);
            CountDownLatch start = new CountDownLatch(1);
            try {
                List<Future<float[][]>> futures = new ArrayList<>();
                for (int t = 0; t < 8; t++) {
                    int offset = t;
                    futures.add(pool.submit(() -> {
                        start.await();
                        float[][] tiles = new float[4][];
                        for (int k = 0; k < 4; k++) {
                            int q = (k + offset) % 4;
                            tiles[q] = src.getTile(12, X0 + (q & 1), Y0 + (q >> 1));
                        }
                        return tiles;
                    }));
                }
                start.countDown();
                float[][] first = futures.get(0).get();
                for (Future<float[][]> f : futures) {
                    float[][] tiles = f.get();
                    for (int q = 0; q < 4; q++) {
                        assertArrayEquals(first[q], tiles[q], 0f);
                    }
                }
            } finally {
                pool.shutdownNow();
            }
            for (int q = 0; q < 4; q++) {
                assertEquals(1, server.requestCount(path(Surface.PARABOLOID, X0 + (q & 1), Y0 + (q >> 1))));
            }
            assertEquals(4, server.totalRequests());
            assertEquals(4, src.getFetchCount());
        }
    }

    @Nested
    class Faults {

        private UncheckedIOException fails(MapterhornTileSource src, int x, int y) {
            UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> src.getTile(12, x, y));
            String msg = e.getMessage();
            assertTrue(msg.contains("12/" + x + "/" + y), msg);
            assertTrue(msg.contains(src.getConfig().tileUrl(12, x, y)), msg);
            return e;
        }

        private void assertNothingCached() {
            List<String> files = TestTiles.files(cache);
            assertEquals(List.of(), files, "no tile and no temporary file in the cache");
        }

        @Test
        void notFound() {
            MapterhornTileSource src = source(Surface.PLANE);
            assertTrue(fails(src, 7, 7).getMessage().contains("HTTP status 404"));
            assertNothingCached();
        }

        @Test
        void serverError() {
            server.setFault(path(Surface.PLANE, X0, Y0), Fault.status(500));
            MapterhornTileSource src = source(Surface.PLANE);
            assertTrue(fails(src, X0, Y0).getMessage().contains("HTTP status 500"));
            assertNothingCached();
        }

        @Test
        void aFailureIsNotCachedTheNextRequestTriesAgain() {
            // 500, not 503: a 503 is retried (HttpTileFetcherTest)
            server.setFault(path(Surface.PLANE, X0, Y0), Fault.status(500));
            MapterhornTileSource src = source(Surface.PLANE);
            fails(src, X0, Y0);
            server.setFault(path(Surface.PLANE, X0, Y0), null);
            assertArrayEquals(TerrariumFixtures.expected(Surface.PLANE, X0, Y0), src.getTile(12, X0, Y0), 0f);
            assertEquals(2, server.requestCount(path(Surface.PLANE, X0, Y0)));
            assertTrue(Files.exists(cached(X0, Y0)));
        }

        @Test
        void stallingServerTimesOut() {
            server.setFault(path(Surface.PLANE, X0, Y0), Fault.stall(Duration.ofSeconds(20)));
            MapterhornTileSource src = new MapterhornTileSource(TestTiles.config(server, Surface.PLANE, cache)
                    .withConnectTimeout(Duration.ofMillis(200))
                    .withReadTimeout(Duration.ofMillis(300)));
            long t0 = System.nanoTime();
            UncheckedIOException e = fails(src, X0, Y0);
            assertTrue(e.getMessage().contains("timed out"), e.getMessage());
            assertTrue(System.nanoTime() - t0 < 10_000_000_000L, "gave up long before the server answered");
            assertNothingCached();
        }

        @Test
        void connectionDroppedMidBody() {
            server.setFault(path(Surface.PARABOLOID, X0, Y0), Fault.truncate(1000));
            MapterhornTileSource src = source(Surface.PARABOLOID);
            fails(src, X0, Y0);
            assertNothingCached();
        }

        @Test
        void truncatedBody() {
            byte[] webp = TerrariumFixtures.webp(Surface.PARABOLOID, X0, Y0);
            server.setFault(path(Surface.PARABOLOID, X0, Y0), Fault.body(Arrays.copyOf(webp, webp.length / 2)));
            MapterhornTileSource src = source(Surface.PARABOLOID);
            assertTrue(fails(src, X0, Y0).getMessage().contains("undecodable"));
            assertNothingCached();
        }

        @Test
        void garbageBody() {
            server.setFault(
                    path(Surface.PLANE, X0, Y0),
                    Fault.body("<html>rate limited</html>".getBytes(StandardCharsets.UTF_8)));
            MapterhornTileSource src = source(Surface.PLANE);
            assertTrue(fails(src, X0, Y0).getMessage().contains("not a WebP or PNG image"));
            byte[] fake = new byte[4000];
            new Random(1).nextBytes(fake);
            System.arraycopy("RIFF\0\0\0\0WEBPVP8L".getBytes(StandardCharsets.US_ASCII), 0, fake, 0, 16);
            server.setFault(path(Surface.PLANE, X0, Y0), Fault.body(fake));
            assertTrue(fails(src, X0, Y0).getMessage().contains("undecodable"));
            server.setFault(path(Surface.PLANE, X0, Y0), Fault.body(new byte[0]));
            fails(src, X0, Y0);
            assertNothingCached();
        }

        @Test
        void serverGoneMidRun() {
            MapterhornTileSource src = source(Surface.PLANE);
            float[] first = src.getTile(12, X0, Y0);
            server.close();
            UncheckedIOException e = fails(src, X0 + 1, Y0);
            assertTrue(
                    e.getMessage().contains("ConnectException")
                            || e.getMessage().contains("onnect"),
                    e.getMessage());
            assertArrayEquals(first, src.getTile(12, X0, Y0), 0f);
            assertEquals(List.of("mapterhorn/12/2100/1460.webp"), TestTiles.files(cache));
        }

        @Test
        void connectionRefused() throws Exception {
            int port;
            try (java.net.ServerSocket s = new java.net.ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
                port = s.getLocalPort();
            }
            MapterhornTileSource src = new MapterhornTileSource(TestTiles.config(server, Surface.PLANE, cache)
                    .withTileUrlTemplate("http://127.0.0.1:" + port + "/{z}/{x}/{y}.webp"));
            fails(src, X0, Y0);
            assertNothingCached();
        }

        @Test
        void aCorruptCachedFileIsFetchedAgain() throws Exception {
            Files.createDirectories(cached(X0, Y0).getParent());
            Files.write(cached(X0, Y0), "not a tile".getBytes(StandardCharsets.UTF_8));
            MapterhornTileSource src = source(Surface.PLANE);
            assertArrayEquals(TerrariumFixtures.expected(Surface.PLANE, X0, Y0), src.getTile(12, X0, Y0), 0f);
            assertEquals(1, server.totalRequests());
            assertArrayEquals(TerrariumFixtures.webp(Surface.PLANE, X0, Y0), Files.readAllBytes(cached(X0, Y0)));
        }

        @Test
        void aCorruptCachedFileIsFetchedOnceThenReported() throws Exception {
            byte[] webp = TerrariumFixtures.webp(Surface.PARABOLOID, X0, Y0);
            Files.createDirectories(cached(X0, Y0).getParent());
            Files.write(cached(X0, Y0), Arrays.copyOf(webp, webp.length - 5000));
            server.setFault(path(Surface.PARABOLOID, X0, Y0), Fault.body(Arrays.copyOf(webp, 3000)));
            MapterhornTileSource src = source(Surface.PARABOLOID);
            UncheckedIOException e = fails(src, X0, Y0);
            assertTrue(e.getMessage().contains("corrupt"), e.getMessage());
            assertEquals(1, server.totalRequests());
            assertNothingCached();
        }

        @Test
        void aCorruptCachedFileOffline() throws Exception {
            Files.createDirectories(cached(X0, Y0).getParent());
            Files.write(cached(X0, Y0), new byte[] {1, 2, 3});
            MapterhornTileSource src = new MapterhornTileSource(
                    TestTiles.config(server, Surface.PLANE, cache).withOffline(true));
            UncheckedIOException e = fails(src, X0, Y0);
            assertTrue(e.getMessage().contains("corrupt") && e.getMessage().contains("offline"), e.getMessage());
            assertEquals(0, server.totalRequests());
            assertNothingCached();
        }

        /** Recovery: the tile is used from memory, the cache folder is left as it was. */
        @Test
        void aReadOnlyCacheFolder() throws Exception {
            Path root = cache.resolve("ro");
            Files.createDirectories(root);
            Files.setPosixFilePermissions(root, PosixFilePermissions.fromString("r-xr-xr-x"));
            try {
                assumeFalse(
                        Files.isWritable(root),
                        "running as root: permissions do not stop writes, test skipped "
                                + "(aCacheFolderBlockedByAFile covers the same recovery)");
                MapterhornTileSource src = new MapterhornTileSource(TestTiles.config(server, Surface.PLANE, root));
                assertArrayEquals(TerrariumFixtures.expected(Surface.PLANE, X0, Y0), src.getTile(12, X0, Y0), 0f);
                assertEquals(List.of(), TestTiles.files(root));
            } finally {
                Files.setPosixFilePermissions(root, PosixFilePermissions.fromString("rwxr-xr-x"));
            }
        }

        /** Recovery when the cache folder cannot be created (a file stands where it should be). */
        @Test
        void aCacheFolderBlockedByAFile() throws Exception {
            Files.write(cache.resolve("mapterhorn"), new byte[] {42});
            MapterhornTileSource src = source(Surface.PLANE);
            assertArrayEquals(TerrariumFixtures.expected(Surface.PLANE, X0, Y0), src.getTile(12, X0, Y0), 0f);
            assertEquals(List.of("mapterhorn"), TestTiles.files(cache));
            assertArrayEquals(new byte[] {42}, Files.readAllBytes(cache.resolve("mapterhorn")));
            assertFalse(Files.isDirectory(cache.resolve("mapterhorn")));
        }
    }
}
