package io.github.glandais.gpx.virtual.power.aero.wind;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;

/** Still air everywhere. */
public final class WindProviderNone implements WindProvider {

    /** A stateless provider. */
    public WindProviderNone() {}

    @Override
    public Wind getWind(Course course, Point location) {
        return Wind.NONE;
    }
}
