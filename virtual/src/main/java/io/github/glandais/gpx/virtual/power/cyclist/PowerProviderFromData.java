package io.github.glandais.gpx.virtual.power.cyclist;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.Checks;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.MovingTime;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import java.util.Objects;

/**
 * The power recorded in the input at this location (interpolated by distance along the path), times
 * the drivetrain efficiency: {@link PropertyKeys#powerRecorded} when present, else {@link
 * PropertyKeys#power}. A recorded 0 W (coasting) is kept.
 *
 * <p><b>Missing power is never 0 W.</b> Power sensors drop out. {@link #bridgeDropouts(GPXPath)},
 * which the pipeline ({@link io.github.glandais.gpx.virtual.GPXEnhancer}) runs on the recorded path
 * before resampling, fills a dropout of at most {@link #getMaxBridgeS()} seconds ({@value
 * #DEFAULT_MAX_BRIDGE_S} s by default; {@value #DEFAULT_MAX_BRIDGE_M} m on untimed paths) by linear
 * interpolation between the values around it. A recorded 0 W is a dropout too when the recorded
 * motion needs pedalling ({@link #markZeroDropouts}: at least {@value #ZERO_DROPOUT_MIN_S} s, not a
 * descent, at least {@value #ZERO_DROPOUT_W} W needed): it is made missing first. Where power is
 * still missing (longer dropouts, before the first and after the last recorded value), the virtual
 * rider holds the recorded speed ({@link #holdRecordedSpeedW}: the course's resistances at the
 * recorded speed), so a dropout neither speeds up nor slows down the replay whatever the rider; on
 * an untimed path (no recorded speed) or a path without power it gets what the fallback gives: by
 * default {@link PowerProviderConstant}, the configured rider. All are counted ({@link Dropouts},
 * {@link ZeroDropouts}) and reported by the pipeline.
 *
 * <p><b>A replay without artefacts.</b> The pipeline first turns the recording's stops and gaps into
 * pauses ({@link #dropPauses}): the virtual ride pauses there for the recorded time and never rides
 * them. And where the recording coasts, a virtual rider who arrived much slower does not crawl
 * through the coast at the 2 km/h floor: it takes the power the recording has at the end of the
 * coast (the lag rule, {@link #getPowerW}; {@code docs/virtual.md}, "Your own rider"). Nor does it
 * crawl anywhere the recording rode: below {@value MovingTime#MIN_SPEED_MS} m/s it gets at least the
 * power that holds the recorded speed there (a power meter reading a few watts on a climb the
 * rider rode at 12 km/h).
 */
public final class PowerProviderFromData implements PowerProvider {

    /** Longest dropout bridged by interpolation by default, seconds. */
    public static final double DEFAULT_MAX_BRIDGE_S = 30;

    /** Longest dropout bridged by interpolation on an untimed path, metres. */
    public static final double DEFAULT_MAX_BRIDGE_M = 200;

    /**
     * What {@link #bridgeDropouts} did.
     *
     * @param bridged dropouts filled by interpolation
     * @param bridgedPoints points filled by interpolation
     * @param fallbackPoints points still without power, ridden by the fallback
     * @param firstFallbackIndex the first of them, {@code -1} when none
     */
    public record Dropouts(int bridged, int bridgedPoints, int fallbackPoints, int firstFallbackIndex) {}

    /**
     * What {@link #markZeroDropouts} found.
     *
     * @param runs runs of recorded 0 W marked as missing power
     * @param points the points marked
     * @param seconds their recorded duration, seconds
     * @param firstIndex the first run's first point, {@code -1} when none
     */
    public record ZeroDropouts(int runs, int points, double seconds, int firstIndex) {}

