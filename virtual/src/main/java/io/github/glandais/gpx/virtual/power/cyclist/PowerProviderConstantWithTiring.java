package io.github.glandais.gpx.virtual.power.cyclist;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.util.Checks;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * A tiring rider: the optimal power decays with the elapsed time t,
 * {@code P*(t) = P*·max(0.5, 1 − 0.6·t/duration)}, then the band rule of {@link
 * PowerProviderConstant} applies around the optimal speed for P*(t). A missing (NaN) elapsed time
 * counts as 0.
 */
public final class PowerProviderConstantWithTiring implements PowerProvider {

    private final double powerW;
    private final double durationS;

    /**
     * Uses the course cyclist's power as P*.
     *
     * @param durationS the nominal ride duration, seconds, finite and {@code > 0}
     */
    public PowerProviderConstantWithTiring(double durationS) {
        this(Double.NaN, durationS);
    }

    /**
     * @param powerW the fresh optimal power P*, watts, NaN for the course cyclist's, otherwise finite
     *     and {@code >= 0}
     * @param durationS the nominal ride duration, seconds, finite and {@code > 0}
     * @throws IllegalArgumentException when a value is out of range
     */
    public PowerProviderConstantWithTiring(double powerW, double durationS) {
        if (!Double.isNaN(powerW)) { // NaN: the course cyclist's
            Checks.nonNegative("powerW", powerW);
        }
        Checks.positive("durationS", durationS);
        this.powerW = powerW;
        this.durationS = durationS;
    }

    /**
     * @param freshPowerW P*, watts
     * @param elapsedS elapsed time, seconds (NaN counts as 0)
     * @return {@code P*·max(0.5, 1 − 0.6·t/duration)}, watts
     */
    public double getTiredPowerW(double freshPowerW, double elapsedS) {
        double t = Double.isNaN(elapsedS) ? 0.0 : Math.max(0.0, elapsedS);
        return freshPowerW * Math.max(0.5, 1 - 0.6 * t / durationS);
    }

    @Override
    public double getPowerW(Course course, Point location) {
        double fresh = Double.isNaN(powerW) ? course.getCyclist().getPowerW() : powerW;
        double pStar = getTiredPowerW(fresh, location.getElapsedSeconds());
        double vStar = course.getOptimalSpeeds().getOptimalSpeedMs(location, pStar);
        return PowerProviderConstant.bandPowerW(pStar, location.getSpeed(), vStar)
                * course.getBike().getEfficiency();
    }

    /** @return 3·P* (fresh), the power at standstill, watts at the pedals */
    @Override
    public double getMaxPowerW(Course course) {
        double fresh = Double.isNaN(powerW) ? course.getCyclist().getPowerW() : powerW;
        return PowerProviderConstant.STANDSTILL_FACTOR * fresh;
    }

    /** @return {@link PowerProviderConstant#START_FACTOR}·P* (fresh), the start cap, watts at the pedals */
    @Override
    public double getStartPowerW(Course course) {
        double fresh = Double.isNaN(powerW) ? course.getCyclist().getPowerW() : powerW;
        return PowerProviderConstant.START_FACTOR * fresh;
    }
}
