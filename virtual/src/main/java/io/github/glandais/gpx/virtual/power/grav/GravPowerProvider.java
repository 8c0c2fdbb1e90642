package io.github.glandais.gpx.virtual.power.grav;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * Gravity: {@code P = -sin(atan(grade))·m·g·v} watts: negative when climbing, positive when
 * descending. A missing (NaN) grade counts as flat.
 */
public final class GravPowerProvider implements PowerProvider {

    /** A stateless provider. */
    public GravPowerProvider() {}

    /**
     * @param massKg total mass, kg
     * @param grade grade ratio (rise over run), NaN counts as 0
     * @param speedMs speed, m/s
     * @return the gravity power, watts
     */
    public static double powerW(double massKg, double grade, double speedMs) {
        if (Double.isNaN(grade)) {
            return 0.0;
        }
        double coef = Math.sin(Math.atan(grade));
        return -massKg * Constants.G * speedMs * coef;
    }

    @Override
    public double getPowerW(Course course, Point location) {
        return powerW(course.getCyclist().getMKg(), location.getGrade(), location.getSpeed());
    }
}
