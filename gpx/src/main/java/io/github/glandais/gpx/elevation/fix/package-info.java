/**
 * Elevation from Mapterhorn terrain tiles: {@link io.github.glandais.gpx.elevation.fix.GPXElevationFixer}
 * sets every point's elevation from Terrarium-encoded WebP tiles (zoom 12, 512 px, bilinear between
 * the four surrounding pixel centres) read through {@link
 * io.github.glandais.gpx.elevation.fix.MapterhornTileSource} (disk cache {@code
 * <cache>/mapterhorn/{z}/{x}/{y}.webp}, bounded memory cache, one download per tile), configured by
 * {@link io.github.glandais.gpx.elevation.fix.MapterhornConfig}.
 *
 * <pre>{@code
 * MapterhornConfig config = MapterhornConfig.defaults()
 *         .withTileUrlTemplate("https://mirror.example.org/terrain/{z}/{x}/{y}.webp")
 *         .withCacheRoot(Path.of("/var/cache/gpx2web"));
 * GPXElevationFixer fixer = new GPXElevationFixer(config);
 * fixer.fixElevation(gpx);                                   // every path, in parallel
 * double eleM = fixer.getTileSource().getElevationM(45.832905, 6.864688);
 * }</pre>
 *
 * <p><b>Pixel convention.</b> Pixel (i, j) of the global pixel grid covers [i, i+1) × [j, j+1) and
 * its value sits at its centre (i + 0.5, j + 0.5): web tiles are "pixel is area" (tile edges are
 * the tile bounds, neighbours share no pixel). A point is interpolated between the four centres
 * around it, reading the neighbour tiles within half a pixel of a tile edge, wrapping across the
 * antimeridian and clamping at the Web-Mercator limit ±85.0511°.
 *
 * <p><b>Errors.</b> Any failure to obtain a tile is an {@link java.io.UncheckedIOException} naming
 * the tile and its URL; nothing bad is cached and no elevation is made up.
 *
 * <p><b>Attribution.</b> Elevation data is © Mapterhorn and its upstream sources (mostly CC BY
 * 4.0): credit them when you publish results.
 */
package io.github.glandais.gpx.elevation.fix;
