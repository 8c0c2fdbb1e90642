package io.github.glandais.gpx.virtual.power.aero.wind;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;

/**
 * The wind at a location and time. Implementations must be stateless, thread-safe, and should not
 * allocate (they run once per simulated second).
 */
@FunctionalInterface
public interface WindProvider {

    /**
     * @param course the ride
     * @param location the location (position, time)
     * @return the wind there, never {@code null}
     */
    Wind getWind(Course course, Point location);
}
