/**
 * Raster map tiles: {@link io.github.glandais.gpx.map.tile.TileServerConfig} (URL template,
 * User-Agent, attribution, timeouts, cache), {@link io.github.glandais.gpx.map.tile.TileFetcher}
 * (the I/O boundary) with its HTTP implementation {@link
 * io.github.glandais.gpx.map.tile.HttpTileFetcher}, and {@link
 * io.github.glandais.gpx.map.tile.TileDiskCache}.
 *
 * <pre>{@code
 * TileServerConfig osm = TileServerConfig.openStreetMap()
 *         .withUserAgent("my-app/2.0 (me@example.org)")
 *         .withCacheDir(Path.of(System.getProperty("user.home"), ".cache", "gpx2web"));
 * byte[] png = new HttpTileFetcher(osm).fetch(11, 1054, 743);
 * }</pre>
 */
package io.github.glandais.gpx.map.tile;