    /**
     * What {@link #dropPauses} did.
     *
     * @param stops pauses made of short intervals only (standing still: GPS jitter below 1 m/s)
     * @param gaps pauses with a recording gap (an interval over {@value MovingTime#MAX_INTERVAL_S} s)
     * @param pausedS the recorded duration of all the pauses, seconds
     * @param pausedM the recorded distance of all the pauses (jitter, and the jump across a gap), metres
     * @param droppedPoints the points dropped (those strictly inside a pause, and before the first and
     *     after the last riding interval)
     * @param firstIndex the index, in the path as it was, of the first pause's first point; {@code -1}
     *     when none
     */
    public record Pauses(int stops, int gaps, double pausedS, double pausedM, int droppedPoints, int firstIndex) {

        /** @return stops plus gaps */
        public int count() {
            return stops + gaps;
        }
    }

    /** Below this recorded power (W at the pedals) a location is coasting, for the lag rule. */
    public static final double COAST_W = 10;

    /** Below this grade a coasting location is a descent, where the lag rule does not apply. */
    public static final double DESCENT_GRADE = -0.02;

    /**
     * The virtual rider lags where it is slower than this fraction of the recording's speed at the
     * same place.
     */
    public static final double LAG_SPEED_RATIO = 0.5;

    /** How far ahead in recording time the lag rule looks for the end of a coast, seconds. */
    public static final double LOOK_AHEAD_S = 60;

    /**
     * Where power is missing on a timed path, the virtual rider is brought to the recorded speed in
     * about this time, seconds ({@link #holdRecordedSpeedW}).
     */
    public static final double HOLD_TAU_S = 5;

    private final PowerProvider fallback;
    private final double maxBridgeS;

    /** Bridges dropouts up to {@value #DEFAULT_MAX_BRIDGE_S} s; the configured rider elsewhere. */
    public PowerProviderFromData() {
        this(new PowerProviderConstant(), DEFAULT_MAX_BRIDGE_S);
    }

    /**
     * @param fallback the power where none is recorded (a long dropout)
     * @param maxBridgeS the longest dropout filled by interpolation, seconds, finite, {@code >= 0}
     */
    public PowerProviderFromData(PowerProvider fallback, double maxBridgeS) {
        this.fallback = Objects.requireNonNull(fallback, "fallback");
        Checks.nonNegative("maxBridgeS", maxBridgeS);
        this.maxBridgeS = maxBridgeS;
    }

    /** @return the longest dropout filled by interpolation, seconds */
    public double getMaxBridgeS() {
        return maxBridgeS;
    }

    /** @return the provider used where no power is recorded */
    public PowerProvider getFallback() {
        return fallback;
    }

    @Override
    public double getPowerW(Course course, Point location) {
        double p = recorded(location);
        if (Double.isNaN(p)) {
            return missing(course, location);
        }
        if (p < COAST_W) {
            // the lag rule: a late rider does not crawl through the recording's coasting
            p = lagging(course, location, p);
            if (Double.isNaN(p)) {
                return fallback.getPowerW(course, location);
            }
        }
        if (!(p > 0) || p == Double.POSITIVE_INFINITY) {
            p = 0.0;
        }
        double w = p * course.getBike().getEfficiency();
        if (location.getSpeed() < MovingTime.MIN_SPEED_MS) {
            // never a crawl where the recording rode: at least the power of the recorded speed
            double hold = holdRecordedSpeedW(course, location);
            if (hold > w) {
                return hold;
            }
        }
        return w;
    }

    /**
     * Where the recording has no power (a dropout longer than the bridge) or the lag rule finds none:
     * on a timed path, the power that holds the recording's speed here ({@link #holdRecordedSpeedW});
     * otherwise the fallback's.
     */
    private double missing(Course course, Point location) {
        double w = holdRecordedSpeedW(course, location);
        return Double.isNaN(w) ? fallback.getPowerW(course, location) : w;
    }

