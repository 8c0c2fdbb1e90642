package io.github.glandais.gpx.virtual.power.cyclist;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.util.Checks;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * A paced rider: one pedal power per segment of the path, as {@link PacingPlanner} plans it. The
 * segment {@code i} runs from {@code distM[i]} (inclusive) to {@code distM[i + 1]} (exclusive); before
 * the first knot the first power, from the last knot on the last one. The power does not depend on
 * the speed, so it never exceeds the plan's maximum, the start of the ride included ({@link
 * #getStartPowerW} is that maximum: a paced rider sets off at the power of the first segment).
 * Multiplied by the bike's drivetrain efficiency, since providers return power at the wheel.
 * Immutable and thread-safe.
 */
public final class PowerProviderPaced implements PowerProvider {

    private final double[] distM;
    private final double[] powerW;
    private final double maxW;

    /**
     * @param distM the start of each segment along the path, metres, finite and non-decreasing, at
     *     least one
     * @param powerW the pedal power of each segment, watts, finite and {@code >= 0}, same length
     * @throws IllegalArgumentException when the arrays are empty or of different lengths, when a
     *     distance is not finite or smaller than the previous one, or when a power is negative or not
     *     finite
     */
    public PowerProviderPaced(double[] distM, double[] powerW) {
        if (distM.length == 0 || distM.length != powerW.length) {
            throw new IllegalArgumentException(
                    "need as many distances as powers, at least one; got " + distM.length + " and " + powerW.length);
        }
        double max = 0;
        for (int i = 0; i < distM.length; i++) {
            Checks.check(
                    Double.isFinite(distM[i]) && (i == 0 || distM[i] >= distM[i - 1]),
                    "distM[" + i + "]",
                    i == 0 ? "finite" : "finite and >= distM[" + (i - 1) + "] (" + distM[i - 1] + ")",
                    distM[i]);
            Checks.nonNegative("powerW[" + i + "]", powerW[i]);
            max = Math.max(max, powerW[i]);
        }
        this.distM = distM.clone();
        this.powerW = powerW.clone();
        this.maxW = max;
    }

    /**
     * @param dist distance along the path, metres (NaN counts as the start)
     * @return the pedal power of the segment holding {@code dist}, watts
     */
    public double getPedalPowerW(double dist) {
        return powerW[segmentOf(dist)];
    }

    /** The last segment starting at or before {@code dist} (0 before the first). */
    private int segmentOf(double dist) {
        if (!(dist > distM[0])) {
            return 0;
        }
        int lo = 0;
        int hi = distM.length - 1;
        if (dist >= distM[hi]) {
            return hi;
        }
        // distM[lo] <= dist < distM[hi]
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (distM[mid] <= dist) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** @return the number of segments */
    public int size() {
        return distM.length;
    }

    /** @return a copy of the segment starts, metres */
    public double[] distancesM() {
        return distM.clone();
    }

    /** @return a copy of the segment powers at the pedals, watts */
    public double[] powersW() {
        return powerW.clone();
    }

    @Override
    public double getPowerW(Course course, Point location) {
        return getPedalPowerW(location.getDist()) * course.getBike().getEfficiency();
    }

    /** @return the largest segment power, watts at the pedals */
    @Override
    public double getMaxPowerW(Course course) {
        return maxW;
    }

    /** @return the largest segment power, watts at the pedals: the plan already obeys the rider's limit */
    @Override
    public double getStartPowerW(Course course) {
        return maxW;
    }
}
