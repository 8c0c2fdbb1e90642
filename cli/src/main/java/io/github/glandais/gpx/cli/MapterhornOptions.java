package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import java.nio.file.Path;
import java.time.Duration;
import picocli.CommandLine.Option;

/**
 * The options choosing where Mapterhorn elevation tiles come from ({@code --tiles}, {@code --cache},
 * {@code --offline}) and the tile budget of a file ({@code --max-tiles}, {@code --tiles-deadline}), shared by the commands that fix elevations ({@code @Mixin}).
 */
final class MapterhornOptions {

    @Option(
            names = "--tiles",
            paramLabel = "URL",
            description = "elevation tile URL template with {z}, {x} and {y}: a Mapterhorn mirror, http(s): or"
                    + " file: (default: " + MapterhornConfig.DEFAULT_TILE_URL_TEMPLATE + ")")
    String tiles;

    @Option(
            names = "--cache",
            paramLabel = "DIR",
            description = "elevation tile cache folder; tiles go to DIR/mapterhorn/{z}/{x}/{y}.webp"
                    + " (default: $XDG_CACHE_HOME/gpx2web or ~/.cache/gpx2web)")
    Path cache;

    @Option(names = "--offline", description = "never download: use the tiles already in the cache folder")
    boolean offline;

    @Option(
            names = "--max-tiles",
            paramLabel = "N",
            description = "most distinct elevation tiles one file may need (default: "
                    + ElevationFixOptions.DEFAULT_MAX_TILES_PER_DOCUMENT + ", a 2 000 km ride at zoom 12)")
    Integer maxTiles;

    @Option(
            names = "--tiles-deadline",
            paramLabel = "SECONDS",
            description = "longest time getting one file's elevation tiles may take (default: "
                    + "300 s)")
    Long tilesDeadlineS;

    /**
     * @param options the command's fix options
     * @return them with the tile cap and deadline of these options
     * @throws IllegalArgumentException when a value is out of range
     */
    ElevationFixOptions apply(ElevationFixOptions options) {
        ElevationFixOptions o = options;
        if (maxTiles != null) {
            o = o.withMaxTilesPerDocument(maxTiles);
        }
        if (tilesDeadlineS != null) {
            if (tilesDeadlineS < 1) {
                throw new IllegalArgumentException("--tiles-deadline must be at least 1 s, got " + tilesDeadlineS);
            }
            o = o.withDocumentDeadline(Duration.ofSeconds(tilesDeadlineS));
        }
        return o;
    }

    /**
     * @return the configuration these options describe
     * @throws IllegalArgumentException when the URL template is invalid
     */
    MapterhornConfig config() {
        MapterhornConfig c = MapterhornConfig.defaults();
        if (tiles != null) {
            c = c.withTileUrlTemplate(tiles);
        }
        if (cache != null) {
            c = c.withCacheRoot(cache);
        }
        return c.withOffline(offline);
    }
}
