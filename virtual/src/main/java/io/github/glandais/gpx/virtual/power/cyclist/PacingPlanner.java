package io.github.glandais.gpx.virtual.power.cyclist;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.io.fit.NormalizedPower;
import io.github.glandais.gpx.util.Checks;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.MaxSpeedComputer;
import io.github.glandais.gpx.virtual.PowerComputer;
import io.github.glandais.gpx.virtual.VirtualizeService;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import java.util.Objects;

/**
 * Pacing at equal normalized power: plans one pedal power per segment of a course's path so that the
 * ride is as fast as possible at the normalized power (NP) of the course's own rider, bounded by a
 * maximum power and by the path's speed limits.
 *
 * <p>The reference: the course is first ridden as it is (its cyclist provider, e.g. the constant
 * rider P*) by the engine, and its NP taken as the FIT session of the written ride carries it (the
 * power at every whole second as {@link GPXPerSecond} resamples it, then {@link NormalizedPower#of}:
 * 30 s rolling mean, fourth-power mean). That ridden NP, not P*, is the target: the constant rider's NP differs from P* (3·P* out of
 * a hairpin, 0 W on a fast descent), and the comparison a user makes is between the two written
 * rides.
 *
 * <p>The plan: segment i (from point i to i + 1, length Lᵢ) is ridden at a steady speed vᵢ, its pedal
 * power Pᵢ(v) = Rᵢ(v)/η where Rᵢ is the sum of the course's resistances at that segment's grade and
 * bearing (sampled from the course's providers through {@link PowerComputer#getNewPower} at three
 * speeds and interpolated as {@code R(v) = v·(a + b·v + c·v²)}, exact for rolling, bearings, gravity
 * and still-air drag), and {@code tᵢ = Lᵢ/vᵢ}. Minimising the time T = Σtᵢ at a fixed NP⁴ = Σtᵢ·Pᵢ⁴/T
 * is, with a Lagrange multiplier μ, minimising Σtᵢ·(1 + μ·Pᵢ⁴): every segment alone solves, in one
 * dimension, {@code dt/dP = −μ·d(t·P⁴)/dP}, i.e. {@code μ·P³·(4·v·P' − P) = 1} (P' = dP/dv), whose
 * root is unique (the left side increases with v) and is found by a safeguarded Newton iteration. A
 * segment's speed stays within (its coasting speed, min(its speed limit, the speed at the maximum
 * power)]: a descent faster than the limit is ridden at 0 W, a climb the rider would take above the
 * maximum power at that power. Then μ is found (Illinois root finding on log μ) such that the plan's
 * NP equals the target. Climbs get more than flats (about (11/3)^¼ ≈ 1.38 times as much when gravity
 * dominates), descents less.
 *
 * <p>Closing the loop: the plan is ridden by the engine (acceleration, braking, the 30 s rolling
 * mean all make the ridden NP differ a little from the plan's), and the plan's target is corrected by
 * a secant step until the ridden NP is within {@value #NP_TOLERANCE} (relative) of the reference, at
 * most {@value #MAX_RIDES} rides; the plan closest to the reference is kept. When even the maximum
 * power everywhere cannot reach the reference NP (a maximum below it), the rider rides at the
 * maximum.
 *
 * <p>Cost: per course one reference ride and usually two or three planned rides of the engine, and
 * per target a few dozen passes of arithmetic over the segments. Stateless and thread-safe.
 */
public final class PacingPlanner {

    /** Default maximum power as a multiple of the cyclist's P*: the constant rider's start cap. */
    public static final double DEFAULT_MAX_POWER_FACTOR = PowerProviderConstant.START_FACTOR;

    /** Relative tolerance on the ridden NP against the reference. */
    public static final double NP_TOLERANCE = 0.001;

    /** Most planned rides of the engine per course (besides the reference ride). */
    public static final int MAX_RIDES = 6;

    /** Relative tolerance of the plan's NP against its target (well below {@link #NP_TOLERANCE}). */
    private static final double PLAN_TOLERANCE = 1e-5;

    /** Speeds at which a segment's resistances are sampled, m/s. */
    private static final double[] SAMPLE_SPEEDS_MS = {2, 7, 14};

