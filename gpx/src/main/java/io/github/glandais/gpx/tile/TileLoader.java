package io.github.glandais.gpx.tile;

import com.github.benmanes.caffeine.cache.Cache;
import com.github.benmanes.caffeine.cache.Caffeine;
import io.github.glandais.gpx.util.Checks;
import java.io.IOException;
import java.net.http.HttpTimeoutException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The one tile layer: memory cache → disk cache → fetch, for elevation tiles and map tiles alike.
 *
 * <p>A tile is looked for, in order, in memory (Caffeine, at most {@code memoryTiles} decoded tiles),
 * in the {@link TileDiskCache}, then fetched (unless offline) through the {@link TileFetcher}, decoded,
 * and only then written to the disk cache, atomically. However many threads ask for the same tile at
 * once, it is read and fetched once (single flight): the others wait for that load. At most {@code
 * maxConcurrentFetches} fetches run at once across all callers. A cached file that does not decode (or
 * is larger than {@code maxTileBytes}) is deleted and the tile fetched again, once; if that body is bad
 * too the error says both. A disk cache that cannot be written (read-only folder, a file in the way,
 * full disk) is logged (SLF4J WARN) and the tile used from memory.
 *
 * <p>Every failure, whatever the cause (status other than 2xx, timeout, refused or dropped connection,
 * truncated, oversized, undecodable or wrongly sized body, offline with the tile missing), is a {@link
 * TileException} (an {@link java.io.UncheckedIOException}) naming the tile and its URL. Nothing is
 * cached for a failed tile: the next request tries again.
 *
 * <p>A batch ({@link #getAll(Collection, int, boolean, FetchDeadline)}, {@link #prefetch}) may have a
 * {@link FetchDeadline}: once it passes, the fetches still running are interrupted and the tiles not
 * obtained are failures saying so. {@link #prefetch} loads tiles into the memory cache without
 * keeping them, so decoded tiles live only in the bounded cache.
 *
 * <p>Thread-safe.
 *
 * @param <T> the decoded tile (elevations, an image)
 */
public final class TileLoader<T> {

    /**
     * Turns the bytes of a tile into its decoded form, checking it (format, declared size).
     *
     * @param <T> the decoded tile
     */
    @FunctionalInterface
    public interface Decoder<T> {
        /**
         * @param bytes the body or cached file
         * @return the decoded tile, never {@code null}
         * @throws IOException when the bytes are not a valid tile
         */
        T decode(byte[] bytes) throws IOException;
    }

    /** The URL of a tile. */
    @FunctionalInterface
    public interface Urls {
        /**
         * @param z zoom
         * @param x column
         * @param y row
         * @return the tile's URL
         */
        String url(int z, int x, int y);
    }

    /**
     * The outcome of {@link #getAll}: the tiles obtained and the failures, each in the order asked.
     *
     * @param tiles the decoded tiles
     * @param failures the tiles that failed (empty when every tile was obtained)
     * @param <T> the decoded tile
     */
    public record Batch<T>(Map<TileKey, T> tiles, Map<TileKey, TileException> failures) {

        /** Makes the maps unmodifiable. */
        public Batch {
            tiles = Collections.unmodifiableMap(tiles);
            failures = Collections.unmodifiableMap(failures);
        }

        /** @throws TileException the first failure, when there is one */
        public void throwFirstFailure() {
            for (TileException e : failures.values()) {
                throw new TileException(e);
            }
        }
    }

    private static final Logger LOG = LoggerFactory.getLogger(TileLoader.class);
    private static final AtomicInteger THREADS = new AtomicInteger();

    private final String label;
    private final Urls urls;
    private final TileFetcher fetcher;
    private final TileDiskCache disk;
    private final boolean offline;
    private final int maxTileBytes;
    private final Decoder<T> decoder;
    private final Cache<TileKey, T> memory;
    private final ConcurrentHashMap<TileKey, CompletableFuture<T>> loading = new ConcurrentHashMap<>();
    private final Semaphore fetchPermits;
    private final AtomicLong fetchCount = new AtomicLong();

    /**
     * @param label what the tiles are, for messages ("Mapterhorn tile", "map tile")
     * @param urls the URL of each tile
     * @param fetcher how to get a tile's bytes; may be {@code null} only when offline
     * @param disk the disk cache, or {@code null} for none
     * @param offline when {@code true} no fetch is made: a tile missing from the disk cache is an error
     * @param memoryTiles how many decoded tiles are kept in memory, {@code >= 1}
     * @param maxConcurrentFetches how many fetches may run at once (all callers together), {@code >= 1}
     * @param maxTileBytes the largest accepted cached file (the fetcher caps what it reads itself)
     * @param decoder checks and decodes a tile's bytes
     */
    public TileLoader(
            String label,
            Urls urls,
            TileFetcher fetcher,
            TileDiskCache disk,
            boolean offline,
            int memoryTiles,
            int maxConcurrentFetches,
            int maxTileBytes,
            Decoder<T> decoder) {
        this.label = Objects.requireNonNull(label, "label");
        this.urls = Objects.requireNonNull(urls, "urls");
        this.offline = offline;
        if (!offline) {
            Objects.requireNonNull(fetcher, "fetcher (only offline mode may have none)");
        }
        if (offline && disk == null) {
            throw new IllegalArgumentException("offline mode needs a disk cache");
        }
        Checks.atLeast("memoryTiles", memoryTiles, 1);
        Checks.atLeast("maxConcurrentFetches", maxConcurrentFetches, 1);
        HttpTileFetcher.checkMaxBytes(maxTileBytes);
        this.fetcher = fetcher;
        this.disk = disk;
        this.maxTileBytes = maxTileBytes;
        this.decoder = Objects.requireNonNull(decoder, "decoder");
        // maintenance (eviction) on the calling thread: deterministic, no common-pool task per tile
        this.memory = Caffeine.newBuilder()
                .maximumSize(memoryTiles)
                .executor(Runnable::run)
                .build();
        this.fetchPermits = new Semaphore(maxConcurrentFetches, true);
    }

    /** @return how many fetches were made (successful or not); cache hits do not count */
    public long fetchCount() {
        return fetchCount.get();
    }

    /** @return the disk cache, when there is one */
    public Optional<TileDiskCache> diskCache() {
        return Optional.ofNullable(disk);
    }

    /**
     * @param z zoom
     * @param x column
     * @param y row
     * @return where the tile is (or would be) cached on disk, empty when there is no disk cache
     */
    public Optional<Path> cacheFile(int z, int x, int y) {
        return disk == null ? Optional.empty() : Optional.of(disk.file(z, x, y));
    }

    /**
     * One tile, from memory, disk or the fetcher. The returned object is shared: do not modify it.
     *
     * @param tile the tile
     * @return the decoded tile
     * @throws TileException when it cannot be obtained (the message names the tile and its URL)
     */
    public T get(TileKey tile) {
        T data = memory.getIfPresent(tile);
        if (data != null) {
            return data;
        }
        CompletableFuture<T> mine = new CompletableFuture<>();
        CompletableFuture<T> other = loading.putIfAbsent(tile, mine);
        if (other != null) {
            return await(other);
        }
        try {
            // another thread may have completed this tile between the two look-ups
            data = memory.getIfPresent(tile);
            if (data == null) {
                data = load(tile);
                memory.put(tile, data);
            }
            mine.complete(data);
            return data;
        } catch (RuntimeException | Error e) {
            mine.completeExceptionally(e);
            throw e;
        } finally {
            loading.remove(tile, mine);
        }
    }

    /**
     * Many tiles at once, loaded by up to {@code parallelism} threads (fetches are further bounded by
     * {@code maxConcurrentFetches}). Duplicates are loaded once.
     *
     * @param tiles the tiles
     * @param parallelism how many threads load tiles, {@code >= 1}
     * @param stopAtFirstFailure when {@code true}, no new tile is started once one failed (those
     *     already started finish); the batch then holds fewer tiles
     * @return the tiles obtained and the failures, in the order asked
     */
    public Batch<T> getAll(Collection<TileKey> tiles, int parallelism, boolean stopAtFirstFailure) {
        return getAll(tiles, parallelism, stopAtFirstFailure, null);
    }

    /**
     * {@link #getAll(Collection, int, boolean)} within a deadline: once it passes, the tiles not yet
     * obtained are failures saying so ({@link FetchDeadline#describe()}) and the fetches still running
     * are interrupted (their connections closed).
     *
     * @param tiles the tiles
     * @param parallelism how many threads load tiles, {@code >= 1}
     * @param stopAtFirstFailure whether to start no new tile once one failed
     * @param deadline the deadline, or {@code null} for none (each tile still has its own timeout)
     * @return the tiles obtained and the failures, in the order asked
     */
    public Batch<T> getAll(
            Collection<TileKey> tiles, int parallelism, boolean stopAtFirstFailure, FetchDeadline deadline) {
        Map<TileKey, T> ok = new LinkedHashMap<>();
        Map<TileKey, TileException> failed = new LinkedHashMap<>();
        List<TileKey> keys = load(tiles, parallelism, stopAtFirstFailure, deadline, ok, failed);
        return ordered(keys, ok, failed);
    }

    /**
     * Loads tiles into the memory cache (and the disk cache) without keeping them: the decoded tiles
     * stay only in the bounded memory cache, so a caller warming the cache for a stretch of a path
     * holds no tile itself. Stops at the first failure.
     *
     * @param tiles the tiles
     * @param parallelism how many threads load tiles, {@code >= 1}
     * @param deadline the deadline, or {@code null} for none
     * @throws TileException the first failure (the deadline passing included)
     */
    public void prefetch(Collection<TileKey> tiles, int parallelism, FetchDeadline deadline) {
        Map<TileKey, TileException> failed = new LinkedHashMap<>();
        List<TileKey> keys = load(tiles, parallelism, true, deadline, null, failed);
        for (TileKey k : keys) {
            TileException e = failed.get(k);
            if (e != null) {
                throw new TileException(e);
            }
        }
    }

    /** Loads the tiles; puts them in {@code ok} unless it is {@code null}, failures in {@code failed}. */
    private List<TileKey> load(
            Collection<TileKey> tiles,
            int parallelism,
            boolean stopAtFirstFailure,
            FetchDeadline deadline,
            Map<TileKey, T> ok,
            Map<TileKey, TileException> failed) {
        Checks.atLeast("parallelism", parallelism, 1);
        List<TileKey> keys = new ArrayList<>(new LinkedHashSet<>(tiles));
        List<TileKey> missing = new ArrayList<>();
        for (TileKey k : keys) {
            T data = memory.getIfPresent(k);
            if (data == null) {
                missing.add(k);
            } else if (ok != null) {
                ok.put(k, data);
            }
        }
        if (missing.isEmpty()) {
            return keys;
        }
        if (deadline != null && deadline.passed()) {
            for (TileKey k : missing) {
                failed.put(k, failure(k, urls.url(k.z(), k.x(), k.y()), deadline.describe(), deadlineCause(deadline)));
                if (stopAtFirstFailure) {
                    break;
                }
            }
            return keys;
        }
        if (deadline == null && (missing.size() == 1 || parallelism == 1)) {
            for (TileKey k : missing) {
                try {
                    T data = get(k);
                    if (ok != null) {
                        ok.put(k, data);
                    }
                } catch (TileException e) {
                    failed.put(k, e);
                    if (stopAtFirstFailure) {
                        break;
                    }
                }
            }
            return keys;
        }
        AtomicBoolean stop = new AtomicBoolean();
        boolean keep = ok != null;
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(parallelism, missing.size()), r -> {
            Thread t = new Thread(r, "gpx2web-tiles-" + THREADS.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
        try {
            Map<TileKey, Future<T>> futures = new LinkedHashMap<>();
            for (TileKey k : missing) {
                // without keep the task returns nothing: the futures must not hold the decoded tiles
                futures.put(k, pool.submit(() -> {
                    if (stop.get()) {
                        return null;
                    }
                    T data = getOrStop(k, stop, stopAtFirstFailure);
                    return keep ? data : null;
                }));
            }
            boolean late = false;
            for (Map.Entry<TileKey, Future<T>> e : futures.entrySet()) {
                TileKey k = e.getKey();
                if (late) {
                    if (!stopAtFirstFailure) {
                        failed.put(
                                k,
                                failure(
                                        k,
                                        urls.url(k.z(), k.x(), k.y()),
                                        deadline.describe(),
                                        deadlineCause(deadline)));
                    }
                    continue;
                }
                try {
                    T data = deadline == null
                            ? e.getValue().get()
                            : e.getValue().get(Math.max(0, deadline.remainingNanos()), TimeUnit.NANOSECONDS);
                    if (data != null) {
                        ok.put(k, data);
                    }
                } catch (TimeoutException te) {
                    stop.set(true);
                    late = true;
                    failed.put(
                            k, failure(k, urls.url(k.z(), k.x(), k.y()), deadline.describe(), deadlineCause(deadline)));
                    // the running fetches are interrupted: their connections are closed now
                    pool.shutdownNow();
                } catch (InterruptedException ie) {
                    Thread.currentThread().interrupt();
                    failed.put(
                            k,
                            new TileException(
                                    label, k, urls.url(k.z(), k.x(), k.y()), "interrupted", new IOException(ie)));
                    stop.set(true);
                } catch (ExecutionException ee) {
                    Throwable c = ee.getCause();
                    if (c instanceof TileException) {
                        failed.put(k, (TileException) c);
                    } else if (c instanceof RuntimeException) {
                        throw (RuntimeException) c;
                    } else if (c instanceof Error) {
                        throw (Error) c;
                    } else {
                        throw new IllegalStateException(c);
                    }
                }
            }
        } finally {
            pool.shutdownNow();
        }
        return keys;
    }

    private static IOException deadlineCause(FetchDeadline deadline) {
        return new HttpTimeoutException(deadline.describe());
    }

    private T getOrStop(TileKey k, AtomicBoolean stop, boolean stopAtFirstFailure) {
        try {
            return get(k);
        } catch (TileException e) {
            if (stopAtFirstFailure) {
                stop.set(true);
            }
            throw e;
        }
    }

    private Batch<T> ordered(List<TileKey> keys, Map<TileKey, T> ok, Map<TileKey, TileException> failed) {
        Map<TileKey, T> tilesInOrder = new LinkedHashMap<>();
        Map<TileKey, TileException> failuresInOrder = new LinkedHashMap<>();
        for (TileKey k : keys) {
            if (ok.containsKey(k)) {
                tilesInOrder.put(k, ok.get(k));
            } else if (failed.containsKey(k)) {
                failuresInOrder.put(k, failed.get(k));
            }
        }
        return new Batch<>(tilesInOrder, failuresInOrder);
    }

    private static <T> T await(CompletableFuture<T> future) {
        try {
            return future.join();
        } catch (CompletionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof TileException) {
                // a fresh exception so the waiting thread's stack is in the trace
                throw new TileException((TileException) cause);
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

    private T load(TileKey tile) {
        int z = tile.z();
        int x = tile.x();
        int y = tile.y();
        String url = urls.url(z, x, y);
        String corrupt = null;
        if (disk != null) {
            Path file = disk.file(z, x, y);
            byte[] cached = null;
            IOException unreadable = null;
            try {
                cached = disk.read(z, x, y, maxTileBytes);
            } catch (HttpTileFetcher.TooLarge e) {
                unreadable = e;
            } catch (IOException e) {
                throw failure(tile, url, "cannot read the cached file " + file + ": " + HttpTileFetcher.describe(e), e);
            }
            if (cached != null || unreadable != null) {
                try {
                    if (unreadable != null) {
                        throw unreadable;
                    }
                    return decode(cached);
                } catch (IOException e) {
                    corrupt = "the cached file " + file + " was corrupt (" + e.getMessage() + ") and was deleted";
                    LOG.warn("{} {}: {}; fetching it again from {}", label, tile, corrupt, url);
                    try {
                        disk.delete(z, x, y);
                    } catch (IOException d) {
                        throw failure(
                                tile,
                                url,
                                "the cached file " + file + " is corrupt (" + e.getMessage()
                                        + ") and cannot be deleted: " + HttpTileFetcher.describe(d),
                                d);
                    }
                }
            }
        }
        if (offline) {
            Path file = disk.file(z, x, y);
            String why = corrupt != null
                    ? corrupt + "; offline mode, not fetched again"
                    : "not in the disk cache (" + file + ") and offline mode forbids fetching it";
            throw failure(tile, url, why, new NoSuchFileException(file.toString()));
        }
        byte[] bytes;
        try {
            fetchPermits.acquire();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw failure(tile, url, "interrupted while waiting to fetch", new IOException(e));
        }
        try {
            fetchCount.incrementAndGet();
            bytes = fetcher.fetch(url);
        } catch (IOException e) {
            String why = e instanceof TileFetchException || e instanceof HttpTileFetcher.TooLarge
                    ? e.getMessage()
                    : HttpTileFetcher.describe(e);
            throw failure(tile, url, (corrupt != null ? corrupt + "; then " : "") + why, e);
        } finally {
            fetchPermits.release();
        }
        if (bytes == null) {
            throw failure(tile, url, "the fetcher returned no body", new IOException("no body"));
        }
        if (bytes.length > maxTileBytes) {
            throw failure(
                    tile,
                    url,
                    "the body has " + bytes.length + " bytes, more than the limit of " + maxTileBytes
                            + " bytes per tile (maxTileBytes)",
                    new IOException("tile too large"));
        }
        T data;
        try {
            data = decode(bytes);
        } catch (IOException e) {
            throw failure(
                    tile, url, (corrupt != null ? corrupt + "; then the fetched body: " : "") + e.getMessage(), e);
        }
        if (disk != null) {
            try {
                disk.write(z, x, y, bytes);
            } catch (IOException e) {
                LOG.warn(
                        "{} {}: cannot write the disk cache {} ({}); the tile is used from memory only",
                        label,
                        tile,
                        disk.file(z, x, y),
                        HttpTileFetcher.describe(e));
            }
        }
        return data;
    }

    private T decode(byte[] bytes) throws IOException {
        T data;
        try {
            data = decoder.decode(bytes);
        } catch (RuntimeException e) {
            throw new IOException("undecodable image (" + bytes.length + " bytes): " + HttpTileFetcher.describe(e), e);
        }
        if (data == null) {
            throw new IOException("undecodable image (" + bytes.length + " bytes)");
        }
        return data;
    }

    private TileException failure(TileKey tile, String url, String why, IOException cause) {
        return new TileException(label, tile, url, why, cause);
    }
}
