package io.github.glandais.gpx.climb;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.elevation.ElevationProfile;
import io.github.glandais.gpx.filter.DouglasPeucker;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.TreeMap;

/**
 * Finds the climbs of an elevation profile with the original library's rules (DESIGN §3 "Climbs"),
 * returning exactly what its exhaustive O(n²) search returns, in near-linear time.
 *
 * <p><b>Rules</b> ({@link ClimbParameters#defaults()}, the original library's as issue 11 states
 * them). Let {@code totalGain} be the sum of the positive deltas of the profile given (already
 * smoothed by the caller, not smoothed again) and {@code R = clamp(totalGain / 100, 10, 35)} m. A
 * candidate from point {@code i} to a later point {@code j} (distance {@code D}, net gain {@code G},
 * positive gain {@code P}, uphill distance {@code U} = length of the steps that go up) is considered
 * only when {@code D > 10 m} and is valid when {@code G / D ≥ 3 %}, {@code G ≥ R} and {@code (P / U)
 * / (G / D) ≤ 1.3}; its score is {@code D × (G / D)^1.3}. For every start {@code i} the valid end
 * with the highest score is kept, the <em>farthest</em> one on a tie (the original replaces the best
 * on {@code score ≥ best}); these candidates are then taken by decreasing score (the earlier start
 * on a tie), each dropped if its start or its end lies in the <em>closed</em> interval {@code [a, b]}
 * of a climb already taken, or if it contains that climb (so a climb may not start where another
 * ends), and the climbs are returned sorted by start. Each climb's parts are the segments of the
 * Douglas-Peucker simplification of its (distance, elevation) profile with tolerance {@code
 * clamp(G / 50, 10, 50)} m.
 *
 * <p><b>Search.</b> The only expensive step is the best end of every start. Instead of scanning
 * every later point, a max segment tree over the points holds, per node, the highest elevation and
 * the highest {@code e − 0.03·d} (the "3 % detrended" elevation). For a start {@code i}, nodes are
 * explored best-first by an upper bound of the score of any end inside them, {@code D_min ×
 * (G_max / D_min)^1.3} (the score grows with the gain and, for an exponent ≥ 1, falls with the
 * distance), and a node is discarded without looking inside when (1) its highest elevation is below
 * {@code e_i + R}, or (2) its highest detrended elevation is below {@code e_i − 0.03·d_i} (then no
 * point of the node reaches 3 % from {@code i}), or (3) even its smallest {@code P·D} exceeds
 * {@code 1.3 × G_max × U_max} (no point can pass the climbing-grade rule), or (4) its bound is below
 * the best score already found. Each test only drops nodes in which no end is valid or no end can
 * score more than the best one found, so the best end found is the one the exhaustive scan would
 * find; every end tying with the best is evaluated and the largest index wins, as in the scan (the
 * bounds carry a 10⁻⁹ relative margin so that rounding never discards an equal score). The same score function is evaluated on
 * the same arrays, so the results are identical, not merely close (the test sources keep the
 * exhaustive version and compare both on random and real profiles).
 *
 * <p>In practice a start needs O(log n) node visits: on a steady climb the bound of every node far
 * below the top is beaten by the top's score, and on descents and flats the tree's maxima rule out
 * whole ranges. About 30 ms for a 20 000-point synthetic Alpine stage here, 15 ms for the 36 600
 * points of the 217 km BWR ride resampled at 10 m.
 *
 * <p>Missing elevations (NaN) are skipped: the profile is made of the points that have one.
 * Stateless and thread-safe.
 *
 * <pre>{@code
 * new GPXPerDistance().computeOnePointPerDistance(path, 10.0);
 * new SmoothService().smoothEle(path, 150.0);
 * List<Climb> climbs = new ClimbDetector().getClimbs(path);
 * }</pre>
 */
public final class ClimbDetector {

    /** Relative margin of the upper bounds, far above the rounding error of the score. */
    private static final double MARGIN = 1e-9;

    /** Nodes of at most this many points are scanned directly. */
    private static final int LEAF_SPAN = 16;

    /**
     * Elevations beyond this magnitude are not terrain (the readers already read elevations outside
     * physical bounds as missing); a profile holding one is refused rather than overflowing the
     * scores, metres.
     */
    public static final double MAX_ABS_ELEVATION_M = 1_000_000;

