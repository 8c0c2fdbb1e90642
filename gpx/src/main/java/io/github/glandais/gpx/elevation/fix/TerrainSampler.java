package io.github.glandais.gpx.elevation.fix;

import io.github.glandais.gpx.tile.TileKey;
import io.github.glandais.gpx.util.Checks;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * Bilinear elevation lookup on a Web-Mercator grid of Terrarium tiles at one zoom.
 *
 * <h2>Pixel convention</h2>
 *
 * In global pixel coordinates at zoom {@code z} (x from 0 at 180° W to {@code W = tileSize·2^z} at
 * 180° E, y from 0 at 85.0511° N to {@code W} at 85.0511° S), pixel {@code (i, j)} covers the square
 * {@code [i, i+1) × [j, j+1)} and its value is located at its centre {@code (i + 0.5, j + 0.5)}.
 * This is "pixel is area", the convention of web map tiles: a tile's outer edges are exactly the
 * tile's bounds, neighbouring tiles share no pixel, and each pixel is the terrain over its square.
 * Reading the value at the pixel's corner instead (pixel is point) would shift the whole surface by
 * half a pixel, 9.6 m south-east at the equator at zoom 12, and would make a tile's last row and
 * column undefined.
 *
 * <p>A point {@code (x, y)} is therefore interpolated between the four pixel centres around it:
 * {@code i0 = floor(x − 0.5)}, {@code j0 = floor(y − 0.5)}, weights {@code x − 0.5 − i0} and {@code
 * y − 0.5 − j0}. Within the outer half pixel of a tile the four centres span two or four tiles and
 * the neighbour tiles are read. Columns wrap across the antimeridian (column {@code W} is column
 * 0); rows are clamped at the Mercator limit ±85.0511° (beyond the centre of the first or last row
 * the value is that row's), and latitudes beyond that limit are clamped to it.
 *
 * <p>Subclasses supply the tiles; {@link #tile(int, int)} is called once per lookup in the common
 * case (all four pixels in one tile) and up to four times near tile edges. No allocation per lookup.
 */
abstract class TerrainSampler {

    /** {@code atan(sinh(π))}: the latitude of the top edge of the Web-Mercator square, degrees. */
    static final double MAX_LAT_DEG = Math.toDegrees(Math.atan(Math.sinh(Math.PI)));

    private static final double DEG_TO_RAD = Math.PI / 180.0;
    private static final double INV_4PI = 1.0 / (4.0 * Math.PI);

    final int zoom;
    final int tileSize;
    private final long worldPx;
    private final double worldPxD;
    private final double pxPerDeg;

    TerrainSampler(int zoom, int tileSize) {
        this.zoom = zoom;
        this.tileSize = tileSize;
        this.worldPx = (long) tileSize << zoom;
        this.worldPxD = worldPx;
        this.pxPerDeg = worldPxD / 360.0;
    }

    /**
     * @param tx a tile column at {@link #zoom}, in [0, 2^zoom)
     * @param ty a tile row, in [0, 2^zoom)
     * @return the tile's elevations, row-major, not to be modified
     */
    abstract float[] tile(int tx, int ty);

    /**
     * @param latDeg latitude, degrees in [-90, 90] (clamped to ±85.0511°)
     * @param lonDeg longitude, degrees, finite (wrapped into [-180, 180))
     * @return the bilinear elevation, metres
     * @throws IllegalArgumentException when the latitude is NaN or outside [-90, 90], or the longitude
     *     is not finite
     */
    final double elevationM(double latDeg, double lonDeg) {
        Checks.check(latDeg >= -90.0 && latDeg <= 90.0, "latitude", "in [-90, 90] degrees", latDeg);
        if (!(lonDeg >= -180.0 && lonDeg <= 180.0)) {
            Checks.finite("longitude", lonDeg);
            lonDeg -= 360.0 * Math.floor((lonDeg + 180.0) / 360.0);
        }
        double lat = latDeg > MAX_LAT_DEG ? MAX_LAT_DEG : (latDeg < -MAX_LAT_DEG ? -MAX_LAT_DEG : latDeg);
        double s = Math.sin(lat * DEG_TO_RAD);
        // Web-Mercator y = W · (1/2 − atanh(sin φ) / 2π), then shifted by half a pixel to centres
        double gx = (lonDeg + 180.0) * pxPerDeg - 0.5;
        double gy = (0.5 - Math.log((1.0 + s) / (1.0 - s)) * INV_4PI) * worldPxD - 0.5;
        double fx = Math.floor(gx);
        double fy = Math.floor(gy);
        double wx = gx - fx;
        double wy = gy - fy;
        long i0 = (long) fx;
        if (i0 < 0) {
            i0 += worldPx;
        } else if (i0 >= worldPx) {
            i0 -= worldPx;
        }
        long j0 = (long) fy;
        int size = tileSize;
        int ti = (int) (i0 / size);
        int li = (int) (i0 - (long) ti * size);
        if (j0 >= 0 && j0 < worldPx - 1 && li < size - 1) {
            int tj = (int) (j0 / size);
            int lj = (int) (j0 - (long) tj * size);
            if (lj < size - 1) {
                float[] t = tile(ti, tj);
                int k = lj * size + li;
                double top = t[k] + (t[k + 1] - t[k]) * wx;
                double bottom = t[k + size] + (t[k + size + 1] - t[k + size]) * wx;
                return top + (bottom - top) * wy;
            }
        }
        return acrossTiles(i0, j0, wx, wy);
    }

    /** The four pixel centres span several tiles, wrap around the antimeridian or pass a pole. */
    private double acrossTiles(long i0, long j0, double wx, double wy) {
        // a neighbour with weight 0 is not read (a point on a pixel centre needs no other tile)
        long i1 = wx == 0 ? i0 : (i0 + 1 == worldPx ? 0 : i0 + 1);
        long last = worldPx - 1;
        long ja = j0 < 0 ? 0 : (j0 > last ? last : j0);
        long jb = wy == 0 ? ja : (j0 + 1 < 0 ? 0 : (j0 + 1 > last ? last : j0 + 1));
        double v00 = pixel(i0, ja);
        double v10 = pixel(i1, ja);
        double v01 = pixel(i0, jb);
        double v11 = pixel(i1, jb);
        double top = v00 + (v10 - v00) * wx;
        double bottom = v01 + (v11 - v01) * wx;
        return top + (bottom - top) * wy;
    }

    private double pixel(long i, long j) {
        int size = tileSize;
        int ti = (int) (i / size);
        int tj = (int) (j / size);
        float[] t = tile(ti, tj);
        return t[(int) (j - (long) tj * size) * size + (int) (i - (long) ti * size)];
    }

    /**
     * A sampler remembering the last tiles it used (8 slots, direct-mapped on the tile coordinates),
     * so a path, or points scattered over a few tiles, never goes back to the shared cache; for one
     * thread.
     */
    static final class Memo extends TerrainSampler {
        private static final int SLOTS = 8;
        private final MapterhornTileSource source;
        private final int[] xs = new int[SLOTS];
        private final int[] ys = new int[SLOTS];
        private final float[][] tiles = new float[SLOTS][];

        Memo(MapterhornTileSource source) {
            super(source.getConfig().zoom(), source.getConfig().tileSize());
            this.source = source;
        }

        /** Forgets the remembered tiles (so they are only in the shared, bounded cache). */
        void forget() {
            Arrays.fill(tiles, null);
        }

        @Override
        float[] tile(int tx, int ty) {
            int slot = (tx + 3 * ty) & (SLOTS - 1);
            float[] t = tiles[slot];
            if (t != null && xs[slot] == tx && ys[slot] == ty) {
                return t;
            }
            t = source.tileData(zoom, tx, ty);
            tiles[slot] = t;
            xs[slot] = tx;
            ys[slot] = ty;
            return t;
        }
    }

    /**
     * Records which tiles lookups read, without reading any (every tile is a shared array of zeros):
     * exactly the tiles the same lookups on a real sampler would need, so they can be fetched
     * concurrently beforehand.
     */
    static final class Recorder extends TerrainSampler {
        private final float[] zeros;
        private final Set<TileKey> tiles = new LinkedHashSet<>();
        private final List<TileKey> added = new ArrayList<>();

        Recorder(int zoom, int tileSize) {
            super(zoom, tileSize);
            this.zeros = new float[tileSize * tileSize];
        }

        @Override
        float[] tile(int tx, int ty) {
            TileKey k = new TileKey(zoom, tx, ty);
            if (tiles.add(k)) {
                added.add(k);
            }
            return zeros;
        }

        /** Records the tiles of one lookup; {@link #undoLast()} forgets those it added. */
        void record(double latDeg, double lonDeg) {
            added.clear();
            elevationM(latDeg, lonDeg);
        }

        void undoLast() {
            tiles.removeAll(added);
            added.clear();
        }

        Set<TileKey> tiles() {
            return tiles;
        }

        void clear() {
            tiles.clear();
            added.clear();
        }
    }
}
