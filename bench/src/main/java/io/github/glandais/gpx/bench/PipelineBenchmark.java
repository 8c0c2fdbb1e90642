package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.power.cyclist.PacingPlanner;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * The whole pipeline ({@link GPXEnhancer#virtualize}: 10 m resampling, elevation fix from Mapterhorn
 * tiles, max speeds, ride, heart rate with the shipped model, per-second resampling) on a 100 km
 * route of 4 001 points, tiles cached (target ≤ 200 ms warm). The tiles are generated locally (see
 * {@link BenchTiles}) into a disk cache read offline; after the first call they are all in the
 * memory cache, so "warm" means no tile decode. Each call rides a fresh copy of the route, made
 * outside the timed section.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 2)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class PipelineBenchmark {

    static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    GPXPath route;
    GPX work;
    GPXEnhancer enhancer;
    GPXEnhancer paced;

    @Setup
    public void setup() {
        route = BenchData.syntheticRoute(100_000, 25);
        double minLat = 90;
        double maxLat = -90;
        double minLon = 180;
        double maxLon = -180;
        for (int i = 0; i < route.size(); i++) {
            minLat = Math.min(minLat, route.get(PropertyKeys.lat, i));
            maxLat = Math.max(maxLat, route.get(PropertyKeys.lat, i));
            minLon = Math.min(minLon, route.get(PropertyKeys.lon, i));
            maxLon = Math.max(maxLon, route.get(PropertyKeys.lon, i));
        }
        Path root = BenchTiles.sharedRoot();
        int tiles = BenchTiles.fill(root, minLat, maxLat, minLon, maxLon);
        MapterhornTileSource source = new MapterhornTileSource(BenchTiles.offline(root));
        GPXElevationFixer fixer = new GPXElevationFixer(source, ElevationFixOptions.defaults());
        enhancer = new GPXEnhancer(fixer::fixElevation, HRSimulator.withDefaultModel()::simulateHeartRate);
        paced = enhancer.withPacing(new PacingPlanner());
        GPX once = new GPX(null, List.of(route.copy()), List.of());
        enhancer.virtualize(once, START, Course::getDefault, false);
        GPXPath ride = once.getPaths().get(0);
        System.out.printf(
                java.util.Locale.ROOT,
                "%n100 km route: %d points, %d tiles; ride %d points, %.0f s%n",
                route.size(),
                tiles,
                ride.size(),
                ride.get(PropertyKeys.elapsed, ride.size() - 1));
    }

    @Setup(Level.Invocation)
    public void freshRoute() {
        work = new GPX(null, List.of(route.copy()), List.of());
    }

    @Benchmark
    public List<Course> pipeline100km() {
        return enhancer.virtualize(work, START, Course::getDefault, false);
    }

    /** The same with {@code --pacing np} (a reference ride, the plan, its ride). */
    @Benchmark
    public List<Course> pipeline100kmPaced() {
        return paced.virtualize(work, START, Course::getDefault, false);
    }
}
