package io.github.glandais.gpx.map;

import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.map.mercator.MapFrame;
import io.github.glandais.gpx.map.mercator.WebMercator;
import io.github.glandais.gpx.map.terrain.TerrainTileSource;
import io.github.glandais.gpx.tile.FetchDeadline;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * The terrain tiles under a map frame, loaded in parallel, sampled bilinearly over pixel centres in
 * display pixels. Tiles that fail are recorded and read as NaN.
 */
final class TerrainGrid {

    private final int tileSizePx;
    private final int terrainZoom;
    private final int tileCount;
    /** Terrain pixels per display pixel. */
    private final double scale;

    private final long left;
    private final long top;
    private final Map<Long, float[]> tiles;
    private final List<FailedTile> failed;
    private long lastKey = Long.MIN_VALUE;
    private float[] lastTile;

    private TerrainGrid(
            int tileSizePx,
            int terrainZoom,
            double scale,
            long left,
            long top,
            Map<Long, float[]> tiles,
            List<FailedTile> failed) {
        this.tileSizePx = tileSizePx;
        this.terrainZoom = terrainZoom;
        this.tileCount = WebMercator.tileCount(terrainZoom);
        this.scale = scale;
        this.left = left;
        this.top = top;
        this.tiles = tiles;
        this.failed = failed;
    }

    /**
     * Loads the tiles covering a frame plus a one-pixel border.
     *
     * @param source the tiles
     * @param tileSizePx their size
     * @param maxTerrainZoom the largest zoom the source has
     * @param frame the map
     * @param parallelism how many tiles to load at once
     * @param mapDeadline the longest time loading the tiles may take; those not loaded by then fail
     * @throws LimitExceededException when the tiles hold more than {@link
     *     PixelBudget#ELEVATION_MAP_MAX_TERRAIN_PIXELS} pixels
     */
    static TerrainGrid load(
            TerrainTileSource source,
            int tileSizePx,
            int maxTerrainZoom,
            MapFrame frame,
            int parallelism,
            Duration mapDeadline) {
        int shift = Integer.numberOfTrailingZeros(tileSizePx) - 8; // log2(tileSize / 256)
        int zt = Math.max(0, Math.min(maxTerrainZoom, frame.zoom() - shift));
        double scale = tileSizePx * Math.pow(2, zt) / (WebMercator.TILE_SIZE_PX * Math.pow(2, frame.zoom()));
        int n = WebMercator.tileCount(zt);
        long maxPx = (long) n * tileSizePx - 1;
        long gx0 = (long) Math.floor((frame.leftPx() - 1 + 0.5) * scale - 0.5);
        long gx1 = (long) Math.floor((frame.leftPx() + frame.widthPx() + 0.5) * scale - 0.5) + 1;
        long gy0 = Math.max(0, (long) Math.floor((frame.topPx() - 1 + 0.5) * scale - 0.5));
        long gy1 = Math.min(maxPx, (long) Math.floor((frame.topPx() + frame.heightPx() + 0.5) * scale - 0.5) + 1);
        Map<Long, int[]> wanted = new LinkedHashMap<>();
        for (long ty = Math.floorDiv(gy0, tileSizePx); ty <= Math.floorDiv(gy1, tileSizePx); ty++) {
            for (long tx = Math.floorDiv(gx0, tileSizePx); tx <= Math.floorDiv(gx1, tileSizePx); tx++) {
                int x = WebMercator.wrapTileX(tx, zt);
                wanted.putIfAbsent(key(x, (int) ty), new int[] {x, (int) ty});
            }
        }
        long terrainPixels = (long) wanted.size() * tileSizePx * tileSizePx;
        if (terrainPixels > PixelBudget.ELEVATION_MAP_MAX_TERRAIN_PIXELS) {
            throw new LimitExceededException(
                    "elevation map at zoom " + frame.zoom() + ": " + wanted.size() + " terrain tiles of " + tileSizePx
                            + " px at zoom " + zt + ", " + LimitExceededException.amountOf(terrainPixels)
                            + " terrain pixels, more than the limit of "
                            + LimitExceededException.amountOf(PixelBudget.ELEVATION_MAP_MAX_TERRAIN_PIXELS)
                            + " (PixelBudget.ELEVATION_MAP_MAX_TERRAIN_PIXELS; lower --width/--height or --zoom)",
                    "pixels",
                    terrainPixels,
                    PixelBudget.ELEVATION_MAP_MAX_TERRAIN_PIXELS);
        }
        FetchDeadline deadline = FetchDeadline.start("the elevation map", mapDeadline);
        Map<Long, float[]> tiles = new HashMap<>();
        List<FailedTile> failed = new ArrayList<>();
        if (!wanted.isEmpty() && gy0 <= gy1) {
            ExecutorService pool = Executors.newFixedThreadPool(Math.min(parallelism, wanted.size()), r -> {
                Thread t = new Thread(r, "gpx2web-terrain");
                t.setDaemon(true);
                return t;
            });
            try {
                Map<Long, Future<float[]>> futures = new LinkedHashMap<>();
                for (Map.Entry<Long, int[]> e : wanted.entrySet()) {
                    int x = e.getValue()[0];
                    int y = e.getValue()[1];
                    futures.put(e.getKey(), pool.submit(() -> source.getTile(zt, x, y)));
                }
                int expected = tileSizePx * tileSizePx;
                boolean late = false;
                for (Map.Entry<Long, Future<float[]>> e : futures.entrySet()) {
                    int[] xy = wanted.get(e.getKey());
                    if (late) {
                        failed.add(new FailedTile(zt, xy[0], xy[1], deadline.describe()));
                        continue;
                    }
                    try {
                        float[] tile = e.getValue().get(Math.max(0, deadline.remainingNanos()), TimeUnit.NANOSECONDS);
                        if (tile == null || tile.length != expected) {
                            failed.add(new FailedTile(
                                    zt,
                                    xy[0],
                                    xy[1],
                                    "terrain tile has "
                                            + (tile == null ? "no" : Integer.toString(tile.length))
                                            + " values, expected "
                                            + expected));
                        } else {
                            tiles.put(e.getKey(), tile);
                        }
                    } catch (TimeoutException te) {
                        late = true;
                        failed.add(new FailedTile(zt, xy[0], xy[1], deadline.describe()));
                        // interrupts the loads still running
                        pool.shutdownNow();
                    } catch (InterruptedException ie) {
                        Thread.currentThread().interrupt();
                        failed.add(new FailedTile(zt, xy[0], xy[1], "interrupted"));
                    } catch (ExecutionException ee) {
                        Throwable c = ee.getCause();
                        failed.add(new FailedTile(
                                zt,
                                xy[0],
                                xy[1],
                                c.getMessage() == null ? c.getClass().getSimpleName() : c.getMessage()));
                    }
                }
            } finally {
                pool.shutdownNow();
            }
        }
        return new TerrainGrid(tileSizePx, zt, scale, frame.leftPx(), frame.topPx(), tiles, failed);
    }

