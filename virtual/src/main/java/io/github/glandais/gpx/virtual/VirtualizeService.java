package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import java.util.Arrays;
import java.util.Map;
import java.util.Objects;

/**
 * Rides a course: integrates the power balance second by second along the path and replaces the
 * path's points with the ride.
 *
 * <p>The loop, as the specification's: start at the first point at {@link Constants#MINIMAL_SPEED};
 * at every step the net power P (resistances + cyclist, {@link PowerComputer#getNewPower}) gives the
 * distance covered in {@link Constants#DT} = 1 s ({@link PowerComputer#getDx}); if that reaches the
 * next input point, the step stops exactly there and its duration comes from {@link
 * PowerComputer#getDt} (bisection); otherwise the new location is interpolated on the current
 * segment. The new speed is {@code 2·dx/dt − v} (trapezoid), capped at the location's {@link
 * PropertyKeys#speedMax}, and dt is recomputed as {@code 2·dx/(v + v_new)}. The loop ends when the
 * last input point is reached (by index, never by comparing distances). Finally the cyclist's pedal
 * power between consecutive output points is back-computed ({@link
 * PowerComputer#computeCyclistPower}); the last point repeats the previous value.
 *
 * <p>The net power of a step is the mean of the power at its start speed (the specification's
 * {@code getNewPower}) and at its end speed, the power being linearised in speed (its slope is taken
 * by a finite difference): the end speed is then the root of a quadratic (a linearised implicit
 * trapezoid rule), and that mean power goes through the specification's {@code getDx}/{@code getDt}.
 * Two reasons. With the power at the start speed only (explicit Euler), the energy and the trapezoid
 * distance disagree: a gravity-only descent gains {@code v·dt/(2·distance)} too little energy (2.5 %
 * at 20 m/s on a 5 % descent); with the mean, gravity's work is exact. And a 1 s explicit step is
 * unstable where the power falls fast with speed (on a 40 % ramp the time constant is 0.25 s: the
 * explicit ride oscillates between 2 km/h and 10 km/h instead of settling at 3.3 km/h); the implicit
 * rule is stable. A steady state is unchanged (P = 0 at both ends).
 *
 * <p>The start: the ride begins at {@link Constants#MINIMAL_SPEED}, where a speed-dependent rule
 * such as {@link io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant}'s gives its
 * standstill power (3·P*), which would make the first second the ride's maximum power. So from the
 * first step the cyclist provider's power is capped at its {@link PowerProvider#getStartPowerW}
 * (1.5·P* for the constant providers) until the rule itself gives no more than that at the speed
 * reached; from then on the rule alone decides, as everywhere else in the ride.
 *
 * <p>Other differences from the original, on purpose: every input point is a stop (the original stopped
 * only at the last input point a step crossed, so it dropped points above 10 m/s on a 10 m path);
 * during a step the grade and bearing are those of the segment being ridden (the grade to the next
 * point), not interpolated between two segments, so gravity works on each segment at that
 * segment's grade.
 *
 * <p>Output, in place: one point per step (about one per second) plus every input point, with
 * position, elevation and the other location properties interpolated by distance; {@link
 * PropertyKeys#time} from the course's start, {@link PropertyKeys#speed} (m/s), {@link
 * PropertyKeys#speedMax}, {@link PropertyKeys#power} (the simulated pedal power, W). The input's
 * recorded power is kept under {@link PropertyKeys#powerRecorded} (unless the input already has that
 * column, which is then carried over); the recorded heart rate and cadence, which belong to the
 * recorded timing, are dropped. Points keep their segment.
 *
 * <p><b>Segment breaks</b> (DESIGN §3 "Reading GPX"): a path's segments are ridden one after the
 * other, never the straight line (the gap) between them. The distance ridden is the travel distance
 * (it does not grow across a break, whatever the input's {@link PropertyKeys#dist} column says); the
 * rider arrives at a segment's last point (braking for it as for the path's end: {@link
 * MaxSpeedComputer} gives it {@link Constants#FINAL_SPEED_MS}), pauses, and starts the next segment
 * from its first point at {@link Constants#MINIMAL_SPEED}, with the start's power cap as at the
 * beginning of the ride. The pause lasts the input's recorded time between those two points when
 * both are timed, and at least {@link #MIN_PAUSE_S} (an untimed input: {@link #MIN_PAUSE_S}); no
 * point lies inside it and its power is 0 W (the last point before it has power 0); the output keeps
 * the segment indexes, so the FIT writer stops its timer over the pause and {@link RideSummary}
 * counts it in the total time, not the moving time. The duration limit counts the moving time only.
 * Which gaps are breaks is the caller's choice: {@link GPXEnhancer} first joins the segments
 * separated by a short gap (see there).
 *
 * <p>Edge cases: a path of one point (or of points all at the same place) becomes the same points at
 * the start time, speed {@link Constants#MINIMAL_SPEED}, 0 W. Duplicated points are output at the
 * same time. The speed never drops below {@link Constants#MINIMAL_SPEED}, so a rider without power on
 * a climb crawls at 2 km/h rather than stopping: the loop always terminates.
 *
 * <p>Bounded: the ride has every input point plus at least one point per {@code speedMax · DT} of
 * distance, so before anything is allocated a path whose distance alone would pass {@link
 * Limits#maxPoints()} is refused, and the loop refuses as soon as the ride passes {@link
 * Limits#maxPoints()} points or {@link Limits#maxDurationS()} seconds ({@link
 * LimitExceededException} naming the path; the path is then unchanged).
 *
 * <p>Stateless and thread-safe (different courses may be ridden concurrently); primitive arrays,
 * no allocation per step.
 */
