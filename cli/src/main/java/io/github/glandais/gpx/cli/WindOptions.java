package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.virtual.power.aero.wind.Wind;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import picocli.CommandLine.Option;

/**
 * The options of a constant wind ({@code --wind-speed}, {@code --wind-direction}), declared once and
 * shared by the commands that ride ({@code @Mixin}).
 */
final class WindOptions {

    @Option(names = "--wind-speed", paramLabel = "MS", description = "wind speed, m/s (default: 0)")
    @OptionRange(min = 0, max = Wind.MAX_SPEED_MS, unit = "m/s")
    double windSpeedMs;

    @Option(
            names = "--wind-direction",
            paramLabel = "DEG",
            description = "where the wind comes from, degrees clockwise from north (default: 0)")
    @OptionRange(min = 0, max = 360, unit = "°")
    double windDirectionDeg;

    /**
     * @return no wind when the speed is 0, else a constant wind
     * @throws IllegalArgumentException when the direction is not finite or the speed is out of range
     */
    WindProvider wind() {
        if (!Double.isFinite(windDirectionDeg)) {
            throw new IllegalArgumentException("--wind-direction must be finite, got " + windDirectionDeg);
        }
        return windSpeedMs == 0
                ? new WindProviderNone()
                : new WindProviderConstant(windSpeedMs, Math.toRadians(windDirectionDeg));
    }
}