    private final VirtualizeService engine;
    private final MaxSpeedComputer maxSpeedComputer;
    private final PowerComputer powerComputer;
    private final double maxPowerW;

    /** With a default engine and the default maximum power. */
    public PacingPlanner() {
        this(new VirtualizeService(), Double.NaN);
    }

    /**
     * @param engine rides the reference and the plans, not {@code null}
     * @param maxPowerW the rider's maximum pedal power, watts, in (0, {@value Cyclist#MAX_POWER_W}];
     *     {@code NaN}: {@value #DEFAULT_MAX_POWER_FACTOR} × the course cyclist's {@link
     *     Cyclist#powerW()}
     * @throws IllegalArgumentException when {@code maxPowerW} is neither NaN nor in range
     */
    public PacingPlanner(VirtualizeService engine, double maxPowerW) {
        this.engine = Objects.requireNonNull(engine, "engine");
        if (!Double.isNaN(maxPowerW)) {
            Checks.check(
                    maxPowerW > 0 && maxPowerW <= Cyclist.MAX_POWER_W,
                    "maxPowerW",
                    "in (0, " + Cyclist.MAX_POWER_W + "] or NaN",
                    maxPowerW);
        }
        this.maxPowerW = maxPowerW;
        this.maxSpeedComputer = new MaxSpeedComputer();
        this.powerComputer = new PowerComputer();
    }

    /** @return the maximum power given, watts, NaN for the default */
    public double getMaxPowerW() {
        return maxPowerW;
    }

    /**
     * @param course a course
     * @return the maximum power for it, watts at the pedals
     */
    public double maxPowerW(Course course) {
        return Double.isNaN(maxPowerW)
                ? DEFAULT_MAX_POWER_FACTOR * course.getCyclist().getPowerW()
                : maxPowerW;
    }

    /**
     * The result of planning a course.
     *
     * @param provider the paced rider, one power per segment of the path
     * @param referenceNpW the NP of the course's own rider as ridden, watts (its time-weighted mean
     *     power when the ride is shorter than the 30 s window; NaN when it has no power)
     * @param referenceTimeS that ride's duration, seconds
     * @param npW the NP of the paced ride as ridden, watts (same rule)
     * @param timeS the paced ride's duration, seconds
     * @param maxPowerW the maximum power the plan obeys, watts
     * @param rides how many planned rides the engine made
     */
    public record Plan(
            PowerProviderPaced provider,
            double referenceNpW,
            double referenceTimeS,
            double npW,
            double timeS,
            double maxPowerW,
            int rides) {

        /** @throws NullPointerException when {@code provider} is null */
        public Plan {
            Objects.requireNonNull(provider, "provider");
        }

        /** @return the time saved against the reference, as a fraction of its time (NaN for a 0 s ride) */
        public double savingRatio() {
            return referenceTimeS > 0 ? 1 - timeS / referenceTimeS : Double.NaN;
        }
    }

    /**
     * Plans the course (see the class comment). When its path has no distances or speed limits yet,
     * they are computed first ({@link GPXPath#computeArrays}, {@link
     * MaxSpeedComputer#computeMaxSpeeds}), as {@link VirtualizeService#virtualizeTrack} would; the path
     * is otherwise unchanged (the trial rides ride copies).
     *
     * @param course the course, its path not empty
     * @return the plan
     * @throws IllegalArgumentException when the path is empty
     * @throws io.github.glandais.gpx.data.LimitExceededException when a trial ride passes the engine's
     *     limits
     */
    public Plan plan(Course course) {
        return plan(course, false);
    }

    /**
     * {@link #plan} and the ride: the course's path is replaced by the paced ride, exactly as {@link
     * VirtualizeService#virtualizeTrack} of the course with {@link Plan#provider()} would replace it
     * (it is that ride, made while planning, not ridden again).
     *
     * @param course the course, its path not empty (replaced by the ride)
     * @return the plan
     * @throws IllegalArgumentException when the path is empty
     * @throws io.github.glandais.gpx.data.LimitExceededException when a ride passes the engine's limits
     *     (the path is then unchanged, except for distances and speed limits computed first)
     */
    public Plan ride(Course course) {
        return plan(course, true);
    }

