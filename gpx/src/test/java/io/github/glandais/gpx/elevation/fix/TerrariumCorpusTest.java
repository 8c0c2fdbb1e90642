package io.github.glandais.gpx.elevation.fix;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TestData;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The real Terrarium tiles of the corpus ({@code tiles/}, 256 px PNG), served by a local server as
 * PNG and, converted at run time with {@code cwebp -lossless -exact}, as WebP; expected values from
 * EXPECTED.md §6.
 */
class TerrariumCorpusTest {

    private LocalTileServer server;

    @TempDir
    Path dir;

    @BeforeEach
    void start() {
        server = LocalTileServer.start();
    }

    @AfterEach
    void stop() {
        server.close();
    }

    private MapterhornTileSource source(String template, int zoom) {
        return new MapterhornTileSource(MapterhornConfig.defaults()
                .withTileUrlTemplate(server.url(template))
                .withZoom(zoom)
                .withTileSize(256)
                .withCacheRoot(dir.resolve("cache"))
                .withReadTimeout(Duration.ofSeconds(10)));
    }

    private static double min(float[] t) {
        double m = Double.POSITIVE_INFINITY;
        for (float v : t) {
            m = Math.min(m, v);
        }
        return m;
    }

    private static double max(float[] t) {
        double m = Double.NEGATIVE_INFINITY;
        for (float v : t) {
            m = Math.max(m, v);
        }
        return m;
    }

    private static double round1(double v) {
        return Math.round(v * 10) / 10.0;
    }

    @Test
    void tile12_646_1400AsPng() throws Exception {
        server.put("/png/12/646/1400.png", Files.readAllBytes(TestData.file("tiles/terrarium_12_646_1400.png")));
        MapterhornTileSource src = source("/png/{z}/{x}/{y}.png", 12);
        float[] t = src.getTile(12, 646, 1400);
        assertEquals(256 * 256, t.length);
        assertEquals(-3.6, round1(min(t)), 0);
        assertEquals(1062.2, round1(max(t)), 0);
        assertEquals(1049.0, round1(t[0]), 0);
        assertEquals(438.54, t[128 * 256 + 128], 0.005);
        // the pixel's centre, looked up by coordinates at zoom 12 with 256 px tiles
        double worldPx = 256.0 * 4096;
        double px = 646 * 256 + 128.5;
        double py = 1400 * 256 + 128.5;
        double lon = px / worldPx * 360 - 180;
        double lat = Math.toDegrees(Math.atan(Math.sinh(Math.PI * (1 - 2 * py / worldPx))));
        assertEquals(t[128 * 256 + 128], src.getElevationM(lat, lon), 1e-6);
    }

    @Test
    void tile8_45_99AsPng() throws Exception {
        server.put("/png/8/45/99.png", Files.readAllBytes(TestData.file("tiles/terrarium_8_45_99.png")));
        float[] t = source("/png/{z}/{x}/{y}.png", 8).getTile(8, 45, 99);
        assertEquals(734, min(t), 0.05);
        assertEquals(2795, max(t), 0.05);
        assertEquals(1672, t[0], 0.05);
        assertEquals(1403, t[128 * 256 + 128], 0.05);
    }

    @Test
    void loadersGlTerrarium() throws Exception {
        server.put("/png/0/0/0.png", Files.readAllBytes(TestData.file("tiles/loadersgl_terrarium.png")));
        float[] t = source("/png/{z}/{x}/{y}.png", 0).getTile(0, 0, 0);
        assertEquals(852.1, round1(min(t)), 0);
        assertEquals(2475.1, round1(max(t)), 0);
    }

    /** The same tiles converted to lossless WebP decode to exactly the same elevations. */
    @Test
    void convertedToLosslessWebPDecodeIdentically() throws Exception {
        assumeTrue(
                TerrariumFixtures.cwebpAvailable(),
                "cwebp not installed (Debian package webp): WebP corpus test skipped");
        String[][] tiles = {
            {"terrarium_12_646_1400.png", "12", "646", "1400"}, {"terrarium_8_45_99.png", "8", "45", "99"}
        };
        for (String[] tile : tiles) {
            Path png = TestData.file("tiles/" + tile[0]);
            Path webp = dir.resolve(tile[0] + ".webp");
            TerrariumFixtures.cwebp(png, webp);
            String name = "/" + tile[1] + "/" + tile[2] + "/" + tile[3];
            server.put("/png" + name + ".png", Files.readAllBytes(png));
            server.put("/webp" + name + ".webp", Files.readAllBytes(webp));
            int z = Integer.parseInt(tile[1]);
            int x = Integer.parseInt(tile[2]);
            int y = Integer.parseInt(tile[3]);
            float[] fromPng = new MapterhornTileSource(
                            source("/png/{z}/{x}/{y}.png", z).getConfig().withCacheRoot(null))
                    .getTile(z, x, y);
            float[] fromWebp = new MapterhornTileSource(
                            source("/webp/{z}/{x}/{y}.webp", z).getConfig().withCacheRoot(null))
                    .getTile(z, x, y);
            assertArrayEquals(fromPng, fromWebp, 0f, tile[0]);
        }
    }
}
