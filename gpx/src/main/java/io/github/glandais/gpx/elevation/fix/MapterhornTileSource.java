package io.github.glandais.gpx.elevation.fix;

import io.github.glandais.gpx.tile.FetchDeadline;
import io.github.glandais.gpx.tile.HttpTileFetcher;
import io.github.glandais.gpx.tile.TileDiskCache;
import io.github.glandais.gpx.tile.TileFetcher;
import io.github.glandais.gpx.tile.TileKey;
import io.github.glandais.gpx.tile.TileLoader;
import io.github.glandais.gpx.util.Checks;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.Collection;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.Semaphore;

/**
 * Mapterhorn Terrarium elevation tiles, with a disk cache and a bounded in-memory cache of decoded
 * tiles, and bilinear elevation lookups on them.
 *
 * <p>A tile is looked for, in order, in memory (Caffeine, at most {@link
 * MapterhornConfig#memoryCacheTiles()} decoded tiles), in the disk cache {@code
 * <cacheRoot>/mapterhorn/{z}/{x}/{y}.webp}, then fetched from {@link MapterhornConfig#tileUrl(int,
 * int, int)} (unless offline), decoded, and only then written to the disk cache (atomically). However
 * many threads ask for the same tile at once, it is read and fetched once: the others wait for that
 * load. A cached file that does not decode is deleted and the tile fetched again, once; if that body
 * does not decode either the failure is reported. A failure to write the disk cache (read-only
 * folder, full disk) is logged and the tile still returned. All of this is the shared tile layer,
 * {@link TileLoader} with {@link HttpTileFetcher} and {@link TileDiskCache} (package {@code
 * io.github.glandais.gpx.tile}), which the map producers use too.
 *
 * <p>Every failure to get a tile, whatever the cause (status other than 2xx, timeout, refused
 * connection, truncated or undecodable body, offline with the tile missing from the disk cache),
 * raises an {@link UncheckedIOException} whose message names the tile {@code z/x/y} and its URL.
 * Nothing is cached for a failed tile: the next request tries again. No elevation is ever made up.
 *
 * <p>Thread-safe. Create one per configuration and share it (the fixer, the elevation map and the
 * pipeline can all use the same instance, and so the same memory cache).
 */
public final class MapterhornTileSource {

    private final MapterhornConfig config;
    private final TileLoader<float[]> loader;
    private final Shared shared;
    private final Semaphore stretchPermits;

    /**
     * A source fetching with the JDK HTTP client (or from files for a {@code file:} template): the
     * configured User-Agent, {@code connectTimeout + readTimeout} for the whole exchange, at most
     * {@link MapterhornConfig#maxTileBytes()} per tile.
     *
     * @param config the configuration
     */
    public MapterhornTileSource(MapterhornConfig config) {
        this(config, httpFetcher(Objects.requireNonNull(config, "config")));
    }

    /**
     * A source fetching tiles through {@code fetcher}.
     *
     * @param config the configuration (its timeouts and User-Agent are the fetcher's business)
     * @param fetcher how to get a tile's bytes from its URL
     */
    public MapterhornTileSource(MapterhornConfig config, TileFetcher fetcher) {
        this.config = Objects.requireNonNull(config, "config");
        Objects.requireNonNull(fetcher, "fetcher");
        int size = config.tileSize();
        this.loader = new TileLoader<>(
                "Mapterhorn tile",
                config::tileUrl,
                fetcher,
                config.cacheRoot() == null ? null : TileDiskCache.mapterhorn(config.cacheRoot()),
                config.offline(),
                config.memoryCacheTiles(),
                config.maxConcurrentFetches(),
                config.maxTileBytes(),
                bytes -> TerrariumDecoder.decode(bytes, size));
        this.shared = new Shared(this);
        this.stretchPermits = new Semaphore(config.memoryCacheTiles(), true);
    }

    private static HttpTileFetcher httpFetcher(MapterhornConfig config) {
        return new HttpTileFetcher(
                config.userAgent(),
                config.connectTimeout(),
                config.connectTimeout().plus(config.readTimeout()),
                config.maxTileBytes());
    }

    /** @return the configuration */
    public MapterhornConfig getConfig() {
        return config;
    }

    /**
     * @return how many tiles were fetched through the {@link TileFetcher} (successfully or not)
     *     since this source was created; tiles read from the disk or memory cache do not count
     */
    public long getFetchCount() {
        return loader.fetchCount();
    }

    /**
     * @param z zoom, in [0, {@value MapterhornConfig#MAX_ZOOM}]
     * @param x tile column, in [0, 2^z)
     * @param y tile row, in [0, 2^z)
     * @return where this tile is (or would be) cached on disk, empty when there is no disk cache
     */
    public Optional<Path> getCacheFile(int z, int x, int y) {
        checkTile(z, x, y);
        return loader.cacheFile(z, x, y);
    }

