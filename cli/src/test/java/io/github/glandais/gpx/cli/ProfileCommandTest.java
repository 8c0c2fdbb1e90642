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

    @Test
    void aProfilePastThePixelBudgetIsOneLine() throws IOException {
        Path png = dir.resolve("huge.png");
        CliRun r = CliRun.of(
                "profile",
                MapCommandsFixtures.climbGpx(dir).toString(),
                png.toString(),
                "--width",
                "16384",
                "--height",
                "16384");
        assertEquals(2, r.exitCode(), r.err());
        assertEquals(
                "gpx2web profile: profile of 16384 × 16384 px: 268 435 456 pixels, more than the limit of"
                        + " 16 777 216 (PixelBudget.PROFILE_MAX_PIXELS; lower --width/--height)",
                r.err().strip());
        assertTrue(!png.toFile().exists());
    }
}
