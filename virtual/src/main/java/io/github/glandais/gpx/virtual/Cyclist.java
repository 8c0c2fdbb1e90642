package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.util.Checks;

/**
 * The rider: mass, power and handling limits. Immutable and validated.
 *
 * <p>Each value must lie in its physical range (the constants below; the command line's options
 * use the same): a rider of {@code 1e308} kg or a 65 000 W sprint is refused, not ridden.
 *
 * @param massKg total mass of cyclist and bike, kg, in [{@value #MIN_MASS_KG}, {@value #MAX_MASS_KG}]
 * @param powerW optimal (sustained) power at the pedals, watts, in [0, {@value #MAX_POWER_W}]
 * @param maxBrakeG maximum braking deceleration in g, in (0, {@value #MAX_BRAKE_G}]
 * @param cd aerodynamic drag coefficient, in (0, {@value #MAX_CD}]
 * @param areaM2 frontal area, m², in (0, {@value #MAX_AREA_M2}]
 * @param maxLeanDeg maximum lean angle in corners, degrees, in (0, {@value #MAX_LEAN_DEG}]
 * @param maxSpeedKmh absolute maximum speed, km/h, in (0, {@value #MAX_SPEED_KMH}]
 */
public record Cyclist(
        double massKg,
        double powerW,
        double maxBrakeG,
        double cd,
        double areaM2,
        double maxLeanDeg,
        double maxSpeedKmh) {

    /**
     * Validates every value.
     *
     * @throws IllegalArgumentException naming the rule and the value when one is out of range or NaN
     */
    public Cyclist {
        Checks.inRange("cyclist massKg", massKg, MIN_MASS_KG, MAX_MASS_KG);
        Checks.inRange("cyclist powerW", powerW, 0, MAX_POWER_W);
        upTo("cyclist maxBrakeG", maxBrakeG, MAX_BRAKE_G);
        upTo("cyclist cd", cd, MAX_CD);
        upTo("cyclist areaM2", areaM2, MAX_AREA_M2);
        upTo("cyclist maxLeanDeg", maxLeanDeg, MAX_LEAN_DEG);
        upTo("cyclist maxSpeedKmh", maxSpeedKmh, MAX_SPEED_KMH);
    }

    /** The lightest rider and bike, kg (a child on a small bike). */
    public static final double MIN_MASS_KG = 20;

    /** The heaviest rider and bike, kg (a loaded tandem or cargo bike). */
    public static final double MAX_MASS_KG = 400;

    /** The most power at the pedals, W (a track sprinter's peak). */
    public static final double MAX_POWER_W = 2_500;

    /** The hardest braking, g (rubber on dry asphalt stays below 1.2 g). */
    public static final double MAX_BRAKE_G = 1.5;

    /** The largest drag coefficient (an upright rider in a cape). */
    public static final double MAX_CD = 2;

    /** The largest frontal area, m² (a tandem or cargo bike with its load). */
    public static final double MAX_AREA_M2 = 2;

    /** The largest lean angle, degrees (tyres lose grip near 45°). */
    public static final double MAX_LEAN_DEG = 60;

    /** The highest speed, km/h (the open-road descent records are near 130 km/h). */
    public static final double MAX_SPEED_KMH = 150;

    /** Values in (0, max]. */
    static void upTo(String name, double value, double max) {
        Checks.check(value > 0 && value <= max, name, "in (0, " + max + "]", value);
    }

    /** @return the specification's default rider: 80 kg, 280 W, 0.6 g, Cd 0.7, 0.5 m², 35°, 100 km/h */
    public static Cyclist getDefault() {
        return new Cyclist(
                Constants.DEFAULT_CYCLIST_MASS_KG,
                Constants.DEFAULT_CYCLIST_POWER_W,
                Constants.DEFAULT_MAX_BRAKE_G,
                Constants.DEFAULT_DRAG_COEFFICIENT,
                Constants.DEFAULT_FRONTAL_AREA,
                Constants.DEFAULT_MAX_LEAN_ANGLE_DEG,
                Constants.DEFAULT_MAX_SPEED_KMH);
    }

    /** @return total mass, kg (the specification's name) */
    public double getMKg() {
        return massKg;
    }

    /** @return optimal power at the pedals, watts */
    public double getPowerW() {
        return powerW;
    }

    /** @return drag coefficient */
    public double getCd() {
        return cd;
    }

    /** @return frontal area, m² (the specification's name) */
    public double getA() {
        return areaM2;
    }

    /** @return maximum braking deceleration, g */
    public double getMaxBrakeG() {
        return maxBrakeG;
    }

    /** @return maximum braking deceleration as a (positive) acceleration, m/s² */
    public double getMaxBrakeMs2() {
        return maxBrakeG * Constants.G;
    }

    /** @return tan of the maximum lean angle */
    public double getTanMaxAngle() {
        return Math.tan(Math.toRadians(maxLeanDeg));
    }

    /** @return maximum speed, m/s */
    public double getMaxSpeedMs() {
        return maxSpeedKmh / 3.6;
    }

    /** @param powerW the new optimal power, watts @return a copy with that power */
    public Cyclist withPowerW(double powerW) {
        return new Cyclist(massKg, powerW, maxBrakeG, cd, areaM2, maxLeanDeg, maxSpeedKmh);
    }

    /** @param massKg the new total mass, kg @return a copy with that mass */
    public Cyclist withMassKg(double massKg) {
        return new Cyclist(massKg, powerW, maxBrakeG, cd, areaM2, maxLeanDeg, maxSpeedKmh);
    }
}
