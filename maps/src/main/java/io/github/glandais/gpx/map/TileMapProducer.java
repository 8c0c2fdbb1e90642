package io.github.glandais.gpx.map;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.map.mercator.Framing;
import io.github.glandais.gpx.map.mercator.GeoBounds;
import io.github.glandais.gpx.map.mercator.MapFrame;
import io.github.glandais.gpx.map.mercator.WebMercator;
import io.github.glandais.gpx.map.tile.TileServerConfig;
import io.github.glandais.gpx.tile.FetchDeadline;
import io.github.glandais.gpx.tile.HttpTileFetcher;
import io.github.glandais.gpx.tile.TileDiskCache;
import io.github.glandais.gpx.tile.TileException;
import io.github.glandais.gpx.tile.TileFetcher;
import io.github.glandais.gpx.tile.TileImages;
import io.github.glandais.gpx.tile.TileKey;
import io.github.glandais.gpx.tile.TileLoader;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Draws a GPX over raster map tiles ("static map with map tiles").
 *
 * <p>The map is framed by a {@link Framing} within the server's zoom range; the tiles it covers are
 * fetched in parallel ({@link TileServerConfig#parallelism()} at a time) through the shared tile
 * layer ({@link TileLoader}: memory cache, disk cache, one download per tile, byte cap, declared
 * image size checked before decoding), and drawn at their native resolution. A tile is stored only after it has been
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

    /** How many decoded map tiles a producer keeps in memory (about 256 KiB each for 256 px tiles). */
    public static final int MEMORY_TILES = 64;

    private final TileServerConfig config;
    private final TileLoader<BufferedImage> loader;

    /**
     * A producer fetching over HTTP with the shared tile client ({@link HttpTileFetcher}: the
     * configured User-Agent, {@code connectTimeout + requestTimeout} for the whole exchange, at most
     * {@link TileServerConfig#maxTileBytes()} per tile), or, in offline mode, from the disk cache only.
     *
     * @param config the tile server settings
     */
    public TileMapProducer(TileServerConfig config) {
        this(
                config,
                config.offline()
                        ? null
                        : new HttpTileFetcher(
                                config.userAgent(),
                                config.connectTimeout(),
                                config.connectTimeout().plus(config.requestTimeout()),
                                config.maxTileBytes()));
    }

    /**
     * A producer with its own tile source; the disk cache and offline mode of {@code config} still
     * apply.
     *
     * @param config the tile server settings (zoom range, attribution, parallelism, cache)
     * @param fetcher where tiles come from (given each tile's URL), or {@code null} to use the disk
     *     cache only
     */
    public TileMapProducer(TileServerConfig config, TileFetcher fetcher) {
        this.config = Objects.requireNonNull(config, "config");
        TileFetcher f = config.offline() ? null : fetcher;
        TileDiskCache cache =
                config.cacheDir() == null ? null : TileDiskCache.forTemplate(config.cacheDir(), config.urlTemplate());
        if (f == null && cache == null) {
            throw new IllegalArgumentException("a tile map needs a tile fetcher or a disk cache");
        }
        this.loader = new TileLoader<>(
                "map tile",
                config::url,
                f,
                cache,
                f == null,
                MEMORY_TILES,
                config.parallelism(),
                config.maxTileBytes(),
                bytes -> TileImages.readBounded(bytes, TileImages.MAX_SIDE_PX));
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
     * @return the map and the tiles that failed (those not obtained within {@link
     *     TileServerConfig#mapDeadline()} among them)
     * @throws io.github.glandais.gpx.data.LimitExceededException when the frame has more than {@link
     *     PixelBudget#MAP_MAX_PIXELS} pixels (nothing fetched)
     */
    public MapImage render(GPX gpx, MapFrame frame, TrackStyle style) {
        PixelBudget.check("map", frame.widthPx(), frame.heightPx(), PixelBudget.MAP_MAX_PIXELS, "MAP_MAX_PIXELS");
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
        // one row of tiles at a time: the map holds at most a row of decoded tiles beside the cache;
        // a tile shown twice (a map wider than the world) is fetched once per row
        FetchDeadline deadline = FetchDeadline.start("the map", config.mapDeadline());
        List<FailedTile> failed = new ArrayList<>();
        java.util.Set<Long> reported = new java.util.HashSet<>();
        for (long ty = ty0; ty <= ty1; ty++) {
            Map<Long, int[]> unique = new LinkedHashMap<>();
            for (long tx = tx0; tx <= tx1; tx++) {
                int x = WebMercator.wrapTileX(tx, zoom);
                unique.putIfAbsent(((long) x << 32) | ty, new int[] {x, (int) ty});
            }
            Map<Long, Result> results = fetchAll(zoom, unique, deadline);
            for (Map.Entry<Long, Result> e : results.entrySet()) {
                if (e.getValue().failure != null && reported.add(e.getKey())) {
                    failed.add(e.getValue().failure);
                }
            }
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

    private Map<Long, Result> fetchAll(int zoom, Map<Long, int[]> tiles, FetchDeadline deadline) {
        Map<Long, Result> results = new LinkedHashMap<>();
        if (tiles.isEmpty()) {
            return results;
        }
        List<TileKey> keys = new ArrayList<>();
        for (int[] xy : tiles.values()) {
            keys.add(new TileKey(zoom, xy[0], xy[1]));
        }
        TileLoader.Batch<BufferedImage> batch = loader.getAll(keys, config.parallelism(), false, deadline);
        for (Map.Entry<Long, int[]> e : tiles.entrySet()) {
            TileKey k = new TileKey(zoom, e.getValue()[0], e.getValue()[1]);
            BufferedImage img = batch.tiles().get(k);
            if (img != null) {
                results.put(e.getKey(), Result.ok(img));
            } else {
                TileException failure = batch.failures().get(k);
                String why = failure == null ? "not loaded" : failure.reason() + " (" + failure.url() + ")";
                LOG.debug("map tile {} failed: {}", k, why);
                results.put(e.getKey(), Result.failed(new FailedTile(zoom, k.x(), k.y(), why)));
            }
        }
        return results;
    }

    /** @return the decoded image, or {@code null} when the bytes are not a readable tile image */
    static BufferedImage decode(byte[] bytes) {
        try {
            return TileImages.readBounded(bytes, TileImages.MAX_SIDE_PX);
        } catch (IOException e) {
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
}
