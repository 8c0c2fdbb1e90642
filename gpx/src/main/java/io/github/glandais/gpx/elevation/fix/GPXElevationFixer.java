package io.github.glandais.gpx.elevation.fix;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.tile.FetchDeadline;
import java.io.InterruptedIOException;
import java.io.UncheckedIOException;
import java.net.http.HttpTimeoutException;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Replaces the elevation of every point by the terrain elevation from Mapterhorn tiles, then smooths
 * it over 150 m as the original library does.
 *
 * <pre>{@code
 * GPXElevationFixer fixer = new GPXElevationFixer(MapterhornConfig.defaults());
 * fixer.fixElevation(path);            // in place; grades recomputed
 * }</pre>
 *
 * <p>Thread-safe: one fixer (and its tile source and caches) can serve many threads. Elevation
 * lookups run on primitive arrays with a per-path last-tile memo, without allocation. The tiles of
 * a path are fetched a stretch at a time (at most half the memory cache), concurrently ({@link
 * MapterhornConfig#maxConcurrentFetches()} at a time), into the bounded memory cache only, then
 * sampled; decoded tiles are never kept beside that cache (the memo's 8 references are dropped after
 * each stretch). Concurrent fixes on one source share the cache: each stretch takes permits for its
 * tiles from the source, so together they never prefetch more tiles than the cache holds, and heap use
 * stays at about {@code memoryCacheTiles × 4 × tileSize²} bytes (64 MiB by default) plus the tiles
 * being decoded, however many documents and threads.
 *
 * <p>The tile budget of a document ({@link ElevationFixOptions#maxTilesPerDocument()}) is checked
 * before any tile is fetched; its deadline ({@link ElevationFixOptions#documentDeadline()}) bounds all
 * its fetches.
 */
public final class GPXElevationFixer {

    private final MapterhornTileSource source;
    private final ElevationFixOptions options;
    private final Limits limits;
    private final SmoothService smoothService = new SmoothService();

    /**
     * A fixer with its own tile source and the default options (smoothing 150 m, no densification).
     *
     * @param config where the tiles come from
     */
    public GPXElevationFixer(MapterhornConfig config) {
        this(new MapterhornTileSource(config), ElevationFixOptions.defaults());
    }

    /**
     * @param config where the tiles come from
     * @param options smoothing and densification
     */
    public GPXElevationFixer(MapterhornConfig config, ElevationFixOptions options) {
        this(new MapterhornTileSource(config), options);
    }

    /**
     * A fixer on a shared tile source.
     *
     * @param source the tiles (and their caches)
     * @param options smoothing and densification
     */
    public GPXElevationFixer(MapterhornTileSource source, ElevationFixOptions options) {
        this(source, options, Limits.defaults());
    }

    /**
     * A fixer on a shared tile source, with its own limits.
     *
     * @param source the tiles (and their caches)
     * @param options smoothing and densification
     * @param limits the most points densification may create for one path
     */
    public GPXElevationFixer(MapterhornTileSource source, ElevationFixOptions options, Limits limits) {
        this.source = Objects.requireNonNull(source, "source");
        this.options = Objects.requireNonNull(options, "options");
        this.limits = Objects.requireNonNull(limits, "limits");
    }

    /** @return the limits */
    public Limits getLimits() {
        return limits;
    }

    /** @return the tile source */
    public MapterhornTileSource getTileSource() {
        return source;
    }

    /** @return the options */
    public ElevationFixOptions getOptions() {
        return options;
    }

    /**
     * Fixes one path in place: optional densification, then every point's {@link PropertyKeys#ele}
     * from the tiles, then (unless disabled) {@link SmoothService#smoothEle(GPXPath, double)}, then
     * {@link GPXPath#computeArrays()} so grades follow the new profile. An empty path is left as is.
     *
     * <p>The path is its own document for the tile budget: the distinct tiles its points need are
     * counted before any is fetched and refused past {@link ElevationFixOptions#maxTilesPerDocument()};
     * getting them must end within {@link ElevationFixOptions#documentDeadline()}. The tiles are
     * fetched a stretch at a time into the bounded memory cache only (see the class description).
     *
     * <p>On failure the path's elevations are left unchanged (every lookup happens before anything is
     * written), except that densification, when enabled, has already added its points.
     *
     * @param path the path, modified in place
     * @throws UncheckedIOException when a tile cannot be obtained (the message names the tile and its
     *     URL) or the deadline passed
     * @throws IllegalArgumentException when a point has a latitude outside [-90, 90] or a non-finite
     *     coordinate (the message gives its index)
     * @throws LimitExceededException when densification would give the path more than {@link
     *     Limits#maxPoints()} points (checked before any point is added; the path is unchanged), or when
     *     its points need more distinct tiles than {@link ElevationFixOptions#maxTilesPerDocument()}
     *     (checked before any tile is fetched)
     */
    public void fixElevation(GPXPath path) {
        Objects.requireNonNull(path, "path");
        if (path.isEmpty()) {
            return;
        }
        if (options.densifyMaxStepM() > 0) {
            densify(path, options.densifyMaxStepM(), limits);
        }
        String what = "path " + quoted(path.getName());
        checkTileBudget(what, List.of(path), null, null);
        fixPath(path, FetchDeadline.start("the elevation fix of " + what, options.documentDeadline()));
    }

    private void fixPath(GPXPath path, FetchDeadline deadline) {
        int n = path.size();
        if (n == 0) {
            return;
        }
        double[] lat = path.rawColumn(PropertyKeys.lat);
        double[] lon = path.rawColumn(PropertyKeys.lon);
        double[] ele = sample(lat, lon, n, "path " + quoted(path.getName()), deadline);
        path.setValues(PropertyKeys.ele, ele);
        path.computeArrays();
        if (options.smooth()) {
            // recomputes the derived columns itself
            smoothService.smoothEle(path, options.smoothHalfWidthM());
        }
    }

    /**
     * The terrain elevations at {@code n} positions, a stretch at a time: the tiles of a stretch
     * (at most half the memory cache) are counted, permits for them taken from the source's shared
     * budget, fetched concurrently into the memory cache, then sampled; the sampler's memo is cleared
     * and the permits given back before the next stretch.
     */
    private double[] sample(double[] lat, double[] lon, int n, String what, FetchDeadline deadline) {
        double[] ele = new double[n];
        TerrainSampler.Memo sampler = source.newSampler();
        MapterhornConfig config = source.getConfig();
        TerrainSampler.Recorder recorder = new TerrainSampler.Recorder(config.zoom(), config.tileSize());
        int cacheTiles = config.memoryCacheTiles();
        int chunkTiles = Math.max(1, cacheTiles / 2);
        Semaphore permits = source.stretchPermits();
        int start = 0;
        while (start < n) {
            recorder.clear();
            int end = start;
            while (end < n) {
                record(recorder, lat[end], lon[end], end, what);
                if (recorder.tiles().size() > chunkTiles && end > start) {
                    recorder.undoLast();
                    break;
                }
                end++;
            }
            int need = Math.min(cacheTiles, recorder.tiles().size());
            acquire(permits, need, deadline, what);
            try {
                source.prefetch(recorder.tiles(), deadline);
                for (int i = start; i < end; i++) {
                    ele[i] = sampler.elevationM(lat[i], lon[i]);
                }
            } finally {
                sampler.forget();
                permits.release(need);
            }
            start = end;
        }
        return ele;
    }

    private static void record(TerrainSampler.Recorder recorder, double latDeg, double lonDeg, int index, String what) {
        try {
            recorder.record(latDeg, lonDeg);
        } catch (IllegalArgumentException e) {
            String point = what.startsWith("waypoints") ? "waypoint " + index : "point " + index + " of " + what;
            throw new IllegalArgumentException(point + ": " + e.getMessage(), e);
        }
    }

    private static void acquire(Semaphore permits, int need, FetchDeadline deadline, String what) {
        try {
            if (!permits.tryAcquire(need, Math.max(0, deadline.remainingNanos()), TimeUnit.NANOSECONDS)) {
                throw new UncheckedIOException(new HttpTimeoutException(
                        what + ": " + deadline.describe() + " while waiting for a share of the tile cache"));
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new UncheckedIOException(new InterruptedIOException(what + ": interrupted while waiting for tiles"));
        }
    }

    /**
     * Counts the distinct tiles the positions of {@code paths} and the waypoints need (stopping one
     * past the limit) and refuses them past {@link ElevationFixOptions#maxTilesPerDocument()}.
     */
    private void checkTileBudget(String what, List<GPXPath> paths, double[] wLat, double[] wLon) {
        MapterhornConfig config = source.getConfig();
        TerrainSampler.Recorder recorder = new TerrainSampler.Recorder(config.zoom(), config.tileSize());
        int max = options.maxTilesPerDocument();
        if (wLat != null) {
            for (int i = 0; i < wLat.length; i++) {
                record(recorder, wLat[i], wLon[i], i, "waypoints");
                if (recorder.tiles().size() > max) {
                    throw tooManyTiles(what, max, config.zoom());
                }
            }
        }
        for (GPXPath p : paths) {
            int n = p.size();
            if (n == 0) {
                continue;
            }
            double[] lat = p.rawColumn(PropertyKeys.lat);
            double[] lon = p.rawColumn(PropertyKeys.lon);
            String name = "path " + quoted(p.getName());
            for (int i = 0; i < n; i++) {
                record(recorder, lat[i], lon[i], i, name);
                if (recorder.tiles().size() > max) {
                    throw tooManyTiles(what, max, config.zoom());
                }
            }
        }
    }

    private static LimitExceededException tooManyTiles(String what, int max, int zoom) {
        return new LimitExceededException(
                "elevation fix of " + what + ": the points need more than " + LimitExceededException.amountOf(max)
                        + " distinct terrain tiles at zoom " + zoom + ", the limit per document"
                        + " (ElevationFixOptions.maxTilesPerDocument, --max-tiles); nothing was fetched",
                "tiles",
                max + 1.0,
                max);
    }

    private static String quoted(String name) {
        return name == null ? "(unnamed)" : "'" + name + "'";
    }

    /**
     * Fixes every path of a document, in parallel (one thread per path up to the number of
     * processors), and sets each waypoint's elevation to the terrain's at its position (not smoothed:
     * a waypoint has no neighbours), in the same stretch-by-stretch pass as the points.
     *
     * <p>The tile budget is the document's: the distinct tiles of all its paths and waypoints are
     * counted first (after densification) and refused past {@link
     * ElevationFixOptions#maxTilesPerDocument()} before any tile is fetched; one {@link
     * ElevationFixOptions#documentDeadline()} covers all the fetches. The document is {@linkplain
     * GPX#markRewritten() marked as rewritten} (its creator becomes this library).
     *
     * @param gpx the document, its paths and waypoints modified in place
     * @throws UncheckedIOException when a tile cannot be obtained or the deadline passed; the other
     *     paths may or may not have been fixed
     * @throws LimitExceededException when the document needs more distinct tiles than allowed
     *     (nothing fetched, nothing changed but densification) or densification would create too many
     *     points
     * @throws IllegalArgumentException when a position is invalid (the message gives its index)
     */
    public void fixElevation(GPX gpx) {
        Objects.requireNonNull(gpx, "gpx");
        List<GPXPath> paths = new ArrayList<>(gpx.getPaths());
        if (options.densifyMaxStepM() > 0) {
            for (GPXPath p : paths) {
                if (!p.isEmpty()) {
                    densify(p, options.densifyMaxStepM(), limits);
                }
            }
        }
        List<GPXWaypoint> waypoints = gpx.getWaypoints();
        int w = waypoints.size();
        double[] wLat = new double[w];
        double[] wLon = new double[w];
        for (int k = 0; k < w; k++) {
            wLat[k] = waypoints.get(k).latDeg();
            wLon[k] = waypoints.get(k).lonDeg();
        }
        String what = gpx.getName() == null ? "the document" : "document " + quoted(gpx.getName());
        checkTileBudget(what, paths, wLat, wLon);
        FetchDeadline deadline = FetchDeadline.start("the elevation fix of " + what, options.documentDeadline());
        gpx.markRewritten();
        if (w > 0) {
            double[] ele = sample(wLat, wLon, w, "waypoints of " + what, deadline);
            for (int k = 0; k < w; k++) {
                GPXWaypoint p = waypoints.get(k);
                waypoints.set(
                        k,
                        new GPXWaypoint(
                                p.name(), p.latDeg(), p.lonDeg(), ele[k], p.time(), p.description(), p.symbol()));
            }
        }
        if (paths.size() <= 1) {
            for (GPXPath p : paths) {
                fixPath(p, deadline);
            }
            return;
        }
        int threads = Math.min(paths.size(), Runtime.getRuntime().availableProcessors());
        AtomicInteger counter = new AtomicInteger();
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "gpx2web-elevation-" + counter.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<?>> futures = new ArrayList<>();
            for (GPXPath p : paths) {
                futures.add(pool.submit(() -> fixPath(p, deadline)));
            }
            RuntimeException first = null;
            for (Future<?> f : futures) {
                try {
                    f.get();
                } catch (ExecutionException e) {
                    RuntimeException re = asRuntime(e.getCause());
                    if (first == null) {
                        first = re;
                    } else if (re != first) {
                        first.addSuppressed(re);
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new IllegalStateException("interrupted while fixing elevations", e);
                }
            }
            if (first != null) {
                throw first;
            }
        } finally {
            pool.shutdownNow();
        }
    }

    private static RuntimeException asRuntime(Throwable t) {
        if (t instanceof RuntimeException) {
            return (RuntimeException) t;
        }
        if (t instanceof Error) {
            throw (Error) t;
        }
        return new IllegalStateException(t);
    }

    /** {@link #densify(GPXPath, double, Limits)} with the default limits. */
    static void densify(GPXPath path, double maxStepM) {
        densify(path, maxStepM, Limits.defaults());
    }

    /**
     * Inserts evenly spaced points in every gap longer than {@code maxStepM} within a segment (never
     * across a segment break: that is a recording gap, not a road). The output size is computed
     * first and refused past {@code limits}.
     */
    static void densify(GPXPath path, double maxStepM, Limits limits) {
        path.computeArrays();
        int n = path.size();
        double[] dist = path.rawColumn(PropertyKeys.dist);
        double extra = 0;
        for (int i = 1; i < n; i++) {
            if (path.getSegment(i) == path.getSegment(i - 1)) {
                extra += Math.max(0, Math.ceil((dist[i] - dist[i - 1]) / maxStepM) - 1);
            }
        }
        if (extra == 0) {
            return;
        }
        limits.checkPoints("densifying every " + maxStepM + " m", path.getName(), n + extra);
        List<Point> points = new ArrayList<>((int) (n + extra));
        Point previous = null;
        for (int i = 0; i < n; i++) {
            Point p = path.getPoint(i);
            if (previous != null && p.getSegment() == previous.getSegment()) {
                int parts = (int) Math.ceil((dist[i] - dist[i - 1]) / maxStepM);
                for (int k = 1; k < parts; k++) {
                    Point q = Point.interpolate(previous, p, (double) k / parts);
                    q.setEle(Double.NaN);
                    points.add(q);
                }
            }
            points.add(p);
            previous = p;
        }
        List<PropertyKeys> derived = new ArrayList<>();
        for (PropertyKeys key : PropertyKeys.values()) {
            if (path.isDerived(key)) {
                derived.add(key);
            }
        }
        path.setPoints(points);
        // interpolated from derived values (a speed computed from the times): still derived
        for (PropertyKeys key : derived) {
            path.setDerived(key, true);
        }
    }
}
