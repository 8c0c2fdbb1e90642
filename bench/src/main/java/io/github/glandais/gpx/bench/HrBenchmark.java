package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.hr.HRSimulator;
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
 * Heart-rate simulation of a 10 h ride recorded at 1 Hz (36 001 points with power), with the shipped
 * model (target ≤ 50 ms): features every 5 s, free-running prediction, smoothing. The simulation
 * overwrites the heart rate only, from the power and the time, so repeating it on the same path
 * does the same work.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class HrBenchmark {

    GPXPath ride;
    private final HRSimulator simulator = HRSimulator.withDefaultModel();

    @Setup
    public void setup() {
        ride = BenchData.syntheticRideSeconds(10 * 3600);
    }

    @Benchmark
    public GPXPath simulate10h() {
        simulator.simulateHeartRate(ride);
        return ride;
    }
}
