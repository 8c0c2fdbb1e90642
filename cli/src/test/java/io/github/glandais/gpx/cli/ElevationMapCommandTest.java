package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.testsupport.LocalTileServer;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code elevation-map} through the elevation fixer's tile client against a local server. */
class ElevationMapCommandTest {

    @TempDir
    Path dir;

    LocalTileServer server;

    @BeforeEach
    void start() {
        server = LocalTileServer.start();
        server.setDefaultFault(LocalTileServer.Fault.body(MapCommandsFixtures.terrarium(400)));
    }

    @AfterEach
    void stop() {
        server.close();
    }

    @Test
    void drawsTheTerrainAndKeepsItsTilesInTheSharedCache() throws IOException {
        Path gpx = MapCommandsFixtures.climbGpx(dir);
        Path png = dir.resolve("ele.png");
        String[] args = {
            "elevation-map",
            gpx.toString(),
            png.toString(),
            "--tiles",
            server.url("/terrain/{z}/{x}/{y}.webp"),
            "--cache",
            dir.resolve("cache").toString(),
            "--max-size",
            "500"
        };
        CliRun r = CliRun.of(args);
        assertEquals(0, r.exitCode(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        assertTrue(img.getWidth() <= 500 && img.getHeight() <= 500);
        int requests = server.totalRequests();
        assertTrue(requests > 0);

        String[] offline = java.util.Arrays.copyOf(args, args.length + 1);
        offline[args.length] = "--offline";
        CliRun again = CliRun.of(offline);
        assertEquals(0, again.exitCode(), again.err());
        assertEquals(requests, server.totalRequests());
    }

    @Test
    void failingTerrainTilesAreReported() throws IOException {
        server.setDefaultFault(LocalTileServer.Fault.status(500));
        Path png = dir.resolve("ele.png");
        CliRun r = CliRun.of(
                "elevation-map",
                MapCommandsFixtures.climbGpx(dir).toString(),
                png.toString(),
                "--tiles",
                server.url("/terrain/{z}/{x}/{y}.webp"),
                "--cache",
                dir.resolve("cache").toString());
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(r.err().contains("warning: tile"), r.err());
    }

    @Test
    void anEmptyTrackIsAClearError() throws IOException {
        CliRun r = CliRun.of(
                "elevation-map",
                MapCommandsFixtures.emptyGpx(dir).toString(),
                dir.resolve("e.png").toString(),
                "--tiles",
                server.url("/t/{z}/{x}/{y}.webp"),
                "--cache",
                dir.toString());
        assertEquals(1, r.exitCode());
        assertTrue(r.err().contains("no point"), r.err());
    }
}
