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
 * rebuilt on every run. Built once per {@link Course}; stateless and thread-safe.
 */
public final class OptimalSpeeds {

    private static final double BEARINGS_LINEAR = 91 / 1000.0;
    private static final double BEARINGS_QUADRATIC = 8.7 / 1000.0;
    private static final double MAX_SPEED_MS = 10_000;

    private final Course course;
    private final double massKg;
    private final double crr;
    private final double efficiency;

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
        double theta = Double.isNaN(grade) ? 0.0 : Math.atan(grade);
        double a = massKg * Constants.G * (Math.sin(theta) + crr * Math.cos(theta)) + BEARINGS_LINEAR;
        double k = course.getAeroProvider().getAeroCoef(course, location);
        Wind wind = course.getWindProvider().getWind(course, location);
        if (wind.windSpeed() == 0) {
            return solveStill(a, k, target);
        }
        return solveWind(a, k, target, location.getBearing(), wind);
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

    private static double initialUpper(double a, double k, double target) {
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
            double df = (windF(a, k, target, v + h, bearing, wind) - windF(a, k, target, v - h, bearing, wind)) / (2 * h);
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
