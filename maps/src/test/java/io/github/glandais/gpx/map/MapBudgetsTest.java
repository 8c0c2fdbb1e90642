package io.github.glandais.gpx.map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.map.mercator.MapFrame;
import io.github.glandais.gpx.map.tile.TileServerConfig;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.LocalTileServer.Fault;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** Pixel budgets, map deadlines against a dripping server, PNG on a full disk. */
class MapBudgetsTest {

    private LocalTileServer server;

    @BeforeEach
    void start() {
        server = LocalTileServer.start();
    }

    @AfterEach
    void stop() {
        server.close();
    }

    private TileServerConfig config(String path) {
        return TileServerConfig.openStreetMap()
                .withUrlTemplate(server.url(path), List.of())
                .withUserAgent("budgets-test/1")
                .withTimeouts(Duration.ofSeconds(2), Duration.ofSeconds(60))
                .withParallelism(2);
    }

    @Test
    void aMapPastThePixelBudgetFailsInOneLineBeforeAnyFetch() {
        TileMapProducer producer = new TileMapProducer(config("/osm/{z}/{x}/{y}.png"));
        MapFrame frame = new MapFrame(12, 2100 * 256L, 1460 * 256L, 8192, 8192);
        LimitExceededException e = assertThrows(
                LimitExceededException.class, () -> producer.render(new GPX(), frame, TrackStyle.defaults()));
        assertEquals(
                "map of 8192 × 8192 px: 67 108 864 pixels, more than the limit of 16 777 216"
                        + " (PixelBudget.MAP_MAX_PIXELS; lower --width/--height or --max-size)",
                e.getMessage());
        assertEquals(0, server.totalRequests());
    }

    @Test
    void anElevationMapPastThePixelBudgetFailsBeforeAnyTile() {
        int[] calls = {0};
        ElevationMapProducer producer = new ElevationMapProducer(
                (z, x, y) -> {
                    calls[0]++;
                    return new float[512 * 512];
                },
                512,
                12,
                "",
                2);
        MapFrame frame = new MapFrame(18, 134_000L * 256, 93_000L * 256, 4096, 4096);
        LimitExceededException e = assertThrows(LimitExceededException.class, () -> producer.render(new GPX(), frame));
        assertTrue(
                e.getMessage()
                        .startsWith("elevation map of 4096 × 4096 px: 16 777 216 pixels, more than"
                                + " the limit of 4 194 304 (PixelBudget.ELEVATION_MAP_MAX_PIXELS"),
                e.getMessage());
        assertEquals(0, calls[0]);
    }

    @Test
    void anElevationMapNeedingTooManyTerrainTilesFails() {
        // 4096 px terrain tiles: one of them is 16.7 M terrain pixels (64 MiB decoded)
        int[] calls = {0};
        ElevationMapProducer producer = new ElevationMapProducer(
                (z, x, y) -> {
                    calls[0]++;
                    return new float[1];
                },
                4096,
                10,
                "",
                2);
        MapFrame frame = new MapFrame(14, 4_000L * 256, 3_000L * 256, 1024, 1024);
        LimitExceededException e = assertThrows(LimitExceededException.class, () -> producer.render(new GPX(), frame));
        assertTrue(e.getMessage().contains("(PixelBudget.ELEVATION_MAP_MAX_TERRAIN_PIXELS"), e.getMessage());
        assertTrue(e.getMessage().startsWith("elevation map at zoom 14: "), e.getMessage());
        assertEquals(0, calls[0]);
    }

    @Test
    void aProfilePastThePixelBudgetIsRefused() {
        LimitExceededException e =
                assertThrows(LimitExceededException.class, () -> new ElevationProfileProducer(16_384, 16_384));
        assertEquals(
                "profile of 16384 × 16384 px: 268 435 456 pixels, more than the limit of 16 777 216"
                        + " (PixelBudget.PROFILE_MAX_PIXELS; lower --width/--height)",
                e.getMessage());
        new ElevationProfileProducer(4096, 4096);
    }

    /** 6 tiles, each dripping one byte every 200 ms: the map's deadline ends it, not 6 × 60 s. */
    @Test
    void theMapDeadlineBoundsADrippingServer() {
        server.setDefaultFault(Fault.drip(Duration.ofMillis(200)));
        TileMapProducer producer =
                new TileMapProducer(config("/drip/{z}/{x}/{y}.png").withMapDeadline(Duration.ofSeconds(2)));
        MapFrame frame = new MapFrame(11, 1053 * 256L, 742 * 256L, 768, 512);
        long t0 = System.nanoTime();
        MapImage map = producer.render(new GPX(), frame, TrackStyle.defaults());
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertTrue(ms < 6_000, "took " + ms + " ms");
        assertEquals(6, map.failedTiles().size(), map.failedTiles().toString());
        for (FailedTile t : map.failedTiles()) {
            assertTrue(t.reason().contains("the deadline of 2 s for the map passed"), t.reason());
        }
    }

    @Test
    void theElevationMapDeadlineBoundsSlowTiles() {
        ElevationMapProducer producer = new ElevationMapProducer(
                (z, x, y) -> {
                    try {
                        Thread.sleep(30_000);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                    return new float[512 * 512];
                },
                512,
                12,
                "",
                2,
                Duration.ofMillis(800));
        MapFrame frame = new MapFrame(13, 4200L * 512 - 256, 2920L * 512 - 256, 512, 512);
        long t0 = System.nanoTime();
        MapImage map = producer.render(new GPX(), frame);
        assertTrue(System.nanoTime() - t0 < 5_000_000_000L);
        assertEquals(4, map.failedTiles().size(), map.failedTiles().toString());
        assertTrue(
                map.failedTiles().get(0).reason().contains("the deadline of 800 ms for the elevation map passed"),
                map.failedTiles().toString());
    }

    @Test
    void aFullDiskGivesNoSpaceLeftOnDeviceInOneException() {
        BufferedImage image = new BufferedImage(300, 200, BufferedImage.TYPE_INT_RGB);
        OutputStream full = new OutputStream() {
            @Override
            public void write(int b) throws IOException {
                throw new IOException("No space left on device");
            }

            @Override
            public void write(byte[] b, int off, int len) throws IOException {
                throw new IOException("No space left on device");
            }
        };
        IOException e = assertThrows(IOException.class, () -> Png.write(image, full));
        assertEquals("No space left on device", e.getMessage());
    }

    @Test
    void pngBytesAreAReadablePng() throws IOException {
        BufferedImage image = new BufferedImage(300, 200, BufferedImage.TYPE_INT_RGB);
        image.setRGB(10, 10, 0x123456);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        Png.write(image, out);
        BufferedImage back = javax.imageio.ImageIO.read(new java.io.ByteArrayInputStream(out.toByteArray()));
        assertEquals(0x123456, back.getRGB(10, 10) & 0xFFFFFF);
        assertEquals(300, back.getWidth());
    }
}
