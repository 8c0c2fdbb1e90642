package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * The physics of the virtual ride: power balance, equivalent mass, and the kinetic-energy relation
 * between power, speed, distance and time. Stateless and thread-safe.
 *
 * <p>Units: power W, mass kg, speed m/s, distance m, time s.
 */
public final class PowerComputer {

    /** Maximum bisection iterations of {@link #getDt} (the tolerance is reached long before). */
    private static final int MAX_BISECTIONS = 200;

    /** A stateless computer. */
    public PowerComputer() {}

    /**
     * The power balance at a location: the sum of the course's resistance providers (negative) and,
     * when asked, the cyclist's power at the wheel.
     *
     * @param course the course
     * @param current the location, with its speed
     * @param withCyclist whether to add the course's cyclist power provider
     * @return the net power at the wheel, watts (finite for finite speed, grade and bearing)
     * @throws IllegalStateException when a provider returns NaN (a provider bug or an unset speed)
     */
    public double getNewPower(Course course, Point current, boolean withCyclist) {
        double pSum = 0;
        for (PowerProvider provider : course.powerProviderArray()) {
            pSum += checked(provider, provider.getPowerW(course, current), current);
        }
        if (withCyclist) {
            PowerProvider cyclist = course.getCyclistPowerProvider();
            pSum += checked(cyclist, cyclist.getPowerW(course, current), current);
        }
        return pSum;
    }

    private static double checked(PowerProvider provider, double w, Point location) {
        if (Double.isNaN(w)) {
            throw new IllegalStateException(provider.getClass().getName() + " returned NaN watts at " + location);
        }
        return w;
    }

    /**
     * The equivalent mass {@code M_eq = m + (I_front + I_rear) / r²}, the mass whose translational
     * kinetic energy equals the rider's plus the wheels' rotational energy.
     *
     * @param course the course
     * @return M_eq, kg
     */
    public double getEquivalentMass(Course course) {
        double mKg = course.getCyclist().getMKg();
        double inertiaFront = course.getBike().getInertiaFront();
        double inertiaRear = course.getBike().getInertiaRear();
        double wheelRadius = course.getBike().getWheelRadius();
        double inertia = inertiaFront + inertiaRear;
        return mKg + (inertia / (wheelRadius * wheelRadius));
    }

    /**
     * The speed after {@code dt} seconds of constant net power:
     * {@code max(√(2·dt·P/M_eq + v²), MINIMAL_SPEED)}. A negative (or NaN) radicand, i.e. the power
     * would stop the rider within dt, gives {@link Constants#MINIMAL_SPEED}, never NaN.
     *
     * @param pSum net power, watts
     * @param equivalentMass M_eq, kg
     * @param currentSpeed speed at the start, m/s
     * @param dt duration, seconds
     * @return the new speed, m/s, {@code >= MINIMAL_SPEED}
     */
    public double getNewSpeed(double pSum, double equivalentMass, double currentSpeed, double dt) {
        double radicand = dt * pSum / (0.5 * equivalentMass) + currentSpeed * currentSpeed;
        double newSpeed = radicand > 0 ? Math.sqrt(radicand) : 0.0;
        return Math.max(newSpeed, Constants.MINIMAL_SPEED);
    }

    /**
     * The distance covered in {@code dt} seconds of constant net power, by the trapezoid rule:
     * {@code (v_new + v)·dt/2} with {@code v_new} from {@link #getNewSpeed}.
     *
     * @param pSum net power, watts
     * @param equivalentMass M_eq, kg
     * @param currentSpeed speed at the start, m/s
     * @param dt duration, seconds, {@code >= 0}
     * @return the distance, metres
     */
    public double getDx(double pSum, double equivalentMass, double currentSpeed, double dt) {
        double newSpeed = getNewSpeed(pSum, equivalentMass, currentSpeed, dt);
        return (newSpeed + currentSpeed) * dt / 2;
    }

    /**
     * The inverse of {@link #getDx}: the time needed to cover {@code dx} metres, by bisection to a
     * distance tolerance of {@code dx/10⁷}. When the power decelerates the rider so hard that {@code
     * getDx} is not monotonic in dt (the speed falls below a third of the initial speed), the first
     * time at which dx is reached is returned.
     *
     * @param pSum net power, watts
     * @param equivalentMass M_eq, kg
     * @param currentSpeed speed at the start, m/s, finite and {@code >= 0}
     * @param dx distance, metres ({@code <= 0} or NaN gives 0)
     * @return the duration, seconds, {@code >= 0}, never NaN
     */
    public double getDt(double pSum, double equivalentMass, double currentSpeed, double dx) {
        if (!(dx > 0)) {
            return 0.0;
        }
        double lo = 0;
        double hi = Constants.DT;
        int grow = 0;
        while (getDx(pSum, equivalentMass, currentSpeed, hi) < dx && grow++ < 64) {
            lo = hi;
            hi *= 2;
        }
        if (pSum < 0) {
            // dx(dt) peaks where the new speed is v/3 (if that is above the minimal speed)
            double v = currentSpeed;
            if (v / 3 > Constants.MINIMAL_SPEED) {
                double dtPeak = -4 * v * v * equivalentMass / (9 * pSum);
                if (dtPeak < hi && getDx(pSum, equivalentMass, currentSpeed, dtPeak) >= dx) {
                    lo = 0;
                    hi = dtPeak;
                }
            }
        }
        return bisect(pSum, equivalentMass, currentSpeed, dx, lo, hi);
    }