public final class VirtualizeService {

    /** Distance below which the next input point counts as reached, metres. */
    private static final double REACH_EPS_M = 1e-9;

    /** Relative speed increment for the slope of the power with speed, m/s per (1 + v). */
    private static final double SLOPE_STEP = 1e-4;

    /**
     * The shortest pause at a segment break, seconds: the two sides of a gap are never at one
     * instant.
     */
    public static final double MIN_PAUSE_S = Constants.DT;

    /** How a limit error names this operation. */
    private static final String OPERATION = "the virtual ride";

    /** Fixed-point iterations for the end speed of a step stopping at an input point. */
    private static final int CROSSING_ITERATIONS = 4;

    /** Input columns not carried over to the ride (recomputed, replaced, or tied to the recorded timing). */
    private static final PropertyKeys[] NOT_INTERPOLATED = {
        PropertyKeys.lat,
        PropertyKeys.lon,
        PropertyKeys.time,
        PropertyKeys.elapsed,
        PropertyKeys.dist,
        PropertyKeys.grade,
        PropertyKeys.bearing,
        PropertyKeys.speed,
        PropertyKeys.power,
        PropertyKeys.powerRecorded,
        PropertyKeys.heartRate,
        PropertyKeys.cadence
    };

    /** Location properties given to the providers besides dist, grade, bearing, speed and time. */
    private static final PropertyKeys[] LOCATION_KEYS = {
        PropertyKeys.lat,
        PropertyKeys.lon,
        PropertyKeys.ele,
        PropertyKeys.power,
        PropertyKeys.powerRecorded,
        PropertyKeys.temperature
    };

    private final PowerComputer powerComputer;
    private final MaxSpeedComputer maxSpeedComputer;
    private final Limits limits;

    /** With a new {@link PowerComputer} and {@link MaxSpeedComputer}, and the default limits. */
    public VirtualizeService() {
        this(new PowerComputer(), new MaxSpeedComputer());
    }

    /**
     * @param powerComputer the physics, not {@code null}
     * @param maxSpeedComputer computes speed limits when the path has none, not {@code null}
     */
    public VirtualizeService(PowerComputer powerComputer, MaxSpeedComputer maxSpeedComputer) {
        this(powerComputer, maxSpeedComputer, Limits.defaults());
    }

    /**
     * @param powerComputer the physics, not {@code null}
     * @param maxSpeedComputer computes speed limits when the path has none, not {@code null}
     * @param limits the most points and seconds a ride may have, not {@code null}
     */
    public VirtualizeService(PowerComputer powerComputer, MaxSpeedComputer maxSpeedComputer, Limits limits) {
        this.powerComputer = Objects.requireNonNull(powerComputer, "powerComputer");
        this.maxSpeedComputer = Objects.requireNonNull(maxSpeedComputer, "maxSpeedComputer");
        this.limits = Objects.requireNonNull(limits, "limits");
    }

