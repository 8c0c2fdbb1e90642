package io.github.glandais.gpx.filter;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.Objects;

/**
 * Resamples a timed path to one point per second.
 *
 * <p>Rule (DESIGN §3 "Resampling"): the output has one point at every whole second of the epoch
 * (UTC) between the first and the last time, plus the first and the last points themselves when
 * their time is not a whole second (so a path never loses its start or its end). The time of a grid
 * point is the whole second exactly; every other property (position, elevation, heart rate, power,
 * cadence, temperature, speed, …) is interpolated linearly in time between the two surrounding
 * input points; a property missing (NaN) at either of them is missing there, except when the grid
 * second coincides with an input point, which is copied. A grid point belongs to the segment of the
 * input point before it. The derived columns are recomputed ({@link GPXPath#computeArrays()}).
 *
 * <p>Segments are resampled one by one: the grid covers each segment from its first to its last
 * time, never the gap between two segments (a pause of a virtual ride, a recording gap), where no
 * point is created; each segment keeps its first and last point. The duration limit applies to the
 * time inside segments.
 *
 * <p>Untimed input points (time NaN) and points whose time goes backwards (earlier than a previous
 * point's) are dropped. A path without any timed point is refused.
 *
 * <p>The output size is computed before anything is allocated: a time inside segments longer than {@link
 * Limits#maxDurationS()} (10 days by default) or more than {@link Limits#maxPoints()} points is
 * refused with a {@link LimitExceededException} naming the path and the size (a timestamp jumping
 * 30 years would ask for 946 million points), and the path is left unchanged.
 *
 * <p>O(n + output) time. Stateless and thread-safe.
 *
 * <pre>{@code
 * new GPXPerSecond().computeOnePointPerSecond(path);
 * }</pre>
 */
public final class GPXPerSecond {

    private static final PropertyKeys[] KEYS = PropertyKeys.values();

    private final Limits limits;

    /** A stateless resampler with the {@linkplain Limits#defaults() default limits}. */
    public GPXPerSecond() {
        this(Limits.defaults());
    }

    /**
     * A stateless resampler with its own limits.
     *
     * @param limits the longest time span and the most points it may create for one path
     */
    public GPXPerSecond(Limits limits) {
        this.limits = Objects.requireNonNull(limits, "limits");
    }

    /** @return the limits */
    public Limits getLimits() {
        return limits;
    }

    /** The number of output points of one segment's run from {@code t0} to {@code tN}. */
    private static double runSize(double t0, double tN) {
        double first = Math.ceil(t0);
        double last = Math.floor(tN);
        double grid = last >= first ? (last - first) + 1 : 0;
        return grid + (first != t0 ? 1 : 0) + (last != tN && tN != t0 ? 1 : 0);
    }

    /**
     * Resamples {@code path} in place to one point per whole second (see the class comment). An empty
     * path is left unchanged.
     *
     * @param path the path, modified in place
     * @throws IllegalArgumentException if the path has points but none with a time
     * @throws LimitExceededException if the time span is longer than {@link Limits#maxDurationS()}
     *     or the output would have more than {@link Limits#maxPoints()} points (the path is then
     *     unchanged)
     */
    public void computeOnePointPerSecond(GPXPath path) {
        int n = path.size();
        if (n == 0) {
            return;
        }
        double[] time = path.rawColumn(PropertyKeys.time);
        int[] valid = new int[n];
        int m = 0;
        if (time != null) {
            for (int i = 0; i < n; i++) {
                double t = time[i];
                if (!Double.isNaN(t) && (m == 0 || t >= time[valid[m - 1]])) {
                    valid[m++] = i;
                }
            }
        }
        if (m == 0) {
            throw new IllegalArgumentException("computeOnePointPerSecond: path '" + path.getName() + "' has " + n
                    + " points and none has a time; one point per second needs timed points");
        }
        // runs: the valid points of one segment each; nothing is created in the gap between two
        int[] runStart = new int[m];
        int runs = 0;
        for (int k = 0; k < m; k++) {
            if (k == 0 || path.getSegment(valid[k]) != path.getSegment(valid[k - 1])) {
                runStart[runs++] = k;
            }
        }
        double movingS = 0;
        double total = 0;
        for (int r = 0; r < runs; r++) {
            int ka = runStart[r];
            int kb = r + 1 < runs ? runStart[r + 1] - 1 : m - 1;
            movingS += time[valid[kb]] - time[valid[ka]];
            total += runSize(time[valid[ka]], time[valid[kb]]);
        }
        limits.checkDuration("resampling per second", path.getName(), movingS);
        limits.checkPoints("resampling per second", path.getName(), total);
        int size = (int) total;

        // for every output point: the input index before it, and the fraction to the next one
        int[] before = new int[size];
        double[] frac = new double[size];
        double[] times = new double[size];
        int o = 0;
        for (int r = 0; r < runs; r++) {
            int ka = runStart[r];
            int kb = r + 1 < runs ? runStart[r + 1] - 1 : m - 1;
            double t0 = time[valid[ka]];
            double tN = time[valid[kb]];
            double first = Math.ceil(t0);
            double last = Math.floor(tN);
            double grid = last >= first ? (last - first) + 1 : 0;
            if (first != t0) {
                before[o] = ka;
                times[o++] = t0;
            }
            int a = ka; // index into valid
            for (int s = 0; s < (int) grid; s++) {
                double t = first + s;
                while (a < kb && time[valid[a + 1]] <= t) {
                    a++;
                }
                before[o] = a;
                if (a < kb) {
                    double ta = time[valid[a]];
                    double tb = time[valid[a + 1]];
                    frac[o] = tb > ta ? (t - ta) / (tb - ta) : 0.0;
                }
                times[o++] = t;
            }
            if (last != tN && tN != t0) {
                before[o] = kb;
                times[o++] = tN;
            }
        }

        double[][] out = new double[KEYS.length][];
        for (PropertyKeys key : KEYS) {
            double[] c = path.rawColumn(key);
            if (c == null) {
                continue;
            }
            double[] r = new double[size];
            if (key == PropertyKeys.time) {
                System.arraycopy(times, 0, r, 0, size);
            } else {
                boolean isLon = key == PropertyKeys.lon;
                for (int k = 0; k < size; k++) {
                    int ia = valid[before[k]];
                    double f = frac[k];
                    if (f == 0.0) {
                        r[k] = c[ia];
                    } else {
                        double va = c[ia];
                        double vb = c[valid[before[k] + 1]];
                        r[k] = isLon ? PathColumns.interpolateLon(va, vb, f) : va + (vb - va) * f;
                    }
                }
            }
            out[key.ordinal()] = r;
        }
        int[] segments = new int[size];
        for (int k = 0; k < size; k++) {
            segments[k] = path.getSegment(valid[before[k]]);
        }
        PathColumns.replace(path, size, out, segments);
    }
}