    private static long key(int x, int y) {
        return ((long) x << 32) | (y & 0xFFFFFFFFL);
    }

    List<FailedTile> failedTiles() {
        return failed;
    }

    int terrainZoom() {
        return terrainZoom;
    }

    /** One terrain pixel, NaN when missing or beyond the poles. */
    private double pixel(long gx, long gy) {
        if (gy < 0 || gy >= (long) tileCount * tileSizePx) {
            return Double.NaN;
        }
        long tx = Math.floorDiv(gx, tileSizePx);
        long ty = gy / tileSizePx;
        long k = key(WebMercator.wrapTileX(tx, terrainZoom), (int) ty);
        float[] tile;
        if (k == lastKey) {
            tile = lastTile;
        } else {
            tile = tiles.get(k);
            lastKey = k;
            lastTile = tile;
        }
        if (tile == null) {
            return Double.NaN;
        }
        int u = (int) (gx - tx * tileSizePx);
        int v = (int) (gy - ty * tileSizePx);
        return tile[v * tileSizePx + u];
    }

    /**
     * Bilinear elevation at an image position.
     *
     * @param xPx image x, pixels (pixel centres at +0.5)
     * @param yPx image y, pixels
     * @return metres, NaN when a needed pixel is missing
     */
    double eleAt(double xPx, double yPx) {
        double gx = (left + xPx) * scale - 0.5;
        double gy = (top + yPx) * scale - 0.5;
        long ix = (long) Math.floor(gx);
        long iy = (long) Math.floor(gy);
        double fx = gx - ix;
        double fy = gy - iy;
        long maxY = (long) tileCount * tileSizePx - 1;
        long iy0 = Math.max(0, Math.min(maxY, iy));
        long iy1 = Math.max(0, Math.min(maxY, iy + 1));
        if ((top + yPx) < 0 || (top + yPx) * scale > maxY + 1) {
            return Double.NaN;
        }
        double a = pixel(ix, iy0);
        double b = pixel(ix + 1, iy0);
        double c = pixel(ix, iy1);
        double d = pixel(ix + 1, iy1);
        return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
    }

    /**
     * @return elevations at the centres of the frame's pixels plus a one-pixel border, row-major,
     *     {@code (width + 2) × (height + 2)}
     */
    double[] sampleWithBorder(int widthPx, int heightPx) {
        int stride = widthPx + 2;
        double[] out = new double[stride * (heightPx + 2)];
        for (int r = 0; r < heightPx + 2; r++) {
            double y = r - 1 + 0.5;
            for (int c = 0; c < stride; c++) {
                out[r * stride + c] = eleAt(c - 1 + 0.5, y);
            }
        }
        return out;
    }
}
