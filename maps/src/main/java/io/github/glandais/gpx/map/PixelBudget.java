package io.github.glandais.gpx.map;

import io.github.glandais.gpx.data.LimitExceededException;

/**
 * The pixel budgets of the producers, sized so that one picture, its working arrays, its tiles and
 * the PNG encoding fit in a 256 MB heap beside the tile caches (docs/maps.md):
 *
 * <ul>
 *   <li>a tile map, {@value #MAP_MAX_PIXELS} pixels (4096 × 4096): 4 bytes a pixel for the image,
 *       64 MiB, and one row of tiles at a time;
 *   <li>an elevation map, {@value #ELEVATION_MAP_MAX_PIXELS} pixels (2048 × 2048): about 24 bytes a
 *       pixel (elevations and shading in doubles, colours, image), 96 MiB, plus at most {@value
 *       #ELEVATION_MAP_MAX_TERRAIN_PIXELS} decoded terrain pixels (36 tiles of 512 px, 36 MiB);
 *   <li>an elevation profile, {@value #PROFILE_MAX_PIXELS} pixels (4096 × 4096), 64 MiB.
 * </ul>
 *
 * Past a budget the producer throws a {@link LimitExceededException} naming the size, the limit and
 * the options, before any tile is fetched or any pixel allocated.
 */
public final class PixelBudget {

    /** Most pixels of a tile map. */
    public static final long MAP_MAX_PIXELS = 4096L * 4096L;

    /** Most pixels of an elevation map. */
    public static final long ELEVATION_MAP_MAX_PIXELS = 2048L * 2048L;

    /** Most terrain pixels an elevation map decodes (its tiles × their area). */
    public static final long ELEVATION_MAP_MAX_TERRAIN_PIXELS = 36L * 512L * 512L;

    /** Most pixels of an elevation profile. */
    public static final long PROFILE_MAX_PIXELS = 4096L * 4096L;

    private PixelBudget() {}

    /**
     * @param what the picture ("map", "elevation map", "profile")
     * @param widthPx its width, pixels
     * @param heightPx its height, pixels
     * @param maxPixels the budget
     * @param constant the name of the budget's constant, for the message
     * @throws LimitExceededException when {@code widthPx × heightPx > maxPixels}
     */
    public static void check(String what, int widthPx, int heightPx, long maxPixels, String constant) {
        long pixels = (long) widthPx * heightPx;
        if (pixels > maxPixels) {
            throw new LimitExceededException(
                    what + " of " + widthPx + " × " + heightPx + " px: " + LimitExceededException.amountOf(pixels)
                            + " pixels, more than the limit of " + LimitExceededException.amountOf(maxPixels)
                            + " (PixelBudget." + constant + "; lower --width/--height"
                            + ("profile".equals(what) ? ")" : " or --max-size)"),
                    "pixels",
                    pixels,
                    maxPixels);
        }
    }
}