    private Plan plan(Course course, boolean adopt) {
        GPXPath path = course.getPath();
        int n = path.size();
        if (n == 0) {
            throw new IllegalArgumentException("cannot pace an empty path: " + path);
        }
        if (path.rawColumn(PropertyKeys.dist) == null || path.rawColumn(PropertyKeys.grade) == null) {
            path.computeArrays();
        }
        if (path.rawColumn(PropertyKeys.speedMax) == null) {
            maxSpeedComputer.computeMaxSpeeds(course);
        }
        double maxW = maxPowerW(course);
        Ridden reference = ride(course, course.getCyclistPowerProvider());
        double targetW = reference.metricW();
        Segments segments = new Segments(course, powerComputer, maxW);
        if (!(targetW > 0) || !(maxW > 0) || segments.count == 0) {
            double p = targetW > 0 ? Math.min(targetW, maxW) : 0.0;
            PowerProviderPaced flat =
                    new PowerProviderPaced(new double[] {path.get(PropertyKeys.dist, 0)}, new double[] {p});
            Ridden r = ride(course, flat);
            if (adopt) {
                replaceContent(path, r.ride);
            }
            return new Plan(flat, targetW, reference.timeS, r.metricW(), r.timeS, maxW, 1);
        }
        double aim = targetW;
        double prevAim = Double.NaN;
        double prevGot = Double.NaN;
        PowerProviderPaced best = null;
        Ridden bestRide = null;
        int rides = 0;
        while (rides < MAX_RIDES) {
            boolean saturated = segments.solve(aim);
            PowerProviderPaced provider = segments.provider();
            Ridden r = ride(course, provider);
            rides++;
            double got = r.metricW();
            if (best == null || Math.abs(got - targetW) < Math.abs(bestRide.metricW() - targetW)) {
                best = provider;
                bestRide = r;
            }
            if (!(Math.abs(got / targetW - 1) > NP_TOLERANCE) || (saturated && got < targetW)) {
                break;
            }
            double next = aim * targetW / got;
            if (!Double.isNaN(prevAim) && got != prevGot) {
                double secant = aim + (targetW - got) * (aim - prevAim) / (got - prevGot);
                if (secant > 0.5 * next && secant < 2 * next) {
                    next = secant;
                }
            }
            prevAim = aim;
            prevGot = got;
            aim = next;
        }
        if (adopt) {
            replaceContent(path, bestRide.ride);
        }
        return new Plan(best, targetW, reference.timeS, bestRide.metricW(), bestRide.timeS, maxW, rides);
    }

    /** Gives {@code path} the content of {@code ride} (columns, segments, derived flags). */
    private static void replaceContent(GPXPath path, GPXPath ride) {
        int m = ride.size();
        path.retain(new boolean[path.size()]);
        for (int i = 0; i < m; i++) {
            path.addPoint(ride.get(PropertyKeys.lat, i), ride.get(PropertyKeys.lon, i));
        }
        for (PropertyKeys key : PropertyKeys.values()) {
            if (key == PropertyKeys.lat || key == PropertyKeys.lon) {
                continue;
            }
            if (ride.hasColumn(key) && !ride.isDerived(key)) {
                path.setValues(key, ride.values(key));
            } else if (path.hasColumn(key)) {
                path.clear(key);
            }
        }
        for (int i = 0; i < m; i++) {
            path.setSegment(i, ride.getSegment(i));
        }
        path.computeArrays();
    }

    /** A trial ride's figures, and the ride (the engine's output). */
    private record Ridden(double npW, double avgW, double timeS, GPXPath ride) {
        double metricW() {
            return Double.isNaN(npW) ? avgW : npW;
        }
    }

    private Ridden ride(Course course, PowerProvider provider) {
        GPXPath copy = course.getPath().copy();
        Course trial = course.withPath(copy, course.getStart()).withCyclistPowerProvider(provider);
        engine.virtualizeTrack(trial);
        return measure(copy);
    }

