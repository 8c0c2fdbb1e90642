package io.github.glandais.gpx.virtual.memory;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.LocalTileServer.Fault;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TerrariumFixtures.Surface;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.MaxSpeedComputer;
import io.github.glandais.gpx.virtual.VirtualizeService;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * The program {@link ElevationFixMemoryTest} runs in a child JVM under {@code -Xmx256m}: a local tile
 * server answering every tile with the same real 512 px lossless WebP Terrarium tile (a committed
 * fixture), no disk cache (every tile decoded from a download), and one scenario:
 *
 * <ul>
 *   <li>{@code route}: a 1 000 km route of 10 000 route points ridden by {@link GPXEnhancer} with the
 *       elevation fix; prints {@code OK …} and exits 0;
 *   <li>{@code scattered}: 3 000 points scattered over the globe in one track; prints the {@link
 *       LimitExceededException}'s message after {@code LIMIT } and exits 3;
 *   <li>{@code concurrent}: four 700-point fixes at once on one shared fixer, each over its own 60
 *       tiles; prints {@code OK …} and exits 0.
 * </ul>
 *
 * The last line printed gives the number of tile requests the server answered.
 */
public final class ElevationFixChild {

    private ElevationFixChild() {}

    /**
     * @param args the scenario
     * @throws Exception on failure (exit 1 with the stack trace)
     */
    public static void main(String[] args) throws Exception {
        byte[] tile = TerrariumFixtures.webp(Surface.PLANE, TerrariumFixtures.X0, TerrariumFixtures.Y0);
        try (LocalTileServer server = LocalTileServer.start()) {
            server.setDefaultFault(Fault.body(tile));
            MapterhornConfig config = MapterhornConfig.defaults()
                    .withTileUrlTemplate(server.url("/t/{z}/{x}/{y}.webp"))
                    .withCacheRoot(null)
                    .withConnectTimeout(Duration.ofSeconds(5))
                    .withReadTimeout(Duration.ofSeconds(30))
                    .withUserAgent("gpx2web-test/1.0");
            MapterhornTileSource source = new MapterhornTileSource(config);
            GPXElevationFixer fixer = new GPXElevationFixer(source, ElevationFixOptions.defaults());
            int code;
            switch (args[0]) {
                case "route" -> code = route(fixer);
                case "scattered" -> code = scattered(fixer);
                case "concurrent" -> code = concurrent(fixer);
                default -> throw new IllegalArgumentException(args[0]);
            }
            System.out.println("requests " + server.totalRequests());
            System.out.flush();
            System.exit(code);
        }
    }

    /** From (42° N, 0°) to (48° N, 9.6° E): about 1 000 km across some 200 tiles at zoom 12. */
    private static int route(GPXElevationFixer fixer) {
        GPXPath p = new GPXPath("long route", PathType.ROUTE);
        int n = 10_000;
        for (int i = 0; i < n; i++) {
            double f = i / (double) (n - 1);
            p.addPoint(42 + 6 * f, 9.6 * f);
        }
        p.computeArrays();
        GPX gpx = new GPX("long route", new ArrayList<>(List.of(p)), new ArrayList<>());
        GPXEnhancer enhancer = new GPXEnhancer(
                new GPXPerDistance(),
                fixer::fixElevation,
                new MaxSpeedComputer(),
                new VirtualizeService(),
                HRSimulator.withDefaultModel()::simulateHeartRate,
                new GPXPerSecond());
        enhancer.virtualize(gpx, Instant.parse("2024-05-01T06:00:00Z"), Course::getDefault, false);
        GPXPath ride = gpx.getPaths().get(0);
        double km = ride.rawColumn(PropertyKeys.dist)[ride.size() - 1] / 1000;
        System.out.printf(
                java.util.Locale.ROOT,
                "OK %d points, %.0f km, max heap %d MiB%n",
                ride.size(),
                km,
                Runtime.getRuntime().maxMemory() >> 20);
        return 0;
    }

    private static int scattered(GPXElevationFixer fixer) {
        Random random = new Random(19);
        GPXPath p = new GPXPath("scattered", PathType.TRACK);
        for (int i = 0; i < 3_000; i++) {
            p.addPoint(-80 + 160 * random.nextDouble(), -180 + 360 * random.nextDouble());
        }
        p.computeArrays();
        GPX gpx = new GPX("scattered", new ArrayList<>(List.of(p)), new ArrayList<>());
        try {
            fixer.fixElevation(gpx);
        } catch (LimitExceededException e) {
            System.out.println("LIMIT " + e.getMessage());
            return 3;
        }
        System.out.println("no limit");
        return 0;
    }

    /** Each path crosses a 10 × 6 block of its own tiles (240 tiles in all, the cache holds 64). */
    private static int concurrent(GPXElevationFixer fixer) throws Exception {
        double tileDeg = 360.0 / 4096;
        ExecutorService pool = Executors.newFixedThreadPool(4);
        List<Future<Integer>> futures = new ArrayList<>();
        for (int t = 0; t < 4; t++) {
            int thread = t;
            futures.add(pool.submit(() -> {
                GPXPath p = new GPXPath("fix " + thread, PathType.TRACK);
                double lon0 = -100 + 40 * thread;
                for (int i = 0; i < 700; i++) {
                    int tileIndex = i * 60 / 700;
                    int col = tileIndex % 10;
                    int row = tileIndex / 10;
                    // inside the tile, away from its edges
                    double lon = lon0 + (col + 0.3 + 0.04 * (i % 10)) * tileDeg;
                    double lat = 20 + (row + 0.5) * tileDeg * 0.9;
                    p.addPoint(lat, lon);
                }
                p.computeArrays();
                fixer.fixElevation(p);
                return p.size();
            }));
        }
        int points = 0;
        for (Future<Integer> f : futures) {
            points += f.get();
        }
        pool.shutdown();
        System.out.println("OK " + points + " points fixed, max heap "
                + (Runtime.getRuntime().maxMemory() >> 20) + " MiB");
        return 0;
    }
}
