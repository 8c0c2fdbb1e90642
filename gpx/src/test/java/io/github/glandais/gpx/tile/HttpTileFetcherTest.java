package io.github.glandais.gpx.tile;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.LocalTileServer.Fault;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.http.HttpTimeoutException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.ZoneOffset;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class HttpTileFetcherTest {

    private LocalTileServer server;
    private HttpTileFetcher fetcher;

    @BeforeEach
    void start() {
        server = LocalTileServer.start();
        fetcher = new HttpTileFetcher("ua-test/2", Duration.ofMillis(500), Duration.ofMillis(1200), 64 * 1024);
    }

    @AfterEach
    void stop() {
        server.close();
    }

    @Test
    void returnsTheBodyAndSendsTheUserAgent() throws IOException {
        server.put("/a", new byte[] {1, 2, 3});
        assertArrayEquals(new byte[] {1, 2, 3}, fetcher.fetch(server.url("/a")));
        assertEquals(List.of("ua-test/2"), server.userAgents());
    }

    @Test
    void anyStatusOtherThan2xxFails() {
        server.setFault("/a", Fault.status(404));
        assertEquals(
                "HTTP status 404",
                assertThrows(IOException.class, () -> fetcher.fetch(server.url("/a")))
                        .getMessage());
        server.setFault("/a", Fault.status(304));
        assertEquals(
                "HTTP status 304",
                assertThrows(IOException.class, () -> fetcher.fetch(server.url("/a")))
                        .getMessage());
        server.setFault("/a", Fault.status(500));
        assertEquals(
                "HTTP status 500",
                assertThrows(IOException.class, () -> fetcher.fetch(server.url("/a")))
                        .getMessage());
    }

    @Test
    void followsRedirects() throws IOException {
        server.put("/b", new byte[] {9});
        server.setFault("/a", (ex, body) -> {
            ex.getResponseHeaders().set("Location", "/b");
            ex.sendResponseHeaders(302, -1);
            ex.close();
        });
        assertArrayEquals(new byte[] {9}, fetcher.fetch(server.url("/a")));
    }

    /** For the retry and redirect tests: a timeout a loaded build machine cannot miss. */
    private final HttpTileFetcher patient =
            new HttpTileFetcher("ua-test/2", Duration.ofSeconds(5), Duration.ofSeconds(20), 64 * 1024);

    /** Answers with {@code status} and these headers the first {@code times} requests, then normally. */
    private static Fault first(int times, int status, String header, String value) {
        AtomicInteger n = new AtomicInteger();
        return (ex, body) -> {
            if (n.getAndIncrement() < times) {
                if (header != null) {
                    ex.getResponseHeaders().set(header, value);
                }
                ex.sendResponseHeaders(status, -1);
                ex.close();
            } else {
                ex.sendResponseHeaders(200, body.length);
                try (OutputStream out = ex.getResponseBody()) {
                    out.write(body);
                }
            }
        };
    }

    @Test
    void a429WithRetryAfterSecondsIsRetriedAfterThatTime() throws IOException {
        server.put("/a", new byte[] {7});
        server.setFault("/a", first(1, 429, "Retry-After", "1"));
        long t0 = System.nanoTime();
        assertArrayEquals(new byte[] {7}, patient.fetch(server.url("/a")));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertTrue(ms >= 950, "waited " + ms + " ms");
        assertEquals(2, server.requestCount("/a"));
    }

    @Test
    void a503WithRetryAfterAnHttpDateIsRetried() throws IOException {
        server.put("/a", new byte[] {8});
        String date = DateTimeFormatter.RFC_1123_DATE_TIME.format(
                ZonedDateTime.now(ZoneOffset.UTC).plusSeconds(1));
        server.setFault("/a", first(1, 503, "Retry-After", date));
        assertArrayEquals(new byte[] {8}, patient.fetch(server.url("/a")));
        assertEquals(2, server.requestCount("/a"));
    }

    @Test
    void aRetryAfterBeyondTheBoundFailsAtOnceSayingSo() {
        server.put("/a", new byte[] {8});
        server.setFault("/a", first(10, 429, "Retry-After", "3600"));
        long t0 = System.nanoTime();
        IOException e = assertThrows(TileFetchException.class, () -> patient.fetch(server.url("/a")));
        assertEquals(
                "HTTP status 429 (the server asks to wait 3600 s, beyond the 30 s of retry waits allowed per tile)",
                e.getMessage());
        assertTrue(System.nanoTime() - t0 < 3_000_000_000L);
        assertEquals(1, server.requestCount("/a"));
    }

    @Test
    void retriesAreBoundedInCount() {
        HttpTileFetcher once = new HttpTileFetcher(
                "ua-test/2", Duration.ofSeconds(5), Duration.ofSeconds(20), 1024, 1, Duration.ofSeconds(30));
        server.put("/a", new byte[] {8});
        // no Retry-After: 1 s before the first retry
        server.setFault("/a", first(10, 503, null, null));
        IOException e = assertThrows(TileFetchException.class, () -> once.fetch(server.url("/a")));
        assertEquals("HTTP status 503 (given up after 1 retries)", e.getMessage());
        assertEquals(2, server.requestCount("/a"));
    }

    @Test
    void retryAfterParsing() {
        assertEquals(2000, HttpTileFetcher.retryAfterMs("2", 0));
        assertEquals(1000, HttpTileFetcher.retryAfterMs(null, 0));
        assertEquals(4000, HttpTileFetcher.retryAfterMs("soon", 2));
        assertEquals(0, HttpTileFetcher.retryAfterMs("Wed, 21 Oct 2015 07:28:00 GMT", 0));
    }

    @Test
    void aRedirectToAnotherHostIsNotFollowed() {
        server.put("/b", new byte[] {9});
        server.setFault("/a", (ex, body) -> {
            ex.getResponseHeaders().set("Location", "http://localhost:" + server.port() + "/b");
            ex.sendResponseHeaders(302, -1);
            ex.close();
        });
        IOException e = assertThrows(TileFetchException.class, () -> patient.fetch(server.url("/a")));
        assertEquals("HTTP status 302 (redirect to another host refused: localhost)", e.getMessage());
        assertEquals(0, server.requestCount("/b"));
    }

    @Test
    void aRedirectLoopStops() {
        server.setFault("/a", (ex, body) -> {
            ex.getResponseHeaders().set("Location", "/a");
            ex.sendResponseHeaders(301, -1);
            ex.close();
        });
        IOException e = assertThrows(TileFetchException.class, () -> patient.fetch(server.url("/a")));
        assertEquals("HTTP status 301 (more than 5 redirects)", e.getMessage());
        assertEquals(6, server.requestCount("/a"));
    }

    @Test
    void aStalledResponseTimesOut() {
        server.setFault("/a", Fault.stall(Duration.ofSeconds(30)));
        long t0 = System.nanoTime();
        IOException e = assertThrows(HttpTimeoutException.class, () -> fetcher.fetch(server.url("/a")));
        assertTrue(e.getMessage().contains("timed out"), e.getMessage());
        assertTrue(System.nanoTime() - t0 < 8_000_000_000L);
    }

    /** Headers on time, then a body that never ends: the total deadline still applies. */
    @Test
    void aStalledBodyTimesOut() throws IOException {
        HttpServer stalling = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        stalling.createContext("/", ex -> {
            ex.sendResponseHeaders(200, 1000);
            ex.getResponseBody().write(new byte[10]);
            ex.getResponseBody().flush();
            try {
                Thread.sleep(30_000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            ex.close();
        });
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newCachedThreadPool();
        stalling.setExecutor(pool);
        stalling.start();
        try {
            long t0 = System.nanoTime();
            String url = "http://127.0.0.1:" + stalling.getAddress().getPort() + "/t";
            assertThrows(HttpTimeoutException.class, () -> fetcher.fetch(url));
            assertTrue(System.nanoTime() - t0 < 8_000_000_000L);
        } finally {
            stalling.stop(0);
            pool.shutdownNow();
        }
    }

    @Test
    void aDroppedConnectionFails() throws IOException {
        server.put("/a", new byte[5000]);
        server.setFault("/a", Fault.truncate(100));
        assertThrows(IOException.class, () -> fetcher.fetch(server.url("/a")));
    }

    @Test
    void readsFileUrls(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("12/1/2.webp");
        Files.createDirectories(f.getParent());
        Files.write(f, new byte[] {4, 5});
        assertArrayEquals(new byte[] {4, 5}, fetcher.fetch(f.toUri().toString()));
        assertThrows(
                java.nio.file.NoSuchFileException.class,
                () -> fetcher.fetch(dir.resolve("nope").toUri().toString()));
    }

    @Test
    void aTooLargeFileIsRefused(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("big.webp");
        Files.write(f, new byte[64 * 1024 + 1]);
        IOException e =
                assertThrows(IOException.class, () -> fetcher.fetch(f.toUri().toString()));
        assertTrue(e.getMessage().contains("limit of 65536 bytes"), e.getMessage());
        Files.write(f, new byte[64 * 1024]);
        assertEquals(64 * 1024, fetcher.fetch(f.toUri().toString()).length);
    }

    @Test
    void aDeclaredContentLengthOverTheCapIsRefusedBeforeReading() {
        server.put("/a", new byte[64 * 1024 + 1]);
        IOException e = assertThrows(IOException.class, () -> fetcher.fetch(server.url("/a")));
        assertTrue(e.getMessage().contains("Content-Length 65537 exceeds the limit of 65536 bytes"), e.getMessage());
    }

    @Test
    void anEndlessChunkedBodyIsCutAtTheCap() {
        server.setFault("/a", Fault.endless());
        long t0 = System.nanoTime();
        IOException e = assertThrows(IOException.class, () -> fetcher.fetch(server.url("/a")));
        assertTrue(e.getMessage().contains("the response body exceeds the limit of 65536 bytes"), e.getMessage());
        assertTrue(System.nanoTime() - t0 < 5_000_000_000L);
        // the client stopped reading: the server could push at most the cap plus what the socket
        // buffers hold, never the endless body (heap-independent check)
        server.awaitIdle();
        assertTrue(server.bytesSent() < 32L * 1024 * 1024, "bytes sent " + server.bytesSent());
    }

    @Test
    void theCapIsValidated() {
        assertThrows(
                IllegalArgumentException.class,
                () -> new HttpTileFetcher("ua", Duration.ofSeconds(1), Duration.ofSeconds(1), 0));
        assertThrows(
                IllegalArgumentException.class,
                () -> new HttpTileFetcher(" ", Duration.ofSeconds(1), Duration.ofSeconds(1), 10));
        assertThrows(
                IllegalArgumentException.class,
                () -> new HttpTileFetcher("ua", Duration.ofSeconds(1), Duration.ZERO, 10));
    }

    @Test
    void describesExceptionsWithoutMessage() {
        assertEquals("ConnectException", HttpTileFetcher.describe(new java.net.ConnectException()));
        assertEquals("IOException: x", HttpTileFetcher.describe(new IOException("x")));
    }
}
