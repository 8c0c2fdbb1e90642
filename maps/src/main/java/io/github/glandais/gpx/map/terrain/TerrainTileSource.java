package io.github.glandais.gpx.map.terrain;

/**
 * Where elevation tiles come from: the I/O boundary of {@code ElevationMapProducer}. In
 * production, the elevation fixer's Mapterhorn tile client ({@code MapterhornTileSource::getTile}),
 * so maps and elevation fixes share one tile client and one cache; in tests, a function of the
 * coordinates. Implementations must be thread-safe.
 */
@FunctionalInterface
public interface TerrainTileSource {

    /**
     * @param zoom the tile's zoom level
     * @param x the tile column, in [0, 2^zoom)
     * @param y the tile row, in [0, 2^zoom)
     * @return elevations in metres, row-major, {@code tileSize × tileSize}, north-west pixel first;
     *     NaN where there is no data
     * @throws java.io.UncheckedIOException when the tile cannot be obtained
     */
    float[] getTile(int zoom, int x, int y);
}