    /** A stateless detector. */
    public ClimbDetector() {}

    /**
     * Climbs of a path with the default rules.
     *
     * @param path the path (unchanged: a missing {@code dist} column is computed for the detection
     *     only)
     * @return the climbs, sorted by start; empty when the path has fewer than two elevations
     */
    public List<Climb> getClimbs(GPXPath path) {
        return getClimbs(path, ClimbParameters.defaults());
    }

    /**
     * Climbs of a path.
     *
     * @param path the path (unchanged); points without elevation are skipped ({@link
     *     ElevationProfile#of(GPXPath)})
     * @param parameters the rules
     * @return the climbs, sorted by start
     * @throws IllegalArgumentException if an elevation's magnitude exceeds {@link
     *     #MAX_ABS_ELEVATION_M}
     */
    public List<Climb> getClimbs(GPXPath path, ClimbParameters parameters) {
        return getClimbs(ElevationProfile.ofSegments(path), parameters);
    }

    /**
     * Climbs of a path's segments ({@link ElevationProfile#ofSegments(GPXPath)}): each segment's
     * profile on its own (its required gain from its own total gain), so that no climb spans the gap
     * between two segments; the climbs of all segments, sorted by start.
     *
     * @param segments the profiles of consecutive segments, in order
     * @param parameters the rules
     * @return the climbs, sorted by start
     */
    public static List<Climb> getClimbs(List<ElevationProfile> segments, ClimbParameters parameters) {
        if (segments.size() == 1) {
            return getClimbs(segments.get(0), parameters);
        }
        List<Climb> climbs = new ArrayList<>();
        for (ElevationProfile segment : segments) {
            climbs.addAll(getClimbs(segment, parameters));
        }
        return List.copyOf(climbs);
    }

    /**
     * Climbs of an elevation profile (a pure function of it).
     *
     * @param profile the profile, e.g. {@code ElevationProfile.of(path).smoothed(150)}
     * @param parameters the rules
     * @return the climbs, sorted by start
     */
    public static List<Climb> getClimbs(ElevationProfile profile, ClimbParameters parameters) {
        return getClimbs(profile.distancesM(), profile.elevationsM(), parameters);
    }

    /**
     * Climbs of a profile given as arrays.
     *
     * @param distM distances along the path, metres, non-decreasing, no NaN
     * @param eleM elevations, metres, no NaN, as many as {@code distM}
     * @param parameters the rules
     * @return the climbs, sorted by start
     * @throws IllegalArgumentException if the arrays differ in length, contain NaN or infinities, or
     *     an elevation whose magnitude exceeds {@link #MAX_ABS_ELEVATION_M}, or the distances decrease
     */
    public static List<Climb> getClimbs(double[] distM, double[] eleM, ClimbParameters parameters) {
        Profile profile = Profile.of(distM, eleM, parameters);
        int[] bestEnd = new int[profile.size()];
        double[] bestScore = new double[profile.size()];
        new Search(profile).bestEnds(bestEnd, bestScore);
        return select(profile, bestEnd, bestScore);
    }

    /**
     * The greedy selection: candidates by decreasing score (earlier start on ties), overlapping ones
     * dropped, the rest sorted by start and built into climbs.
     */
    static List<Climb> select(Profile profile, int[] bestEnd, double[] bestScore) {
        int m = profile.size();
        int count = 0;
        for (int i = 0; i < m; i++) {
            if (bestEnd[i] >= 0) {
                count++;
            }
        }
        if (count == 0) {
            return List.of();
        }
        int[] order = new int[count];
        int k = 0;
        for (int i = 0; i < m; i++) {
            if (bestEnd[i] >= 0) {
                order[k++] = i;
            }
        }
        sortByScore(order, bestScore);
        TreeMap<Integer, Integer> taken = new TreeMap<>();
        for (int i : order) {
            int j = bestEnd[i];
            // closed intervals: [i, j] and a taken [a, b] overlap when i <= b and a <= j (the taken
            // climbs are disjoint, so the nearest one on each side of i decides)
            var before = taken.floorEntry(i);
            if (before != null && before.getValue() >= i) {
                continue;
            }
            var after = taken.ceilingEntry(i);
            if (after != null && after.getKey() <= j) {
                continue;
            }
            taken.put(i, j);
        }
        List<Climb> climbs = new ArrayList<>(taken.size());
        for (var entry : taken.entrySet()) {
            climbs.add(profile.climb(entry.getKey(), entry.getValue()));
        }
        return List.copyOf(climbs);
    }

