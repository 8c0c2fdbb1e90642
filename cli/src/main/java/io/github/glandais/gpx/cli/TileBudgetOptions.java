package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import java.time.Duration;
import picocli.CommandLine.Option;

/**
 * The tile budget of one file's elevation fix ({@code --max-tiles}, {@code --tiles-deadline}), shared
 * by the commands that fix elevations ({@code @Mixin}).
 */
final class TileBudgetOptions {

    @Option(
            names = "--max-tiles",
            paramLabel = "N",
            description = "most distinct elevation tiles one file may need (default: "
                    + ElevationFixOptions.DEFAULT_MAX_TILES_PER_DOCUMENT + ", a 2 000 km ride at zoom 12)")
    @OptionRange(min = 1, max = ElevationFixOptions.MAX_TILES_PER_DOCUMENT_LIMIT)
    Integer maxTiles;

    @Option(
            names = "--tiles-deadline",
            paramLabel = "SECONDS",
            description = "longest time getting one file's elevation tiles may take, seconds (default: " + "300)")
    @OptionRange(min = 1, max = 86_400, unit = "s")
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
}
