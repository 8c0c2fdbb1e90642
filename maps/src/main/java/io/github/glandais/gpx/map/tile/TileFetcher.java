package io.github.glandais.gpx.map.tile;

import java.io.IOException;

/**
 * Where map tiles come from: the single I/O boundary of {@code TileMapProducer}. {@link
 * HttpTileFetcher} is the real one; tests pass a lambda or a fetcher pointed at a local server.
 * Implementations must be thread-safe: tiles are fetched in parallel.
 */
@FunctionalInterface
public interface TileFetcher {

    /**
     * Fetches the encoded image of one tile (PNG, JPEG or WebP bytes).
     *
     * @param zoom the zoom level
     * @param x the tile column, in [0, 2^zoom)
     * @param y the tile row, in [0, 2^zoom)
     * @return the encoded bytes, never {@code null}
     * @throws IOException when the tile cannot be obtained (the message says which tile and why)
     */
    byte[] fetch(int zoom, int x, int y) throws IOException;
}
