package io.github.glandais.gpx.filter;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.Checks;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * Detects, and on request removes, the glitches of GPS recordings (DESIGN §3 "Untrusted input").
 *
 * <p><b>Rules</b> (defaults in {@link Options#defaults()}):
 *
 * <ul>
 *   <li><b>Missing positions.</b> A point at exactly (0, 0) (the "null island" of a unit without a
 *       fix) is a missing position when the nearest other points before and after it lie more than
 *       {@value #NULL_ISLAND_RADIUS_M} m away: a track really passing through (0, 0) keeps it. A path
 *       made only of (0, 0) points is left alone. (FIT's own invalid positions never become points:
 *       the FIT reader skips them.)
 *   <li><b>Time glitches.</b> Between consecutive timed points, a jump of more than {@link
 *       Options#maxTimeJumpS()} (one year by default) forwards or backwards splits the path into runs;
 *       the run with the most timed points is the reference, and every run lying entirely more than
 *       the limit before or after it has glitched times (a GPS week roll-over, a reset clock). Real
 *       pauses, even of weeks, stay below the limit.
 *   <li><b>Spikes, timed.</b> From the last good point P, a point Q is reached at an impossible speed
 *       when the great-circle distance over the time between them (at least {@value #MIN_DT_S} s)
 *       exceeds {@link Options#maxSpeedKmh()} and the leg is longer than {@value #MIN_TIMED_JUMP_M} m:
 *       {@value #DEFAULT_MAX_SPEED_KMH} km/h by default, above the fastest road descents (120–130
 *       km/h) with room for GPS noise, and far below what real glitches need (a 500 m jump in one
 *       second is 1 800 km/h). Q and the points after it are a spike (a <em>displaced block</em>,
 *       one point or many) when leaving the block for the next point R also needs an impossible
 *       speed while the track before and after it agree: R is reachable from P and lies closer to P
 *       than {@value #TIMED_RETURN_RATIO} of the shorter leg. A block holds at most {@link
 *       Options#maxBlockPoints(int)} points ({@value #DEFAULT_MAX_SPIKE_POINTS}, and at most {@value
 *       #DEFAULT_MAX_SPIKE_FRACTION} of the path's points, by default); its points may scatter among
 *       themselves, the first {@value #MAX_BLOCK_EXITS} impossible legs after Q being tried as its
 *       exit.
 *   <li><b>Spikes, untimed</b> (routes, time-less exports; any of P, Q, R without a usable time). The
 *       same displaced block, by geometry only: both legs P→Q and (last block point)→R at least {@link
 *       Options#minExcursionM()} ({@value #DEFAULT_MIN_EXCURSION_M} m) long, and P and R close to each
 *       other compared with the legs: {@code d(P, R)}, the local spacing (the steps just before P and
 *       just after R) and, for a block of several points, its own length along the path at most {@link
 *       Options#closeRatio()} ({@value #DEFAULT_CLOSE_RATIO}) of the shorter leg. A sparse route whose
 *       points are all far apart is therefore never cut (its turn-arounds are as long as its steps).
 *   <li><b>Path ends.</b> The first (last) point is a spike only when the {@value
 *       #END_AGREEING_POINTS} points after (before) it agree with each other and lie far from it:
 *       timed, its leg and the jumps from it to each of them are impossible while their own steps are
 *       not; untimed, its leg is at least {@link Options#minExcursionM()} and their steps at most
 *       {@link Options#closeRatio()} of it, and no other point of the path comes closer to it than
 *       {@value #END_AWAY_RATIO} of its leg (a loop's start is where it ends). A path of up to {@value
 *       #END_AGREEING_POINTS} points keeps its ends: an impossible leg there is a jump.
 *   <li><b>Jumps.</b> A point reached at an impossible speed from which the track does not come back
 *       within a block is a jump: reported, never dropped (which side is right cannot be told), and
 *       the walk goes on from it. A path whose legs are impossible (which cannot be ridden as
 *       recorded) therefore says so with its jumps.
 * </ul>
 *
 * <p>{@link #detect} only reports; {@link #drop} removes the spikes and missing positions and clears
 * (sets to {@code NaN}) the glitched times, then recomputes the derived columns. Recorded data is
 * never changed silently: callers report {@link SpikeReport#describe()}.
 *
 * <p><b>Cost.</b> One pass over the points, O(n) whatever the input: the common case reads the path's
 * {@link PropertyKeys#dist} column (as left by {@link GPXPath#computeArrays()}, which readers and every
 * algorithm changing the geometry call) and the times, with no trigonometry; a suspicious point looks
 * at most {@link Options#maxBlockPoints(int)} points ahead and tries at most {@value
 * #MAX_BLOCK_EXITS} exits, and an untimed end that looks like a spike costs one more pass. A path of
 * 10⁶ points that are all jumps takes about a second for detect and drop on a loaded 2-core machine
 * (GpsSpikeFilterTest, GpxReadBenchmark.spikeDetectHostile). About 0.1 % of
 * reading the GPX it comes from (0.2–0.4 ms on a 32 k-point ride, docs/benchmarks.md). It allocates
 * the copies of the columns it reads ({@link GPXPath#rawColumn}) and, when something is found, a few
 * flag arrays.
 *
 * <p><b>Elevations</b> outside ({@value #MIN_ELEVATION_M}, {@value #MAX_ELEVATION_M}] m are not
 * physical ({@link #isPlausibleElevation}); the readers turn them into missing values with a warning
 * ({@link #clearImplausibleElevations}).
 *
 * <p>Immutable and thread-safe.
 *
 * <pre>{@code
 * SpikeReport found = new GpsSpikeFilter().detect(path);     // path unchanged
 * SpikeReport r = new GpsSpikeFilter().drop(path);           // spikes removed
 * r.describe().forEach(log::warn);
 * }</pre>
 */
public final class GpsSpikeFilter {

    /** Default speed above which reaching a timed point is impossible, km/h. */
    public static final double DEFAULT_MAX_SPEED_KMH = 150;

    /** Default shortest leg of an untimed spike, metres. */
    public static final double DEFAULT_MIN_EXCURSION_M = 500;

    /** Default largest ratio of the neighbours' distance (and local spacing) to the shorter leg. */
    public static final double DEFAULT_CLOSE_RATIO = 0.1;

    /**
     * Default largest number of consecutive points of one spike (a displaced block), whatever the
     * path's length; see also {@link #DEFAULT_MAX_SPIKE_FRACTION}.
     */
    public static final int DEFAULT_MAX_SPIKE_POINTS = 50;

    /**
     * Default largest share of a path's points one spike may hold: a block is at most {@code
     * max(1, min(maxSpikePoints, floor(maxSpikeFraction × n)))} points of an n-point path, so the
     * track around it always outweighs it.
     */
    public static final double DEFAULT_MAX_SPIKE_FRACTION = 0.2;

    /**
     * How many impossible legs after a spike's entry are tried as its exit: the points of a block may
     * scatter among themselves (up to this many − 1 jumps inside it). Bounds the look-ahead of a
     * suspicious point, so that a path made only of jumps costs O(n).
     */
    public static final int MAX_BLOCK_EXITS = 5;

    /**
     * The first or last point of a path is a spike only when this many points next to it agree with
     * each other and lie far from it; shorter paths (up to this many points) keep their ends.
     */
    public static final int END_AGREEING_POINTS = 5;

    /**
     * An untimed end point is a spike only when no other point of the path lies closer to it than this
     * fraction of its leg (a route that comes back to its start keeps it).
     */
    public static final double END_AWAY_RATIO = 0.5;

    /** Default largest jump of time between consecutive timed points, seconds (365 days). */
    public static final double DEFAULT_MAX_TIME_JUMP_S = 365 * 86_400.0;

    /** A (0, 0) point with another point within this distance, metres, is a real position. */
    public static final double NULL_ISLAND_RADIUS_M = 10_000;

    /**
     * A timed spike comes back: the point after it lies closer to the point before it than this
     * fraction of the shorter leg (a fast vehicle turning a corner is not a spike).
     */
    public static final double TIMED_RETURN_RATIO = 0.5;

    /**
     * Shortest timed leg that can be impossible, metres: below it a step is GPS noise or a repeated
     * timestamp, never a spike.
     */
    public static final double MIN_TIMED_JUMP_M = 100;

    /** Metres per degree of latitude on {@link Geo#EARTH_RADIUS_M}'s sphere. */
    private static final double M_PER_DEGREE_LAT = Geo.EARTH_RADIUS_M * Math.PI / 180;

    /** Shortest time used between two points for a speed, seconds (1 Hz recording). */
    public static final double MIN_DT_S = 1.0;

    /**
     * Lowest plausible elevation, metres, excluded: the Dead Sea shore is at −430 m; −500 m itself
     * is what a FIT altitude of raw 0 decodes to (a unit's "no altitude").
     */
    public static final double MIN_ELEVATION_M = -500;

    /** Highest plausible elevation, metres, included (Everest: 8 849 m). */
    public static final double MAX_ELEVATION_M = 9_000;

    /**
     * The thresholds.
     *
     * @param maxSpeedKmh speed above which reaching a timed point is impossible, km/h, finite, {@code
     *     > 0}
     * @param minExcursionM shortest leg of an untimed spike, metres, finite, {@code >= 0}
     * @param closeRatio largest ratio of the neighbours' distance to the shorter leg (untimed), in (0,
     *     1]
     * @param maxSpikePoints largest number of consecutive points of one spike, {@code >= 1}
     * @param maxSpikeFraction largest share of a path's points one spike may hold, in (0, 1] (a block
     *     is at most {@code max(1, min(maxSpikePoints, floor(maxSpikeFraction × n)))} points)
     * @param maxTimeJumpS largest jump of time between consecutive timed points, seconds, finite,
     *     {@code > 0}
     */
    public record Options(
            double maxSpeedKmh,
            double minExcursionM,
            double closeRatio,
            int maxSpikePoints,
            double maxSpikeFraction,
            double maxTimeJumpS) {

        /** Validates. */
        public Options {
            Checks.positive("maxSpeedKmh", maxSpeedKmh);
            Checks.nonNegative("minExcursionM", minExcursionM);
            Checks.check(closeRatio > 0 && closeRatio <= 1, "closeRatio", "in (0, 1]", closeRatio);
            Checks.atLeast("maxSpikePoints", maxSpikePoints, 1);
            Checks.check(
                    maxSpikeFraction > 0 && maxSpikeFraction <= 1, "maxSpikeFraction", "in (0, 1]", maxSpikeFraction);
            Checks.positive("maxTimeJumpS", maxTimeJumpS);
        }

        /** @return the documented defaults */
        public static Options defaults() {
            return new Options(
                    DEFAULT_MAX_SPEED_KMH,
                    DEFAULT_MIN_EXCURSION_M,
                    DEFAULT_CLOSE_RATIO,
                    DEFAULT_MAX_SPIKE_POINTS,
                    DEFAULT_MAX_SPIKE_FRACTION,
                    DEFAULT_MAX_TIME_JUMP_S);
        }

        /**
         * @param kmh the new speed limit, km/h
         * @return these options with another speed limit
         */
        public Options withMaxSpeedKmh(double kmh) {
            return new Options(kmh, minExcursionM, closeRatio, maxSpikePoints, maxSpikeFraction, maxTimeJumpS);
        }

        /**
         * @param points the new largest number of consecutive points of one spike, {@code >= 1}
         * @return these options with another block cap
         */
        public Options withMaxSpikePoints(int points) {
            return new Options(maxSpeedKmh, minExcursionM, closeRatio, points, maxSpikeFraction, maxTimeJumpS);
        }

        /**
         * @param pointCount the number of points of a path, {@code >= 0}
         * @return the largest number of consecutive points one spike of that path may hold: {@code
         *     max(1, min(maxSpikePoints, floor(maxSpikeFraction × pointCount)))}
         */
        public int maxBlockPoints(int pointCount) {
            return Math.max(1, Math.min(maxSpikePoints, (int) Math.floor(maxSpikeFraction * pointCount)));
        }
    }

    private final Options options;
    private final double maxSpeedMs;

    /** With {@link Options#defaults()}. */
    public GpsSpikeFilter() {
        this(Options.defaults());
    }

    /** @param options the thresholds */
    public GpsSpikeFilter(Options options) {
        this.options = Objects.requireNonNull(options, "options");
        this.maxSpeedMs = options.maxSpeedKmh() / 3.6;
    }

    /** @return the thresholds */
    public Options options() {
        return options;
    }

    /**
     * Whether the gap before point {@code i} (a segment start) is short enough to be ridden, as the
     * virtual ride does (DESIGN §3 "Reading GPX"): its straight line is shorter than {@link
     * Options#minExcursionM()} (the shortest untimed jump, 500 m by default) and, when both its ends
     * are timed, covering it needs no more than {@link Options#maxSpeedKmh()} (the time between them
     * taken as at least {@value #MIN_DT_S} s). A longer or faster gap is a recording gap: the ride
     * pauses there and goes on from the next segment.
     *
     * @param path the path
     * @param i a point index in [1, size) with {@link GPXPath#isSegmentStart(int)}
     * @return whether the gap may be ridden as a straight line
     * @throws IllegalArgumentException when point {@code i} does not start a segment
     */
    public boolean isRideableGap(GPXPath path, int i) {
        if (!path.isSegmentStart(i)) {
            throw new IllegalArgumentException("point " + i + " of " + path + " does not start a segment");
        }
        double d = Geo.distanceM(
                path.get(PropertyKeys.lat, i - 1),
                path.get(PropertyKeys.lon, i - 1),
                path.get(PropertyKeys.lat, i),
                path.get(PropertyKeys.lon, i));
        if (!(d < options.minExcursionM())) {
            return false;
        }
        double t0 = path.get(PropertyKeys.time, i - 1);
        double t1 = path.get(PropertyKeys.time, i);
        if (Double.isNaN(t0) || Double.isNaN(t1)) {
            return true;
        }
        return d / Math.max(Math.abs(t1 - t0), MIN_DT_S) <= maxSpeedMs;
    }

    /**
     * Joins the segments separated by a {@linkplain #isRideableGap rideable gap}: the later segment
     * takes the earlier one's index (the indexes are renumbered from 0, in order), so the gap becomes
     * travel distance; the derived columns are recomputed when something was joined.
     *
     * @param path the path, modified in place
     * @return how many gaps were joined
     */
    public int joinRideableGaps(GPXPath path) {
        int n = path.size();
        boolean[] join = new boolean[n];
        int joined = 0;
        for (int i = 1; i < n; i++) {
            if (path.isSegmentStart(i) && isRideableGap(path, i)) {
                join[i] = true;
                joined++;
            }
        }
        if (joined == 0) {
            return 0;
        }
        int seg = 0;
        int[] segments = new int[n];
        for (int i = 1; i < n; i++) {
            if (path.isSegmentStart(i) && !join[i]) {
                seg++;
            }
            segments[i] = seg;
        }
        for (int i = 0; i < n; i++) {
            path.setSegment(i, segments[i]);
        }
        path.computeArrays();
        return joined;
    }

    /**
     * @param eleM an elevation, metres
     * @return whether it lies in ({@value #MIN_ELEVATION_M}, {@value #MAX_ELEVATION_M}] m ({@code
     *     false} for NaN and infinities)
     */
    public static boolean isPlausibleElevation(double eleM) {
        return eleM > MIN_ELEVATION_M && eleM <= MAX_ELEVATION_M;
    }

    /**
     * Clears (sets to {@code NaN}) every elevation outside the plausible range ({@code -9999}
     * sentinels, {@code 1e300}, infinities). Missing elevations stay missing. Does not recompute the
     * derived columns (the grade): call {@link GPXPath#computeArrays()} afterwards.
     *
     * @param path the path, changed in place
     * @return how many were cleared, the first index and its value
     */
    public static SpikeReport.Finding clearImplausibleElevations(GPXPath path) {
        if (!path.hasColumn(PropertyKeys.ele)) {
            return SpikeReport.Finding.NONE;
        }
        int n = path.size();
        int from = 0; // the common case, every elevation plausible, copies nothing
        while (from < n) {
            double e = path.get(PropertyKeys.ele, from);
            if (!isPlausibleElevation(e) && !Double.isNaN(e)) {
                break;
            }
            from++;
        }
        if (from == n) {
            return SpikeReport.Finding.NONE;
        }
        double[] ele = path.rawColumn(PropertyKeys.ele);
        int count = 0;
        int first = -1;
        double firstValue = Double.NaN;
        for (int i = from; i < n; i++) {
            double e = ele[i];
            if (!isPlausibleElevation(e) && !Double.isNaN(e)) {
                if (count++ == 0) {
                    first = i;
                    firstValue = e;
                }
                ele[i] = Double.NaN;
            }
        }
        if (count > 0) {
            path.replaceValues(PropertyKeys.ele, ele);
        }
        return count == 0 ? SpikeReport.Finding.NONE : new SpikeReport.Finding(count, first, firstValue);
    }

    /**
     * The warnings a reader gives for one path: the elevations it read as missing, then {@link
     * SpikeReport#describe()}, each line starting with the path's number and name, e.g. {@code "path
     * 1 'Ventoux': 1 GPS spike (first at point 812, 4953.1 km off the track), kept"}.
     *
     * @param pathIndex the path's index in its document, from 0
     * @param clearedElevations what {@link #clearImplausibleElevations} found
     * @param report what {@link #detect} found
     * @return the lines, empty when the path is clean
     */
    public static List<String> readerWarnings(
            int pathIndex, SpikeReport.Finding clearedElevations, SpikeReport report) {
        if (!clearedElevations.found() && report.isClean()) {
            return List.of();
        }
        String label = label(pathIndex, report.pathName());
        List<String> lines = new ArrayList<>(5);
        if (clearedElevations.found()) {
            lines.add(String.format(
                    java.util.Locale.ROOT,
                    "%s%d elevation%s outside [%.0f, %.0f] m read as missing (first at point %d: %s m)",
                    label,
                    clearedElevations.count(),
                    clearedElevations.count() == 1 ? "" : "s",
                    MIN_ELEVATION_M,
                    MAX_ELEVATION_M,
                    clearedElevations.firstIndex(),
                    Double.toString(clearedElevations.firstAmount())));
        }
        for (String line : report.describe()) {
            lines.add(label + line);
        }
        return lines;
    }

    /**
     * @param pathIndex the path's index, from 0
     * @param name its name, may be {@code null}
     * @return {@code "path 1 'name': "}
     */
    public static String label(int pathIndex, String name) {
        return "path " + (pathIndex + 1) + (name == null ? "" : " '" + name + "'") + ": ";
    }

    /**
     * Finds the glitches of a path without changing it.
     *
     * @param path the path (its derived columns up to date)
     * @return what was found, {@link SpikeReport#dropped()} false
     */
    public SpikeReport detect(GPXPath path) {
        return analyse(path).report(path, false);
    }

    /**
     * Removes the spikes and missing positions of a path and clears its glitched times (see the class
     * comment); the derived columns are recomputed when something changed.
     *
     * @param path the path (its derived columns up to date), changed in place
     * @return what was found and dropped, {@link SpikeReport#dropped()} true
     */
    public SpikeReport drop(GPXPath path) {
        Analysis a = analyse(path);
        SpikeReport report = a.report(path, true);
        boolean changed = false;
        if (a.badTime != null) {
            double[] time = path.rawColumn(PropertyKeys.time);
            for (int i = 0; i < a.n; i++) {
                if (a.badTime[i]) {
                    time[i] = Double.NaN;
                }
            }
            path.replaceValues(PropertyKeys.time, time);
            changed = true;
        }
        if (a.drop != null) {
            boolean[] keep = new boolean[a.n];
            for (int i = 0; i < a.n; i++) {
                keep[i] = !a.drop[i];
            }
            path.retain(keep); // recomputes the derived columns
        } else if (changed) {
            path.computeArrays();
        }
        return report;
    }

    /**
     * {@link #detect(GPXPath)} on every path of a document.
     *
     * @param gpx the document (unchanged)
     * @return one report per path, in order
     */
    public List<SpikeReport> detect(GPX gpx) {
        List<SpikeReport> reports = new ArrayList<>(gpx.getPaths().size());
        for (GPXPath p : gpx.getPaths()) {
            reports.add(detect(p));
        }
        return reports;
    }

    /**
     * {@link #drop(GPXPath)} on every path of a document.
     *
     * @param gpx the document, changed in place
     * @return one report per path, in order
     */
    public List<SpikeReport> drop(GPX gpx) {
        List<SpikeReport> reports = new ArrayList<>(gpx.getPaths().size());
        for (GPXPath p : gpx.getPaths()) {
            reports.add(drop(p));
        }
        return reports;
    }

    /** Flags and findings of one pass. */
    private static final class Analysis {
        final int n;
        boolean[] drop;
        boolean[] badTime;
        SpikeReport.Finding spikes = SpikeReport.Finding.NONE;
        SpikeReport.Finding missing = SpikeReport.Finding.NONE;
        SpikeReport.Finding timeGlitches = SpikeReport.Finding.NONE;
        SpikeReport.Finding jumps = SpikeReport.Finding.NONE;

        Analysis(int n) {
            this.n = n;
        }

        SpikeReport report(GPXPath path, boolean dropped) {
            return new SpikeReport(path.getName(), n, spikes, missing, timeGlitches, jumps, dropped);
        }
    }

    private Analysis analyse(GPXPath path) {
        int n = path.size();
        Analysis a = new Analysis(n);
        if (n == 0) {
            return a;
        }
        Walk w = new Walk(path, a);
        w.missingPositions();
        w.timeGlitches();
        w.spikes();
        return a;
    }

    /** The state of one analysis (not shared). */
    private final class Walk {
        final GPXPath path;
        final Analysis a;
        final int n;
        final double[] lat;
        final double[] lon;
        final double[] time;
        final double[] dist;

        Walk(GPXPath path, Analysis a) {
            this.path = path;
            this.a = a;
            this.n = path.size();
            this.lat = path.rawColumn(PropertyKeys.lat);
            this.lon = path.rawColumn(PropertyKeys.lon);
            this.time = path.rawColumn(PropertyKeys.time);
            this.dist = path.rawColumn(PropertyKeys.dist);
        }

        boolean isDropped(int i) {
            return a.drop != null && a.drop[i];
        }

        void markDropped(int i) {
            if (a.drop == null) {
                a.drop = new boolean[n];
            }
            a.drop[i] = true;
        }

        double distance(int i, int j) {
            // the travel distance is the leg inside a segment only (it does not grow across a gap)
            if (j == i + 1 && dist != null && !path.isSegmentStart(j)) {
                return dist[j] - dist[i];
            }
            if (i == j + 1 && dist != null && !path.isSegmentStart(i)) {
                return dist[i] - dist[j];
            }
            return Geo.distanceM(lat[i], lon[i], lat[j], lon[j]);
        }

        boolean timed(int i) {
            return time != null && !Double.isNaN(time[i]) && (a.badTime == null || !a.badTime[i]);
        }

        /** Points at exactly (0, 0) whose nearest other points are far. */
        void missingPositions() {
            int i = 0;
            int count = 0;
            int first = -1;
            double firstAmount = Double.NaN;
            while (i < n) {
                if (lat[i] != 0 || lon[i] != 0) {
                    i++;
                    continue;
                }
                int from = i;
                while (i < n && lat[i] == 0 && lon[i] == 0) {
                    i++;
                }
                int before = from - 1;
                int after = i < n ? i : -1;
                if (before < 0 && after < 0) {
                    return; // only (0, 0): nothing to compare with
                }
                double dBefore = before < 0 ? Double.POSITIVE_INFINITY : Geo.distanceM(0, 0, lat[before], lon[before]);
                double dAfter = after < 0 ? Double.POSITIVE_INFINITY : Geo.distanceM(0, 0, lat[after], lon[after]);
                if (dBefore <= NULL_ISLAND_RADIUS_M || dAfter <= NULL_ISLAND_RADIUS_M) {
                    continue; // a track really at (0, 0)
                }
                for (int k = from; k < i; k++) {
                    markDropped(k);
                }
                if (count == 0) {
                    first = from;
                    firstAmount = before < 0 ? Double.NaN : dBefore;
                }
                count += i - from;
            }
            if (count > 0) {
                a.missing = new SpikeReport.Finding(count, first, firstAmount);
            }
        }

        /** Runs of times separated by jumps over the limit; runs far from the largest one are glitched. */
        void timeGlitches() {
            if (time == null) {
                return;
            }
            double limit = options.maxTimeJumpS();
            double last = Double.NaN;
            boolean jump = false;
            for (int i = 0; i < n && !jump; i++) {
                double t = time[i];
                if (Double.isNaN(t)) {
                    continue;
                }
                jump = !Double.isNaN(last) && Math.abs(t - last) > limit;
                last = t;
            }
            if (!jump) {
                return;
            }
            int[] runOf = new int[n];
            int[] count = new int[8];
            double[] min = new double[8];
            double[] max = new double[8];
            int runs = 0;
            last = Double.NaN;
            for (int i = 0; i < n; i++) {
                double t = time[i];
                if (Double.isNaN(t)) {
                    runOf[i] = -1;
                    continue;
                }
                if (runs == 0 || Math.abs(t - last) > limit) {
                    if (runs == count.length) {
                        count = Arrays.copyOf(count, runs * 2);
                        min = Arrays.copyOf(min, runs * 2);
                        max = Arrays.copyOf(max, runs * 2);
                    }
                    min[runs] = t;
                    max[runs] = t;
                    runs++;
                }
                int r = runs - 1;
                runOf[i] = r;
                count[r]++;
                min[r] = Math.min(min[r], t);
                max[r] = Math.max(max[r], t);
                last = t;
            }
            int ref = 0;
            for (int r = 1; r < runs; r++) {
                if (count[r] > count[ref]) {
                    ref = r;
                }
            }
            boolean[] glitched = new boolean[runs];
            for (int r = 0; r < runs; r++) {
                glitched[r] = max[r] < min[ref] - limit || min[r] > max[ref] + limit;
            }
            int total = 0;
            int first = -1;
            double amount = Double.NaN;
            int previousGood = -1;
            for (int i = 0; i < n; i++) {
                int r = runOf[i];
                if (r < 0) {
                    continue;
                }
                if (!glitched[r]) {
                    previousGood = i;
                    continue;
                }
                if (a.badTime == null) {
                    a.badTime = new boolean[n];
                }
                a.badTime[i] = true;
                if (total++ == 0) {
                    first = i;
                    if (previousGood >= 0) {
                        amount = time[i] - time[previousGood];
                    } else {
                        int k = i;
                        while (k < n && (runOf[k] < 0 || glitched[runOf[k]])) {
                            k++;
                        }
                        int lastGlitched = k - 1;
                        while (runOf[lastGlitched] < 0) {
                            lastGlitched--;
                        }
                        amount = k < n ? time[lastGlitched] - time[k] : Double.NaN;
                    }
                }
            }
            if (total > 0) {
                a.timeGlitches = new SpikeReport.Finding(total, first, amount);
            }
        }

        /** Whether going from i to j needs an impossible speed (timed) or is a long leg (untimed). */
        boolean jump(int i, int j, double d) {
            if (timed(i) && timed(j)) {
                double dt = Math.max(Math.abs(time[j] - time[i]), MIN_DT_S);
                return d > MIN_TIMED_JUMP_M && d > maxSpeedMs * dt;
            }
            return d >= options.minExcursionM();
        }

        /** The next index after i that is not dropped, or n. */
        int next(int i) {
            int k = i + 1;
            while (k < n && isDropped(k)) {
                k++;
            }
            return k;
        }

        /** The previous index before i that is not dropped, or -1. */
        int previous(int i) {
            int k = i - 1;
            while (k >= 0 && isDropped(k)) {
                k--;
            }
            return k;
        }

        /**
         * Whether the block first..last, reached from p by a jump of {@code reach} metres and left for r
         * by a jump of {@code leave} metres, is a spike: the track before and after it agree.
         */
        boolean comesBack(int pp, int p, int first, int last, int r, double reach, double leave) {
            double shorter = Math.min(reach, leave);
            if (timed(p) && timed(first) && timed(last) && timed(r)) {
                // R reachable from P: at most max(MIN_TIMED_JUMP_M, speed × time) away
                double dt = Math.max(Math.abs(time[r] - time[p]), MIN_DT_S);
                double reachable = Math.max(MIN_TIMED_JUMP_M, maxSpeedMs * dt);
                if (!within(p, r, Math.min(TIMED_RETURN_RATIO * shorter, reachable))) {
                    return false;
                }
                double back = distance(p, r);
                return !jump(p, r, back) && back <= TIMED_RETURN_RATIO * shorter;
            }
            if (!(shorter >= options.minExcursionM())) {
                return false;
            }
            double close = options.closeRatio() * shorter;
            if (!within(p, r, close)) {
                return false;
            }
            // a block lies off the line as a whole: its own extent is small beside its legs
            if (last != first && !(blockLengthM(first, last) <= close)) {
                return false;
            }
            if (pp >= 0 && !(distance(pp, p) <= close)) {
                return false;
            }
            int rr = next(r);
            return rr >= n || distance(r, rr) <= close;
        }

        /**
         * Whether points i and j lie at most {@code boundM} apart; far pairs are told by their latitudes
         * alone (a great circle is at least as long as its meridian component), without trigonometry.
         */
        boolean within(int i, int j, double boundM) {
            if (Math.abs(lat[i] - lat[j]) * M_PER_DEGREE_LAT > boundM) {
                return false;
            }
            return distance(i, j) <= boundM;
        }

        /** The length along the path from first to last, metres (an upper bound when points were dropped). */
        double blockLengthM(int first, int last) {
            if (dist != null && path.getSegment(first) == path.getSegment(last)) {
                return dist[last] - dist[first];
            }
            double sum = 0;
            for (int k = first; k < last; k = next(k)) {
                sum += distance(k, next(k));
            }
            return sum;
        }

        /**
         * Whether the end point {@code end} is a spike: the {@value #END_AGREEING_POINTS} points {@code
         * rest[0..]} next to it (going away from it, rest[0] its neighbour) agree with each other and lie
         * far from it, at an impossible speed (timed) or far beyond their own spacing (untimed).
         */
        boolean endIsSpike(int end, int[] rest, double leg) {
            boolean timed = timed(end);
            for (int k : rest) {
                timed &= timed(k);
            }
            if (timed) {
                if (!jump(end, rest[0], leg)) {
                    return false;
                }
                for (int j = 1; j < rest.length; j++) {
                    if (jump(rest[j - 1], rest[j], distance(rest[j - 1], rest[j]))) {
                        return false; // the rest does not agree
                    }
                    if (!jump(end, rest[j], distance(end, rest[j]))) {
                        return false; // the end can be reached from the rest
                    }
                }
                return true;
            }
            if (!(leg >= options.minExcursionM())) {
                return false;
            }
            double close = options.closeRatio() * leg;
            for (int j = 1; j < rest.length; j++) {
                if (!(distance(rest[j - 1], rest[j]) <= close)) {
                    return false;
                }
            }
            // the rest of the path lies far from it: no other point (a loop's other end) comes near it
            double away = END_AWAY_RATIO * leg;
            for (int k = 0; k < n; k++) {
                if (k != end && !isDropped(k) && within(end, k, away)) {
                    return false;
                }
            }
            return true;
        }

        /** The {@value #END_AGREEING_POINTS} kept points after (or before) end, or null when fewer. */
        int[] neighbours(int end, boolean after) {
            int[] rest = new int[END_AGREEING_POINTS];
            int k = end;
            for (int j = 0; j < rest.length; j++) {
                k = after ? next(k) : previous(k);
                if (k < 0 || k >= n) {
                    return null;
                }
                rest[j] = k;
            }
            return rest;
        }

        void spikes() {
            int spikeCount = 0;
            int spikeFirst = -1;
            double spikeAmount = Double.NaN;
            int jumpCount = 0;
            int jumpFirst = -1;
            double jumpAmount = Double.NaN;
            int p = next(-1);
            if (p >= n) {
                return;
            }
            int pp = -1;
            // the first point: the rest of the path (five points that agree) lies far from it
            int q1 = next(p);
            int[] rest = q1 < n ? neighbours(p, true) : null;
            if (rest != null) {
                double d01 = distance(p, q1);
                if (endIsSpike(p, rest, d01)) {
                    markDropped(p);
                    spikeCount = 1;
                    spikeFirst = p;
                    spikeAmount = d01;
                    p = q1;
                }
            }
            int kept = 0;
            for (int k = 0; k < n; k++) {
                kept += isDropped(k) ? 0 : 1;
            }
            int maxBlock = options.maxBlockPoints(kept);
            int i = next(p);
            while (i < n) {
                double reach = distance(p, i);
                if (!jump(p, i, reach)) {
                    pp = p;
                    p = i;
                    i = next(i);
                    continue;
                }
                // a block i..last left for r by a jump; at most maxBlock points and MAX_BLOCK_EXITS
                // jumps looked at, so that the look-ahead is bounded (O(n) overall)
                int last = i;
                int r = next(i);
                int back = -1;
                int exits = 0;
                int members = 1; // kept points in i..last
                while (r < n && members <= maxBlock) {
                    double leave = distance(last, r);
                    if (jump(last, r, leave)) {
                        if (comesBack(pp, p, i, last, r, reach, leave)) {
                            back = r;
                            break;
                        }
                        if (++exits >= MAX_BLOCK_EXITS) {
                            break;
                        }
                    }
                    last = r;
                    members++;
                    r = next(r);
                }
                if (back >= 0) {
                    for (int k = i; k < back; k++) {
                        if (!isDropped(k)) {
                            markDropped(k);
                            if (spikeCount++ == 0) {
                                spikeFirst = k;
                                spikeAmount = reach;
                            }
                        }
                    }
                    i = back;
                    continue; // back is checked from p like any point
                }
                if (next(i) >= n) {
                    // the last point: the rest of the path (five points that agree) lies far from it
                    int[] before = neighbours(i, false);
                    if (before != null && before[0] == p && endIsSpike(i, before, reach)) {
                        markDropped(i);
                        if (spikeCount++ == 0) {
                            spikeFirst = i;
                            spikeAmount = reach;
                        }
                        break;
                    }
                }
                if (timed(p) && timed(i)) {
                    if (jumpCount++ == 0) {
                        jumpFirst = i;
                        jumpAmount = reach;
                    }
                }
                pp = p;
                p = i;
                i = next(i);
            }
            if (spikeCount > 0) {
                a.spikes = new SpikeReport.Finding(spikeCount, spikeFirst, spikeAmount);
            }
            if (jumpCount > 0) {
                a.jumps = new SpikeReport.Finding(jumpCount, jumpFirst, jumpAmount);
            }
        }
    }
}
