package io.github.glandais.gpx.filter;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.Checks;
import java.util.Objects;

/**
 * Resamples a path by distance: consecutive points end up at most {@code stepM} apart.
 *
 * <p>Rule (DESIGN §3 "Resampling"): walking the points in order, a point is kept only if it is
 * more than {@value #MIN_SPACING_M} m (great-circle) from the previous kept point; the first and the
 * last points (of every segment) are always kept (when the last one is within {@value #MIN_SPACING_M} m of the
 * previous kept point, it replaces that point). Then every gap between two kept points longer than
 * {@code stepM} receives {@code ceil(gap / stepM) − 1} evenly spaced points, so the gap is split
 * into equal pieces no longer than {@code stepM} (up to a relative 10⁻⁹ rounding slack, so a gap of
 * exactly {@code k} steps gives {@code k} pieces). Original points are never moved.
 *
 * <p>Every property (time, elevation, heart rate, power, cadence, temperature, speed, …) of an
 * inserted point is interpolated linearly between the two kept points at the fraction of the gap;
 * latitude and longitude too (the short way round the antimeridian). A property missing (NaN) at
 * either end of a gap is missing in the points inserted there. An inserted point belongs to the
 * segment of the point before it. Segments are resampled one by one: each keeps its own first and
 * last point, and nothing is inserted in the gap between two segments (it is not travel distance,
 * {@link GPXPath#computeArrays()}), so a 226 km jump between two segments costs no point.
 * The derived columns are recomputed ({@link GPXPath#computeArrays()}).
 *
 * <p>The output size is computed before anything is allocated: more than {@link
 * Limits#maxPoints()} points (1 000 000 by default, a 10 000 km ride) is refused with a {@link
 * LimitExceededException} naming the path and the size, and the path is left unchanged.
 *
 * <p>O(n + output) time, primitive arrays only. Stateless and thread-safe.
 *
 * <pre>{@code
 * new GPXPerDistance().computeOnePointPerDistance(path, 10.0);
 * }</pre>
 */
public final class GPXPerDistance {

    /** Points closer than this to the previous kept point are dropped, metres. */
    public static final double MIN_SPACING_M = 0.5;

    private static final PropertyKeys[] KEYS = PropertyKeys.values();

    private final Limits limits;

    /** A stateless resampler with the {@linkplain Limits#defaults() default limits}. */
    public GPXPerDistance() {
        this(Limits.defaults());
    }

    /**
     * A stateless resampler with its own limits.
     *
     * @param limits the most points it may create for one path
     */
    public GPXPerDistance(Limits limits) {
        this.limits = Objects.requireNonNull(limits, "limits");
    }

    /** @return the limits */
    public Limits getLimits() {
        return limits;
    }

    /**
     * Resamples {@code path} in place so that consecutive points are at most {@code stepM} apart (see
     * the class comment for the exact rule). A path of fewer than two points only gets its derived
     * columns recomputed.
     *
     * @param path the path, modified in place
     * @param stepM the maximum spacing, metres, finite and {@code > 0}
     * @throws IllegalArgumentException if {@code stepM} is not a positive finite number
     * @throws LimitExceededException if the output would have more than {@link Limits#maxPoints()}
     *     points (the path is then unchanged)
     */
    public void computeOnePointPerDistance(GPXPath path, double stepM) {
        Checks.positive("stepM", stepM);
        int n = path.size();
        if (n < 2) {
            path.computeArrays();
            return;
        }
        Plan plan = plan(path, stepM);
        int[] kept = plan.kept;
        int m = plan.m;
        int[] inserts = plan.inserts;
        double total = plan.total;
        limits.checkPoints(operation(stepM), path.getName(), total);
        int size = (int) total;

        // pass 3: build every column
        double[][] out = new double[KEYS.length][];
        for (PropertyKeys key : KEYS) {
            double[] c = path.rawColumn(key);
            if (c == null) {
                continue;
            }
            boolean isLon = key == PropertyKeys.lon;
            double[] r = new double[size];
            int o = 0;
            for (int g = 0; g < m - 1; g++) {
                double va = c[kept[g]];
                double vb = c[kept[g + 1]];
                r[o++] = va;
                int k = inserts[g];
                for (int s = 1; s <= k; s++) {
                    double f = (double) s / (k + 1);
                    r[o++] = isLon ? PathColumns.interpolateLon(va, vb, f) : va + (vb - va) * f;
                }
            }
            r[o] = c[kept[m - 1]];
            out[key.ordinal()] = r;
        }
        int[] segments = new int[size];
        int o = 0;
        for (int g = 0; g < m - 1; g++) {
            int seg = path.getSegment(kept[g]);
            for (int s = 0; s <= inserts[g]; s++) {
                segments[o++] = seg;
            }
        }
        segments[o] = path.getSegment(kept[m - 1]);
        PathColumns.replace(path, size, out, segments);
    }