    /**
     * {@link #getDt(double, double, double, double)} with a first guess of the duration: when the
     * guess is within 0.01 % the bisection starts from that narrow bracket (about 11 halvings instead
     * of 25), otherwise from the full one. Same result within the same tolerance.
     *
     * @param pSum net power, watts
     * @param equivalentMass M_eq, kg
     * @param currentSpeed speed at the start, m/s
     * @param dx distance, metres
     * @param dtGuess a guess of the duration, seconds (NaN or {@code <= 0}: no guess)
     * @return the duration, seconds, {@code >= 0}, never NaN
     */
    public double getDt(double pSum, double equivalentMass, double currentSpeed, double dx, double dtGuess) {
        if (!(dx > 0)) {
            return 0.0;
        }
        if (dtGuess > 0 && dtGuess < Double.POSITIVE_INFINITY) {
            double lo = dtGuess * (1 - 1e-4);
            double hi = dtGuess * (1 + 1e-4);
            boolean monotonic = pSum >= 0
                    || currentSpeed / 3 <= Constants.MINIMAL_SPEED
                    || hi < -4 * currentSpeed * currentSpeed * equivalentMass / (9 * pSum);
            if (monotonic
                    && getDx(pSum, equivalentMass, currentSpeed, lo) < dx
                    && getDx(pSum, equivalentMass, currentSpeed, hi) >= dx) {
                return bisect(pSum, equivalentMass, currentSpeed, dx, lo, hi);
            }
        }
        return getDt(pSum, equivalentMass, currentSpeed, dx);
    }

    private double bisect(double pSum, double equivalentMass, double currentSpeed, double dx, double lo, double hi) {
        double tolerance = dx / 1e7;
        for (int iter = 0; iter < MAX_BISECTIONS; iter++) {
            double mid = (lo + hi) / 2;
            double d = getDx(pSum, equivalentMass, currentSpeed, mid);
            if (Math.abs(d - dx) <= tolerance) {
                return mid;
            }
            if (d < dx) {
                lo = mid;
            } else {
                hi = mid;
            }
            if (!(hi - lo > 0)) {
                break;
            }
        }
        return (lo + hi) / 2;
    }

    /**
     * The power that changes the kinetic energy: {@code ½·M_eq·(s2² − s1²)/dt}.
     *
     * @param equivalentMass M_eq, kg
     * @param s1 speed at the start, m/s
     * @param s2 speed at the end, m/s
     * @param dt duration, seconds, {@code > 0}
     * @return the power, watts
     */
    public double getTotPower(double equivalentMass, double s1, double s2, double dt) {
        return 0.5 * equivalentMass * (s2 * s2 - s1 * s1) / dt;
    }

    /**
     * The cyclist's pedal power between two consecutive points of a ride:
     * {@code max(0, ½·M_eq·(s2² − s1²)/dt − R) / η}, where R is the sum of the resistances at {@code
     * p1}'s location averaged over the step's two speeds, {@code (R(p1, s1) + R(p1, s2))/2}, the
     * same average {@link VirtualizeService} integrates (with {@code s1 = s2} this is the
     * specification's {@code getNewPower(course, p1, false)}). When the points have the same time
     * (dt ≤ 0: duplicated input points) the kinetic term is taken as 0.
     *
     * @param course the course
     * @param equivalentMass M_eq, kg
     * @param p1 the first point (speed, grade, bearing, elapsed time); left unchanged
     * @param p2 the next point (speed, elapsed time)
     * @return the pedal power, watts, {@code >= 0}, never NaN
     */
    public double computeCyclistPower(Course course, double equivalentMass, Point p1, Point p2) {
        double s1 = p1.getSpeed();
        double s2 = p2.getSpeed();
        double power = getNewPower(course, p1, false);
        if (s2 != s1) {
            p1.setSpeed(s2);
            try {
                power = 0.5 * (power + getNewPower(course, p1, false));
            } finally {
                p1.setSpeed(s1);
            }
        }
        double dt = p2.getElapsedSeconds() - p1.getElapsedSeconds();
        if (Double.isNaN(dt)) {
            dt = p2.getEpochSeconds() - p1.getEpochSeconds();
        }
        double totPower = dt > 0 ? getTotPower(equivalentMass, s1, s2, dt) : 0.0;
        double cyclistPower = totPower - power;
        if (!(cyclistPower > 0)) {
            return 0.0;
        }
        return cyclistPower / course.getBike().getEfficiency();
    }
}
