package io.github.glandais.gpx.tile;

import io.github.glandais.gpx.util.Checks;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.time.format.DateTimeParseException;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.OptionalLong;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Flow;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The one HTTP tile client: {@link TileFetcher} over the JDK {@link HttpClient}, shared by the
 * elevation fixer and the map producers.
 *
 * <ul>
 *   <li>sends the configured {@code User-Agent};
 *   <li>follows redirects (301, 302, 303, 307, 308) only to the same host, at most {@value
 *       #MAX_REDIRECTS} of them; a redirect to another host is a {@link TileFetchException} naming it;
 *   <li>retries {@code 429 Too Many Requests} and {@code 503 Service Unavailable} after the time the
 *       server asks for in {@code Retry-After} (seconds or an HTTP date; 1 s, 2 s, 4 s… when absent),
 *       at most {@code maxRetries} times (default {@value #DEFAULT_MAX_RETRIES}) and {@code
 *       maxRetryWait} of waiting in all (default 30 s); a server asking for longer fails the tile at
 *       once, saying so;
 *   <li>any other status other than 2xx is a {@link TileFetchException}, and its body is not read;
 *   <li>the whole exchange, connection, headers <em>and body</em>, must complete within the total
 *       timeout, so a server that stalls in the middle of a body times out too;
 *   <li>the body is read as it streams and refused as soon as it exceeds {@code maxBytes} (a
 *       declared {@code Content-Length} beyond it is refused before any byte is read), so a server
 *       answering 200 with an endless body costs at most {@code maxBytes} of memory, never an
 *       {@link OutOfMemoryError};
 *   <li>{@code file:} URLs (a local mirror) are read from the file system with the same size cap.
 * </ul>
 *
 * <p>Thread-safe; one instance holds one {@link HttpClient} (and its connection pool).
 */
public final class HttpTileFetcher implements TileFetcher {

    /**
     * Default cap on the bytes of one tile, 4 MiB: a 512 × 512 lossless WebP Terrarium tile of rough
     * terrain is about 250 KB, a 256 × 256 PNG map tile 10–100 KB, so this is 16 times the largest
     * real tile and still small enough that a few concurrent fetches cannot exhaust a small heap.
     */
    public static final int DEFAULT_MAX_TILE_BYTES = 4 * 1024 * 1024;

    /** Largest accepted {@code maxBytes}: 256 MiB. */
    public static final int MAX_TILE_BYTES_LIMIT = 256 * 1024 * 1024;

    /** Most redirects followed for one tile. */
    public static final int MAX_REDIRECTS = 5;

    /** Default most retries of a 429 or 503 answer for one tile. */
    public static final int DEFAULT_MAX_RETRIES = 3;

    /** Default most time spent waiting before retries of one tile, in all. */
    public static final Duration DEFAULT_MAX_RETRY_WAIT = Duration.ofSeconds(30);

    private static final String ACCEPT = "image/webp,image/png,image/jpeg;q=0.9,image/*;q=0.8,*/*;q=0.1";

    private final HttpClient client;
    private final String userAgent;
    private final Duration totalTimeout;
    private final int maxBytes;
    private final int maxRetries;
    private final Duration maxRetryWait;

    /**
     * A fetcher with the default retry bounds ({@value #DEFAULT_MAX_RETRIES} retries, 30 s of waiting).
     *
     * @param userAgent the {@code User-Agent} header, one non-blank line
     * @param connectTimeout the maximum time to open a connection, positive
     * @param totalTimeout the maximum time for the whole exchange, body included, positive
     * @param maxBytes the largest accepted body, in [1, {@value #MAX_TILE_BYTES_LIMIT}]
     */
    public HttpTileFetcher(String userAgent, Duration connectTimeout, Duration totalTimeout, int maxBytes) {
        this(userAgent, connectTimeout, totalTimeout, maxBytes, DEFAULT_MAX_RETRIES, DEFAULT_MAX_RETRY_WAIT);
    }

    /**
     * @param userAgent the {@code User-Agent} header, one non-blank line
     * @param connectTimeout the maximum time to open a connection, positive
     * @param totalTimeout the maximum time for each exchange, body included, positive
     * @param maxBytes the largest accepted body, in [1, {@value #MAX_TILE_BYTES_LIMIT}]
     * @param maxRetries how many times a 429 or 503 answer is retried, in [0, 10]
     * @param maxRetryWait the most time spent waiting before retries of one tile, in all, {@code >= 0}
     */
    public HttpTileFetcher(
            String userAgent,
            Duration connectTimeout,
            Duration totalTimeout,
            int maxBytes,
            int maxRetries,
            Duration maxRetryWait) {
        Objects.requireNonNull(userAgent, "userAgent");
        Checks.check(
                !userAgent.isBlank() && userAgent.indexOf('\r') < 0 && userAgent.indexOf('\n') < 0,
                "userAgent",
                "one non-blank line",
                "\"" + userAgent + "\"");
        Checks.positive("connectTimeout", connectTimeout);
        Checks.positive("totalTimeout", totalTimeout);
        checkMaxBytes(maxBytes);
        Checks.inRange("maxRetries", maxRetries, 0, 10);
        Objects.requireNonNull(maxRetryWait, "maxRetryWait");
        Checks.check(!maxRetryWait.isNegative(), "maxRetryWait", ">= 0", maxRetryWait);
        this.maxRetries = maxRetries;
        this.maxRetryWait = maxRetryWait;
        // redirects are followed here, only to the same host
        this.client = HttpClient.newBuilder()
                .connectTimeout(connectTimeout)
                .followRedirects(HttpClient.Redirect.NEVER)
                .build();
        this.userAgent = userAgent;
        this.totalTimeout = totalTimeout;
        this.maxBytes = maxBytes;
    }

    /**
     * @param maxBytes a tile size cap
     * @throws IllegalArgumentException when it is outside [1, {@value #MAX_TILE_BYTES_LIMIT}]
     */
    public static void checkMaxBytes(int maxBytes) {
        Checks.inRange("maxTileBytes", maxBytes, 1, MAX_TILE_BYTES_LIMIT);
    }

    /** @return the largest accepted body, bytes */
    public int maxBytes() {
        return maxBytes;
    }

    @Override
    public byte[] fetch(String url) throws IOException {
        URI uri;
        try {
            uri = new URI(url);
        } catch (URISyntaxException e) {
            throw new IOException("invalid tile URL: " + e.getMessage(), e);
        }
        String scheme = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(Locale.ROOT);
        if (scheme.equals("file")) {
            return readFile(Path.of(uri), maxBytes);
        }
        if (!scheme.equals("http") && !scheme.equals("https")) {
            throw new IOException("unsupported URL scheme \"" + scheme + "\": http, https or file expected");
        }
        URI current = uri;
        int redirects = 0;
        int retries = 0;
        long waitedMs = 0;
        while (true) {
            try {
                return exchange(current);
            } catch (NotOk e) {
                int status = e.status;
                if (isRedirect(status)) {
                    URI target = e.location == null ? null : resolve(current, e.location);
                    if (target == null) {
                        throw new TileFetchException(url, status, "redirect without a valid Location");
                    }
                    if (!sameHost(current, target)) {
                        throw new TileFetchException(
                                url, status, "redirect to another host refused: " + target.getHost());
                    }
                    if (++redirects > MAX_REDIRECTS) {
                        throw new TileFetchException(url, status, "more than " + MAX_REDIRECTS + " redirects");
                    }
                    current = target;
                    continue;
                }
                if (status == 429 || status == 503) {
                    long waitMs = retryAfterMs(e.retryAfter, retries);
                    if (retries >= maxRetries) {
                        throw new TileFetchException(url, status, "given up after " + retries + " retries");
                    }
                    if (waitedMs + waitMs > maxRetryWait.toMillis()) {
                        throw new TileFetchException(
                                url,
                                status,
                                "the server asks to wait " + (waitMs + 999) / 1000 + " s, beyond the "
                                        + maxRetryWait.toSeconds() + " s of retry waits allowed per tile");
                    }
                    try {
                        Thread.sleep(waitMs);
                    } catch (InterruptedException ie) {
                        Thread.currentThread().interrupt();
                        throw new InterruptedIOException("interrupted while waiting to retry");
                    }
                    waitedMs += waitMs;
                    retries++;
                    continue;
                }
                throw new TileFetchException(url, status);
            }
        }
    }

    private static boolean isRedirect(int status) {
        return status == 301 || status == 302 || status == 303 || status == 307 || status == 308;
    }

    private static URI resolve(URI base, String location) {
        try {
            URI target = base.resolve(new URI(location.trim()));
            String scheme = target.getScheme() == null ? "" : target.getScheme().toLowerCase(Locale.ROOT);
            return (scheme.equals("http") || scheme.equals("https")) && target.getHost() != null ? target : null;
        } catch (URISyntaxException | IllegalArgumentException e) {
            return null;
        }
    }

    /** Same host name (case-insensitive) and same port, the scheme's default port counted as given. */
    static boolean sameHost(URI a, URI b) {
        return a.getHost() != null
                && a.getHost().equalsIgnoreCase(b.getHost())
                && (port(a) == port(b) || !a.getScheme().equalsIgnoreCase(b.getScheme()));
    }

    private static int port(URI u) {
        if (u.getPort() >= 0) {
            return u.getPort();
        }
        return "https".equalsIgnoreCase(u.getScheme()) ? 443 : 80;
    }

    /**
     * @param retryAfter the {@code Retry-After} header, or {@code null}
     * @param retries the retries made so far
     * @return how long to wait, ms: the header's seconds or date (at least 0), else 1 s, 2 s, 4 s…
     */
    static long retryAfterMs(String retryAfter, int retries) {
        long fallback = 1000L << Math.min(retries, 10);
        if (retryAfter == null || retryAfter.isBlank()) {
            return fallback;
        }
        String v = retryAfter.trim();
        try {
            long seconds = Long.parseLong(v);
            return seconds < 0 ? fallback : Math.min(seconds, 86_400L * 365) * 1000L;
        } catch (NumberFormatException e) {
            try {
                ZonedDateTime when = ZonedDateTime.parse(v, DateTimeFormatter.RFC_1123_DATE_TIME);
                return Math.max(
                        0, Duration.between(Instant.now(), when.toInstant()).toMillis());
            } catch (DateTimeParseException d) {
                return fallback;
            }
        }
    }

    private byte[] exchange(URI uri) throws IOException {
        HttpRequest request = HttpRequest.newBuilder(uri)
                .timeout(totalTimeout)
                .header("User-Agent", userAgent)
                .header("Accept", ACCEPT)
                .GET()
                .build();
        AtomicReference<CappedBody> body = new AtomicReference<>();
        CompletableFuture<HttpResponse<byte[]>> future = client.sendAsync(request, info -> {
            CappedBody b = new CappedBody(info, maxBytes);
            body.set(b);
            return b;
        });
        long deadlineMs = totalTimeout.toMillis();
        try {
            return future.get(deadlineMs, TimeUnit.MILLISECONDS).body();
        } catch (TimeoutException e) {
            abort(future, body.get());
            throw new HttpTimeoutException("timed out: no complete response within " + deadlineMs + " ms");
        } catch (InterruptedException e) {
            abort(future, body.get());
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while fetching");
        } catch (ExecutionException e) {
            Throwable cause = unwrap(e.getCause());
            if (cause instanceof NotOk || cause instanceof TooLarge) {
                throw (IOException) cause;
            }
            if (cause instanceof HttpTimeoutException) {
                throw new HttpTimeoutException("timed out: " + describe(cause));
            }
            throw new IOException(describe(cause), cause);
        }
    }

    /** A status other than 2xx, with the headers that decide what to do next. */
    private static final class NotOk extends IOException {
        private static final long serialVersionUID = 1L;
        final int status;
        final String location;
        final String retryAfter;

        NotOk(int status, String location, String retryAfter) {
            super("HTTP status " + status);
            this.status = status;
            this.location = location;
            this.retryAfter = retryAfter;
        }
    }

    private static void abort(CompletableFuture<?> future, CappedBody body) {
        if (body != null) {
            body.cancel();
        }
        future.cancel(true);
    }

    private static Throwable unwrap(Throwable t) {
        Throwable c = t;
        while ((c instanceof CompletionException || c instanceof ExecutionException) && c.getCause() != null) {
            c = c.getCause();
        }
        return c;
    }

    /**
     * Reads a file of at most {@code maxBytes} (a special file such as {@code /dev/zero} is cut at the
     * cap too).
     *
     * @param file the file
     * @param maxBytes the cap
     * @return its bytes
     * @throws IOException when it cannot be read or is larger than the cap
     */
    static byte[] readFile(Path file, int maxBytes) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            byte[] bytes = in.readNBytes(maxBytes + 1);
            if (bytes.length > maxBytes) {
                throw new TooLarge(maxBytes, "file " + file + " is larger than");
            }
            return bytes;
        }
    }

    /** A body (or file) over the cap. */
    static final class TooLarge extends IOException {
        private static final long serialVersionUID = 1L;

        TooLarge(long maxBytes, String what) {
            super(what + " the limit of " + maxBytes + " bytes per tile (maxTileBytes): refused");
        }
    }

    /**
     * Collects a 2xx body up to the cap, refusing it as soon as it grows beyond; for any other status
     * cancels the body at once and fails with a {@link TileFetchException}.
     */
    private static final class CappedBody implements HttpResponse.BodySubscriber<byte[]> {
        private final CompletableFuture<byte[]> result = new CompletableFuture<>();
        private final int status;
        private final long declared;
        private final int maxBytes;
        private final String location;
        private final String retryAfter;
        private final ByteArrayOutputStream buffer;
        private volatile Flow.Subscription subscription;
        private long received;

        CappedBody(HttpResponse.ResponseInfo info, int maxBytes) {
            this.status = info.statusCode();
            OptionalLong length = info.headers().firstValueAsLong("Content-Length");
            this.declared = length.orElse(-1);
            this.maxBytes = maxBytes;
            this.location = info.headers().firstValue("Location").orElse(null);
            this.retryAfter = info.headers().firstValue("Retry-After").orElse(null);
            this.buffer = new ByteArrayOutputStream(
                    declared >= 0 && declared <= maxBytes ? (int) declared : Math.min(maxBytes, 64 * 1024));
        }

        @Override
        public void onSubscribe(Flow.Subscription s) {
            subscription = s;
            if (status < 200 || status > 299) {
                s.cancel();
                result.completeExceptionally(new NotOk(status, location, retryAfter));
            } else if (declared > maxBytes) {
                s.cancel();
                result.completeExceptionally(new TooLarge(maxBytes, "Content-Length " + declared + " exceeds"));
            } else {
                s.request(Long.MAX_VALUE);
            }
        }

        @Override
        public void onNext(List<ByteBuffer> items) {
            if (result.isDone()) {
                return;
            }
            for (ByteBuffer b : items) {
                int n = b.remaining();
                if (received + n > maxBytes) {
                    cancel();
                    result.completeExceptionally(new TooLarge(maxBytes, "the response body exceeds"));
                    return;
                }
                received += n;
                if (b.hasArray()) {
                    buffer.write(b.array(), b.arrayOffset() + b.position(), n);
                    b.position(b.limit());
                } else {
                    byte[] chunk = new byte[n];
                    b.get(chunk);
                    buffer.write(chunk, 0, n);
                }
            }
        }

        @Override
        public void onError(Throwable t) {
            result.completeExceptionally(t);
        }

        @Override
        public void onComplete() {
            result.complete(buffer.toByteArray());
        }

        @Override
        public CompletionStage<byte[]> getBody() {
            return result;
        }

        void cancel() {
            Flow.Subscription s = subscription;
            if (s != null) {
                s.cancel();
            }
        }
    }

    /**
     * @param t a failure
     * @return a readable one-line description even when its message is null (ConnectException)
     */
    public static String describe(Throwable t) {
        String msg = t.getMessage();
        String name = t.getClass().getSimpleName();
        return msg == null || msg.isBlank() ? name : name + ": " + msg;
    }
}