    /**
     * The NP and duration of an engine ride as the written FIT will carry them: the power at every
     * whole second (linear in time between the ride's points, the first and last points themselves
     * kept, as {@link GPXPerSecond} resamples before writing), then {@link NormalizedPower#of}.
     */
    static Ridden measure(GPXPath ride) {
        int n = ride.size();
        double[] t = ride.rawColumn(PropertyKeys.time);
        double[] p = ride.rawColumn(PropertyKeys.power);
        double t0 = t[0];
        double tn = t[n - 1];
        double time = tn - t0;
        double avg = time > 0 ? ride.getAverage(0, time, PropertyKeys.power) : Double.NaN;
        long first = (long) Math.ceil(t0);
        long last = (long) Math.floor(tn);
        int size = (int) Math.max(0, last - first + 1) + (first != t0 ? 1 : 0) + (last != tn && tn > t0 ? 1 : 0);
        double[] gt = new double[size];
        double[] gp = new double[size];
        int[] gs = new int[size];
        int k = 0;
        if (first != t0) {
            gt[k] = t0;
            gp[k] = p[0];
            gs[k] = ride.getSegment(0);
            k++;
        }
        int j = 0;
        for (long s = first; s <= last; s++) {
            while (j + 1 < n && t[j + 1] <= s) {
                j++;
            }
            double w = p[j];
            if (t[j] != s && j + 1 < n && t[j + 1] > t[j]) {
                w += (p[j + 1] - p[j]) * (s - t[j]) / (t[j + 1] - t[j]);
            }
            gt[k] = s;
            gp[k] = w;
            gs[k] = ride.getSegment(j);
            k++;
        }
        if (k < size) {
            gt[k] = tn;
            gp[k] = p[n - 1];
            gs[k] = ride.getSegment(n - 1);
        }
        double np = NormalizedPower.of(gt, gp, null, gs);
        return new Ridden(np, avg, time, ride);
    }

    /**
     * The segments' resistance models and the per-segment solution for a multiplier. Primitive
     * arrays; the speeds of the last solution warm-start the next.
     */
    private static final class Segments {
        final int count;
        final double[] start;
        final double[] length;
        final double[] a;
        final double[] b;
        final double[] c;
        final double[] vLow;
        final double[] vHigh;
        final double[] speed;
        final double[] power;
        final double efficiency;
        final double maxW;
        /** Q / target of the last solution, 0 before the first. */
        double lastRatio;

        Segments(Course course, PowerComputer powerComputer, double maxW) {
            GPXPath path = course.getPath();
            int n = path.size();
            count = Math.max(0, n - 1);
            start = new double[count];
            length = new double[count];
            a = new double[count];
            b = new double[count];
            c = new double[count];
            vLow = new double[count];
            vHigh = new double[count];
            speed = new double[count];
            power = new double[count];
            efficiency = course.getBike().getEfficiency();
            this.maxW = maxW;
            double[] dist = path.rawColumn(PropertyKeys.dist);
            double[] grade = path.rawColumn(PropertyKeys.grade);
            double[] bearing = path.rawColumn(PropertyKeys.bearing);
            double[] speedMax = path.rawColumn(PropertyKeys.speedMax);
            double cyclistMax = course.getCyclist().getMaxSpeedMs();
            double startEpoch = GPXPath.toEpochSeconds(course.getStart());
            Point p = new Point();
            double[] r = new double[SAMPLE_SPEEDS_MS.length];
            for (int i = 0; i < count; i++) {
                start[i] = dist[i];
                length[i] = Math.max(0, dist[i + 1] - dist[i]);
                p.set(PropertyKeys.lat, path.get(PropertyKeys.lat, i));
                p.set(PropertyKeys.lon, path.get(PropertyKeys.lon, i));
                p.set(PropertyKeys.ele, path.get(PropertyKeys.ele, i));
                p.set(PropertyKeys.time, startEpoch);
                p.set(PropertyKeys.elapsed, 0);
                p.setDist(dist[i]);
                p.setGrade(grade == null || Double.isNaN(grade[i]) ? 0 : grade[i]);
                p.setBearing(bearing == null || Double.isNaN(bearing[i]) ? 0 : bearing[i]);
                for (int k = 0; k < r.length; k++) {
                    p.setSpeed(SAMPLE_SPEEDS_MS[k]);
                    // R(v)/v, the resistive force
                    r[k] = -powerComputer.getNewPower(course, p, false) / SAMPLE_SPEEDS_MS[k];
                }
                fitQuadratic(r, i);
                double cap = Math.min(limit(speedMax, i, cyclistMax), limit(speedMax, i + 1, cyclistMax));
                cap = Math.max(cap, Constants.MINIMAL_SPEED);
                double v0 = coastingSpeed(i);
                double vMax = speedAtPower(i, maxW, cap);
                vLow[i] = Math.min(v0, cap);
                vHigh[i] = Math.max(vLow[i], Math.min(cap, vMax));
                speed[i] = vHigh[i];
            }
        }

