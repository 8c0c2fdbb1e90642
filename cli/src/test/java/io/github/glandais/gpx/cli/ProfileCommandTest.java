package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ProfileCommandTest {

    @TempDir
    Path dir;

    @Test
    void writesTheProfileChart() throws IOException {
        Path png = dir.resolve("profile.png");
        CliRun r = CliRun.of(
                "profile",
                MapCommandsFixtures.climbGpx(dir).toString(),
                png.toString(),
                "--width",
                "640",
                "--height",
                "240");
        assertEquals(0, r.exitCode(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(640, img.getWidth());
        assertEquals(240, img.getHeight());
    }

    @Test
    void aTrackWithoutElevationIsAClearError() throws IOException {
        CliRun r = CliRun.of(
                "profile",
                MapCommandsFixtures.emptyGpx(dir).toString(),
                dir.resolve("p.png").toString());
        assertEquals(1, r.exitCode());
        assertTrue(r.err().contains("empty.gpx") && r.err().contains("elevation"), r.err());
        assertEquals(2, CliRun.of("profile", "a.gpx", "b.svg").exitCode());
    }
}