    /**
     * The power at the wheel that holds the recording's speed at a location: the course's
     * resistances (every {@link Course#getPowerProviders() power provider}: rolling, bearings,
     * gravity, drag) at the recorded speed, plus what brings the virtual speed to it in {@value
     * #HOLD_TAU_S} s ({@code m·v·(v_rec − v)/τ}), at least 0 and at most the fallback's maximum. The
     * recorded speed is the recorded distance over ±{@value MovingTime#HALF_WINDOW_S} s of recorded
     * time around the location, inside its segment.
     *
     * @param course the course, its path the recorded one (timed)
     * @param location the virtual rider's location and speed (left as it is)
     * @return watts at the wheel, NaN on an untimed path or off its ends
     */
    public double holdRecordedSpeedW(Course course, Point location) {
        double vRec = recordedSpeedMs(course.getPath(), location.getDist());
        if (Double.isNaN(vRec)) {
            return Double.NaN;
        }
        double v = location.getSpeed();
        location.setSpeed(vRec);
        double resistances = 0;
        try {
            for (PowerProvider r : course.getPowerProviders()) {
                resistances += r.getPowerW(course, location);
            }
        } finally {
            location.setSpeed(v);
        }
        double w = -resistances + course.getCyclist().getMKg() * Math.max(v, 0) * (vRec - v) / HOLD_TAU_S;
        return Math.max(
                0, Math.min(w, fallback.getMaxPowerW(course) * course.getBike().getEfficiency()));
    }

