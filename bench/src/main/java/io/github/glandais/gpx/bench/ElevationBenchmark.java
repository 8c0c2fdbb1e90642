package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import java.nio.file.Path;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Elevation lookups on cached tiles, one thread (target ≥ 10 M points/s): bilinear
 * {@link MapterhornTileSource#getElevationM} over 4 096 points, as ops/s = lookups/s.
 *
 * <ul>
 *   <li>{@code alongTrack}: consecutive points 10 m apart on a loop (as a resampled ride asks them), so
 *       successive lookups mostly hit the same tile;
 *   <li>{@code random}: points spread uniformly over 5 × 5 tiles, a new tile almost every time (the
 *       memory cache's look-up on every call).
 * </ul>
 *
 * The tiles are generated locally (see {@link BenchTiles}), put in a temporary disk cache, read
 * offline, and all in the memory cache after the first warm-up call.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class ElevationBenchmark {

    static final int N = 4096;

    MapterhornTileSource source;
    double[] trackLat = new double[N];
    double[] trackLon = new double[N];
    double[] randomLat = new double[N];
    double[] randomLon = new double[N];

    @Setup
    public void setup() {
        double lat0 = 44.0;
        double lon0 = 5.0;
        double span = 0.12; // about 5 × 5 tiles at zoom 12
        Path root = BenchTiles.sharedRoot();
        BenchTiles.fill(root, lat0, lat0 + span, lon0, lon0 + span);
        source = new MapterhornTileSource(BenchTiles.offline(root));
        SplittableRandom rnd = new SplittableRandom(42);
        // the track: a 5 km radius loop around the centre of the box, points 10 m apart
        double radiusM = 5_000;
        double cLat = lat0 + span / 2;
        double cLon = lon0 + span / 2;
        for (int i = 0; i < N; i++) {
            double a = i * 10.0 / radiusM;
            trackLat[i] = cLat + radiusM * Math.cos(a) / 111_320.0;
            trackLon[i] = cLon + radiusM * Math.sin(a) / (111_320.0 * Math.cos(Math.toRadians(cLat)));
            randomLat[i] = lat0 + span * rnd.nextDouble();
            randomLon[i] = lon0 + span * rnd.nextDouble();
        }
        // load every tile once
        random();
        alongTrack();
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double alongTrack() {
        double sum = 0;
        for (int i = 0; i < N; i++) {
            sum += source.getElevationM(trackLat[i], trackLon[i]);
        }
        return sum;
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double random() {
        double sum = 0;
        for (int i = 0; i < N; i++) {
            sum += source.getElevationM(randomLat[i], randomLon[i]);
        }
        return sum;
    }
}
