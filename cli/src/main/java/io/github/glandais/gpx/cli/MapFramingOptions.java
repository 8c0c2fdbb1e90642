package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.map.mercator.Framing;
import io.github.glandais.gpx.map.mercator.WebMercator;
import io.github.glandais.gpx.map.tile.TileServerConfig;
import java.time.Duration;
import picocli.CommandLine.Option;

/**
 * The options framing a map ({@code --width W --height H | --max-size PX}, {@code --zoom Z},
 * {@code --margin PX}) and the deadline of its tiles ({@code --tiles-deadline}), shared by {@code map} and {@code elevation-map} ({@code @Mixin}).
 */
final class MapFramingOptions {

    /** Default maximum size of a map, pixels. */
    static final int DEFAULT_MAX_SIZE_PX = 1024;

    /** Default maximum size of a map at a fixed zoom, pixels. */
    static final int DEFAULT_MAX_SIZE_AT_ZOOM_PX = 4096;

    /** Default maximum size of an elevation map at a fixed zoom, pixels (its pixel budget's side). */
    static final int DEFAULT_ELEVATION_MAX_SIZE_AT_ZOOM_PX = 2048;

    @Option(
            names = "--tiles-deadline",
            paramLabel = "SECONDS",
            description = "longest time getting one map's tiles may take, seconds; the tiles not obtained by then"
                    + " are missing (default: 60)")
    @OptionRange(min = 1, max = 86_400, unit = "s")
    Long tilesDeadlineS;

    @Option(names = "--width", paramLabel = "W", description = "exact image width, pixels (with --height)")
    @OptionRange(min = 1, max = Framing.MAX_SIZE_PX, unit = "px")
    Integer widthPx;

    @Option(names = "--height", paramLabel = "H", description = "exact image height, pixels (with --width)")
    @OptionRange(min = 1, max = Framing.MAX_SIZE_PX, unit = "px")
    Integer heightPx;

    @Option(
            names = "--max-size",
            paramLabel = "PX",
            description = "largest width and height, pixels; the image is as large as the track needs (default: "
                    + DEFAULT_MAX_SIZE_PX + ", or " + DEFAULT_MAX_SIZE_AT_ZOOM_PX + " with --zoom; "
                    + DEFAULT_ELEVATION_MAX_SIZE_AT_ZOOM_PX + " for elevation-map)")
    @OptionRange(min = 1, max = Framing.MAX_SIZE_PX, unit = "px")
    Integer maxSizePx;

    @Option(
            names = "--zoom",
            paramLabel = "Z",
            description = "fixed zoom level (default: the largest at which the track fits)")
    @OptionRange(min = 0, max = WebMercator.MAX_ZOOM)
    Integer zoom;

    @Option(
            names = "--margin",
            paramLabel = "PX",
            description =
                    "space between the track and the image edge, pixels (default: " + Framing.DEFAULT_MARGIN_PX + ")")
    @OptionRange(min = 0, max = 1_000, unit = "px")
    Integer marginPx;

    /**
     * @return the framing these options describe
     * @throws IllegalArgumentException when they are inconsistent or out of range
     */
    Framing framing() {
        return framing(DEFAULT_MAX_SIZE_AT_ZOOM_PX);
    }

    /**
     * @return the deadline for the tiles of one map ({@code --tiles-deadline}, default 60 s)
     * @throws IllegalArgumentException when it is below 1 s
     */
    Duration mapDeadline() {
        if (tilesDeadlineS == null) {
            return TileServerConfig.DEFAULT_MAP_DEADLINE;
        }
        if (tilesDeadlineS < 1) {
            throw new IllegalArgumentException("--tiles-deadline must be at least 1 s, got " + tilesDeadlineS);
        }
        return Duration.ofSeconds(tilesDeadlineS);
    }

    /**
     * @param defaultMaxAtZoomPx the largest side with {@code --zoom} and no {@code --max-size}
     * @return the framing these options describe
     * @throws IllegalArgumentException when they are inconsistent or out of range
     */
    Framing framing(int defaultMaxAtZoomPx) {
        if ((widthPx == null) != (heightPx == null)) {
            throw new IllegalArgumentException("--width and --height go together");
        }
        boolean exact = widthPx != null;
        if (exact && maxSizePx != null) {
            throw new IllegalArgumentException("--max-size cannot be combined with --width/--height");
        }
        int margin = marginPx == null ? Framing.DEFAULT_MARGIN_PX : marginPx;
        if (zoom != null) {
            if (exact) {
                return new Framing.AtZoomInto(zoom, widthPx, heightPx);
            }
            int max = maxSizePx == null ? defaultMaxAtZoomPx : maxSizePx;
            return new Framing.AtZoom(zoom, max, max, margin);
        }
        if (exact) {
            return new Framing.FitInto(widthPx, heightPx, margin);
        }
        int max = maxSizePx == null ? DEFAULT_MAX_SIZE_PX : maxSizePx;
        return new Framing.FitWithin(max, max, margin);
    }
}
