/**
 * Static pictures of a ride: {@link io.github.glandais.gpx.map.TileMapProducer} (the track over web
 * map tiles), {@link io.github.glandais.gpx.map.ElevationMapProducer} (the track over its
 * hillshaded terrain from the Mapterhorn tiles of the elevation fixer) and {@link
 * io.github.glandais.gpx.map.ElevationProfileProducer} (the elevation profile with its climbs). The
 * geometry is in {@code map.mercator}, the tile client in {@code map.tile}, the terrain rendering in
 * {@code map.terrain}.
 *
 * <pre>{@code
 * GPX gpx = new GPXFileReader().read(Path.of("ventoux.gpx"));
 *
 * TileMapProducer maps = new TileMapProducer(TileServerConfig.openStreetMap()
 *         .withUserAgent("my-app/1.0 (me@example.org)")
 *         .withCacheDir(Path.of(System.getProperty("user.home"), ".cache", "gpx2web")));
 * MapImage map = maps.produce(gpx, Framing.fitWithin(1024));
 * map.writePng(Path.of("ventoux-map.png"));          // map.failedTiles(): what could not be drawn
 *
 * MapterhornTileSource terrain = new MapterhornTileSource(MapterhornConfig.defaults());
 * new ElevationMapProducer(terrain).produce(gpx, Framing.fitInto(800, 600))
 *         .writePng(Path.of("ventoux-elevation.png"));
 *
 * Png.write(new ElevationProfileProducer().produce(gpx), Path.of("ventoux-profile.png"));
 * }</pre>
 *
 * <p>Failures to get a tile never abort a map: the tile's area is drawn in a neutral grey and the
 * tile is listed in {@link io.github.glandais.gpx.map.MapImage#failedTiles()}. Nothing to frame (no
 * point, no waypoint) is an {@link java.lang.IllegalArgumentException}.
 */
package io.github.glandais.gpx.map;
