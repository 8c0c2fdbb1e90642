package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.filter.DouglasPeucker;
import io.github.glandais.gpx.filter.GPXFilter;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.simplify.DouglasPeuckerSimplifier;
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
 * Douglas-Peucker, ours against JTS {@link DouglasPeuckerSimplifier}, 3 m tolerance, on the same
 * points: the BWR ride (32 k points) and a synthetic 1 M-point ride.
 *
 * <ul>
 *   <li>{@code *Ours3d}: {@link GPXFilter#douglasPeucker} as the library runs it — ECEF (WGS-84)
 *       coordinates with the elevation × 3, the conversion included. It only computes which points
 *       to keep; the path is unchanged, so no copy is timed.
 *   <li>{@code *Ours2d}: {@link DouglasPeucker#simplify(double[], double[], double)} on the planar
 *       coordinates JTS gets (equirectangular metres): the same algorithm on the same input as JTS.
 *   <li>{@code *Jts}: {@code DouglasPeuckerSimplifier.simplify(lineString, 3)} on those planar
 *       coordinates (JTS is 2-D: it ignores the elevation), building the result geometry included.
 * </ul>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx4g")
public class DouglasPeuckerBenchmark {

    static final double TOLERANCE_M = 3.0;

    GPXPath bwr;
    LineString bwrLine;
    double[] bwrX;
    double[] bwrY;
    GPXPath synth;
    LineString synthLine;
    double[] synthX;
    double[] synthY;

    @Setup
    public void setup() throws IOException {
        if (BenchData.hasBwr()) {
            GPX gpx = new GPXFileReader().read(BenchData.bwr());
            bwr = gpx.getPaths().get(0);
            bwrLine = Planar.lineString(bwr);
            bwrX = xs(bwrLine);
            bwrY = ys(bwrLine);
        }
        synth = BenchData.syntheticRide(1_000_000, 6.0);
        synthLine = Planar.lineString(synth);
        synthX = xs(synthLine);
        synthY = ys(synthLine);
        // the same work: print how many points each keeps (visible in the JMH log)
        if (bwr != null) {
            report("BWR", bwr, bwrX, bwrY, bwrLine);
        }
        report("synthetic 1M", synth, synthX, synthY, synthLine);
    }

    private static void report(String name, GPXPath path, double[] x, double[] y, LineString line) {
        System.out.printf(
                java.util.Locale.ROOT,
                "%n%s: %d points; kept: ours 3-D %d, ours 2-D %d, JTS %d%n",
                name,
                path.size(),
                count(GPXFilter.douglasPeucker(path, TOLERANCE_M)),
                count(DouglasPeucker.simplify(x, y, TOLERANCE_M)),
                DouglasPeuckerSimplifier.simplify(line, TOLERANCE_M).getNumPoints());
    }

    private static int count(boolean[] keep) {
        int n = 0;
        for (boolean k : keep) {
            if (k) {
                n++;
            }
        }
        return n;
    }

    private static double[] xs(LineString l) {
        Coordinate[] c = l.getCoordinates();
        double[] x = new double[c.length];
        for (int i = 0; i < c.length; i++) {
            x[i] = c[i].x;
        }
        return x;
    }

    private static double[] ys(LineString l) {
        Coordinate[] c = l.getCoordinates();
        double[] y = new double[c.length];
        for (int i = 0; i < c.length; i++) {
            y[i] = c[i].y;
        }
        return y;
    }

    private static GPXPath need(GPXPath p) {
        if (p == null) {
            BenchData.bwr(); // throws the corpus message
        }
        return p;
    }

    @Benchmark
    public boolean[] bwrOurs3d() {
        return GPXFilter.douglasPeucker(need(bwr), TOLERANCE_M);
    }

    @Benchmark
    public boolean[] bwrOurs2d() {
        need(bwr);
        return DouglasPeucker.simplify(bwrX, bwrY, TOLERANCE_M);
    }

    @Benchmark
    public Geometry bwrJts() {
        need(bwr);
        return DouglasPeuckerSimplifier.simplify(bwrLine, TOLERANCE_M);
    }

    @Benchmark
    public boolean[] synth1mOurs3d() {
        return GPXFilter.douglasPeucker(synth, TOLERANCE_M);
    }

    @Benchmark
    public boolean[] synth1mOurs2d() {
        return DouglasPeucker.simplify(synthX, synthY, TOLERANCE_M);
    }

    @Benchmark
    public Geometry synth1mJts() {
        return DouglasPeuckerSimplifier.simplify(synthLine, TOLERANCE_M);
    }
}
