package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import java.nio.file.Path;
import picocli.CommandLine.Option;

/**
 * The options choosing where Mapterhorn elevation tiles come from ({@code --tiles}, {@code --cache},
 * {@code --offline}), shared by the commands that fix elevations ({@code @Mixin}).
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