    /** @return the limits */
    public Limits getLimits() {
        return limits;
    }

    /**
     * Rides the course and replaces its path's points with the ride (see the class comment). When the
     * path has no {@link PropertyKeys#speedMax} yet, {@link MaxSpeedComputer#computeMaxSpeeds} is run
     * first.
     *
     * @param course the course
     * @throws IllegalArgumentException when the path is empty
     * @throws IllegalStateException when a power provider returns NaN
     * @throws LimitExceededException when the ride would have more than {@link Limits#maxPoints()}
     *     points or last more than {@link Limits#maxDurationS()} (the path is then unchanged, except
     *     for the {@code speedMax} column computed first)
     */
    public void virtualizeTrack(Course course) {
        GPXPath path = course.getPath();
        int n = path.size();
        if (n == 0) {
            throw new IllegalArgumentException("cannot virtualize an empty path: " + path);
        }
        if (path.rawColumn(PropertyKeys.dist) == null || path.rawColumn(PropertyKeys.grade) == null) {
            path.computeArrays();
        }
        if (path.rawColumn(PropertyKeys.speedMax) == null) {
            maxSpeedComputer.computeMaxSpeeds(course);
        }
        Input in = new Input(path);
        Ride ride = simulate(course, in, path.getName());
        double[] power = computePowers(course, in, ride);
        write(course, path, in, ride, power);
    }

    /** The input path's columns, read once. */
    private static final class Input {
        final int n;
        final double[] dist;
        final double[] grade;
        final double[] bearing;
        final double[] speedMax;
        final double[][] location;
        final int[] segments;
        /** Recorded times (epoch seconds, NaN where missing), for the pauses at segment breaks. */
        final double[] time;

        Input(GPXPath path) {
            n = path.size();
            segments = new int[n];
            for (int i = 0; i < n; i++) {
                segments[i] = path.getSegment(i);
            }
            // travel distance: whatever the column says, nothing is ridden across a segment break
            double[] d = path.rawColumn(PropertyKeys.dist);
            dist = new double[n];
            for (int i = 1; i < n; i++) {
                dist[i] = dist[i - 1] + (segments[i] == segments[i - 1] ? d[i] - d[i - 1] : 0.0);
            }
            for (int i = 0; i < n; i++) {
                dist[i] += d[0];
            }
            time = column(path, PropertyKeys.time);
            grade = column(path, PropertyKeys.grade);
            bearing = column(path, PropertyKeys.bearing);
            speedMax = column(path, PropertyKeys.speedMax);
            location = new double[LOCATION_KEYS.length][];
            for (int k = 0; k < LOCATION_KEYS.length; k++) {
                double[] c = path.rawColumn(LOCATION_KEYS[k]);
                location[k] = c == null ? null : Arrays.copyOf(c, n);
            }
        }

        /** Whether point {@code i} starts a new segment (the ride pauses before it). */
        boolean isBreak(int i) {
            return i > 0 && segments[i] != segments[i - 1];
        }

        /**
         * The pause before point {@code i} (a segment start): the recorded time between the previous
         * segment's last point and this point when both are timed, at least {@link #MIN_PAUSE_S}.
         */
        double pauseS(int i) {
            double recorded = time[i] - time[i - 1];
            return recorded > MIN_PAUSE_S ? recorded : MIN_PAUSE_S;
        }

        private static double[] column(GPXPath path, PropertyKeys key) {
            double[] c = path.rawColumn(key);
            if (c == null) {
                double[] r = new double[path.size()];
                Arrays.fill(r, Double.NaN);
                return r;
            }
            return Arrays.copyOf(c, path.size());
        }
    }

    /** The ride: per output point its input segment, fraction, distance, elapsed time and speed. */
    private static final class Ride {
        int size;
        int[] seg;
        double[] coef;
        double[] dist;
        double[] elapsed;
        double[] speed;

