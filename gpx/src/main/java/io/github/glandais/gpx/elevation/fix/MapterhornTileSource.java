package io.github.glandais.gpx.elevation.fix;

import com.github.benmanes.caffeine.cache.Cache;
import com.github.benmanes.caffeine.cache.Caffeine;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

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
 * folder, full disk) is logged and the tile still returned.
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

    private static final Logger LOG = LoggerFactory.getLogger(MapterhornTileSource.class);

    private final MapterhornConfig config;
    private final TileFetcher fetcher;
    private final TileDiskCache disk;
    private final Cache<Long, float[]> memory;
    private final ConcurrentHashMap<Long, CompletableFuture<float[]>> loading = new ConcurrentHashMap<>();
    private final AtomicLong fetchCount = new AtomicLong();
    private final Shared shared;

    /**
     * A source fetching with the JDK HTTP client (or from files for a {@code file:} template).
     *
     * @param config the configuration
     */
    public MapterhornTileSource(MapterhornConfig config) {
        this(config, new HttpTileFetcher(Objects.requireNonNull(config, "config")));
    }

    /**
     * A source fetching tiles through {@code fetcher}.
     *
     * @param config the configuration (its timeouts and User-Agent are the fetcher's business)
     * @param fetcher how to get a tile's bytes from its URL
     */
    public MapterhornTileSource(MapterhornConfig config, TileFetcher fetcher) {
        this.config = Objects.requireNonNull(config, "config");
        this.fetcher = Objects.requireNonNull(fetcher, "fetcher");
        this.disk = config.cacheRoot() == null ? null : new TileDiskCache(config.cacheRoot());
        // maintenance (eviction) on the calling thread: deterministic, no common-pool task per tile
        this.memory = Caffeine.newBuilder()
                .maximumSize(config.memoryCacheTiles())
                .executor(Runnable::run)
                .build();
        this.shared = new Shared(this);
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
        return fetchCount.get();
    }

    /**
     * @param z zoom, in [0, {@value MapterhornConfig#MAX_ZOOM}]
     * @param x tile column, in [0, 2^z)
     * @param y tile row, in [0, 2^z)
     * @return where this tile is (or would be) cached on disk, empty when there is no disk cache
     */
    public Optional<Path> getCacheFile(int z, int x, int y) {
        checkTile(z, x, y);
        return disk == null ? Optional.empty() : Optional.of(disk.file(z, x, y));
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
    TerrainSampler newSampler() {
        return new TerrainSampler.Memo(this);
    }

    private void checkTile(int z, int x, int y) {
        if (z < 0 || z > MapterhornConfig.MAX_ZOOM) {
            throw new IllegalArgumentException("zoom must be in [0, " + MapterhornConfig.MAX_ZOOM + "], got " + z);
        }
        int n = 1 << z;
        if (x < 0 || x >= n || y < 0 || y >= n) {
            throw new IllegalArgumentException(
                    "tile " + z + "/" + x + "/" + y + " out of range: x and y must be in [0, " + n + ")");
        }
    }

    /**
     * The shared decoded tile. Decoded tiles live in the Caffeine cache; a tile being loaded has an
     * entry in {@code loading}, which the first thread to ask creates and every other thread asking
     * meanwhile waits on, so each tile is read and fetched once however many threads want it. A failed
     * load is removed from {@code loading} and never enters the cache. Callers must not modify the
     * array.
     */
    float[] tileData(int z, int x, int y) {
        Long key = ((long) z << 50) | ((long) x << 25) | y;
        float[] data = memory.getIfPresent(key);
        if (data != null) {
            return data;
        }
        CompletableFuture<float[]> mine = new CompletableFuture<>();
        CompletableFuture<float[]> other = loading.putIfAbsent(key, mine);
        if (other != null) {
            return await(other);
        }
        try {
            // another thread may have completed this tile between the two look-ups
            data = memory.getIfPresent(key);
            if (data == null) {
                data = load(z, x, y);
                memory.put(key, data);
            }
            mine.complete(data);
            return data;
        } catch (RuntimeException | Error e) {
            mine.completeExceptionally(e);
            throw e;
        } finally {
            loading.remove(key, mine);
        }
    }

    private static float[] await(CompletableFuture<float[]> future) {
        try {
            return future.join();
        } catch (CompletionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof UncheckedIOException) {
                // a fresh exception so the waiting thread's stack is in the trace
                throw new UncheckedIOException(cause.getMessage(), ((UncheckedIOException) cause).getCause());
            }
            if (cause instanceof RuntimeException) {
                throw (RuntimeException) cause;
            }
            if (cause instanceof Error) {
                throw (Error) cause;
            }
            throw e;
        }
    }

    private float[] load(int z, int x, int y) {
        String url = config.tileUrl(z, x, y);
        int size = config.tileSize();
        String corrupt = null;
        if (disk != null) {
            Path file = disk.file(z, x, y);
            byte[] cached;
            try {
                cached = disk.read(z, x, y);
            } catch (IOException e) {
                throw failure(
                        z, x, y, url, "cannot read the cached file " + file + ": " + HttpTileFetcher.describe(e), e);
            }
            if (cached != null) {
                try {
                    return TerrariumDecoder.decode(cached, size);
                } catch (IOException e) {
                    corrupt = "the cached file " + file + " was corrupt (" + e.getMessage() + ") and was deleted";
                    LOG.warn("Mapterhorn tile {}/{}/{}: {}; fetching it again from {}", z, x, y, corrupt, url);
                    try {
                        disk.delete(z, x, y);
                    } catch (IOException d) {
                        throw failure(
                                z,
                                x,
                                y,
                                url,
                                "the cached file " + file + " is corrupt (" + e.getMessage()
                                        + ") and cannot be deleted: " + HttpTileFetcher.describe(d),
                                d);
                    }
                }
            }
        }
        if (config.offline()) {
            String why = corrupt != null
                    ? corrupt + "; offline mode, not fetched again"
                    : "not in the disk cache (" + disk.file(z, x, y) + ") and offline mode forbids fetching it";
            throw failure(
                    z,
                    x,
                    y,
                    url,
                    why,
                    new NoSuchFileException(disk.file(z, x, y).toString()));
        }
        byte[] bytes;
        fetchCount.incrementAndGet();
        try {
            bytes = fetcher.fetch(url);
        } catch (IOException e) {
            throw failure(z, x, y, url, (corrupt != null ? corrupt + "; then " : "") + HttpTileFetcher.describe(e), e);
        }
        if (bytes == null) {
            throw failure(z, x, y, url, "the fetcher returned no body", new IOException("no body"));
        }
        float[] data;
        try {
            data = TerrariumDecoder.decode(bytes, size);
        } catch (IOException e) {
            throw failure(
                    z, x, y, url, (corrupt != null ? corrupt + "; then the fetched body: " : "") + e.getMessage(), e);
        }
        if (disk != null) {
            try {
                disk.write(z, x, y, bytes);
            } catch (IOException e) {
                LOG.warn(
                        "Mapterhorn tile {}/{}/{}: cannot write the disk cache {} ({}); the tile is used from memory only",
                        z,
                        x,
                        y,
                        disk.file(z, x, y),
                        HttpTileFetcher.describe(e));
            }
        }
        return data;
    }

    private static UncheckedIOException failure(int z, int x, int y, String url, String why, IOException cause) {
        return new UncheckedIOException("Mapterhorn tile " + z + "/" + x + "/" + y + " (" + url + "): " + why, cause);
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
