package io.github.glandais.gpx.map.testsupport;

import io.github.glandais.gpx.map.mercator.WebMercator;
import io.github.glandais.gpx.map.terrain.TerrainTileSource;
import java.awt.image.BufferedImage;

/**
 * Closed-form terrains for the elevation-map tests, turned into tiles: a {@link TerrainTileSource}
 * evaluating the function at every pixel centre, or Terrarium-encoded PNG tiles for a tile server.
 */
public final class SyntheticTerrain {

    /** An elevation function. */
    @FunctionalInterface
    public interface Surface {
        /**
         * @return metres at that position, NaN for no data
         */
        double eleM(double latDeg, double lonDeg);
    }

    private SyntheticTerrain() {}

    /**
     * The elevations of a tile, evaluated at its pixel centres.
     *
     * @param surface the terrain
     * @param tileSizePx the tile size
     */
    public static float[] tile(Surface surface, int tileSizePx, int zoom, int x, int y) {
        float[] out = new float[tileSizePx * tileSizePx];
        // world pixels at this zoom for this tile size, expressed at the 256 px zoom of equal scale
        double worldPx = (double) tileSizePx * (1L << zoom);
        for (int v = 0; v < tileSizePx; v++) {
            double gy = (double) y * tileSizePx + v + 0.5;
            double lat = Math.toDegrees(Math.atan(Math.sinh(Math.PI * (1 - 2 * gy / worldPx))));
            for (int u = 0; u < tileSizePx; u++) {
                double gx = (double) x * tileSizePx + u + 0.5;
                double lon = gx / worldPx * 360 - 180;
                out[v * tileSizePx + u] = (float) surface.eleM(lat, lon);
            }
        }
        return out;
    }

    /** @return a tile source of that surface */
    public static TerrainTileSource source(Surface surface, int tileSizePx) {
        return (z, x, y) -> tile(surface, tileSizePx, z, x, y);
    }

    /** @return a Terrarium-encoded tile of that surface ({@code R·256 + G + B/256 − 32768}) */
    public static BufferedImage terrarium(Surface surface, int tileSizePx, int zoom, int x, int y) {
        float[] ele = tile(surface, tileSizePx, zoom, x, y);
        BufferedImage img = new BufferedImage(tileSizePx, tileSizePx, BufferedImage.TYPE_INT_RGB);
        for (int v = 0; v < tileSizePx; v++) {
            for (int u = 0; u < tileSizePx; u++) {
                double e = ele[v * tileSizePx + u] + 32768.0;
                int whole = (int) Math.floor(e);
                int r = whole >> 8;
                int g = whole & 0xFF;
                int b = (int) Math.floor((e - whole) * 256);
                img.setRGB(u, v, (r << 16) | (g << 8) | b);
            }
        }
        return img;
    }

    /**
     * An east-west ridge like the Mont Ventoux: 1 910 m at 44.1739 N 5.2783 E over plains at about
     * 250 m, with gentle valleys.
     */
    public static double ventoux(double latDeg, double lonDeg) {
        double dxKm = (lonDeg - 5.2783) * 111.32 * Math.cos(Math.toRadians(44.17));
        double dyKm = (latDeg - 44.1739) * 110.57;
        double r = Math.sqrt(dxKm * dxKm / (11.0 * 11.0) + dyKm * dyKm / (4.5 * 4.5));
        double ridge = 1660 * Math.exp(-Math.pow(r, 1.4));
        double valleys = 45 * Math.sin(dxKm / 1.7) * Math.cos(dyKm / 1.3) + 30 * Math.sin((dxKm + dyKm) / 0.9);
        return 250 + ridge + valleys * (1 - 0.6 * Math.exp(-r));
    }

    /**
     * Coastal hills like San Diego's North County: the Pacific (below 0 m) west of a coastline near
     * 117.3° W, hills rising inland to about 900 m.
     */
    public static double coastalHills(double latDeg, double lonDeg) {
        double coast = -117.32 + 0.08 * Math.sin((latDeg - 33.0) * 9);
        double inlandKm = (lonDeg - coast) * 111.32 * Math.cos(Math.toRadians(33.1));
        if (inlandKm < 0) {
            return -20 + 2 * inlandKm;
        }
        double x = lonDeg * 40;
        double y = latDeg * 40;
        double hills = 120 * Math.sin(x * 1.3) * Math.cos(y * 1.1)
                + 80 * Math.sin(x * 2.9 + y * 1.7)
                + 40 * Math.cos(x * 5.3 - y * 4.1);
        return Math.max(1, 18 * inlandKm + (hills + 200) * Math.min(1, inlandKm / 8));
    }

    /** @return {@link WebMercator} world width at a zoom for 256 px tiles (for tests) */
    public static double worldPx(int zoom) {
        return WebMercator.worldSizePx(zoom);
    }
}
