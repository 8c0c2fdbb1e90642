package io.github.glandais.gpx.virtual.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TerrariumFixtures.Surface;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.MaxSpeedComputer;
import io.github.glandais.gpx.virtual.VirtualizeService;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The services are safe to share: {@link GPXFileReader}, {@link GPXElevationFixer} (with its tile
 * source and caches), {@link VirtualizeService}, {@link GPXEnhancer} and {@link HRSimulator}, used by
 * 8 threads at once on the same inputs, give byte for byte the outputs of a single-threaded run.
 *
 * <p>The tiles are the analytic PLANE fixtures of the gpx module, served by a local HTTP server;
 * the concurrent run starts with cold caches (a new fixer and an empty disk cache), so the threads
 * also race for the first load of every tile.
 */
class ServicesThreadSafetyTest {

    static final int THREADS = 8;
    static final int ROUNDS = 2;
    static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    static LocalTileServer server;

    @TempDir
    Path dir;

    @BeforeAll
    static void startServer() {
        server = LocalTileServer.start();
        server.serveResources("/" + Surface.PLANE.dir(), TerrariumFixtures.RESOURCE_ROOT + "/" + Surface.PLANE.dir());
    }

    @AfterAll
    static void stopServer() {
        server.close();
    }

    /** One set of shared services. */
    static final class Services {
        final GPXFileReader reader = new GPXFileReader();
        final GPXElevationFixer fixer;
        final VirtualizeService virtualizeService = new VirtualizeService();
        final HRSimulator hr = HRSimulator.withDefaultModel();
        final GPXEnhancer enhancer;
        final GPXFileWriter writer = new GPXFileWriter();

        Services(Path cache) {
            MapterhornConfig config = MapterhornConfig.defaults()
                    .withTileUrlTemplate(server.url(Surface.PLANE.pathTemplate()))
                    .withCacheRoot(cache)
                    .withConnectTimeout(Duration.ofSeconds(5))
                    .withReadTimeout(Duration.ofSeconds(20))
                    .withUserAgent("gpx2web-test/1.0");
            fixer = new GPXElevationFixer(config, ElevationFixOptions.defaults());
            enhancer = new GPXEnhancer(
                    new GPXPerDistance(),
                    fixer::fixElevation,
                    new MaxSpeedComputer(),
                    virtualizeService,
                    hr::simulateHeartRate,
                    new GPXPerSecond());
        }

        /** Reads a GPX file, rides it and writes the ride: the whole chain on shared services. */
        byte[] ride(byte[] input, String name) throws IOException {
            GPX gpx = reader.read(new ByteArrayInputStream(input), name);
            enhancer.virtualize(gpx, START, Course::getDefault, false);
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            writer.write(gpx, out);
            return out.toByteArray();
        }
    }

    /**
     * A route inside the fixture tiles (tiles 12/2100–2101/1460–1461: lat 45.706°–45.829°, lon
     * 4.570°–4.746°): a loop of the given radius around their common corner (45.7675°, 4.6582°), so
     * that every ride reads all four tiles, points every 25 m, with a wiggle so that the max-speed
     * step sees bends.
     */
    static byte[] route(String name, double radiusM, double laps) throws IOException {
        GPXPath p = new GPXPath(name, PathType.ROUTE);
        int n = (int) (laps * 2 * Math.PI * radiusM / 25);
        for (int i = 0; i <= n; i++) {
            double a = i * 25 / radiusM;
            double r = radiusM * (1 + 0.05 * Math.sin(7 * a));
            double lat = 45.7675 + r * Math.cos(a) / 111_320.0;
            double lon = 4.6582 + r * Math.sin(a) / (111_320.0 * Math.cos(Math.toRadians(45.7675)));
            p.addPoint(lat, lon);
        }
        p.computeArrays();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        new GPXFileWriter().write(new GPX(name, List.of(p), List.of()), out);
        return out.toByteArray();
    }

    @Test
    void eightThreadsOnSharedServicesGiveTheSingleThreadedOutputs() throws Exception {
        List<byte[]> inputs =
                List.of(route("r1", 900, 1), route("r2", 1_400, 1.3), route("r3", 1_800, 0.8), route("r4", 1_100, 1.6));

        Services single = new Services(dir.resolve("cache-single"));
        List<byte[]> expected = new ArrayList<>();
        for (int i = 0; i < inputs.size(); i++) {
            expected.add(single.ride(inputs.get(i), "r" + i));
        }
        int requestsSingle = server.totalRequests();
        assertEquals(4, requestsSingle, "tiles fetched");

        Services shared = new Services(dir.resolve("cache-shared")); // cold caches
        ExecutorService pool = Executors.newFixedThreadPool(THREADS);
        CountDownLatch go = new CountDownLatch(1);
        List<Future<List<String>>> futures = new ArrayList<>();
        for (int t = 0; t < THREADS; t++) {
            int thread = t;
            futures.add(pool.submit(() -> {
                go.await();
                List<String> mismatches = new ArrayList<>();
                for (int round = 0; round < ROUNDS; round++) {
                    for (int k = 0; k < inputs.size(); k++) {
                        int i = (k + thread) % inputs.size(); // each thread in another order
                        byte[] got = shared.ride(inputs.get(i), "r" + i);
                        if (!Arrays.equals(expected.get(i), got)) {
                            mismatches.add("thread " + thread + " round " + round + " input r" + i);
                        }
                    }
                }
                return mismatches;
            }));
        }
        go.countDown();
        List<String> mismatches = new ArrayList<>();
        for (Future<List<String>> f : futures) {
            mismatches.addAll(f.get(10, TimeUnit.MINUTES));
        }
        pool.shutdown();
        assertEquals(List.of(), mismatches);
        // one download per tile however many threads asked for it at once
        assertEquals(requestsSingle, server.totalRequests() - requestsSingle);
        assertEquals(requestsSingle, shared.fixer.getTileSource().getFetchCount());
    }
}
