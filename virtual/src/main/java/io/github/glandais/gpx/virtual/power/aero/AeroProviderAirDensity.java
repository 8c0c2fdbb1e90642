package io.github.glandais.gpx.virtual.power.aero;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.rider.AirDensityRule;

/**
 * The air density of each location from its recorded temperature and its elevation ({@link
 * AirDensityRule#densityKgM3(double, double)}): {@code cyclist.getCd() · cyclist.getA() · ρ / 2},
 * with the course's density ({@link Course#getRho()}) where the location has no temperature.
 * Stateless.
 */
public final class AeroProviderAirDensity implements AeroProvider {

    /** A stateless provider. */
    public AeroProviderAirDensity() {}

    @Override
    public double getAeroCoef(Course course, Point location) {
        double rho = AirDensityRule.densityKgM3(location.get(PropertyKeys.temperature), location.getEle());
        if (Double.isNaN(rho)) {
            rho = course.getRho();
        }
        return course.getCyclist().getCd() * course.getCyclist().getA() * rho / 2;
    }
}
