/**
 * The one tile layer, shared by the elevation fixer ({@code elevation.fix}) and the map producers
 * (module {@code maps}): {@link io.github.glandais.gpx.tile.TileLoader} (memory cache, disk cache,
 * single flight, bounded concurrent fetches, offline mode, nothing bad cached), {@link
 * io.github.glandais.gpx.tile.HttpTileFetcher} (the JDK HTTP client: User-Agent, status check, total
 * deadline including a stalled body, a byte cap while streaming, {@code file:} mirrors), {@link
 * io.github.glandais.gpx.tile.TileDiskCache} (atomic writes, one folder per URL template for map tiles)
 * and {@link io.github.glandais.gpx.tile.TileImages} (image decoding that checks the declared size
 * before decoding).
 *
 * <p><b>Limits against hostile servers.</b> A tile body is read as it streams and refused beyond
 * {@link io.github.glandais.gpx.tile.HttpTileFetcher#DEFAULT_MAX_TILE_BYTES} (4 MiB, configurable:
 * {@code MapterhornConfig.withMaxTileBytes}, {@code TileServerConfig.withMaxTileBytes}); an image
 * must declare the expected size (Mapterhorn: the configured tile size, 512) or, for map tiles, at
 * most {@value io.github.glandais.gpx.tile.TileImages#MAX_SIDE_PX} px a side, checked before any
 * pixel is decoded. Either gives a {@link io.github.glandais.gpx.tile.TileException} naming the tile
 * and its URL, never an {@link OutOfMemoryError}.
 *
 * <p><b>Deadlines and manners.</b> A batch of tiles (a map, a document's elevation fix) has a {@link
 * io.github.glandais.gpx.tile.FetchDeadline} on top of each tile's timeout; {@code 429} and {@code 503}
 * are retried after {@code Retry-After} a bounded number of times; redirects are followed only to the
 * same host.
 */
package io.github.glandais.gpx.tile;
