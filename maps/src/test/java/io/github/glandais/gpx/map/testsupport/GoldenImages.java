package io.github.glandais.gpx.map.testsupport;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;

/**
 * Golden image comparison with a tolerance, not byte for byte: anti-aliasing and font rasterisers
 * differ slightly between JDKs and machines.
 *
 * <p>Rule: the images have the same size; a pixel "differs" when one of its channels differs by
 * more than {@link #PIXEL_TOLERANCE}; at most {@link #MAX_DIFFERING_FRACTION} of the pixels may
 * differ (text edges), and the mean absolute channel difference is at most {@link
 * #MAX_MEAN_DIFFERENCE}.
 *
 * <p>The goldens live in {@code src/test/resources/golden/} and are renders of this project's own
 * code. Regenerate them with {@code -Dgpx2web.updateGoldens=true} (then look at them before
 * committing). On a mismatch the actual image is written to {@code target/golden-actual/}.
 */
public final class GoldenImages {

    /** Largest channel difference for a pixel to count as equal, out of 255. */
    public static final int PIXEL_TOLERANCE = 24;

    /** Largest fraction of differing pixels. */
    public static final double MAX_DIFFERING_FRACTION = 0.01;

    /** Largest mean absolute channel difference, out of 255. */
    public static final double MAX_MEAN_DIFFERENCE = 2.0;

    private GoldenImages() {}

    /**
     * @param name the golden's file name, e.g. {@code "tile-map.png"}
     * @param actual the rendered image
     */
    public static void assertMatches(String name, BufferedImage actual) throws IOException {
        Path source = Path.of("src/test/resources/golden").resolve(name);
        if (Boolean.getBoolean("gpx2web.updateGoldens")) {
            Files.createDirectories(source.getParent());
            ImageIO.write(actual, "png", source.toFile());
            return;
        }
        BufferedImage golden;
        try (InputStream in = GoldenImages.class.getResourceAsStream("/golden/" + name)) {
            if (in == null) {
                fail("golden image " + name + " is missing: run the test with -Dgpx2web.updateGoldens=true");
                return;
            }
            golden = ImageIO.read(in);
        }
        assertEquals(golden.getWidth(), actual.getWidth(), "width of " + name);
        assertEquals(golden.getHeight(), actual.getHeight(), "height of " + name);
        long differing = 0;
        double sum = 0;
        int w = golden.getWidth();
        int h = golden.getHeight();
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int a = golden.getRGB(x, y);
                int b = actual.getRGB(x, y);
                int max = 0;
                for (int shift = 0; shift <= 16; shift += 8) {
                    int d = Math.abs(((a >> shift) & 0xFF) - ((b >> shift) & 0xFF));
                    sum += d;
                    max = Math.max(max, d);
                }
                if (max > PIXEL_TOLERANCE) {
                    differing++;
                }
            }
        }
        double fraction = differing / (double) (w * h);
        double mean = sum / (3.0 * w * h);
        boolean ok = fraction <= MAX_DIFFERING_FRACTION && mean <= MAX_MEAN_DIFFERENCE;
        if (!ok) {
            Path out = Path.of("target/golden-actual").resolve(name);
            Files.createDirectories(out.getParent());
            ImageIO.write(actual, "png", out.toFile());
        }
        assertTrue(
                ok,
                String.format(
                        Locale.ROOT,
                        "%s: %.3f %% of pixels differ by more than %d (max %.1f %%), mean difference %.2f (max %.1f);"
                                + " actual image written to target/golden-actual/%s",
                        name,
                        100 * fraction,
                        PIXEL_TOLERANCE,
                        100 * MAX_DIFFERING_FRACTION,
                        mean,
                        MAX_MEAN_DIFFERENCE,
                        name));
    }
}