        private static double limit(double[] speedMax, int i, double fallback) {
            double v = speedMax == null ? Double.NaN : speedMax[i];
            return v > 0 ? Math.min(v, fallback) : fallback;
        }

        /** R(v)/v = a + b·v + c·v² through the three samples (Lagrange, then monomial coefficients). */
        private void fitQuadratic(double[] f, int i) {
            double x0 = SAMPLE_SPEEDS_MS[0];
            double x1 = SAMPLE_SPEEDS_MS[1];
            double x2 = SAMPLE_SPEEDS_MS[2];
            double d0 = f[0] / ((x0 - x1) * (x0 - x2));
            double d1 = f[1] / ((x1 - x0) * (x1 - x2));
            double d2 = f[2] / ((x2 - x0) * (x2 - x1));
            c[i] = d0 + d1 + d2;
            b[i] = -(d0 * (x1 + x2) + d1 * (x0 + x2) + d2 * (x0 + x1));
            a[i] = d0 * x1 * x2 + d1 * x0 * x2 + d2 * x0 * x1;
        }

        /** Resistive power at the wheel, W. */
        double resistance(int i, double v) {
            return v * (a[i] + v * (b[i] + v * c[i]));
        }

        double resistanceSlope(int i, double v) {
            return a[i] + v * (2 * b[i] + 3 * v * c[i]);
        }

        double resistanceCurvature(int i, double v) {
            return 2 * b[i] + 6 * c[i] * v;
        }

        /** Speed where the resistances vanish (coasting on a descent), 0 when they never do for v > 0. */
        double coastingSpeed(int i) {
            if (!(a[i] < 0)) {
                return 0;
            }
            // largest root of a + b·v + c·v² (c, b >= 0 for the standard resistances)
            double bb = b[i];
            double cc = c[i];
            if (!(cc > 0)) {
                return bb > 0 ? -a[i] / bb : Double.POSITIVE_INFINITY;
            }
            double disc = bb * bb - 4 * cc * a[i];
            return (-bb + Math.sqrt(disc)) / (2 * cc);
        }

        /** The steady speed at pedal power {@code w}, at most {@code cap}. */
        double speedAtPower(int i, double w, double cap) {
            double target = efficiency * w;
            double lo = coastingSpeed(i);
            if (!(lo < cap) || resistance(i, cap) <= target) {
                return cap;
            }
            double hi = cap;
            double v = hi;
            for (int iter = 0; iter < 100; iter++) {
                double f = resistance(i, v) - target;
                if (f > 0) {
                    hi = v;
                } else {
                    lo = v;
                }
                double df = resistanceSlope(i, v);
                double next = df > 0 ? v - f / df : Double.NaN;
                if (!(next > lo && next < hi)) {
                    next = (lo + hi) / 2;
                }
                if (Math.abs(next - v) <= 1e-10 * (1 + v)) {
                    return next;
                }
                v = next;
            }
            return v;
        }

        /**
         * G(v) = (P/Q)³·4·v·P'/Q − (P/Q)⁴ − 1, zero at segment's optimum for μ = Q⁻⁴, and its slope.
         */
        private double g(int i, double v, double q) {
            double pw = Math.max(0, resistance(i, v)) / efficiency;
            double dp = resistanceSlope(i, v) / efficiency;
            double u = pw / q;
            double u3 = u * u * u;
            return 4 * u3 * v * dp / q - u3 * u - 1;
        }

