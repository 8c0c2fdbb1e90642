package io.github.glandais.gpx.map;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.map.mercator.Framing;
import io.github.glandais.gpx.map.mercator.GeoBounds;
import io.github.glandais.gpx.map.mercator.MapFrame;
import io.github.glandais.gpx.map.mercator.WebMercator;
import io.github.glandais.gpx.map.tile.HttpTileFetcher;
import io.github.glandais.gpx.map.tile.TileDiskCache;
import io.github.glandais.gpx.map.tile.TileFetcher;
import io.github.glandais.gpx.map.tile.TileServerConfig;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicInteger;
import javax.imageio.ImageIO;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.MemoryCacheImageInputStream;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Draws a GPX over raster map tiles ("static map with map tiles").
 *
 * <p>The map is framed by a {@link Framing} within the server's zoom range; the tiles it covers are
 * fetched in parallel ({@link TileServerConfig#parallelism()} at a time), read from and stored in
 * the disk cache, and drawn at their native resolution. A tile is stored only after it has been
 * decoded, so an error page or a truncated body is never cached nor drawn: a tile that fails (HTTP
 * status other than 2xx, timeout, undecodable body, offline cache miss) leaves the neutral
 * background {@link #BACKGROUND} and is listed in {@link MapImage#failedTiles()} — the map is still
 * produced. Rows beyond the Mercator world's poles are background too, but not failures.
 *
 * <p>Over the tiles: each path as an anti-aliased line ({@link TrackStyle}), its start and finish
 * markers, the waypoints with their names, and the attribution text of the tile server, drawn in
 * the bottom-right corner.
 *
 * <pre>{@code
 * TileMapProducer producer = new TileMapProducer(TileServerConfig.openStreetMap()
 *         .withUserAgent("my-app/1.0 (me@example.org)").withCacheDir(cacheDir));
 * MapImage map = producer.produce(gpx, Framing.fitWithin(1024));
 * map.writePng(Path.of("ride.png"));
 * map.failedTiles().forEach(t -> log.warn("missing tile {}", t));
 * }</pre>
 *
 * <p>Thread-safe: a producer may render several maps at once.
 */
public final class TileMapProducer {

    /** Colour of areas without a tile (failed tiles, beyond the poles). */
    public static final Color BACKGROUND = new Color(221, 221, 221);

    private static final Logger LOG = LoggerFactory.getLogger(TileMapProducer.class);

    private final TileServerConfig config;
    private final TileFetcher fetcher;
    private final TileDiskCache cache;

    /**
     * A producer fetching over HTTP (or, in offline mode, from the disk cache only).
     *
     * @param config the tile server settings
     */
    public TileMapProducer(TileServerConfig config) {
        this(config, config.offline() ? null : new HttpTileFetcher(config));
    }

    /**
     * A producer with its own tile source; the disk cache and offline mode of {@code config} still
     * apply.
     *
     * @param config the tile server settings (zoom range, attribution, parallelism, cache)
     * @param fetcher where tiles come from, or {@code null} to use the disk cache only
     */
    public TileMapProducer(TileServerConfig config, TileFetcher fetcher) {
        this.config = Objects.requireNonNull(config, "config");
        this.fetcher = config.offline() ? null : fetcher;
        this.cache = config.cacheDir() == null ? null : new TileDiskCache(config.cacheDir(), config.urlTemplate());
        if (this.fetcher == null && this.cache == null) {
            throw new IllegalArgumentException("a tile map needs a tile fetcher or a disk cache");
        }
    }

    /** @return the tile server settings */
    public TileServerConfig getConfig() {
        return config;
    }

    /**
     * Renders a map with the default {@link TrackStyle}.
     *
     * @param gpx the document: its paths and waypoints are framed and drawn
     * @param framing how to choose the zoom and the size
     * @return the map and the tiles that failed
     * @throws IllegalArgumentException when the document has no point and no waypoint
     */
    public MapImage produce(GPX gpx, Framing framing) {
        return produce(gpx, framing, TrackStyle.defaults());
    }

    /**
     * Renders a map.
     *
     * @param gpx the document: its paths and waypoints are framed and drawn
     * @param framing how to choose the zoom and the size
     * @param style how to draw the track
     * @return the map and the tiles that failed
     * @throws IllegalArgumentException when the document has no point and no waypoint
     */
    public MapImage produce(GPX gpx, Framing framing, TrackStyle style) {
        MapFrame frame = framing.frame(GeoBounds.of(gpx), config.minZoom(), config.maxZoom());
        return render(gpx, frame, style);
    }

    /**
     * Renders a map on a given frame.
     *
     * @param gpx the document to draw (may be empty: then only the tiles are drawn)
     * @param frame the window to draw
     * @param style how to draw the track
     * @return the map and the tiles that failed
     */
    public MapImage render(GPX gpx, MapFrame frame, TrackStyle style) {
        BufferedImage image = new BufferedImage(frame.widthPx(), frame.heightPx(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = Painter.graphics(image);
        try {
            g.setColor(BACKGROUND);
            g.fillRect(0, 0, frame.widthPx(), frame.heightPx());
            List<FailedTile> failed = drawTiles(g, frame);
            drawOverlay(g, gpx, frame, style);
            Painter.attribution(g, config.attribution(), frame.widthPx(), frame.heightPx());
            return new MapImage(image, frame, failed);
        } finally {
            g.dispose();
        }
    }

    private List<FailedTile> drawTiles(Graphics2D g, MapFrame frame) {
        int zoom = frame.zoom();
        int size = WebMercator.TILE_SIZE_PX;
        int count = WebMercator.tileCount(zoom);
        long tx0 = Math.floorDiv(frame.leftPx(), size);
        long tx1 = Math.floorDiv(frame.leftPx() + frame.widthPx() - 1, size);
        long ty0 = Math.max(0, Math.floorDiv(frame.topPx(), size));
        long ty1 = Math.min(count - 1L, Math.floorDiv(frame.topPx() + frame.heightPx() - 1, size));
        // unique tiles (a map wider than the world shows some twice)
        Map<Long, int[]> unique = new LinkedHashMap<>();
        for (long ty = ty0; ty <= ty1; ty++) {
            for (long tx = tx0; tx <= tx1; tx++) {
                int x = WebMercator.wrapTileX(tx, zoom);
                unique.putIfAbsent(((long) x << 32) | ty, new int[] {x, (int) ty});
            }
        }
        Map<Long, Result> results = fetchAll(zoom, unique);
        List<FailedTile> failed = new ArrayList<>();
        for (Result r : results.values()) {
            if (r.failure != null) {
                failed.add(r.failure);
            }
        }
        for (long ty = ty0; ty <= ty1; ty++) {
            for (long tx = tx0; tx <= tx1; tx++) {
                int x = WebMercator.wrapTileX(tx, zoom);
                Result r = results.get(((long) x << 32) | ty);
                if (r != null && r.image != null) {
                    int dx = (int) (tx * size - frame.leftPx());
                    int dy = (int) (ty * size - frame.topPx());
                    g.drawImage(r.image, dx, dy, size, size, null);
                }
            }
        }
        return failed;
    }

    private Map<Long, Result> fetchAll(int zoom, Map<Long, int[]> tiles) {
        Map<Long, Result> results = new LinkedHashMap<>();
        if (tiles.isEmpty()) {
            return results;
        }
        ExecutorService pool =
                Executors.newFixedThreadPool(Math.min(config.parallelism(), tiles.size()), new DaemonThreads());
        try {
            Map<Long, Future<Result>> futures = new LinkedHashMap<>();
            for (Map.Entry<Long, int[]> e : tiles.entrySet()) {
                int x = e.getValue()[0];
                int y = e.getValue()[1];
                futures.put(e.getKey(), pool.submit(() -> load(zoom, x, y)));
            }
            for (Map.Entry<Long, Future<Result>> e : futures.entrySet()) {
                int[] xy = tiles.get(e.getKey());
                Result r;
                try {
                    r = e.getValue().get();
                } catch (InterruptedException ie) {
                    Thread.currentThread().interrupt();
                    r = Result.failed(new FailedTile(zoom, xy[0], xy[1], "interrupted"));
                } catch (ExecutionException ee) {
                    r = Result.failed(new FailedTile(zoom, xy[0], xy[1], String.valueOf(ee.getCause())));
                }
                results.put(e.getKey(), r);
            }
        } finally {
            pool.shutdownNow();
        }
        return results;
    }

    /** One tile: the disk cache first, then the fetcher; stored only once decoded. */
    private Result load(int zoom, int x, int y) {
        if (cache != null) {
            try {
                Optional<byte[]> cached = cache.read(zoom, x, y);
                if (cached.isPresent()) {
                    BufferedImage img = decode(cached.get());
                    if (img != null) {
                        return Result.ok(img);
                    }
                    LOG.warn("cached tile {} is undecodable, removing it", cache.file(zoom, x, y));
                    cache.delete(zoom, x, y);
                }
            } catch (IOException e) {
                LOG.warn("cannot read cached tile {}/{}/{}: {}", zoom, x, y, e.toString());
            }
        }
        if (fetcher == null) {
            return Result.failed(new FailedTile(
                    zoom,
                    x,
                    y,
                    "offline and not in the cache: " + (cache == null ? "no cache" : cache.file(zoom, x, y))));
        }
        byte[] bytes;
        try {
            bytes = fetcher.fetch(zoom, x, y);
        } catch (IOException | RuntimeException e) {
            String msg = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
            return Result.failed(new FailedTile(zoom, x, y, msg));
        }
        BufferedImage img = bytes == null ? null : decode(bytes);
        if (img == null) {
            return Result.failed(new FailedTile(
                    zoom,
                    x,
                    y,
                    "undecodable tile image ("
                            + (bytes == null ? "no" : Integer.toString(bytes.length)) + " bytes) from "
                            + config.url(zoom, x, y)));
        }
        if (cache != null) {
            try {
                cache.write(zoom, x, y, bytes);
            } catch (IOException e) {
                LOG.warn("cannot store tile {}/{}/{} in the cache: {}", zoom, x, y, e.toString());
            }
        }
        return Result.ok(img);
    }

    /** @return the decoded image, or {@code null} when the bytes are not a readable image */
    static BufferedImage decode(byte[] bytes) {
        // in memory, not ImageIO's file cache; ImageIO.read closes the stream
        ImageInputStream in = new MemoryCacheImageInputStream(new ByteArrayInputStream(bytes));
        try {
            return ImageIO.read(in);
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    private void drawOverlay(Graphics2D g, GPX gpx, MapFrame frame, TrackStyle style) {
        List<Painter.Projected> projected = new ArrayList<>();
        for (GPXPath path : gpx.getPaths()) {
            if (!path.isEmpty()) {
                projected.add(Painter.Projected.of(path, frame));
            }
        }
        for (Painter.Projected p : projected) {
            Painter.strokePath(g, p, style.color(), style.widthPx(), style.casing());
        }
        if (style.waypoints()) {
            for (GPXWaypoint w : gpx.getWaypoints()) {
                Painter.waypoint(g, frame.xPx(w.lonDeg()), frame.yPx(w.latDeg()), w.name(), frame.widthPx());
            }
        }
        if (style.markers()) {
            for (Painter.Projected p : projected) {
                Painter.startAndFinish(g, p);
            }
        }
    }

    private static final class Result {
        final BufferedImage image;
        final FailedTile failure;

        private Result(BufferedImage image, FailedTile failure) {
            this.image = image;
            this.failure = failure;
        }

        static Result ok(BufferedImage image) {
            return new Result(image, null);
        }

        static Result failed(FailedTile failure) {
            return new Result(null, failure);
        }
    }

    private static final class DaemonThreads implements ThreadFactory {
        private static final AtomicInteger COUNT = new AtomicInteger();

        @Override
        public Thread newThread(Runnable r) {
            Thread t = new Thread(r, "gpx2web-tiles-" + COUNT.incrementAndGet());
            t.setDaemon(true);
            return t;
        }
    }
}
