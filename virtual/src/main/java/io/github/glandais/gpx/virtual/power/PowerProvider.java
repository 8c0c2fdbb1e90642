package io.github.glandais.gpx.virtual.power;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;

/**
 * One term of the power balance at the wheel, in watts: negative for a resistance (rolling, bearings,
 * climbing, drag), positive for a propulsion (the cyclist, descending, a tailwind).
 *
 * <p>Implementations read the location's {@link Point#getSpeed() speed} (m/s), {@link
 * Point#getGrade() grade} (ratio) and {@link Point#getBearing() bearing} (radians) and, for cyclist
 * providers, its distance, elapsed time or recorded power. They must be stateless and thread-safe,
 * allocate nothing (they run once per simulated second) and never return NaN for a location whose
 * speed, grade and bearing are finite.
 */
@FunctionalInterface
public interface PowerProvider {

    /**
     * @param course the ride (cyclist, bike, air density, wind and aero providers)
     * @param location the state: position, speed, grade, bearing, time
     * @return the power at the wheel, watts (negative for a loss)
     */
    double getPowerW(Course course, Point location);

    /**
     * The most this provider can give on a course, at the pedals, for the pipeline's quality check
     * ({@link io.github.glandais.gpx.virtual.QualityReport}): the simulated pedal power should never
     * exceed it.
     *
     * @param course the course (its path as the provider will see it)
     * @return watts at the pedals, {@link Double#POSITIVE_INFINITY} when unknown (the default)
     */
    default double getMaxPowerW(Course course) {
        return Double.POSITIVE_INFINITY;
    }

    /**
     * The most this provider gives while the rider gets up to speed from the start of a ride, at the
     * pedals: {@link io.github.glandais.gpx.virtual.VirtualizeService} caps the provider's power at
     * this value from the first second until the provider's own power at the speed reached falls to
     * it (then the provider rules alone). A rider does not sprint away from a standstill at the power
     * a rule gives for pushing out of a hairpin.
     *
     * @param course the course
     * @return watts at the pedals, {@code >= 0}; {@link #getMaxPowerW} by default (no start cap)
     */
    default double getStartPowerW(Course course) {
        return getMaxPowerW(course);
    }
}
