package io.github.glandais.gpx.virtual.power.aero.wind;

import io.github.glandais.gpx.util.Checks;

/**
 * A wind.
 *
 * @param windSpeed wind speed, m/s, in [0, {@value #MAX_SPEED_MS}]
 * @param windDirection where the wind comes from, radians clockwise from north (0 = from the north,
 *     π/2 = from the east), finite
 */
public record Wind(double windSpeed, double windDirection) {

    /** The strongest wind, m/s (144 km/h: a hurricane; nobody rides in it). */
    public static final double MAX_SPEED_MS = 40;

    /** Still air. */
    public static final Wind NONE = new Wind(0, 0);

    /**
     * @throws IllegalArgumentException when the speed is outside [0, {@value #MAX_SPEED_MS}] m/s or
     *     the direction is not finite
     */
    public Wind {
        Checks.check(
                windSpeed >= 0 && windSpeed <= MAX_SPEED_MS,
                "windSpeed",
                "in [0, " + MAX_SPEED_MS + "] m/s",
                windSpeed);
        Checks.finite("windDirection", windDirection);
    }

    /**
     * @param speedMs wind speed, m/s
     * @param fromDeg where the wind comes from, degrees clockwise from north
     * @return the wind
     */
    public static Wind fromDegrees(double speedMs, double fromDeg) {
        return new Wind(speedMs, Math.toRadians(fromDeg));
    }
}
