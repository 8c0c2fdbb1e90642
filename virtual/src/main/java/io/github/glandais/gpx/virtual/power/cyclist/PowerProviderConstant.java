package io.github.glandais.gpx.virtual.power.cyclist;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.util.Checks;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.OptimalSpeeds;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * A rider holding an optimal power P* (the cyclist's {@link
 * io.github.glandais.gpx.virtual.Cyclist#powerW()} unless given here), modulated by the course's
 * optimal speed v* ({@link OptimalSpeeds}: the speed at which the resistances absorb P* at this
 * grade and bearing). With r = v / v*:
 *
 * <ul>
 *   <li>0.95 ≤ r ≤ 1.05: P*;
 *   <li>r &lt; 0.95: rising linearly to 3·P* at standstill, {@code P*·(3 − 2·r/0.95)} (pushing out of
 *       a hairpin or onto a steeper ramp);
 *   <li>r &gt; 1.05: falling linearly to 0 at 2.1·v*, {@code P*·(2.1 − r)/1.05} (coasting when the
 *       descent goes faster than the power could);
 * </ul>
 *
 * multiplied by the bike's drivetrain efficiency, since providers return power at the wheel. On a
 * constant grade the ride settles exactly at v*, i.e. where {@code η·P*} equals the resistances.
 *
 * <p>The start of a ride is ridden at most at {@value #START_FACTOR}·P* ({@link #getStartPowerW}):
 * from standstill the rule would give 3·P*, a sprint no rider opens a ride with; the cap holds until
 * the speed reaches about 0.71·v*, where the rule itself gives 1.5·P*.
 */
public final class PowerProviderConstant implements PowerProvider {

    /** Lower edge of the constant band, as a fraction of v*. */
    public static final double BAND_LOW = 0.95;
    /** Upper edge of the constant band, as a fraction of v*. */
    public static final double BAND_HIGH = 1.05;
    /** Power at standstill, as a multiple of P*. */
    public static final double STANDSTILL_FACTOR = 3.0;
    /** Speed, as a fraction of v*, at which the power reaches 0. */
    public static final double COAST_RATIO = 2.1;

    /** The most the rider gives while getting up to speed at the start of a ride, as a multiple of P*. */
    public static final double START_FACTOR = 1.5;

    private final double powerW;

    /** Uses the course cyclist's {@link io.github.glandais.gpx.virtual.Cyclist#getPowerW()}. */
    public PowerProviderConstant() {
        this.powerW = Double.NaN;
    }

    /**
     * @param powerW the optimal power P* at the pedals, watts, finite and {@code >= 0}
     * @throws IllegalArgumentException when it is negative or not finite
     */
    public PowerProviderConstant(double powerW) {
        Checks.nonNegative("powerW", powerW);
        this.powerW = powerW;
    }

    /**
     * @param course the course
     * @return P* for this course, watts at the pedals
     */
    public double getOptimalPowerW(Course course) {
        return Double.isNaN(powerW) ? course.getCyclist().getPowerW() : powerW;
    }

    @Override
    public double getPowerW(Course course, Point location) {
        double pStar = getOptimalPowerW(course);
        double vStar = course.getOptimalSpeeds().getOptimalSpeedMs(location, pStar);
        return bandPowerW(pStar, location.getSpeed(), vStar) * course.getBike().getEfficiency();
    }

    /** @return {@value #STANDSTILL_FACTOR}·P*, the power at standstill, watts at the pedals */
    @Override
    public double getMaxPowerW(Course course) {
        return STANDSTILL_FACTOR * getOptimalPowerW(course);
    }

    /** @return {@value #START_FACTOR}·P*, the start cap, watts at the pedals */
    @Override
    public double getStartPowerW(Course course) {
        return START_FACTOR * getOptimalPowerW(course);
    }

    /**
     * The band rule of the class comment, at the pedals.
     *
     * @param pStarW optimal power, watts
     * @param speedMs current speed, m/s (negative counts as 0)
     * @param vStarMs optimal speed, m/s; {@code <= 0} gives 0 W
     * @return the pedal power, watts, in [0, 3·P*]
     */
    public static double bandPowerW(double pStarW, double speedMs, double vStarMs) {
        if (!(vStarMs > 0) || !(pStarW > 0)) {
            return 0.0;
        }
        double r = Math.max(0.0, speedMs / vStarMs);
        if (r < BAND_LOW) {
            return pStarW * (STANDSTILL_FACTOR - (STANDSTILL_FACTOR - 1) * r / BAND_LOW);
        }
        if (r <= BAND_HIGH) {
            return pStarW;
        }
        if (r < COAST_RATIO) {
            return pStarW * (COAST_RATIO - r) / (COAST_RATIO - BAND_HIGH);
        }
        return 0.0;
    }
}
