package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;

/**
 * Terrarium WebP tiles made here, for the benchmarks that look elevations up (no network): an
 * analytic terrain (hills of a few hundred metres) evaluated at each pixel centre, Terrarium-encoded
 * ({@code elevation = R·256 + G + B/256 − 32768}) into a PNG, then converted by {@code cwebp
 * -lossless -exact} (Debian package webp) into a disk cache laid out as the tile source expects:
 * {@code <root>/mapterhorn/12/<x>/<y>.webp}.
 */
final class BenchTiles {

    static final int ZOOM = MapterhornConfig.DEFAULT_ZOOM;
    static final int SIZE = MapterhornConfig.DEFAULT_TILE_SIZE;
    private static final double WORLD_PX = (double) SIZE * (1 << ZOOM);

    private BenchTiles() {}

    /** Version of the terrain, part of the shared cache folder's name: change it with the formula. */
    static final int TERRAIN_VERSION = 2;

    /**
     * The analytic terrain, metres, at a position: hills of ±350 m about 25 km apart, with ±80 m
     * and ±20 m ripples (grades mostly under 10 %).
     */
    static double terrainM(double latDeg, double lonDeg) {
        double x = lonDeg * 20.0;
        double y = latDeg * 25.0;
        return 600 + 350 * Math.sin(x) * Math.cos(y * 0.7) + 80 * Math.sin(3.1 * x + 1.3 * y) + 20 * Math.cos(9 * y);
    }

    static int tileX(double lonDeg) {
        return (int) Math.floor((lonDeg + 180) / 360 * (1 << ZOOM));
    }

    static int tileY(double latDeg) {
        double lat = Math.toRadians(latDeg);
        double merc = Math.log(Math.tan(Math.PI / 4 + lat / 2));
        return (int) Math.floor((1 - merc / Math.PI) / 2 * (1 << ZOOM));
    }

    /**
     * Fills a disk cache with the tiles covering a box (plus one tile of margin), skipping tiles
     * already there.
     *
     * @param root the cache root
     * @param minLat south, degrees
     * @param maxLat north, degrees
     * @param minLon west, degrees
     * @param maxLon east, degrees
     * @return the number of tiles in the box
     */
    static int fill(Path root, double minLat, double maxLat, double minLon, double maxLon) {
        int x0 = tileX(minLon) - 1;
        int x1 = tileX(maxLon) + 1;
        int y0 = tileY(maxLat) - 1;
        int y1 = tileY(minLat) + 1;
        int n = 0;
        for (int x = x0; x <= x1; x++) {
            for (int y = y0; y <= y1; y++) {
                Path file = root.resolve("mapterhorn/" + ZOOM + "/" + x + "/" + y + ".webp");
                if (!Files.exists(file)) {
                    write(x, y, file);
                }
                n++;
            }
        }
        return n;
    }

    /**
     * @param root a filled cache root
     * @return an offline configuration reading only that cache
     */
    static MapterhornConfig offline(Path root) {
        return new MapterhornConfig(
                "http://tiles.invalid/{z}/{x}/{y}.webp",
                ZOOM,
                SIZE,
                256,
                root,
                "gpx2web-bench",
                Duration.ofSeconds(1),
                Duration.ofSeconds(1),
                true);
    }

    /**
     * @param x tile column
     * @param y tile row
     * @return the tile as a Terrarium image
     */
    static BufferedImage image(int x, int y) {
        BufferedImage img = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
        for (int r = 0; r < SIZE; r++) {
            double py = (double) y * SIZE + r + 0.5;
            double lat = Math.toDegrees(Math.atan(Math.sinh(Math.PI * (1 - 2 * py / WORLD_PX))));
            for (int c = 0; c < SIZE; c++) {
                double px = (double) x * SIZE + c + 0.5;
                double lon = px / WORLD_PX * 360 - 180;
                double v = terrainM(lat, lon) + 32768;
                int red = (int) Math.floor(v / 256);
                int green = (int) Math.floor(v) - red * 256;
                int blue = (int) Math.floor((v - Math.floor(v)) * 256);
                img.setRGB(c, r, (red << 16) | (green << 8) | blue);
            }
        }
        return img;
    }

    /**
     * Writes one tile as lossless WebP.
     *
     * @param x tile column
     * @param y tile row
     * @param file the destination
     */
    static void write(int x, int y, Path file) {
        try {
            Files.createDirectories(file.getParent());
            Path png = Files.createTempFile("gpx2web-bench-tile", ".png");
            Path part = file.resolveSibling(
                    "." + file.getFileName() + "." + ProcessHandle.current().pid() + ".part");
            try {
                ImageIO.write(image(x, y), "png", png.toFile());
                Process p = new ProcessBuilder(
                                "cwebp", "-quiet", "-lossless", "-exact", png.toString(), "-o", part.toString())
                        .redirectErrorStream(true)
                        .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                        .start();
                if (!p.waitFor(60, TimeUnit.SECONDS) || p.exitValue() != 0) {
                    throw new IOException("cwebp failed for tile " + x + "/" + y);
                }
                // atomic: a run interrupted here leaves no half tile in the shared cache
                Files.move(
                        part,
                        file,
                        java.nio.file.StandardCopyOption.ATOMIC_MOVE,
                        java.nio.file.StandardCopyOption.REPLACE_EXISTING);
            } finally {
                Files.deleteIfExists(png);
                Files.deleteIfExists(part);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }

    /**
     * The cache root shared by the benchmarks and kept between runs (generating a tile takes a
     * fraction of a second): {@code <java.io.tmpdir>/gpx2web-bench-tiles-v<TERRAIN_VERSION>}.
     *
     * @return the folder, created when missing
     */
    static Path sharedRoot() {
        Path root = Path.of(System.getProperty("java.io.tmpdir"), "gpx2web-bench-tiles-v" + TERRAIN_VERSION);
        try {
            return Files.createDirectories(root);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
