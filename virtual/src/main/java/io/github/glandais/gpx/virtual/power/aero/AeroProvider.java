package io.github.glandais.gpx.virtual.power.aero;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;

/**
 * The aerodynamic coefficient {@code Cd·A·ρ/2} (kg/m) at a location, so that the drag power in
 * still air is {@code -coef·v³}. Implementations must be stateless and thread-safe.
 */
@FunctionalInterface
public interface AeroProvider {

    /**
     * @param course the ride
     * @param location the location
     * @return {@code Cd·A·ρ/2}, kg/m, finite and {@code >= 0}
     */
    double getAeroCoef(Course course, Point location);
}
