package io.github.glandais.gpx.virtual.power.rolling;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * Rolling resistance: {@code P = -cos(atan(grade))·m·g·v·Crr} watts, with the total mass m (kg), the
 * bike's Crr and g = {@link Constants#G}. A missing (NaN) grade counts as flat.
 */
public final class RollingResistancePowerProvider implements PowerProvider {

    /** A stateless provider. */
    public RollingResistancePowerProvider() {}

    /**
     * @param massKg total mass, kg
     * @param crr rolling resistance coefficient
     * @param grade grade ratio, NaN counts as 0
     * @param speedMs speed, m/s
     * @return the rolling loss, watts
     */
    public static double powerW(double massKg, double crr, double grade, double speedMs) {
        double coef = Double.isNaN(grade) ? 1.0 : Math.cos(Math.atan(grade));
        return -coef * massKg * Constants.G * speedMs * crr;
    }

    @Override
    public double getPowerW(Course course, Point location) {
        return powerW(
                course.getCyclist().getMKg(), course.getBike().getCrr(), location.getGrade(), location.getSpeed());
    }
}
