package io.github.glandais.gpx.virtual.rider;

import io.github.glandais.gpx.util.Checks;
import java.util.Locale;

/**
 * How the air density of a ride is chosen.
 *
 * <ul>
 *   <li>{@link Mode#FIXED}: {@code kgM3} everywhere ({@code --air-density KG_M3});
 *   <li>{@link Mode#FILE}: at each point from its recorded temperature and its elevation ({@link
 *       #densityKgM3(double, double)}), {@code kgM3} where the point has no temperature (a route, a
 *       file without a temperature sensor).
 * </ul>
 *
 * @param mode the rule, not {@code null}
 * @param kgM3 the fixed density, or the density where a point has no temperature, kg/m³, in [{@value
 *     #MIN_KG_M3}, {@value #MAX_KG_M3}]
 */
public record AirDensityRule(Mode mode, double kgM3) {

    /** The rule. */
    public enum Mode {
        /** One density everywhere. */
        FIXED,
        /** From each point's temperature and elevation. */
        FILE;

        /** @return the JSON name, {@code "fixed"} or {@code "file"} */
        public String jsonName() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /** The thinnest air accepted, kg/m³ (about 9 000 m of altitude). */
    public static final double MIN_KG_M3 = 0.4;

    /** The densest air accepted, kg/m³ (−40 °C below sea level). */
    public static final double MAX_KG_M3 = 1.6;

    /** Sea-level pressure of the standard atmosphere, Pa. */
    public static final double SEA_LEVEL_PA = 101_325;

    /** Specific gas constant of dry air, J/(kg·K). */
    public static final double R_DRY_AIR = 287.058;

    /**
     * Validates the rule.
     *
     * @throws NullPointerException when {@code mode} is {@code null}
     * @throws IllegalArgumentException when {@code kgM3} is out of range or NaN
     */
    public AirDensityRule {
        java.util.Objects.requireNonNull(mode, "mode");
        Checks.inRange("air density kgM3", kgM3, MIN_KG_M3, MAX_KG_M3);
    }

    /** @param kgM3 the density, kg/m³ @return the fixed rule */
    public static AirDensityRule fixed(double kgM3) {
        return new AirDensityRule(Mode.FIXED, kgM3);
    }

    /** @return the file rule, 1.225 kg/m³ where a point has no temperature */
    public static AirDensityRule fromFile() {
        return new AirDensityRule(Mode.FILE, io.github.glandais.gpx.virtual.Constants.DEFAULT_AIR_DENSITY);
    }

    /**
     * Dry air, ideal gas, with the standard atmosphere's pressure at the altitude: {@code p =
     * 101 325 · (1 − 2.25577e-5 · h)^5.25588} Pa, {@code ρ = p / (287.058 · (T + 273.15))}. 15 °C at
     * sea level gives 1.225 kg/m³, 25 °C at 1 000 m 1.050.
     *
     * @param temperatureC air temperature, °C
     * @param elevationM altitude, metres (NaN counts as 0 m)
     * @return the density, kg/m³, clamped to [{@value #MIN_KG_M3}, {@value #MAX_KG_M3}]; NaN when the
     *     temperature is NaN
     */
    public static double densityKgM3(double temperatureC, double elevationM) {
        if (Double.isNaN(temperatureC)) {
            return Double.NaN;
        }
        double h = Double.isNaN(elevationM) ? 0 : Math.max(-500, Math.min(9_000, elevationM));
        double p = SEA_LEVEL_PA * Math.pow(1 - 2.25577e-5 * h, 5.25588);
        double t = Math.max(-60, Math.min(60, temperatureC)) + 273.15;
        double rho = p / (R_DRY_AIR * t);
        return Math.max(MIN_KG_M3, Math.min(MAX_KG_M3, rho));
    }
}