    /**
     * Sorts candidate starts by decreasing score, the earlier start first on ties: a merge sort of
     * primitives (no object per candidate), one temporary array.
     */
    static void sortByScore(int[] order, double[] score) {
        int n = order.length;
        int[] a = order;
        int[] b = new int[n];
        for (int width = 1; width < n; width <<= 1) {
            for (int lo = 0; lo < n; lo += 2 * width) {
                int mid = Math.min(lo + width, n);
                int hi = Math.min(lo + 2 * width, n);
                int i = lo;
                int j = mid;
                int o = lo;
                while (i < mid && j < hi) {
                    b[o++] = before(a[j], a[i], score) ? a[j++] : a[i++];
                }
                while (i < mid) {
                    b[o++] = a[i++];
                }
                while (j < hi) {
                    b[o++] = a[j++];
                }
            }
            int[] t = a;
            a = b;
            b = t;
        }
        if (a != order) {
            System.arraycopy(a, 0, order, 0, n);
        }
    }

    /** @return whether start {@code x} comes strictly before start {@code y} */
    private static boolean before(int x, int y, double[] score) {
        int c = Double.compare(score[y], score[x]);
        return c != 0 ? c < 0 : x < y;
    }

    /** The profile and its prefix sums. */
    static final class Profile {
        final double[] d;
        final double[] e;
        /** Prefix sums of the positive deltas. */
        final double[] pos;
        /** Prefix sums of the distance of the steps that go up. */
        final double[] up;

        final double required;
        final ClimbParameters parameters;

        private Profile(double[] d, double[] e, double[] pos, double[] up, double required, ClimbParameters p) {
            this.d = d;
            this.e = e;
            this.pos = pos;
            this.up = up;
            this.required = required;
            this.parameters = p;
        }

        static Profile of(double[] d, double[] e, ClimbParameters parameters) {
            if (parameters == null) {
                throw new IllegalArgumentException("parameters must not be null");
            }
            int m = d.length;
            if (e.length != m) {
                throw new IllegalArgumentException("distM and eleM differ in length: " + m + " vs " + e.length);
            }
            double[] pos = new double[m];
            double[] up = new double[m];
            for (int i = 0; i < m; i++) {
                if (!Double.isFinite(d[i]) || !Double.isFinite(e[i])) {
                    throw new IllegalArgumentException(
                            "profile point " + i + " is not finite: dist " + d[i] + ", ele " + e[i]);
                }
                if (Math.abs(e[i]) > MAX_ABS_ELEVATION_M) {
                    throw new IllegalArgumentException("profile point " + i + ": elevation " + e[i]
                            + " m is not a terrain elevation (beyond +/-" + (long) MAX_ABS_ELEVATION_M + " m)");
                }
                if (i > 0) {
                    if (d[i] < d[i - 1]) {
                        throw new IllegalArgumentException(
                                "distances decrease at point " + i + ": " + d[i - 1] + " then " + d[i]);
                    }
                    double delta = e[i] - e[i - 1];
                    pos[i] = pos[i - 1] + (delta > 0 ? delta : 0);
                    up[i] = up[i - 1] + (delta > 0 ? d[i] - d[i - 1] : 0);
                }
            }
            double totalGain = m == 0 ? 0 : pos[m - 1];
            // not copied: the arrays are only read, during the detection (bounded memory at 10^6 points)
            return new Profile(d, e, pos, up, parameters.requiredGainM(totalGain), parameters);
        }

        int size() {
            return d.length;
        }

