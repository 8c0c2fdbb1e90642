package io.github.glandais.gpx.testsupport;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import io.github.glandais.gpx.testsupport.TerrariumFixtures.Surface;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

class TerrariumFixturesTest {

    @Test
    void encodeIsTerrarium() {
        // 1000 m = 33768 = 131·256 + 232, no fraction
        assertEquals((131 << 16) | (232 << 8), TerrariumFixtures.encode(1000));
        assertEquals((128 << 16) | (0 << 8) | 64, TerrariumFixtures.encode(0.25));
        assertEquals((127 << 16) | (255 << 8) | 128, TerrariumFixtures.encode(-0.5));
        assertThrows(IllegalArgumentException.class, () -> TerrariumFixtures.encode(0.001));
        assertThrows(IllegalArgumentException.class, () -> TerrariumFixtures.encode(40000));
    }

    /** Every committed tile is a lossless WebP (VP8L) decoding to exactly the surface's values. */
    @ParameterizedTest
    @EnumSource(Surface.class)
    void committedTilesAreLosslessAndExact(Surface s) throws Exception {
        for (int[] t : s.tiles()) {
            byte[] webp = TerrariumFixtures.webp(s, t[0], t[1]);
            assertEquals("RIFF", new String(webp, 0, 4, StandardCharsets.US_ASCII));
            assertEquals("WEBPVP8L", new String(webp, 8, 8, StandardCharsets.US_ASCII), "lossless WebP chunk");
            BufferedImage img = ImageIO.read(new ByteArrayInputStream(webp));
            assertEquals(TerrariumFixtures.TILE_SIZE, img.getWidth());
            float[] expected = TerrariumFixtures.expected(s, t[0], t[1]);
            float[] actual = new float[expected.length];
            for (int r = 0; r < img.getHeight(); r++) {
                for (int c = 0; c < img.getWidth(); c++) {
                    int rgb = img.getRGB(c, r);
                    actual[r * img.getWidth() + c] =
                            (float) (((rgb >> 16) & 0xFF) * 256 + ((rgb >> 8) & 0xFF) + (rgb & 0xFF) / 256.0 - 32768);
                }
            }
            assertArrayEquals(expected, actual, 0f, s + " tile " + t[0] + "/" + t[1] + " is stale: regenerate it");
        }
    }

    @Test
    void surfacesAreTerrariumExactEverywhere() {
        for (Surface s : Surface.values()) {
            for (int[] t : s.tiles()) {
                // encode() throws unless the value is a multiple of 1/256 in range
                TerrariumFixtures.image(s, t[0], t[1]);
            }
        }
    }

    /** The generator, run now with the local cwebp, gives tiles decoding to the same values. */
    @Test
    void generatorReproducesTheCommittedTiles(@TempDir Path dir) throws Exception {
        assumeTrue(TerrariumFixtures.cwebpAvailable(), "cwebp not installed (Debian package webp): test skipped");
        Path png = dir.resolve("t.png");
        Path webp = dir.resolve("t.webp");
        ImageIO.write(
                TerrariumFixtures.image(Surface.PARABOLOID, TerrariumFixtures.X0, TerrariumFixtures.Y0),
                "png",
                png.toFile());
        TerrariumFixtures.cwebp(png, webp);
        BufferedImage regenerated = ImageIO.read(webp.toFile());
        BufferedImage committed = ImageIO.read(new ByteArrayInputStream(
                TerrariumFixtures.webp(Surface.PARABOLOID, TerrariumFixtures.X0, TerrariumFixtures.Y0)));
        for (int r = 0; r < 512; r += 7) {
            for (int c = 0; c < 512; c++) {
                assertEquals(committed.getRGB(c, r), regenerated.getRGB(c, r));
            }
        }
        assertTrue(Files.size(webp) > 0);
    }
}