    /**
     * One tile's elevations.
     *
     * @param z zoom, in [0, {@value MapterhornConfig#MAX_ZOOM}]
     * @param x tile column, in [0, 2^z), 0 at 180° W
     * @param y tile row, in [0, 2^z), 0 at 85.0511° N
     * @return a new array of {@code tileSize × tileSize} elevations in metres, row-major: pixel
     *     (column {@code c}, row {@code r}) at index {@code r * tileSize + c}; never NaN
     * @throws IllegalArgumentException when the tile coordinates are out of range
     * @throws UncheckedIOException when the tile cannot be read, fetched or decoded (the message names
     *     the tile and its URL)
     */
    public float[] getTile(int z, int x, int y) {
        checkTile(z, x, y);
        return tileData(z, x, y).clone();
    }

    /**
     * The terrain elevation at a point: bilinear interpolation between the four pixel centres around
     * it at the configured zoom (see the package documentation for the pixel convention), reading
     * neighbouring tiles near tile edges, wrapping across the antimeridian and clamping at the
     * Web-Mercator limit ±85.0511°.
     *
     * <p>Calls on the last few tiles used reuse them without a cache look-up (no allocation, no
     * lock); {@link GPXElevationFixer} does the same with a private memo per path.
     *
     * @param latDeg latitude, degrees, in [-90, 90]
     * @param lonDeg longitude, degrees, finite (wrapped)
     * @return the elevation, metres, never NaN
     * @throws IllegalArgumentException when the latitude is NaN or outside [-90, 90] or the longitude
     *     is not finite
     * @throws UncheckedIOException when a needed tile cannot be obtained
     */
    public double getElevationM(double latDeg, double lonDeg) {
        return shared.elevationM(latDeg, lonDeg);
    }

    /** A new single-threaded sampler with its own last-tile memo. */
    TerrainSampler.Memo newSampler() {
        return new TerrainSampler.Memo(this);
    }

    private void checkTile(int z, int x, int y) {
        Checks.inRange("zoom", z, 0, MapterhornConfig.MAX_ZOOM);
        int n = 1 << z;
        Checks.inRange("tile x at zoom " + z, x, 0, n - 1);
        Checks.inRange("tile y at zoom " + z, y, 0, n - 1);
    }

    /**
     * The shared decoded tile, through the tile layer (memory, disk, fetch; one load per tile however
     * many threads ask). Callers must not modify the array.
     */
    float[] tileData(int z, int x, int y) {
        return loader.get(new TileKey(z, x, y));
    }

    /**
     * Loads tiles concurrently ({@link MapterhornConfig#maxConcurrentFetches()} at a time) into the
     * memory cache, stopping at the first failure; nothing is kept beside the cache.
     *
     * @param tiles the tiles, in the order they will be used
     * @param deadline the caller's deadline, or {@code null}
     * @throws UncheckedIOException the first failure, naming the tile and its URL
     */
    void prefetch(Collection<TileKey> tiles, FetchDeadline deadline) {
        loader.prefetch(tiles, config.maxConcurrentFetches(), deadline);
    }

    /**
     * The share of the memory cache a caller may fill before it samples: every concurrent fix of this
     * source takes permits for the tiles of its current stretch, so together they never prefetch more
     * tiles than the cache holds (and never evict each other's tiles before they are sampled).
     */
    Semaphore stretchPermits() {
        return stretchPermits;
    }

    /**
     * The sampler behind {@link #getElevationM}: like {@link TerrainSampler.Memo} (8 direct-mapped
     * slots) but shared by all threads. The slots are read and written without synchronisation, which
     * is safe because a {@link TileRef} is immutable (final fields are visible to any thread that sees
     * the reference) and is checked against the wanted tile before use: a race only costs a look-up in
     * the shared cache.
     */
    private static final class Shared extends TerrainSampler {
        private static final int SLOTS = 8;
        private final MapterhornTileSource source;
        private final TileRef[] slots = new TileRef[SLOTS];

        Shared(MapterhornTileSource source) {
            super(source.config.zoom(), source.config.tileSize());
            this.source = source;
        }

        @Override
        float[] tile(int tx, int ty) {
            int slot = (tx + 3 * ty) & (SLOTS - 1);
            TileRef ref = slots[slot];
            if (ref != null && ref.x == tx && ref.y == ty) {
                return ref.data;
            }
            float[] data = source.tileData(zoom, tx, ty);
            slots[slot] = new TileRef(tx, ty, data);
            return data;
        }
    }

    private static final class TileRef {
        final int x;
        final int y;
        final float[] data;

        TileRef(int x, int y, float[] data) {
            this.x = x;
            this.y = y;
            this.data = data;
        }
    }
}