        /**
         * The score of the candidate from {@code i} to {@code j}, or -1 when it breaks a rule. The
         * exhaustive reference evaluates exactly this expression.
         */
        double score(int i, int j) {
            double dist = d[j] - d[i];
            if (!(dist > parameters.minLengthM()) || !(dist > 0)) {
                return -1;
            }
            double gain = e[j] - e[i];
            if (gain < required) {
                return -1;
            }
            double grade = gain / dist;
            if (grade < parameters.minGrade()) {
                return -1;
            }
            double climbingGrade = (pos[j] - pos[i]) / (up[j] - up[i]);
            if (!(climbingGrade / grade <= parameters.maxClimbingGradeRatio())) {
                return -1;
            }
            return dist * Math.pow(grade, parameters.scoreExponent());
        }

        /** Builds the climb from {@code i} to {@code j}. */
        Climb climb(int i, int j) {
            double length = d[j] - d[i];
            double net = e[j] - e[i];
            double positive = 0;
            double negative = 0;
            for (int k = i + 1; k <= j; k++) {
                double delta = e[k] - e[k - 1];
                if (delta > 0) {
                    positive += delta;
                } else {
                    negative += delta;
                }
            }
            double uphill = up[j] - up[i];
            double grade = 100 * net / length;
            double climbingGrade = uphill > 0 ? 100 * positive / uphill : 0;
            double[] pd = Arrays.copyOfRange(d, i, j + 1);
            double[] pe = Arrays.copyOfRange(e, i, j + 1);
            int[] kept = DouglasPeucker.simplifyIndexes(pd, pe, parameters.partToleranceM(net));
            List<ClimbPart> parts = new ArrayList<>(kept.length - 1);
            for (int k = 1; k < kept.length; k++) {
                int a = kept[k - 1];
                int b = kept[k];
                parts.add(ClimbPart.of(pd[a], pe[a], pd[b], pe[b]));
            }
            return new Climb(
                    d[i],
                    e[i],
                    d[j],
                    e[j],
                    length,
                    net,
                    positive,
                    negative,
                    grade,
                    climbingGrade,
                    parts,
                    parameters.categories().categorize(length, grade),
                    Climb.fiets(net, length, e[j]));
        }
    }

    /** Branch-and-bound search of every start's best end over a max segment tree. */
    static final class Search {
        private final Profile p;
        private final int m;
        private final int size;
        private final int levels;
        private final double[] maxE;
        private final double[] maxH;
        private final double[] suffixMaxE;
        private final double[] suffixMaxH;
        private final double[] h;
        // max-heap of (bound, node)
        private double[] heapKey = new double[64];
        private int[] heapNode = new int[64];
        private int heapSize;

        Search(Profile p) {
            this.p = p;
            this.m = p.size();
            int s = 1;
            int l = 0;
            while (s < Math.max(1, m)) {
                s <<= 1;
                l++;
            }
            this.size = s;
            this.levels = l;
            double g = p.parameters.minGrade();
            h = new double[m];
            for (int i = 0; i < m; i++) {
                h[i] = p.e[i] - g * p.d[i];
            }
            maxE = new double[2 * s];
            maxH = new double[2 * s];
            Arrays.fill(maxE, Double.NEGATIVE_INFINITY);
            Arrays.fill(maxH, Double.NEGATIVE_INFINITY);
            for (int i = 0; i < m; i++) {
                maxE[s + i] = p.e[i];
                maxH[s + i] = h[i];
            }
            for (int k = s - 1; k >= 1; k--) {
                maxE[k] = Math.max(maxE[2 * k], maxE[2 * k + 1]);
                maxH[k] = Math.max(maxH[2 * k], maxH[2 * k + 1]);
            }
            suffixMaxE = new double[m + 1];
            suffixMaxH = new double[m + 1];
            suffixMaxE[m] = Double.NEGATIVE_INFINITY;
            suffixMaxH[m] = Double.NEGATIVE_INFINITY;
            for (int i = m - 1; i >= 0; i--) {
                suffixMaxE[i] = Math.max(suffixMaxE[i + 1], p.e[i]);
                suffixMaxH[i] = Math.max(suffixMaxH[i + 1], h[i]);
            }
        }

        /** Fills, for every start, its best end (-1 if none) and that end's score. */
        void bestEnds(int[] bestEnd, double[] bestScore) {
            for (int i = 0; i < m; i++) {
                bestEnd[i] = -1;
                bestScore[i] = -1;
                if (i + 1 >= m || suffixMaxE[i + 1] - p.e[i] < p.required || suffixMaxH[i + 1] < hFloor(i)) {
                    continue;
                }
                bestEnd(i, bestEnd, bestScore);
            }
        }

