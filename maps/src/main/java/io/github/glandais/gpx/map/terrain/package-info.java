/**
 * Terrain rendering for the elevation map: {@link io.github.glandais.gpx.map.terrain.TerrainTileSource}
 * (the elevation tile boundary, served by the elevation fixer's Mapterhorn client), {@link
 * io.github.glandais.gpx.map.terrain.HornHillshade} (Horn's slope/aspect hillshading, light from the
 * north-west) and {@link io.github.glandais.gpx.map.terrain.ElevationColorRamp}.
 *
 * <pre>{@code
 * double[] shade = HornHillshade.northWest().shade(eleWithBorder, w, h, cellSizeMPerRow);
 * int rgb = ElevationColorRamp.scale(ElevationColorRamp.ground(0.4), 0.3 + 0.9 * shade[0]);
 * }</pre>
 */
package io.github.glandais.gpx.map.terrain;
