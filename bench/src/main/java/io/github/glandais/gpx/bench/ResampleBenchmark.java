package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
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
 * Resampling the 200 km BWR ride (target ≤ 100 ms at 10 m): {@code perDistance10m} gives about
 * 20 k points; {@code perSecond} one point per second of its 10 h. Both work in place, so each call
 * gets a fresh copy of the ride, made outside the timed section.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class ResampleBenchmark {

    GPXPath bwr;
    GPXPath work;
    private final GPXPerDistance perDistance = new GPXPerDistance();
    private final GPXPerSecond perSecond = new GPXPerSecond();

    @Setup
    public void setup() throws IOException {
        bwr = new GPXFileReader().read(BenchData.bwr()).getPaths().get(0);
        GPXPath p = bwr.copy();
        perDistance.computeOnePointPerDistance(p, 10.0);
        System.out.printf(java.util.Locale.ROOT, "%nBWR %d points -> %d at 10 m%n", bwr.size(), p.size());
    }

    @Setup(Level.Invocation)
    public void copy() {
        work = bwr.copy();
    }

    @Benchmark
    public GPXPath perDistance10m() {
        perDistance.computeOnePointPerDistance(work, 10.0);
        return work;
    }

    @Benchmark
    public GPXPath perSecond() {
        perSecond.computeOnePointPerSecond(work);
        return work;
    }
}