        Ride(int capacity) {
            seg = new int[capacity];
            coef = new double[capacity];
            dist = new double[capacity];
            elapsed = new double[capacity];
            speed = new double[capacity];
        }

        void add(int s, double c, double x, double t, double v) {
            if (size == seg.length) {
                int cap = seg.length + (seg.length >> 1) + 16;
                seg = Arrays.copyOf(seg, cap);
                coef = Arrays.copyOf(coef, cap);
                dist = Arrays.copyOf(dist, cap);
                elapsed = Arrays.copyOf(elapsed, cap);
                speed = Arrays.copyOf(speed, cap);
            }
            seg[size] = s;
            coef[size] = c;
            dist[size] = x;
            elapsed[size] = t;
            speed[size] = v;
            size++;
        }
    }

    private Ride simulate(Course course, Input in, String name) {
        int n = in.n;
        double[] dist = in.dist;
        double[] speedMax = in.speedMax;
        double total = dist[n - 1] - dist[0];
        // a lower bound of the ride's size: every input point, and one step per speedMax · DT metres
        // (a missing cap does not bound the speed)
        double fastest = Constants.MINIMAL_SPEED;
        for (double v : speedMax) {
            if (v > fastest || Double.isNaN(v)) {
                fastest = Double.isNaN(v) ? Double.POSITIVE_INFINITY : v;
            }
        }
        double atLeast = n + (Double.isInfinite(fastest) ? 0 : total / (fastest * Constants.DT));
        limits.checkPoints(OPERATION, name, atLeast);
        int maxPoints = limits.maxPoints();
        double maxDurationS = limits.maxDurationS();
        Ride ride = new Ride((int) Math.min(maxPoints, n + Math.min(Integer.MAX_VALUE / 4, total / 5) + 16));
        double equivalentMass = powerComputer.getEquivalentMass(course);
        double startEpoch = GPXPath.toEpochSeconds(course.getStart());
        Point current = new Point();

        // the start: the cyclist's power capped at the provider's start power until its rule gives less
        PowerProvider cyclist = course.getCyclistPowerProvider();
        double startCapW = cyclist.getStartPowerW(course) * course.getBike().getEfficiency();
        boolean starting = startCapW < Double.POSITIVE_INFINITY;
        int seg = 0;
        double coef = 0;
        double x = dist[0];
        double t = 0;
        double v = Constants.MINIMAL_SPEED;
        double pausedS = 0;
        ride.add(0, 0, x, t, v);
        while (seg + 1 < n && !(dist[seg + 1] > x)) {
            seg++;
            if (in.isBreak(seg)) {
                // a segment break: stop, pause, start again from the next segment's first point
                double pause = in.pauseS(seg);
                t += pause;
                pausedS += pause;
                v = Constants.MINIMAL_SPEED;
                starting = startCapW < Double.POSITIVE_INFINITY;
            }
            ride.add(seg, 0, x, t, v);
        }
        long maxSteps = n + (long) Math.ceil(total / Constants.MINIMAL_SPEED) + 16;
        long steps = 0;
        while (seg < n - 1) {
            if (ride.size > maxPoints) {
                // the ride so far plus the input points still ahead
                throw new LimitExceededException(OPERATION, name, "points", ride.size + (n - 1 - seg), maxPoints);
            }
            if (t - pausedS > maxDurationS) {
                throw new LimitExceededException(OPERATION, name, "seconds", t - pausedS, maxDurationS);
            }
            if (++steps > maxSteps) {
                throw new IllegalStateException("virtual ride did not reach the end after " + steps + " steps");
            }
            fill(current, in, seg, coef, x, startEpoch, t, v);
            double next = dist[seg + 1];
            // the specification's power at the start of the step, and its slope with speed
            if (starting && !(cyclist.getPowerW(course, current) > startCapW)) {
                starting = false; // up to speed: from now on the provider's rule alone
            }
            double p1 = netPowerW(course, current, cyclist, starting, startCapW);
            double h = SLOPE_STEP * (1 + v);
            current.setSpeed(v + h);
            double slope = (netPowerW(course, current, cyclist, starting, startCapW) - p1) / h;
            // implicit trapezoid, linearised: the step's power is the mean of the start and end ones
            double sEnd = implicitEndSpeed(v, p1, slope, Constants.DT, equivalentMass);
            double dxTry = (v + sEnd) * Constants.DT / 2;
            boolean reached = x + dxTry >= next - REACH_EPS_M;
            double dxToNext;
            double dtToNext;
            double cap;
            if (reached) {
                dxToNext = next - x;
                double dtGuess = Constants.DT * dxToNext / dxTry;
                for (int k = 0; k < CROSSING_ITERATIONS; k++) {
                    sEnd = implicitEndSpeed(v, p1, slope, dtGuess, equivalentMass);
                    dtGuess = 2 * dxToNext / (v + sEnd);
                }
                double pSum = p1 + 0.5 * slope * (sEnd - v);
                dtToNext = powerComputer.getDt(pSum, equivalentMass, v, dxToNext, dtGuess);
                cap = speedMax[seg + 1];
            } else {
                double pSum = p1 + 0.5 * slope * (sEnd - v);
                double dx = powerComputer.getDx(pSum, equivalentMass, v, Constants.DT);
                dxToNext = dx;
                dtToNext = Constants.DT;
                coef = (x + dx - dist[seg]) / (next - dist[seg]);
                if (!(coef < 1)) {
                    coef = Math.nextDown(1.0);
                }
                cap = interpolate(speedMax, seg, coef);
            }
            double speedNew = dtToNext > 0 ? 2 * (dxToNext / dtToNext) - v : v;
            if (!(speedNew >= Constants.MINIMAL_SPEED)) {
                speedNew = Constants.MINIMAL_SPEED;
            }
            if (speedNew > cap) {
                speedNew = Math.max(cap, Constants.MINIMAL_SPEED);
            }
            dtToNext = 2 * dxToNext / (v + speedNew);
            t += dtToNext;
            v = speedNew;
            if (reached) {
                seg++;
                coef = 0;
                x = next;
                ride.add(seg, 0, x, t, v);
                while (seg + 1 < n && !(dist[seg + 1] > x)) {
                    seg++;
                    if (in.isBreak(seg)) {
                        double pause = in.pauseS(seg);
                        t += pause;
                        pausedS += pause;
                        v = Constants.MINIMAL_SPEED;
                        starting = startCapW < Double.POSITIVE_INFINITY;
                    }
                    ride.add(seg, 0, x, t, v);
                }
            } else {
                x += dxToNext;
                ride.add(seg, coef, x, t, v);
            }
        }
        return ride;
    }

