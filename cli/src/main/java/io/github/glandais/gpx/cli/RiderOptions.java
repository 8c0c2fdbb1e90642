package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.virtual.Bike;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParseResult;

/**
 * The options describing the virtual rider and bike ({@code --power}, {@code --mass}, {@code --cd},
 * {@code --area}, {@code --crr}, {@code --efficiency}, {@code --max-brake-g}, {@code --max-lean-deg},
 * {@code --max-speed-kmh}, {@code --wheel-radius}), declared once and shared by the commands that ride
 * ({@code @Mixin}).
 */
final class RiderOptions {

    @Option(
            names = "--power",
            paramLabel = "W",
            description = "optimal power at the pedals, W (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, max = Cyclist.MAX_POWER_W, unit = "W")
    double powerW = Constants.DEFAULT_CYCLIST_POWER_W;

    @Option(
            names = "--mass",
            paramLabel = "KG",
            description = "total mass, rider and bike, kg (default: ${DEFAULT-VALUE})")
    @OptionRange(min = Cyclist.MIN_MASS_KG, max = Cyclist.MAX_MASS_KG, unit = "kg")
    double massKg = Constants.DEFAULT_CYCLIST_MASS_KG;

    @Option(names = "--cd", description = "drag coefficient (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, minExclusive = true, max = Cyclist.MAX_CD)
    double cd = Constants.DEFAULT_DRAG_COEFFICIENT;

    @Option(names = "--area", paramLabel = "M2", description = "frontal area, m² (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, minExclusive = true, max = Cyclist.MAX_AREA_M2, unit = "m²")
    double areaM2 = Constants.DEFAULT_FRONTAL_AREA;

    @Option(names = "--crr", description = "rolling resistance coefficient (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, max = Bike.MAX_CRR)
    double crr = Constants.DEFAULT_CRR;

    @Option(names = "--efficiency", description = "drivetrain efficiency, (0, 1] (default: ${DEFAULT-VALUE})")
    @OptionRange(min = Bike.MIN_EFFICIENCY, max = 1)
    double efficiency = Constants.DEFAULT_DRIVETRAIN_EFFICIENCY;

    @Option(
            names = "--max-brake-g",
            paramLabel = "G",
            description = "maximum braking deceleration, g (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, minExclusive = true, max = Cyclist.MAX_BRAKE_G, unit = "g")
    double maxBrakeG = Constants.DEFAULT_MAX_BRAKE_G;

    @Option(
            names = "--max-lean-deg",
            paramLabel = "DEG",
            description = "maximum lean angle in corners, degrees (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, minExclusive = true, max = Cyclist.MAX_LEAN_DEG, unit = "°")
    double maxLeanDeg = Constants.DEFAULT_MAX_LEAN_ANGLE_DEG;

    @Option(
            names = "--max-speed-kmh",
            paramLabel = "KMH",
            description = "maximum speed, km/h (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, minExclusive = true, max = Cyclist.MAX_SPEED_KMH, unit = "km/h")
    double maxSpeedKmh = Constants.DEFAULT_MAX_SPEED_KMH;

    @Option(
            names = "--wheel-radius",
            paramLabel = "M",
            description = "wheel radius, m (default: ${DEFAULT-VALUE}, the specification's value)")
    @OptionRange(min = Bike.MIN_WHEEL_RADIUS_M, max = Bike.MAX_WHEEL_RADIUS_M, unit = "m")
    double wheelRadiusM = Constants.DEFAULT_WHEEL_RADIUS;

    /**
     * @return the cyclist these options describe
     * @throws IllegalArgumentException when a value is out of range (the message names it)
     */
    Cyclist cyclist() {
        return new Cyclist(massKg, powerW, maxBrakeG, cd, areaM2, maxLeanDeg, maxSpeedKmh);
    }

    /**
     * @return the bike these options describe (the specification's wheel inertias)
     * @throws IllegalArgumentException when a value is out of range (the message names it)
     */
    Bike bike() {
        return new Bike(crr, Constants.DEFAULT_INERTIA_FRONT, Constants.DEFAULT_INERTIA_REAR, wheelRadiusM, efficiency);
    }

    /**
     * A rider profile with these options on top: without {@code --rider} ({@code base} the
     * defaults) every value; with one, only the options given on the command line (explicit options
     * override the profile). Each value's source says which option set it.
     *
     * @param base the profile read from {@code --rider}, or {@link RiderProfile#defaults()}
     * @param parsed the command line
     * @param fromFile whether {@code base} came from a file
     * @return the profile the ride uses
     * @throws IllegalArgumentException when a value is out of the profile's range
     */
    RiderProfile applyTo(RiderProfile base, ParseResult parsed, boolean fromFile) {
        RiderProfile p = base;
        if (given(parsed, "--mass", fromFile)) {
            p = p.withMassKg(massKg, source(parsed, "--mass"));
        }
        if (given(parsed, "--cd", fromFile) || given(parsed, "--area", fromFile)) {
            double cdA = fromFile && !parsed.hasMatchedOption("--cd")
                    ? p.cdAM2() / Constants.DEFAULT_FRONTAL_AREA * areaM2
                    : fromFile && !parsed.hasMatchedOption("--area")
                            ? cd * Constants.DEFAULT_FRONTAL_AREA
                            : cd * areaM2;
            p = p.withCdAM2(cdA, source(parsed, parsed.hasMatchedOption("--cd") ? "--cd" : "--area"));
        }
        if (given(parsed, "--crr", fromFile)) {
            p = p.withCrr(crr, source(parsed, "--crr"));
        }
        if (given(parsed, "--efficiency", fromFile)) {
            p = p.withEfficiency(efficiency, source(parsed, "--efficiency"));
        }
        return p;
    }

    private static boolean given(ParseResult parsed, String option, boolean fromFile) {
        return !fromFile || parsed.hasMatchedOption(option);
    }

    private static String source(ParseResult parsed, String option) {
        return parsed.hasMatchedOption(option) ? "option " + option : RiderProfile.DEFAULT_SOURCE;
    }
}
