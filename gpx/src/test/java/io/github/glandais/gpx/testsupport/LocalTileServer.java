package io.github.glandais.gpx.testsupport;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A tile server for tests on 127.0.0.1 (port chosen by the system), never the internet. It serves
 * bodies registered with {@link #put}, files of a folder ({@link #serveDirectory}) or class-path
 * resources ({@link #serveResources}), answers 404 for anything else, counts requests per path,
 * records the User-Agent headers, and can misbehave on purpose ({@link #setFault}).
 *
 * <pre>{@code
 * try (LocalTileServer server = LocalTileServer.start()) {
 *     server.serveResources("/plane", TerrariumFixtures.RESOURCE_ROOT + "/plane");
 *     String template = server.url("/plane/{z}/{x}/{y}.webp");
 * }
 * }</pre>
 */
public final class LocalTileServer implements AutoCloseable {

    /** How the server answers one request instead of serving the body. */
    @FunctionalInterface
    public interface Fault {
        /**
         * @param exchange the exchange to answer (and close)
         * @param body the body that would have been served, or {@code null} when there is none
         * @throws IOException on I/O failure
         */
        void respond(HttpExchange exchange, byte[] body) throws IOException;

        /** @return answers with this status and a short text body */
        static Fault status(int status) {
            return (ex, body) -> {
                byte[] msg = ("error " + status).getBytes(java.nio.charset.StandardCharsets.US_ASCII);
                ex.sendResponseHeaders(status, msg.length);
                try (OutputStream out = ex.getResponseBody()) {
                    out.write(msg);
                }
            };
        }

        /** @return waits this long before answering normally (interrupted when the server closes) */
        static Fault stall(Duration delay) {
            return (ex, body) -> {
                try {
                    Thread.sleep(delay.toMillis());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    ex.close();
                    return;
                }
                serve(ex, body);
            };
        }

        /** @return sends headers announcing the whole body, then only {@code bytes} of it, and drops the connection */
        static Fault truncate(int bytes) {
            return (ex, body) -> {
                ex.sendResponseHeaders(200, body.length);
                OutputStream out = ex.getResponseBody();
                out.write(body, 0, Math.min(bytes, body.length));
                out.flush();
                // closing with missing bytes makes the server drop the connection
                try {
                    out.close();
                } catch (IOException expected) {
                    // "insufficient bytes written to stream": the connection is closed
                }
            };
        }

        /**
         * @return answers 200 without a length (chunked) and streams zeros until the client goes away
         *     or the server closes: a hostile "endless" body. Bytes written are counted in {@link
         *     LocalTileServer#bytesSent()}.
         */
        static Fault endless() {
            return (ex, body) -> {
                ex.getResponseHeaders().set("Content-Type", "image/webp");
                ex.sendResponseHeaders(200, 0);
                LocalTileServer owner = (LocalTileServer) ex.getAttribute(OWNER);
                byte[] zeros = new byte[64 * 1024];
                OutputStream out = ex.getResponseBody();
                try {
                    while (!Thread.currentThread().isInterrupted()) {
                        out.write(zeros);
                        owner.sent.addAndGet(zeros.length);
                    }
                } catch (IOException clientGone) {
                    // the client stopped reading and closed the connection
                }
            };
        }

        /**
         * @return sends the headers announcing the whole body and its first half, then stalls this long
         *     (interrupted when the server closes)
         */
        static Fault stallMidBody(Duration stall) {
            return (ex, body) -> {
                ex.sendResponseHeaders(200, body.length);
                OutputStream out = ex.getResponseBody();
                out.write(body, 0, body.length / 2);
                out.flush();
                try {
                    Thread.sleep(stall.toMillis());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            };
        }

        /** @return answers with this status and, as its body, the tile that would have been served */
        static Fault statusWithBody(int status) {
            return (ex, body) -> {
                byte[] b = body == null ? new byte[0] : body;
                ex.sendResponseHeaders(status, b.length == 0 ? -1 : b.length);
                try (OutputStream out = ex.getResponseBody()) {
                    out.write(b);
                }
            };
        }

        /**
         * @return sends headers announcing the whole body, then only {@code bytes} of it, and makes the
         *     server close the connection at once (the handler fails)
         */
        static Fault drop(int bytes) {
            return (ex, body) -> {
                ex.sendResponseHeaders(200, body.length);
                OutputStream out = ex.getResponseBody();
                out.write(body, 0, Math.min(bytes, body.length));
                out.flush();
                throw new IOException("connection dropped on purpose after " + bytes + " bytes");
            };
        }

        /**
         * @return sends the headers announcing the whole body, then one byte every {@code perByte}
         *     (a server that drips: each read makes progress, the body takes minutes); stops when the
         *     client goes away or the server closes; a path without a body gets 4 KiB of zeros
         */
        static Fault drip(Duration perByte) {
            return (ex, served) -> {
                byte[] body = served == null ? new byte[4096] : served;
                ex.sendResponseHeaders(200, body.length);
                OutputStream out = ex.getResponseBody();
                try {
                    for (int i = 0; i < body.length; i++) {
                        out.write(body[i]);
                        out.flush();
                        Thread.sleep(perByte.toMillis());
                    }
                    out.close();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (IOException clientGone) {
                    // the client gave up
                }
            };
        }

        /** @return answers 200 with this body instead */
        static Fault body(byte[] replacement) {
            return (ex, body) -> serve(ex, replacement);
        }
    }

    private final HttpServer server;
    private final ExecutorService executor;
    private final Map<String, byte[]> bodies = new ConcurrentHashMap<>();
    private final Map<String, Path> directories = new ConcurrentHashMap<>();
    private final Map<String, String> resources = new ConcurrentHashMap<>();
    private final Map<String, Fault> faults = new ConcurrentHashMap<>();
    private final Map<String, AtomicInteger> counts = new ConcurrentHashMap<>();
    private final List<String> userAgents = new CopyOnWriteArrayList<>();
    private final AtomicInteger total = new AtomicInteger();
    private final AtomicInteger active = new AtomicInteger();
    private final AtomicInteger maxActive = new AtomicInteger();
    private final java.util.concurrent.atomic.AtomicLong sent = new java.util.concurrent.atomic.AtomicLong();
    private static final String OWNER = "local-tile-server";
    private volatile Fault defaultFault;
    private volatile Duration delay = Duration.ZERO;

    private LocalTileServer() throws IOException {
        server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        executor = Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, "local-tile-server");
            t.setDaemon(true);
            return t;
        });
        server.setExecutor(executor);
        server.createContext("/", this::handle);
        server.start();
    }

    /** @return a started server on 127.0.0.1 */
    public static LocalTileServer start() {
        try {
            return new LocalTileServer();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** @return the port */
    public int port() {
        return server.getAddress().getPort();
    }

    /**
     * @param pathTemplate a path such as {@code "/plane/{z}/{x}/{y}.webp"}
     * @return {@code http://127.0.0.1:<port>} followed by the path
     */
    public String url(String pathTemplate) {
        return "http://127.0.0.1:" + port() + pathTemplate;
    }

    /** Serves {@code body} at exactly {@code path}. */
    public void put(String path, byte[] body) {
        bodies.put(path, body.clone());
    }

    /** Serves {@code <dir>/<rest>} for any path {@code <prefix>/<rest>}. */
    public void serveDirectory(String prefix, Path dir) {
        directories.put(prefix, dir);
    }

    /** Serves the class-path resource {@code <resourcePrefix>/<rest>} for any path {@code <prefix>/<rest>}. */
    public void serveResources(String prefix, String resourcePrefix) {
        resources.put(prefix, resourcePrefix);
    }

    /** Answers requests for {@code path} with a fault ({@code null} removes it). */
    public void setFault(String path, Fault fault) {
        if (fault == null) {
            faults.remove(path);
        } else {
            faults.put(path, fault);
        }
    }

    /** Answers every request without a path-specific fault with {@code fault} ({@code null}: none). */
    public void setDefaultFault(Fault fault) {
        this.defaultFault = fault;
    }

    /** Delays every answer (to make concurrent requests overlap). */
    public void setDelay(Duration delay) {
        this.delay = delay;
    }

    /** @return how many requests were made for {@code path} */
    public int requestCount(String path) {
        AtomicInteger c = counts.get(path);
        return c == null ? 0 : c.get();
    }

    /** @return the request count per path */
    public Map<String, Integer> requestCounts() {
        Map<String, Integer> m = new java.util.TreeMap<>();
        counts.forEach((k, v) -> m.put(k, v.get()));
        return m;
    }

    /** @return the total number of requests */
    public int totalRequests() {
        return total.get();
    }

    /** @return the User-Agent header of every request, in order */
    public List<String> userAgents() {
        return List.copyOf(userAgents);
    }

    /** @return the bytes written by {@link Fault#endless()} answers so far */
    public long bytesSent() {
        return sent.get();
    }

    /** Waits (at most 10 s) until no request is being answered. */
    public void awaitIdle() {
        long end = System.nanoTime() + 10_000_000_000L;
        while (active.get() > 0 && System.nanoTime() < end) {
            try {
                Thread.sleep(20);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /** @return the largest number of requests answered at the same time so far */
    public int maxConcurrentRequests() {
        return maxActive.get();
    }

    private void handle(HttpExchange ex) throws IOException {
        maxActive.accumulateAndGet(active.incrementAndGet(), Math::max);
        try {
            handleCounted(ex);
        } finally {
            active.decrementAndGet();
        }
    }

    private void handleCounted(HttpExchange ex) throws IOException {
        ex.setAttribute(OWNER, this);
        String path = ex.getRequestURI().getPath();
        counts.computeIfAbsent(path, k -> new AtomicInteger()).incrementAndGet();
        total.incrementAndGet();
        String ua = ex.getRequestHeaders().getFirst("User-Agent");
        userAgents.add(ua == null ? "" : ua);
        try {
            Duration d = delay;
            if (!d.isZero()) {
                Thread.sleep(d.toMillis());
            }
            byte[] body = lookup(path);
            Fault fault = faults.getOrDefault(path, defaultFault);
            if (fault != null) {
                fault.respond(ex, body);
            } else if (body == null) {
                Fault.status(404).respond(ex, null);
            } else {
                serve(ex, body);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } finally {
            ex.close();
        }
    }

    private byte[] lookup(String path) throws IOException {
        byte[] b = bodies.get(path);
        if (b != null) {
            return b;
        }
        for (Map.Entry<String, Path> e : directories.entrySet()) {
            if (path.startsWith(e.getKey() + "/")) {
                Path f = e.getValue()
                        .resolve(path.substring(e.getKey().length() + 1))
                        .normalize();
                if (f.startsWith(e.getValue()) && Files.isRegularFile(f)) {
                    return Files.readAllBytes(f);
                }
            }
        }
        for (Map.Entry<String, String> e : resources.entrySet()) {
            if (path.startsWith(e.getKey() + "/") && !path.contains("..")) {
                String name = e.getValue() + "/" + path.substring(e.getKey().length() + 1);
                try (InputStream in = LocalTileServer.class.getClassLoader().getResourceAsStream(name)) {
                    if (in != null) {
                        return in.readAllBytes();
                    }
                }
            }
        }
        return null;
    }

    private static void serve(HttpExchange ex, byte[] body) throws IOException {
        if (body == null) {
            Fault.status(404).respond(ex, null);
            return;
        }
        ex.getResponseHeaders().set("Content-Type", "image/webp");
        ex.sendResponseHeaders(200, body.length);
        try (OutputStream out = ex.getResponseBody()) {
            out.write(body);
        }
    }

    /** Stops the server at once, interrupting stalled answers. */
    @Override
    public void close() {
        server.stop(0);
        executor.shutdownNow();
        try {
            executor.awaitTermination(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