        private double gSlope(int i, double v, double q) {
            double pw = Math.max(0, resistance(i, v)) / efficiency;
            double dp = resistanceSlope(i, v) / efficiency;
            double ddp = resistanceCurvature(i, v) / efficiency;
            double q4 = q * q * q * q;
            return 4 * pw * pw * v * (3 * dp * dp + pw * ddp) / q4;
        }

        /** Per segment the optimal speed for μ = Q⁻⁴; returns the plan's NP, W. */
        double solveFor(double q) {
            double time = 0;
            double fourth = 0;
            for (int i = 0; i < count; i++) {
                double lo = vLow[i];
                double hi = vHigh[i];
                double v;
                if (!(hi > lo) || g(i, hi, q) <= 0) {
                    v = hi;
                } else {
                    v = speed[i];
                    if (!(v > lo && v < hi)) {
                        v = (lo + hi) / 2;
                    }
                    for (int iter = 0; iter < 100; iter++) {
                        double f = g(i, v, q);
                        if (f > 0) {
                            hi = v;
                        } else {
                            lo = v;
                        }
                        double df = gSlope(i, v, q);
                        double next = df > 0 ? v - f / df : Double.NaN;
                        if (!(next > lo && next < hi)) {
                            next = (lo + hi) / 2;
                        }
                        if (Math.abs(next - v) <= 1e-8 * (1 + v)) {
                            v = next;
                            break;
                        }
                        v = next;
                    }
                }
                speed[i] = v;
                double pw = Math.min(maxW, Math.max(0, resistance(i, v)) / efficiency);
                power[i] = pw;
                double t = length[i] / v;
                time += t;
                double p2 = pw * pw;
                fourth += t * p2 * p2;
            }
            return time > 0 ? Math.sqrt(Math.sqrt(fourth / time)) : 0.0;
        }

        /**
         * Finds μ whose plan has the NP {@code targetW} (Illinois on log Q).
         *
         * @return whether the plan is saturated (even the fastest plan within the limits falls short)
         */
        boolean solve(double targetW) {
            double qLo;
            double fLo;
            double qHi;
            double fHi;
            if (lastRatio > 0) {
                // the previous solution scaled to this target: a narrow bracket around it
                double q0 = lastRatio * targetW;
                qLo = q0 / 1.01;
                fLo = Math.log(solveFor(qLo) / targetW);
                int grow = 0;
                while (fLo > 0 && grow++ < 30) {
                    qLo /= 1.5;
                    fLo = Math.log(solveFor(qLo) / targetW);
                }
                qHi = q0 * 1.01;
            } else {
                // P <= (1/3)^(1/4)·Q on every segment (about 0.55·Q on the flat, 0.76·Q uphill), so the
                // plan's NP at Q = target is below the target, and usually above it at Q = 2·target
                qLo = targetW;
                fLo = Math.log(solveFor(qLo) / targetW);
                qHi = 2 * targetW;
            }
            fHi = Math.log(solveFor(qHi) / targetW);
            int grow = 0;
            while (fHi < 0 && grow++ < 30) {
                qLo = qHi;
                fLo = fHi;
                qHi *= 2;
                fHi = Math.log(solveFor(qHi) / targetW);
            }
            if (fHi < 0) {
                return true;
            }
            double xLo = Math.log(qLo);
            double xHi = Math.log(qHi);
            int side = 0;
            for (int iter = 0; iter < 100; iter++) {
                double x = (xLo * fHi - xHi * fLo) / (fHi - fLo);
                if (!(x > xLo && x < xHi)) {
                    x = (xLo + xHi) / 2;
                }
                double f = Math.log(solveFor(Math.exp(x)) / targetW);
                if (Math.abs(f) < PLAN_TOLERANCE || xHi - xLo < 1e-12) {
                    lastRatio = Math.exp(x) / targetW;
                    return false;
                }
                if (f > 0) {
                    xHi = x;
                    fHi = f;
                    if (side == 1) {
                        fLo /= 2;
                    }
                    side = 1;
                } else {
                    xLo = x;
                    fLo = f;
                    if (side == -1) {
                        fHi /= 2;
                    }
                    side = -1;
                }
            }
            return false;
        }

        PowerProviderPaced provider() {
            return new PowerProviderPaced(start, power);
        }
    }
}