    /**
     * The net power at a location: the resistances plus the cyclist's power at the wheel, the latter
     * at most {@code startCapW} while {@code starting}.
     */
    private double netPowerW(Course course, Point current, PowerProvider cyclist, boolean starting, double startCapW) {
        double cyclistW = cyclist.getPowerW(course, current);
        if (Double.isNaN(cyclistW)) {
            throw new IllegalStateException(cyclist.getClass().getName() + " returned NaN watts at " + current);
        }
        if (starting && cyclistW > startCapW) {
            cyclistW = startCapW;
        }
        return powerComputer.getNewPower(course, current, false) + cyclistW;
    }

    /**
     * The end speed s of a step of {@code dt} seconds by the trapezoid rule on kinetic energy with
     * the power linearised around the start speed v: {@code s² − v² = dt·(2·P1 + P'·(s − v))/M}, the
     * positive root of that quadratic, at least {@link Constants#MINIMAL_SPEED} (no real root: the
     * minimal speed).
     */
    static double implicitEndSpeed(double v, double p1, double slope, double dt, double equivalentMass) {
        double beta = dt * slope / equivalentMass;
        double gamma = v * v + dt * (2 * p1 - slope * v) / equivalentMass;
        double disc = beta * beta + 4 * gamma;
        if (!(disc > 0)) {
            return Constants.MINIMAL_SPEED;
        }
        double s = (beta + Math.sqrt(disc)) / 2;
        return s > Constants.MINIMAL_SPEED ? s : Constants.MINIMAL_SPEED;
    }

