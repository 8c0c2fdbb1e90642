package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.power.aero.AeroPowerProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.Wind;

/**
 * The optimal speed v* of a course: the speed at which the four standard resistances (rolling,
 * wheel bearings, gravity, aerodynamic drag with the course's wind) absorb a given pedal power
 * P·η at a location's grade and bearing:
 *
 * <pre>
 * η·P = v·(m·g·(sin θ + Crr·cos θ)) + v·(91 + 8.7·v)/1000 + D(v),   θ = atan(grade)
 * D(v) = k·v³ in still air, k·λ·√l3·l1·v with wind (see {@link AeroPowerProvider})
 * </pre>
 *
 * <p>Solved directly per location (safeguarded Newton inside a bisection bracket, relative
 * precision 1e-12, a handful of iterations), instead of the original library's 526 000-entry table
 * rebuilt on every run; the last solution is remembered, since a ride asks several times per
 * segment. Built once per {@link Course}; thread-safe (the memo is an immutable object, a race only
 * costs a recomputation).
 */
public final class OptimalSpeeds {

    private static final double BEARINGS_LINEAR = 91 / 1000.0;
    private static final double BEARINGS_QUADRATIC = 8.7 / 1000.0;
    private static final double MAX_SPEED_MS = 10_000;

    private final Course course;
    private final double massKg;
    private final double crr;
    private final double efficiency;
    private Memo memo;

    OptimalSpeeds(Course course) {
        this.course = course;
        this.massKg = course.getCyclist().getMKg();
        this.crr = course.getBike().getCrr();
        this.efficiency = course.getBike().getEfficiency();
    }

    /**
     * @param location the location (its grade and bearing are used; NaN grade counts as flat)
     * @param pedalPowerW power at the pedals, watts
     * @return v*, m/s: the steady speed the resistances allow with {@code efficiency × pedalPowerW}
     *     at the wheel; 0 when the power is {@code <= 0} or NaN
     */
    public double getOptimalSpeedMs(Point location, double pedalPowerW) {
        double target = efficiency * pedalPowerW;
        if (!(target > 0)) {
            return 0.0;
        }
        double grade = location.getGrade();
        if (Double.isNaN(grade)) {
            grade = 0.0;
        }
        double k = course.getAeroProvider().getAeroCoef(course, location);
        Wind wind = course.getWindProvider().getWind(course, location);
        double bearing = wind.windSpeed() == 0 ? 0.0 : location.getBearing();
        Memo memo = this.memo;
        if (memo != null && memo.matches(grade, k, target, bearing, wind)) {
            return memo.vStar;
        }
        // sin(atan g) = g/√(1+g²), cos(atan g) = 1/√(1+g²)
        double secant = Math.sqrt(1 + grade * grade);
        double a = massKg * Constants.G * (grade + crr) / secant + BEARINGS_LINEAR;
        double vStar = wind.windSpeed() == 0 ? solveStill(a, k, target) : solveWind(a, k, target, bearing, wind);
        this.memo = new Memo(grade, k, target, bearing, wind, vStar);
        return vStar;
    }

    /**
     * The last solved location (successive calls of a ride are on the same segment). Immutable with
     * final fields, so a racy read sees either a complete memo or another one, never a torn one.
     */
    private static final class Memo {
        final double grade;
        final double k;
        final double target;
        final double bearing;
        final Wind wind;
        final double vStar;

        Memo(double grade, double k, double target, double bearing, Wind wind, double vStar) {
            this.grade = grade;
            this.k = k;
            this.target = target;
            this.bearing = bearing;
            this.wind = wind;
            this.vStar = vStar;
        }

        boolean matches(double grade, double k, double target, double bearing, Wind wind) {
            return this.grade == grade
                    && this.k == k
                    && this.target == target
                    && this.bearing == bearing
                    && (this.wind == wind || this.wind.equals(wind));
        }
    }

    /** Resistances minus target in still air: f(v) = a·v + b·v² + k·v³ − target (convex for v > 0). */
    private static double solveStill(double a, double k, double target) {
        double lo = 0;
        double hi = initialUpper(a, k, target);
        while (stillF(a, k, target, hi) < 0 && hi < MAX_SPEED_MS) {
            lo = hi;
            hi *= 2;
        }
        double v = hi;
        for (int iter = 0; iter < 100; iter++) {
            double f = stillF(a, k, target, v);
            if (f > 0) {
                hi = v;
            } else {
                lo = v;
            }
            double df = a + 2 * BEARINGS_QUADRATIC * v + 3 * k * v * v;
            double next = v - f / df;
            if (!(next > lo && next < hi)) {
                next = (lo + hi) / 2;
            }
            if (Math.abs(next - v) <= 1e-12 * (1 + v)) {
                return next;
            }
            v = next;
        }
        return v;
    }

    private static double stillF(double a, double k, double target, double v) {
        return v * (a + v * (BEARINGS_QUADRATIC + k * v)) - target;
    }

    /** A speed at which the resistances exceed the target (a starting point right of the root). */
    private static double initialUpper(double a, double k, double target) {
        if (a > 0) {
            // each term alone over-estimates v: f >= 0 at the smaller of the two
            double v0 = target / a;
            if (k > 0) {
                v0 = Math.min(v0, Math.cbrt(target / k));
            }
            return Math.max(v0, 1e-3);
        }
        if (k > 0) {
            double v0 = Math.cbrt(2 * target / k);
            if (a < 0) {
                v0 = Math.max(v0, Math.sqrt(-2 * a / k));
            }
            return Math.max(v0, 1e-3);
        }
        return 1.0;
    }

    private static double solveWind(double a, double k, double target, double bearing, Wind wind) {
        double lo = 0;
        double hi = Math.max(initialUpper(a, k, target), 2 * wind.windSpeed() + 1);
        while (windF(a, k, target, hi, bearing, wind) < 0 && hi < MAX_SPEED_MS) {
            lo = hi;
            hi *= 2;
        }
        double v = hi;
        for (int iter = 0; iter < 200; iter++) {
            double f = windF(a, k, target, v, bearing, wind);
            if (f > 0) {
                hi = v;
            } else {
                lo = v;
            }
            double h = 1e-6 * (1 + v);
            double df =
                    (windF(a, k, target, v + h, bearing, wind) - windF(a, k, target, v - h, bearing, wind)) / (2 * h);
            double next = v - f / df;
            if (!(next > lo && next < hi)) {
                next = (lo + hi) / 2;
            }
            if (Math.abs(next - v) <= 1e-12 * (1 + v)) {
                return next;
            }
            v = next;
        }
        return v;
    }

    private static double windF(double a, double k, double target, double v, double bearing, Wind wind) {
        double drag = -AeroPowerProvider.computePAirWithWind(k, v, bearing, wind.windSpeed(), wind.windDirection());
        return v * (a + BEARINGS_QUADRATIC * v) + drag - target;
    }
}
