package io.github.glandais.gpx.virtual.power.cyclist;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.power.PowerProvider;

/**
 * The power recorded in the input at this location (interpolated by distance along the path), times
 * the drivetrain efficiency: {@link PropertyKeys#powerRecorded} when present, else {@link
 * PropertyKeys#power}. Where the input has no power (NaN) the rider gives 0 W, so a track without
 * power is ridden at the {@link io.github.glandais.gpx.virtual.Constants#MINIMAL_SPEED} on flat and
 * uphill ground.
 */
public final class PowerProviderFromData implements PowerProvider {

    /** A stateless provider. */
    public PowerProviderFromData() {}

    @Override
    public double getPowerW(Course course, Point location) {
        double p = location.get(PropertyKeys.powerRecorded);
        if (Double.isNaN(p)) {
            p = location.getPower();
        }
        if (!(p > 0) || p == Double.POSITIVE_INFINITY) {
            return 0.0;
        }
        return p * course.getBike().getEfficiency();
    }
}
