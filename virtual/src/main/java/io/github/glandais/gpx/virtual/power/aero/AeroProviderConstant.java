package io.github.glandais.gpx.virtual.power.aero;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;

/**
 * The same coefficient everywhere: {@code cyclist.getCd() · cyclist.getA() · course.getRho() / 2}
 * (0.7 × 0.5 × 1.225 / 2 = 0.214 kg/m with the defaults).
 */
public final class AeroProviderConstant implements AeroProvider {

    /** A stateless provider. */
    public AeroProviderConstant() {}

    @Override
    public double getAeroCoef(Course course, Point location) {
        return course.getCyclist().getCd() * course.getCyclist().getA() * course.getRho() / 2;
    }
}