    /** The recorded speed at distance x: over ±5 s of recorded time in x's segment; NaN untimed. */
    static double recordedSpeedMs(GPXPath path, double x) {
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] dist = path.rawColumn(PropertyKeys.dist);
        int n = path.size();
        if (time == null || dist == null || n < 2 || !(x >= dist[0]) || !(x <= dist[n - 1])) {
            return Double.NaN;
        }
        int at = floor(dist, n, x);
        int seg = path.getSegment(at);
        double t = time[at];
        if (Double.isNaN(t)) {
            return Double.NaN;
        }
        int lo = at;
        while (lo > 0 && path.getSegment(lo - 1) == seg && time[lo - 1] >= t - MovingTime.HALF_WINDOW_S) {
            lo--;
        }
        int hi = at;
        while (hi + 1 < n && path.getSegment(hi + 1) == seg && time[hi + 1] <= t + MovingTime.HALF_WINDOW_S) {
            hi++;
        }
        if (hi == lo && hi + 1 < n && path.getSegment(hi + 1) == seg) {
            hi++;
        }
        double dt = time[hi] - time[lo];
        return dt > 0 ? (dist[hi] - dist[lo]) / dt : Double.NaN;
    }

    private static double recorded(Point location) {
        double p = location.get(PropertyKeys.powerRecorded);
        return Double.isNaN(p) ? location.getPower() : p;
    }

    /**
     * The lag rule, where the recording coasts ({@code p} below {@link #COAST_W}) and the location is
     * not a descent (grade at least {@value #DESCENT_GRADE}): when the virtual rider is slower here
     * than the recording was (it lags, and would crawl through the coast), it takes the recording's
     * power at the end of the coast instead, the first power of at least {@link #COAST_W} within
     * {@value #LOOK_AHEAD_S} s of recording time in the same segment; when there is none and it is
     * slower than {@link MovingTime#MIN_SPEED_MS}, NaN (the fallback's power): a coast is never
     * crawled at the 2 km/h floor.
     */
    private static double lagging(Course course, Point location, double p) {
        if (location.getGrade() < DESCENT_GRADE) {
            return p;
        }
        GPXPath path = course.getPath();
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] dist = path.rawColumn(PropertyKeys.dist);
        int n = path.size();
        double x = location.getDist();
        if (time == null || dist == null || n < 2 || !(x >= dist[0]) || !(x < dist[n - 1])) {
            return p;
        }
        int lo = floor(dist, n, x);
        int hi = lo + 1;
        while (hi < n - 1 && !(dist[hi] > dist[lo])) {
            hi++;
        }
        double dt = time[hi] - time[lo];
        double recordedSpeed = dt > 0 ? (dist[hi] - dist[lo]) / dt : Double.NaN;
        double v = location.getSpeed();
        if (!(v < LAG_SPEED_RATIO * recordedSpeed)) {
            return p; // as fast as the recording, or untimed: the location's power
        }
        double[] power =
                path.rawColumn(path.has(PropertyKeys.powerRecorded) ? PropertyKeys.powerRecorded : PropertyKeys.power);
        if (power != null) {
            int seg = path.getSegment(lo);
            for (int k = hi; k < n && path.getSegment(k) == seg && time[k] - time[lo] <= LOOK_AHEAD_S; k++) {
                if (power[k] >= COAST_W) {
                    return power[k];
                }
            }
        }
        return v < MovingTime.MIN_SPEED_MS ? Double.NaN : p;
    }

    /** The last index whose value is at most x (xs ascending, xs[0] <= x). */
    private static int floor(double[] xs, int n, double x) {
        int lo = 0;
        int hi = n - 1;
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (xs[mid] <= x) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** @return the largest recorded power of the course's path, or the fallback's maximum if larger */
    @Override
    public double getMaxPowerW(Course course) {
        GPXPath path = course.getPath();
        double max = fallback.getMaxPowerW(course);
        for (PropertyKeys key : new PropertyKeys[] {PropertyKeys.powerRecorded, PropertyKeys.power}) {
            double[] c = path.rawColumn(key);
            if (c != null) {
                for (int i = 0; i < path.size(); i++) {
                    if (c[i] > max && c[i] < Double.POSITIVE_INFINITY) {
                        max = c[i];
                    }
                }
            }
        }
        return max;
    }

    /**
     * Turns the pauses of a recorded ride into segment breaks, in place, before it is replayed: an
     * interval that is not riding by {@link MovingTime#movingIntervals} (under {@value
     * MovingTime#MIN_SPEED_MS} m/s over ±5 s, or a recording gap over {@value
     * MovingTime#MAX_INTERVAL_S} s) is a pause. The points strictly inside a run of pauses are
     * dropped and the point that ends it starts a new segment: {@link
     * io.github.glandais.gpx.virtual.VirtualizeService} pauses there for the recorded duration (so the
     * virtual and the recorded clocks stay comparable, for the lag rule of {@link #getPowerW}) and
     * does not ride the distance in between. Pauses before the first and after the
     * last riding interval are dropped with their points. An untimed path, or one without any riding
     * interval, is left alone.
     *
     * @param path the recorded path (derived columns up to date), changed in place (its derived
     *     columns recomputed)
     * @return what was dropped
     */
    public static Pauses dropPauses(GPXPath path) {
        int n = path.size();
        boolean[] moving = MovingTime.movingIntervals(path);
        boolean[] keep = new boolean[n];
        boolean any = false;
        for (int i = 1; i < n; i++) {
            if (moving[i]) {
                keep[i - 1] = true;
                keep[i] = true;
                any = true;
            }
        }
        if (!any) {
            return new Pauses(0, 0, 0, 0, 0, -1);
        }
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] dist = path.rawColumn(PropertyKeys.dist);
        int[] segment = new int[n];
        int stops = 0;
        int gaps = 0;
        int dropped = 0;
        int firstIndex = -1;
        double pausedS = 0;
        double pausedM = 0;
        int seg = 0;
        int previous = -1; // the last kept point
        boolean gap = false;
        for (int i = 0; i < n; i++) {
            if (i > 0 && !moving[i]) {
                double dt = time[i] - time[i - 1];
                if (dt > 0) {
                    pausedS += dt;
                }
                if (!(dt <= MovingTime.MAX_INTERVAL_S)) {
                    gap = true;
                }
                pausedM += dist[i] - dist[i - 1];
                if (firstIndex < 0) {
                    firstIndex = i - 1;
                }
            }
            if (!keep[i]) {
                dropped++;
                continue;
            }
            if (previous >= 0) {
                boolean paused = !moving[i]; // the chain previous -> i is not all riding
                if (paused) {
                    if (gap) {
                        gaps++;
                    } else {
                        stops++;
                    }
                    seg++;
                } else if (path.getSegment(i) != path.getSegment(previous)) {
                    seg++;
                }
            }
            gap = false;
            segment[i] = seg;
            previous = i;
        }
        if (dropped == 0 && stops + gaps == 0) {
            return new Pauses(0, 0, 0, 0, 0, -1);
        }
        for (int i = 0; i < n; i++) {
            path.setSegment(i, segment[i]);
        }
        path.retain(keep);
        path.computeArrays();
        return new Pauses(stops, gaps, pausedS, pausedM, dropped, firstIndex);
    }

    /** A run of recorded 0 W shorter than this is never a dropout, seconds. */
    public static final double ZERO_DROPOUT_MIN_S = 10;

    /**
     * A run of recorded 0 W on which the recorded motion needs at least this mean power at the
     * wheel is a dropout, watts ({@link #markZeroDropouts}).
     */
    public static final double ZERO_DROPOUT_W = 150;

    /** A run of recorded 0 W whose mean grade is below this is a descent: never a dropout. */
    public static final double ZERO_DROPOUT_MIN_GRADE = -0.01;

    /** The light rider the dropout test assumes: total mass, kg. */
    static final double DROPOUT_MASS_KG = 75;

    /** The light rider the dropout test assumes: ½·ρ·CdA, kg/m (1.2 kg/m³ × 0.25 m²). */
    static final double DROPOUT_DRAG_KG_M = 0.5 * 1.2 * 0.25;

    /** The light rider the dropout test assumes: Crr. */
    static final double DROPOUT_CRR = 0.003;

    /**
     * Marks the recorded 0 W that are power dropouts as missing (NaN), in place, so that {@link
     * #bridgeDropouts} fills them: a run of consecutive points below {@link #COAST_W} (the interval
     * after each riding, by {@link MovingTime}) lasting at least {@value #ZERO_DROPOUT_MIN_S} s, not
     * a descent (mean grade at least {@value #ZERO_DROPOUT_MIN_GRADE}), on which the recorded motion
     * needs a mean power of at least {@value #ZERO_DROPOUT_W} W even for a light rider ({@value
     * #DROPOUT_MASS_KG} kg, CdA 0.25 m², Crr {@value #DROPOUT_CRR}): {@code (Δ(½·m·v²) + m·g·Δh +
     * Σ(Crr·m·g·v + ½·ρ·CdA·v³)·dt) / T}, speeds from the recorded distance, Δh from the recorded
     * elevations (0 without them). A coast slows down; a sensor that dropped to 0 W while the rider
     * kept going does not. A timed path only.
     *
     * @param path the recorded path (derived columns up to date), changed in place
     * @return what was marked
     */
    public static ZeroDropouts markZeroDropouts(GPXPath path) {
        int n = path.size();
        PropertyKeys key = path.has(PropertyKeys.powerRecorded) ? PropertyKeys.powerRecorded : PropertyKeys.power;
        double[] p = path.rawColumn(key);
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] dist = path.rawColumn(PropertyKeys.dist);
        double[] ele = path.rawColumn(PropertyKeys.ele);
        if (p == null || time == null || dist == null || n < 3) {
            return new ZeroDropouts(0, 0, 0, -1);
        }
        boolean[] moving = MovingTime.movingIntervals(path);
        int runs = 0;
        int points = 0;
        double seconds = 0;
        int first = -1;
        int i = 1;
        while (i < n) {
            if (!(p[i - 1] < COAST_W) || !moving[i]) {
                i++;
                continue;
            }
            int s = i - 1;
            if (path.getSegment(i) != path.getSegment(s)) {
                i++; // a segment break: no run across it
                continue;
            }
            while (i < n && moving[i] && p[i - 1] < COAST_W && path.getSegment(i) == path.getSegment(s)) {
                i++;
            }
            int e = i - 1; // the run's intervals are s+1..e, with points s..e-1 at 0 W
            double duration = time[e] - time[s];
            double length = dist[e] - dist[s];
            if (!(duration >= ZERO_DROPOUT_MIN_S) || !(length > 0)) {
                continue;
            }
            double dh = ele == null || Double.isNaN(ele[s]) || Double.isNaN(ele[e]) ? 0 : ele[e] - ele[s];
            if (dh / length < ZERO_DROPOUT_MIN_GRADE) {
                continue;
            }
            double resist = 0;
            for (int k = s + 1; k <= e; k++) {
                double dt = time[k] - time[k - 1];
                if (dt > 0) {
                    double v = (dist[k] - dist[k - 1]) / dt;
                    resist += (DROPOUT_CRR * DROPOUT_MASS_KG * Constants.G * v + DROPOUT_DRAG_KG_M * v * v * v) * dt;
                }
            }
            double v0 = edgeSpeed(time, dist, s, Math.min(e, s + 3));
            double v1 = edgeSpeed(time, dist, Math.max(s, e - 3), e);
            double needed = (0.5 * DROPOUT_MASS_KG * (v1 * v1 - v0 * v0) + DROPOUT_MASS_KG * Constants.G * dh + resist)
                    / duration;
            if (needed >= ZERO_DROPOUT_W) {
                for (int k = s; k < e; k++) {
                    p[k] = Double.NaN;
                }
                runs++;
                points += e - s;
                seconds += duration;
                if (first < 0) {
                    first = s;
                }
            }
        }
        if (runs > 0) {
            path.replaceValues(key, p);
        }
        return new ZeroDropouts(runs, points, seconds, first);
    }

    private static double edgeSpeed(double[] time, double[] dist, int a, int b) {
        double dt = time[b] - time[a];
        return dt > 0 ? (dist[b] - dist[a]) / dt : 0;
    }

    /**
     * Fills the short power dropouts of a recorded path in place (see the class comment): a run of
     * points without power between two points with power, lasting at most {@link #getMaxBridgeS()}
     * (by time when both ends are timed, else at most {@value #DEFAULT_MAX_BRIDGE_M} m), gets the
     * linear interpolation in distance of the two values. Works on {@link PropertyKeys#powerRecorded}
     * when the path has it, else on {@link PropertyKeys#power}. A path without any power is left alone
     * (every point counts as a fallback point).
     *
     * @param path the recorded path (derived columns up to date), changed in place
     * @return what was bridged and what is left to the fallback
     */
    public Dropouts bridgeDropouts(GPXPath path) {
        int n = path.size();
        PropertyKeys key = path.has(PropertyKeys.powerRecorded) ? PropertyKeys.powerRecorded : PropertyKeys.power;
        double[] p = path.rawColumn(key);
        if (p == null || !path.has(key)) {
            return new Dropouts(0, 0, n, n == 0 ? -1 : 0);
        }
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] dist = path.rawColumn(PropertyKeys.dist);
        int bridged = 0;
        int bridgedPoints = 0;
        int fallbackPoints = 0;
        int firstFallback = -1;
        int lastValid = -1;
        int i = 0;
        while (i < n) {
            if (!Double.isNaN(p[i])) {
                lastValid = i;
                i++;
                continue;
            }
            int from = i;
            while (i < n && Double.isNaN(p[i])) {
                i++;
            }
            int a = lastValid;
            int b = i < n ? i : -1;
            boolean bridge = false;
            if (a >= 0 && b >= 0) {
                double ta = time == null ? Double.NaN : time[a];
                double tb = time == null ? Double.NaN : time[b];
                bridge = !Double.isNaN(ta) && !Double.isNaN(tb)
                        ? Math.abs(tb - ta) <= maxBridgeS
                        : dist[b] - dist[a] <= DEFAULT_MAX_BRIDGE_M;
            }
            if (bridge) {
                double span = dist[b] - dist[a];
                for (int k = from; k < b; k++) {
                    double f = span > 0 ? (dist[k] - dist[a]) / span : (double) (k - a) / (b - a);
                    p[k] = p[a] + (p[b] - p[a]) * f;
                }
                bridged++;
                bridgedPoints += b - from;
            } else {
                if (firstFallback < 0) {
                    firstFallback = from;
                }
                fallbackPoints += i - from;
            }
        }
        if (bridgedPoints > 0) {
            path.replaceValues(key, p);
        }
        return new Dropouts(bridged, bridgedPoints, fallbackPoints, firstFallback);
    }
}
