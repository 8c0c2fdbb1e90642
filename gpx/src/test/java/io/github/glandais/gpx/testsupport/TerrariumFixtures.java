package io.github.glandais.gpx.testsupport;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;

/**
 * The analytic terrain tiles of the elevation tests, and their generator.
 *
 * <p>Each {@link Surface} is a closed-form elevation of the global pixel indexes {@code (i, j)} at
 * zoom {@value #ZOOM} with {@value #TILE_SIZE} px tiles, evaluated at the pixel centre and chosen so
 * that every pixel value is a multiple of 1/256 m: Terrarium ({@code R·256 + G + B/256 − 32768})
 * stores it exactly, and bilinear interpolation of the planes is exact everywhere. The tiles are
 * committed as lossless WebP under {@code src/test/resources/}{@value #RESOURCE_ROOT}{@code
 * /<surface>/12/<x>/<y>.webp}; {@code TerrariumFixturesTest} checks that every committed file decodes
 * to exactly the values below, so a stale or lossy file fails the build.
 *
 * <p>To regenerate them (needs {@code cwebp} from the Debian {@code webp} package): {@code
 * gpx/src/test/scripts/regenerate-terrain-tiles.sh}, which runs {@link #main(String[])}: write a PNG
 * per tile, then {@code cwebp -lossless -exact -z 9}.
 */
public final class TerrariumFixtures {

    /** Zoom of every fixture tile. */
    public static final int ZOOM = 12;

    /** Tile size, pixels. */
    public static final int TILE_SIZE = 512;

    /** Number of pixels around the world at {@link #ZOOM}. */
    public static final long WORLD_PX = (long) TILE_SIZE << ZOOM;

    /** Class-path folder of the committed tiles. */
    public static final String RESOURCE_ROOT = "tiles/terrarium";

    /** Tile column of the western fixture tiles (lon 4.57° E). */
    public static final int X0 = 2100;

    /** Tile row of the northern fixture tiles (lat 45.83° N). */
    public static final int Y0 = 1460;

    private static final long I0 = (long) X0 * TILE_SIZE;
    private static final long J0 = (long) Y0 * TILE_SIZE;
    private static final long CI = (long) (X0 + 1) * TILE_SIZE;
    private static final long CJ = (long) (Y0 + 1) * TILE_SIZE;
    private static final long WRAP_I0 = (long) ((1 << ZOOM) - 1) * TILE_SIZE;

    /** The analytic surfaces and the tiles that hold them. */
    public enum Surface {
        /**
         * {@code 1000 + 0.25·(i − I0) + 0.125·(j − J0)} m over the 2 × 2 tiles {@code x ∈ {2100, 2101}, y ∈
         * {1460, 1461}} (about 0.019 and 0.009 m per metre at 45.8° N).
         */
        PLANE(new int[][] {{X0, Y0}, {X0 + 1, Y0}, {X0, Y0 + 1}, {X0 + 1, Y0 + 1}}),
        /**
         * {@code 8000 − r²/128} m with {@code r} the distance in pixels from the pixel centre to the corner
         * shared by the same 2 × 2 tiles.
         */
        PARABOLOID(new int[][] {{X0, Y0}, {X0 + 1, Y0}, {X0, Y0 + 1}, {X0 + 1, Y0 + 1}}),
        /**
         * {@code 500 + max(0, 256 − 4·|i + 0.5 − C|)} m with {@code C} the edge between tiles 2100 and 2101
         * (row 1460): a north-south ridge 254 m high and 128 px (1.7 km) wide, its crest on the tile edge.
         */
        RIDGE(new int[][] {{X0, Y0}, {X0 + 1, Y0}}),
        /**
         * {@code 2000 + 0.5·u + 0.25·(j − J0)} with {@code u = (i − 4095·512) mod W}: a plane continuous
         * across the antimeridian, tiles {@code x ∈ {4095, 0}}, row 1460.
         */
        WRAP(new int[][] {{(1 << ZOOM) - 1, Y0}, {0, Y0}}),
        /**
         * {@code 3000 + 0.25·(i − I0) + 0.5·(j mod 512)} on the first and last rows of tiles ({@code y ∈ {0,
         * 4095}}, {@code x ∈ {2100, 2101}}), to test the clamping at ±85.0511°.
         */
        POLES(new int[][] {{X0, 0}, {X0 + 1, 0}, {X0, (1 << ZOOM) - 1}, {X0 + 1, (1 << ZOOM) - 1}});

        private final int[][] tiles;

        Surface(int[][] tiles) {
            this.tiles = tiles;
        }

        /** @return the {x, y} of the tiles holding this surface */
        public List<int[]> tiles() {
            List<int[]> l = new ArrayList<>();
            for (int[] t : tiles) {
                l.add(t.clone());
            }
            return l;
        }

        /** @return the folder name, e.g. {@code "plane"} */
        public String dir() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }

        /**
         * @param i global pixel column at zoom 12
         * @param j global pixel row at zoom 12
         * @return the exact elevation of that pixel, metres (a multiple of 1/256)
         */
        public double pixelM(long i, long j) {
            switch (this) {
                case PLANE:
                    return 1000 + 0.25 * (i - I0) + 0.125 * (j - J0);
                case PARABOLOID: {
                    double dx = i + 0.5 - CI;
                    double dy = j + 0.5 - CJ;
                    return 8000 - (dx * dx + dy * dy) / 128;
                }
                case RIDGE:
                    return 500 + Math.max(0, 256 - 4 * Math.abs(i + 0.5 - CI));
                case WRAP: {
                    long u = Math.floorMod(i - WRAP_I0, WORLD_PX);
                    return 2000 + 0.5 * u + 0.25 * (j - J0);
                }
                case POLES:
                    return 3000 + 0.25 * (i - I0) + 0.5 * Math.floorMod(j, TILE_SIZE);
                default:
                    throw new AssertionError(this);
            }
        }

        /**
         * @return the class-path resource of one tile
         */
        public String resource(int x, int y) {
            return RESOURCE_ROOT + "/" + dir() + "/" + ZOOM + "/" + x + "/" + y + ".webp";
        }

        /** @return the URL path template under which {@link LocalTileServer#serveResources} serves it */
        public String pathTemplate() {
            return "/" + dir() + "/{z}/{x}/{y}.webp";
        }
    }

    private TerrariumFixtures() {}

    /**
     * @param eleM an elevation, a multiple of 1/256 in [-32768, 32768)
     * @return the Terrarium pixel 0xRRGGBB
     */
    public static int encode(double eleM) {
        double t = eleM + 32768;
        long scaled = Math.round(t * 256);
        if (scaled != t * 256 || scaled < 0 || scaled >= (1L << 24)) {
            throw new IllegalArgumentException("not a Terrarium value: " + eleM);
        }
        return (int) scaled;
    }

    /**
     * @return the tile as an RGB image
     */
    public static BufferedImage image(Surface s, int x, int y) {
        BufferedImage img = new BufferedImage(TILE_SIZE, TILE_SIZE, BufferedImage.TYPE_INT_RGB);
        for (int r = 0; r < TILE_SIZE; r++) {
            for (int c = 0; c < TILE_SIZE; c++) {
                img.setRGB(c, r, encode(s.pixelM((long) x * TILE_SIZE + c, (long) y * TILE_SIZE + r)));
            }
        }
        return img;
    }

    /**
     * @return the expected elevations of a tile, row-major
     */
    public static float[] expected(Surface s, int x, int y) {
        float[] out = new float[TILE_SIZE * TILE_SIZE];
        for (int r = 0; r < TILE_SIZE; r++) {
            for (int c = 0; c < TILE_SIZE; c++) {
                out[r * TILE_SIZE + c] = (float) s.pixelM((long) x * TILE_SIZE + c, (long) y * TILE_SIZE + r);
            }
        }
        return out;
    }

    /** @return the committed WebP bytes of a tile */
    public static byte[] webp(Surface s, int x, int y) {
        try (InputStream in = TerrariumFixtures.class.getClassLoader().getResourceAsStream(s.resource(x, y))) {
            if (in == null) {
                throw new IllegalStateException(
                        "missing fixture " + s.resource(x, y) + ": run regenerate-terrain-tiles.sh");
            }
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** @return whether {@code cwebp} can be run */
    public static boolean cwebpAvailable() {
        try {
            Process p = new ProcessBuilder("cwebp", "-version")
                    .redirectErrorStream(true)
                    .start();
            p.getInputStream().readAllBytes();
            return p.waitFor(30, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException e) {
            return false;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    /**
     * Converts a PNG to lossless WebP with {@code cwebp -lossless -exact}.
     *
     * @param png the input
     * @param webp the output
     * @throws IOException when cwebp fails
     */
    public static void cwebp(Path png, Path webp) throws IOException {
        Process p = new ProcessBuilder(
                        "cwebp",
                        "-quiet",
                        "-lossless",
                        "-exact",
                        "-z",
                        "9",
                        "-metadata",
                        "none",
                        png.toString(),
                        "-o",
                        webp.toString())
                .redirectErrorStream(true)
                .start();
        String out = new String(p.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        try {
            if (!p.waitFor(120, TimeUnit.SECONDS) || p.exitValue() != 0) {
                throw new IOException("cwebp failed on " + png + ": " + out);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted", e);
        }
    }

    /**
     * Writes every fixture tile as {@code <outDir>/<surface>/12/<x>/<y>.webp}.
     *
     * @param args {@code [outDir]}, by default {@code gpx/src/test/resources/tiles/terrarium}
     * @throws IOException when writing or cwebp fails
     */
    public static void main(String[] args) throws IOException {
        Path out = Path.of(args.length > 0 ? args[0] : "gpx/src/test/resources/" + RESOURCE_ROOT);
        Path tmp = Files.createTempDirectory("terrarium-fixtures");
        try {
            for (Surface s : Surface.values()) {
                for (int[] t : s.tiles()) {
                    Path png = tmp.resolve(s.dir() + "_" + t[0] + "_" + t[1] + ".png");
                    ImageIO.write(image(s, t[0], t[1]), "png", png.toFile());
                    Path webp = out.resolve(s.dir())
                            .resolve(Integer.toString(ZOOM))
                            .resolve(Integer.toString(t[0]))
                            .resolve(t[1] + ".webp");
                    Files.createDirectories(webp.getParent());
                    cwebp(png, webp);
                    Files.delete(png);
                    System.out.println(webp + " " + Files.size(webp) + " bytes");
                }
            }
        } finally {
            Files.deleteIfExists(tmp);
        }
    }
}
