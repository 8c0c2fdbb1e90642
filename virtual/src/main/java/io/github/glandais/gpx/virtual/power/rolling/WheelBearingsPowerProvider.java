package io.github.glandais.gpx.virtual.power.rolling;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * Wheel bearing losses (Martin et al. 1998): {@code P = -v·(91 + 8.7·v) / 1000} watts, v in m/s.
 */
public final class WheelBearingsPowerProvider implements PowerProvider {

    /** A stateless provider. */
    public WheelBearingsPowerProvider() {}

    /**
     * @param speedMs speed, m/s
     * @return the bearing loss, watts ({@code <= 0} for {@code speedMs >= 0})
     */
    public static double powerW(double speedMs) {
        return -speedMs * (91 + 8.7 * speedMs) / 1000.0;
    }

    @Override
    public double getPowerW(Course course, Point location) {
        return powerW(location.getSpeed());
    }
}
