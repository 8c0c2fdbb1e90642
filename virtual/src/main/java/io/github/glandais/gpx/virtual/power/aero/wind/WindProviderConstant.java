package io.github.glandais.gpx.virtual.power.aero.wind;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;
import java.util.Objects;

/** The same wind everywhere and all the time. */
public final class WindProviderConstant implements WindProvider {

    private final Wind wind;

    /** @param wind the wind, not {@code null} */
    public WindProviderConstant(Wind wind) {
        this.wind = Objects.requireNonNull(wind, "wind");
    }

    /**
     * @param windSpeedMs wind speed, m/s
     * @param windDirectionRad where the wind comes from, radians clockwise from north
     */
    public WindProviderConstant(double windSpeedMs, double windDirectionRad) {
        this(new Wind(windSpeedMs, windDirectionRad));
    }

    /** @return the wind */
    public Wind getWind() {
        return wind;
    }

    @Override
    public Wind getWind(Course course, Point location) {
        return wind;
    }
}
