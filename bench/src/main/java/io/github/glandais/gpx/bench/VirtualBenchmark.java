package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.MaxSpeedComputer;
import io.github.glandais.gpx.virtual.VirtualizeService;
import java.time.Instant;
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
 * The virtual ride alone ({@link VirtualizeService#virtualizeTrack}, target ≥ 1 M output points/s)
 * on a 100 km route already resampled at 10 m, smoothed and given its max speeds, with the default
 * course (280 W, 80 kg). The {@code points} counter gives output points per second. The ride replaces
 * the path's points, so each call gets a fresh course on a copy of the prepared path, made outside
 * the timed section.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class VirtualBenchmark {

    static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    GPXPath prepared;
    Course course;
    private final VirtualizeService service = new VirtualizeService();

    @Setup
    public void setup() {
        prepared = BenchData.syntheticRoute(100_000, 25);
        new GPXPerDistance().computeOnePointPerDistance(prepared, 10.0);
        new SmoothService().smoothEle(prepared, 150.0);
        new MaxSpeedComputer().computeMaxSpeeds(Course.getDefault(prepared, START));
        Course c = Course.getDefault(prepared.copy(), START);
        service.virtualizeTrack(c);
        System.out.printf(
                java.util.Locale.ROOT,
                "%n100 km route: %d points in, %d points out, %d s ridden%n",
                prepared.size(),
                c.getPath().size(),
                c.getPath().getEndTime().orElseThrow().getEpochSecond() - START.getEpochSecond());
    }

    @Setup(Level.Invocation)
    public void freshCourse() {
        course = Course.getDefault(prepared.copy(), START);
    }

    @Benchmark
    public GPXPath simulation100km(Counters.Points p) {
        service.virtualizeTrack(course);
        p.points += course.getPath().size();
        return course.getPath();
    }
}