    /**
     * The number of points {@link #computeOnePointPerDistance} would give {@code path}, without
     * changing it or allocating the output (O(n) time, O(n) memory): lets a caller check a whole
     * document against its limits before resampling any path.
     *
     * @param path the path (unchanged)
     * @param stepM the maximum spacing, metres, finite and {@code > 0}
     * @return the output size (may exceed an {@code int}); the path's size when it has fewer than two
     *     points
     * @throws IllegalArgumentException if {@code stepM} is not a positive finite number
     */
    public double outputSize(GPXPath path, double stepM) {
        if (!(stepM > 0) || Double.isInfinite(stepM)) {
            throw new IllegalArgumentException("stepM must be a finite number > 0, got " + stepM);
        }
        return path.size() < 2 ? path.size() : plan(path, stepM).total;
    }

    /** Which points stay, how many points each gap receives, and the output size. */
    private record Plan(int[] kept, int m, int[] inserts, double total) {}

    private static Plan plan(GPXPath path, double stepM) {
        int n = path.size();
        double[] lat = path.rawColumn(PropertyKeys.lat);
        double[] lon = path.rawColumn(PropertyKeys.lon);

        // pass 1: which original points stay, segment by segment (each keeps its first and last)
        int[] kept = new int[n];
        int m = 0;
        int start = 0; // index in kept of the current segment's first point
        for (int i = 0; i < n; i++) {
            boolean first = i == 0 || path.isSegmentStart(i);
            boolean last = i == n - 1 || path.isSegmentStart(i + 1);
            if (first) {
                start = m;
                kept[m++] = i;
            } else if (Geo.distanceM(lat[kept[m - 1]], lon[kept[m - 1]], lat[i], lon[i]) > MIN_SPACING_M) {
                kept[m++] = i;
            } else if (last) {
                // the segment's last point replaces the previous kept one (not the segment's first)
                if (m - 1 > start) {
                    kept[m - 1] = i;
                } else {
                    kept[m++] = i;
                }
            }
        }

        // pass 2: how many points each gap receives (none across a segment break)
        int[] inserts = new int[m - 1];
        double total = m;
        for (int g = 0; g < m - 1; g++) {
            int a = kept[g];
            int b = kept[g + 1];
            if (path.getSegment(a) != path.getSegment(b)) {
                continue;
            }
            double gapM = Geo.distanceM(lat[a], lon[a], lat[b], lon[b]);
            // a relative 1e-9 slack so that a gap of exactly k steps (up to rounding) makes k pieces
            double pieces = Math.ceil(gapM / stepM * (1 - 1e-9));
            if (pieces > 1) {
                total += pieces - 1;
                // saturated: when it saturates, the total is past the limit and the check below throws
                inserts[g] = (int) Math.min(pieces - 1, Integer.MAX_VALUE);
            }
        }
        return new Plan(kept, m, inserts, total);
    }

    private static String operation(double stepM) {
        return "resampling every " + stepM + " m";
    }
}
