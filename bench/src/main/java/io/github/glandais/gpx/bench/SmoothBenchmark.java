package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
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
 * Triangular-kernel smoothing of 1 M points (target ≤ 50 ms): the elevation over distance with the
 * pipeline's 150 m half-width, through the path API (which then updates the grades) and on bare
 * arrays (the kernel alone); heart rate over time (10 s).
 *
 * <p>Smoothing in place an already smoothed profile costs the same (the kernel's work does not
 * depend on the values), so the path is not restored between calls.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx4g")
public class SmoothBenchmark {

    static final int POINTS = 1_000_000;

    private final SmoothService smooth = new SmoothService();
    private GPXPath path;
    private double[] dist;
    private double[] ele;

    @Setup
    public void setup() {
        path = BenchData.syntheticRide(POINTS, 10.0);
        dist = path.values(PropertyKeys.dist);
        ele = path.values(PropertyKeys.ele);
    }

    /** {@code smoothEle(path, 150)}: kernel + grade update of 1 M points. */
    @Benchmark
    public GPXPath smoothEle150m() {
        smooth.smoothEle(path, 150.0);
        return path;
    }

    /** The kernel alone on arrays, 150 m. */
    @Benchmark
    public double[] kernelEle150m() {
        return SmoothService.smooth(dist, ele, 150.0);
    }

    /** {@code smoothHr(path)}: 10 s over elapsed time, no recomputation of the geometry. */
    @Benchmark
    public GPXPath smoothHr() {
        smooth.smoothHr(path);
        return path;
    }
}