        /** Lowest detrended elevation an end may have, with a margin for rounding. */
        private double hFloor(int i) {
            return h[i] - 1e-7 * (1 + Math.abs(h[i]));
        }

        private void bestEnd(int i, int[] bestEnd, double[] bestScore) {
            double best = -1;
            int bestJ = -1;
            heapSize = 0;
            // canonical decomposition of [i + 1, m - 1]
            int lo = i + 1 + size;
            int hi = m - 1 + size + 1;
            while (lo < hi) {
                if ((lo & 1) == 1) {
                    push(i, lo++, best);
                }
                if ((hi & 1) == 1) {
                    push(i, --hi, best);
                }
                lo >>= 1;
                hi >>= 1;
            }
            while (heapSize > 0) {
                double bound = heapKey[0];
                int node = heapNode[0];
                pop();
                if (bound < best) {
                    break;
                }
                int level = 31 - Integer.numberOfLeadingZeros(node);
                int span = 1 << (levels - level);
                if (span <= LEAF_SPAN) {
                    int first = (node - (1 << level)) * span;
                    int last = Math.min(first + span - 1, m - 1);
                    for (int j = first; j <= last; j++) {
                        double s = p.score(i, j);
                        if (s > best || (s == best && s > 0 && j > bestJ)) {
                            best = s;
                            bestJ = j;
                        }
                    }
                } else {
                    push(i, 2 * node, best);
                    push(i, 2 * node + 1, best);
                }
            }
            bestEnd[i] = bestJ;
            bestScore[i] = best;
        }

        private void push(int i, int node, double best) {
            double ei = p.e[i];
            double gainMax = maxE[node] - ei;
            if (gainMax < p.required || maxH[node] < hFloor(i)) {
                return;
            }
            int level = 31 - Integer.numberOfLeadingZeros(node);
            int span = 1 << (levels - level);
            int first = (node - (1 << level)) * span;
            int last = Math.min(first + span - 1, m - 1);
            if (first > last) {
                return;
            }
            double di = p.d[i];
            // climbing-grade rule: P·D <= ratio·G·U is needed; P and D only grow with j, G <= gainMax, U <= U(last)
            double pdMin = (p.pos[first] - p.pos[i]) * (p.d[first] - di);
            double guMax = p.parameters.maxClimbingGradeRatio() * gainMax * (p.up[last] - p.up[i]);
            if (pdMin > guMax * (1 + MARGIN) + 1e-9) {
                return;
            }
            double exponent = p.parameters.scoreExponent();
            // valid ends are longer than minLengthM: for an exponent >= 1 the score falls with D
            double dBound = exponent >= 1 ? Math.max(p.d[first] - di, p.parameters.minLengthM()) : p.d[last] - di;
            double bound = dBound > 0
                    ? dBound * Math.pow(gainMax / dBound, exponent) * (1 + MARGIN)
                    : Double.POSITIVE_INFINITY;
            if (bound < best) {
                return;
            }
            if (heapSize == heapKey.length) {
                heapKey = Arrays.copyOf(heapKey, heapSize * 2);
                heapNode = Arrays.copyOf(heapNode, heapSize * 2);
            }
            int c = heapSize++;
            while (c > 0) {
                int parent = (c - 1) >>> 1;
                if (heapKey[parent] >= bound) {
                    break;
                }
                heapKey[c] = heapKey[parent];
                heapNode[c] = heapNode[parent];
                c = parent;
            }
            heapKey[c] = bound;
            heapNode[c] = node;
        }

        private void pop() {
            int n = --heapSize;
            if (n == 0) {
                return;
            }
            double key = heapKey[n];
            int node = heapNode[n];
            int c = 0;
            while (true) {
                int child = 2 * c + 1;
                if (child >= n) {
                    break;
                }
                if (child + 1 < n && heapKey[child + 1] > heapKey[child]) {
                    child++;
                }
                if (heapKey[child] <= key) {
                    break;
                }
                heapKey[c] = heapKey[child];
                heapNode[c] = heapNode[child];
                c = child;
            }
            heapKey[c] = key;
            heapNode[c] = node;
        }
    }
}
