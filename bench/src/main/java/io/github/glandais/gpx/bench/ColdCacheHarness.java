package io.github.glandais.gpx.bench;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;

/**
 * Cold-cache elevation fix of the BWR ride (about 200 km) against a local tile server that answers
 * every request after a fixed latency (100 ms by default), with the tiles fetched one at a time
 * ({@code maxConcurrentFetches = 1}) and concurrently (8, the default). Not a JMH benchmark: every
 * run starts from an empty disk cache and a fresh fixer (a cold start is the thing measured), so each
 * measurement is one wall-clock run; the harness repeats each mode and prints the median.
 *
 * <pre>
 * mvn -q -Pbench -pl bench -am package -DskipTests
 * java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.ColdCacheHarness [latencyMs] [runs]
 * </pre>
 *
 * <p>The tiles are the benchmarks' analytic terrain ({@link BenchTiles}, made with {@code cwebp} once
 * into {@code java.io.tmpdir}), served from 127.0.0.1 only; the BWR ride comes from the shared corpus
 * ({@code -Dgpx2web.testdata=DIR}).
 */
public final class ColdCacheHarness {

    private ColdCacheHarness() {}

    /**
     * @param args optional latency in milliseconds (default 100) and runs per mode (default 3)
     * @throws Exception on any failure
     */
    public static void main(String[] args) throws Exception {
        long latencyMs = args.length > 0 ? Long.parseLong(args[0]) : 100;
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 3;
        PrintStream out = System.out;
        if (!BenchData.hasBwr()) {
            out.println("skipped: the BWR ride of the shared corpus is absent (set -Dgpx2web.testdata=DIR)");
            return;
        }
        GPX gpx = new GPXFileReader().read(BenchData.bwr());
        GPXPath ride = gpx.getPaths().get(0);
        double[] lat = ride.rawColumn(PropertyKeys.lat);
        double[] lon = ride.rawColumn(PropertyKeys.lon);
        double minLat = 90;
        double maxLat = -90;
        double minLon = 180;
        double maxLon = -180;
        for (int i = 0; i < ride.size(); i++) {
            minLat = Math.min(minLat, lat[i]);
            maxLat = Math.max(maxLat, lat[i]);
            minLon = Math.min(minLon, lon[i]);
            maxLon = Math.max(maxLon, lon[i]);
        }
        Path tiles = BenchTiles.sharedRoot();
        int box = BenchTiles.fill(tiles, minLat, maxLat, minLon, maxLon);
        out.printf(
                Locale.ROOT,
                "BWR: %d points, %.1f km; %d tiles in its box (generated in %s)%n",
                ride.size(),
                ride.getTotalDistanceM() / 1000,
                box,
                tiles);

        AtomicInteger requests = new AtomicInteger();
        HttpServer server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        ExecutorService pool = Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, "cold-cache-server");
            t.setDaemon(true);
            return t;
        });
        server.setExecutor(pool);
        server.createContext("/", ex -> serve(ex, tiles, latencyMs, requests));
        server.start();
        String template = "http://127.0.0.1:" + server.getAddress().getPort() + "/{z}/{x}/{y}.webp";
        try {
            out.printf(Locale.ROOT, "server: 127.0.0.1, %d ms before each answer%n", latencyMs);
            out.println("| mode | maxConcurrentFetches | tiles fetched | runs (s) | median (s) |");
            out.println("|---|---|---|---|---|");
            for (int concurrency : new int[] {1, MapterhornConfig.DEFAULT_MAX_CONCURRENT_FETCHES}) {
                List<Double> seconds = new ArrayList<>();
                int fetched = 0;
                for (int run = 0; run < runs; run++) {
                    Path cache = Files.createTempDirectory("gpx2web-cold-cache");
                    try {
                        MapterhornConfig config = MapterhornConfig.defaults()
                                .withTileUrlTemplate(template)
                                .withCacheRoot(cache)
                                .withUserAgent("gpx2web-bench")
                                .withConnectTimeout(Duration.ofSeconds(5))
                                .withReadTimeout(Duration.ofSeconds(30))
                                .withMaxConcurrentFetches(concurrency);
                        GPXElevationFixer fixer = new GPXElevationFixer(config, ElevationFixOptions.defaults());
                        GPXPath copy = new GPXFileReader()
                                .read(BenchData.bwr())
                                .getPaths()
                                .get(0);
                        int before = requests.get();
                        long t0 = System.nanoTime();
                        fixer.fixElevation(copy);
                        seconds.add((System.nanoTime() - t0) / 1e9);
                        fetched = requests.get() - before;
                    } finally {
                        deleteTree(cache);
                    }
                }
                List<Double> sorted = new ArrayList<>(seconds);
                sorted.sort(Comparator.naturalOrder());
                StringBuilder all = new StringBuilder();
                for (double s : seconds) {
                    all.append(all.length() == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%.2f", s));
                }
                out.printf(
                        Locale.ROOT,
                        "| %s | %d | %d | %s | %.2f |%n",
                        concurrency == 1 ? "sequential" : "concurrent",
                        concurrency,
                        fetched,
                        all,
                        sorted.get(sorted.size() / 2));
            }
        } finally {
            server.stop(0);
            pool.shutdownNow();
        }
    }

    private static void serve(HttpExchange ex, Path root, long latencyMs, AtomicInteger requests) throws IOException {
        try {
            requests.incrementAndGet();
            Thread.sleep(latencyMs);
            Path f = root.resolve("mapterhorn" + ex.getRequestURI().getPath()).normalize();
            if (!f.startsWith(root) || !Files.isRegularFile(f)) {
                byte[] msg = "not found".getBytes(StandardCharsets.US_ASCII);
                ex.sendResponseHeaders(404, msg.length);
                try (OutputStream o = ex.getResponseBody()) {
                    o.write(msg);
                }
                return;
            }
            byte[] body = Files.readAllBytes(f);
            ex.getResponseHeaders().set("Content-Type", "image/webp");
            ex.sendResponseHeaders(200, body.length);
            try (OutputStream o = ex.getResponseBody()) {
                o.write(body);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } finally {
            ex.close();
        }
    }

    private static void deleteTree(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
