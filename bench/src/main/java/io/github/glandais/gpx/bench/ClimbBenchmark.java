package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.climb.Climb;
import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.elevation.SmoothService;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Climb detection on a 20 k-point path (target ≤ 50 ms; the original's exhaustive search is
 * quadratic): a synthetic 200 km ride at 10 m spacing — what the pipeline's resampling gives — with
 * four 900 m climbs and rolling hills, smoothed at 150 m as {@code climbs} does.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class ClimbBenchmark {

    GPXPath path;
    private final ClimbDetector detector = new ClimbDetector();

    @Setup
    public void setup() {
        path = BenchData.syntheticRide(20_000, 10.0);
        new SmoothService().smoothEle(path, 150.0);
        System.out.printf(
                java.util.Locale.ROOT,
                "%n%d points, %.0f km: %d climbs%n",
                path.size(),
                path.getTotalDistanceM() / 1000,
                detector.getClimbs(path).size());
    }

    @Benchmark
    public List<Climb> climbs20k() {
        return detector.getClimbs(path);
    }
}