    /** Sets the provider-visible state of a location on segment {@code seg} at fraction {@code coef}. */
    private static void fill(Point p, Input in, int seg, double coef, double x, double startEpoch, double t, double v) {
        for (int k = 0; k < LOCATION_KEYS.length; k++) {
            double[] c = in.location[k];
            p.set(LOCATION_KEYS[k], c == null ? Double.NaN : interpolate(c, seg, coef));
        }
        p.setDist(x);
        p.setGrade(in.grade[seg]);
        p.setBearing(in.bearing[seg]);
        p.setSpeed(v);
        p.set(PropertyKeys.time, startEpoch + t);
        p.set(PropertyKeys.elapsed, t);
    }

    private static double interpolate(double[] c, int seg, double coef) {
        if (coef == 0) {
            return c[seg];
        }
        return c[seg] + (c[seg + 1] - c[seg]) * coef;
    }

    private double[] computePowers(Course course, Input in, Ride ride) {
        int m = ride.size;
        double[] power = new double[m];
        double equivalentMass = powerComputer.getEquivalentMass(course);
        double startEpoch = GPXPath.toEpochSeconds(course.getStart());
        Point p1 = new Point();
        Point p2 = new Point();
        for (int i = 0; i < m - 1; i++) {
            if (ride.seg[i + 1] != ride.seg[i] && in.isBreak(ride.seg[i + 1])) {
                power[i] = 0.0; // the pause at a segment break
                continue;
            }
            fill(p1, in, ride.seg[i], ride.coef[i], ride.dist[i], startEpoch, ride.elapsed[i], ride.speed[i]);
            p2.setSpeed(ride.speed[i + 1]);
            p2.set(PropertyKeys.elapsed, ride.elapsed[i + 1]);
            p2.set(PropertyKeys.time, startEpoch + ride.elapsed[i + 1]);
            power[i] = powerComputer.computeCyclistPower(course, equivalentMass, p1, p2);
        }
        // the last point repeats the previous value (the last one ridden, not a pause)
        power[m - 1] = 0.0;
        for (int i = m - 2; i >= 0; i--) {
            if (!(ride.seg[i + 1] != ride.seg[i] && in.isBreak(ride.seg[i + 1]))) {
                power[m - 1] = power[i];
                break;
            }
        }
        return power;
    }

    private static void write(Course course, GPXPath path, Input in, Ride ride, double[] power) {
        int m = ride.size;
        int n = in.n;
        Map<PropertyKeys, double[]> out = PathContent.newColumns();
        for (PropertyKeys key : PropertyKeys.values()) {
            if (contains(NOT_INTERPOLATED, key) && key != PropertyKeys.lat && key != PropertyKeys.lon) {
                continue;
            }
            double[] c = path.rawColumn(key);
            if (c == null) {
                continue;
            }
            out.put(key, interpolateAll(Arrays.copyOf(c, n), ride));
        }
        double[] recorded = path.rawColumn(PropertyKeys.powerRecorded);
        if (recorded == null) {
            recorded = path.rawColumn(PropertyKeys.power);
        }
        if (recorded != null) {
            out.put(PropertyKeys.powerRecorded, interpolateAll(Arrays.copyOf(recorded, n), ride));
        }
        double startEpoch = GPXPath.toEpochSeconds(course.getStart());
        double[] time = new double[m];
        for (int i = 0; i < m; i++) {
            time[i] = startEpoch + ride.elapsed[i];
        }
        out.put(PropertyKeys.time, time);
        out.put(PropertyKeys.elapsed, Arrays.copyOf(ride.elapsed, m));
        out.put(PropertyKeys.speed, Arrays.copyOf(ride.speed, m));
        out.put(PropertyKeys.power, power);
        int[] segments = new int[m];
        for (int i = 0; i < m; i++) {
            segments[i] = in.segments[ride.seg[i]];
        }
        PathContent.replace(path, m, out, segments);
    }

    private static double[] interpolateAll(double[] c, Ride ride) {
        int m = ride.size;
        double[] r = new double[m];
        for (int i = 0; i < m; i++) {
            r[i] = interpolate(c, ride.seg[i], ride.coef[i]);
        }
        return r;
    }

    private static boolean contains(PropertyKeys[] keys, PropertyKeys key) {
        for (PropertyKeys k : keys) {
            if (k == key) {
                return true;
            }
        }
        return false;
    }
}
