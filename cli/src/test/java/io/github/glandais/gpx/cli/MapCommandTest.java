package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.testsupport.LocalTileServer;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code map} against a local tile server answering every tile with the same generated PNG. */
class MapCommandTest {

    @TempDir
    Path dir;

    LocalTileServer server;

    @BeforeEach
    void start() {
        server = LocalTileServer.start();
        server.setDefaultFault(LocalTileServer.Fault.body(MapCommandsFixtures.tile(0x33AA55)));
    }

    @AfterEach
    void stop() {
        server.close();
    }

    String template() {
        return server.url("/osm/{z}/{x}/{y}.png");
    }

    @Test
    void drawsTheTrackOverTheTilesAtTheAskedSize() throws IOException {
        Path gpx = MapCommandsFixtures.climbGpx(dir);
        Path png = dir.resolve("out.png");
        CliRun r = CliRun.of(
                "map",
                gpx.toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.resolve("cache").toString(),
                "--width",
                "400",
                "--height",
                "300",
                "--user-agent",
                "cli-test/1");
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(r.out().contains("400x300 px"), r.out());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(400, img.getWidth());
        assertEquals(300, img.getHeight());
        assertEquals(0x33AA55, img.getRGB(5, 5) & 0xFFFFFF);
        assertTrue(server.totalRequests() > 0);
        assertTrue(
                server.userAgents().stream().allMatch("cli-test/1"::equals),
                server.userAgents().toString());

        // the cache serves a second run offline
        int requests = server.totalRequests();
        CliRun offline = CliRun.of(
                "map",
                gpx.toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.resolve("cache").toString(),
                "--width",
                "400",
                "--height",
                "300",
                "--offline");
        assertEquals(0, offline.exitCode(), offline.err());
        assertEquals(requests, server.totalRequests());
        assertEquals("", offline.err());
    }

    @Test
    void fixedZoomAndMaximumSize() throws IOException {
        Path gpx = MapCommandsFixtures.climbGpx(dir);
        Path png = dir.resolve("z.png");
        CliRun r = CliRun.of(
                "map",
                gpx.toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.resolve("cache").toString(),
                "--zoom",
                "12");
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(r.out().contains("zoom 12"), r.out());
        CliRun small = CliRun.of(
                "map",
                gpx.toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.resolve("cache").toString(),
                "--max-size",
                "300");
        assertEquals(0, small.exitCode(), small.err());
        BufferedImage img = ImageIO.read(png.toFile());
        assertTrue(img.getWidth() <= 300 && img.getHeight() <= 300);
    }

    @Test
    void missingTilesAreWarnedAboutAndTheMapIsStillWritten() throws IOException {
        server.setDefaultFault(LocalTileServer.Fault.status(404));
        Path png = dir.resolve("gaps.png");
        CliRun r = CliRun.of(
                "map",
                MapCommandsFixtures.climbGpx(dir).toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.resolve("cache").toString());
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(r.err().contains("warning: tile") && r.err().contains("HTTP status 404"), r.err());
        assertTrue(r.out().contains("missing"), r.out());
        assertTrue(Files.exists(png));
    }

    @Test
    void aMapPastThePixelBudgetIsOneLineAndNoTile() throws IOException {
        Path png = dir.resolve("huge.png");
        CliRun r = CliRun.of(
                "map",
                MapCommandsFixtures.climbGpx(dir).toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.resolve("cache").toString(),
                "--width",
                "8192",
                "--height",
                "8192");
        assertEquals(1, r.exitCode(), r.err());
        assertTrue(
                r.err()
                        .strip()
                        .endsWith("map of 8192 × 8192 px: 67 108 864 pixels, more than the limit of 16 777 216"
                                + " (PixelBudget.MAP_MAX_PIXELS; lower --width/--height or --max-size)"),
                r.err());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertEquals(0, server.totalRequests());
        assertTrue(!Files.exists(png));
    }

    @Test
    void aDrippingServerIsCutAtTheMapDeadline() throws IOException {
        server.setDefaultFault(LocalTileServer.Fault.drip(java.time.Duration.ofMillis(200)));
        Path png = dir.resolve("drip.png");
        long t0 = System.nanoTime();
        CliRun r = CliRun.of(
                "map",
                MapCommandsFixtures.climbGpx(dir).toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.resolve("cache").toString(),
                "--tiles-deadline",
                "2");
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(ms < 8_000, "took " + ms + " ms");
        assertTrue(r.err().contains("the deadline of 2 s for the map passed"), r.err());
        assertTrue(Files.exists(png));
    }

    @Test
    void errorsNameTheFileWithoutAStackTrace() throws IOException {
        Path png = dir.resolve("x.png");
        CliRun missing = CliRun.of(
                "map",
                dir.resolve("nope.gpx").toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.toString());
        assertEquals(1, missing.exitCode());
        assertTrue(missing.err().contains("nope.gpx"), missing.err());
        assertFalse(missing.err().contains("\tat "), missing.err());

        CliRun empty = CliRun.of(
                "map",
                MapCommandsFixtures.emptyGpx(dir).toString(),
                png.toString(),
                "--tiles",
                template(),
                "--cache",
                dir.toString());
        assertEquals(1, empty.exitCode());
        assertTrue(empty.err().contains("empty.gpx") && empty.err().contains("no point"), empty.err());
        assertFalse(Files.exists(png));

        Path gpx = MapCommandsFixtures.climbGpx(dir);
        assertEquals(
                2,
                CliRun.of("map", gpx.toString(), png.toString(), "--width", "300")
                        .exitCode());
        assertEquals(
                2,
                CliRun.of("map", gpx.toString(), dir.resolve("x.jpg").toString())
                        .exitCode());
        assertEquals(
                2,
                CliRun.of("map", gpx.toString(), png.toString(), "--tiles", "http://x/{z}/{x}.png")
                        .exitCode());
        assertEquals(
                2,
                CliRun.of("map", gpx.toString(), png.toString(), "--color", "red")
                        .exitCode());
        assertEquals(0, server.totalRequests());
    }
}
