package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.util.Checks;

/**
 * The bicycle: rolling resistance, wheel inertia and drivetrain. Immutable and validated.
 *
 * <p>Each value must lie in its physical range (the constants below; the command line's options
 * use the same).
 *
 * @param crr rolling resistance coefficient, in [0, {@value #MAX_CRR}]
 * @param inertiaFrontKgM2 front wheel rotational inertia, kg·m², in [0, {@value #MAX_INERTIA_KG_M2}]
 * @param inertiaRearKgM2 rear wheel rotational inertia, kg·m², in [0, {@value #MAX_INERTIA_KG_M2}]
 * @param wheelRadiusM wheel radius, metres, in [{@value #MIN_WHEEL_RADIUS_M}, {@value
 *     #MAX_WHEEL_RADIUS_M}] (the specification's default is 0.7 m, see {@link
 *     Constants#DEFAULT_WHEEL_RADIUS})
 * @param efficiency drivetrain efficiency, in [{@value #MIN_EFFICIENCY}, 1]
 */
public record Bike(
        double crr, double inertiaFrontKgM2, double inertiaRearKgM2, double wheelRadiusM, double efficiency) {

    /**
     * Validates every value.
     *
     * @throws IllegalArgumentException naming the rule and the value when one is out of range or NaN
     */
    public Bike {
        Checks.inRange("bike crr", crr, 0, MAX_CRR);
        Checks.inRange("bike inertiaFrontKgM2", inertiaFrontKgM2, 0, MAX_INERTIA_KG_M2);
        Checks.inRange("bike inertiaRearKgM2", inertiaRearKgM2, 0, MAX_INERTIA_KG_M2);
        Checks.inRange("bike wheelRadiusM", wheelRadiusM, MIN_WHEEL_RADIUS_M, MAX_WHEEL_RADIUS_M);
        Checks.inRange("bike efficiency", efficiency, MIN_EFFICIENCY, 1);
    }

    /** The largest rolling resistance coefficient (a fat tyre in sand is about 0.03). */
    public static final double MAX_CRR = 0.05;

    /** The largest wheel inertia, kg·m² (a heavy 29-inch wheel is about 0.15). */
    public static final double MAX_INERTIA_KG_M2 = 1;

    /** The smallest wheel radius, m (a 12-inch folding-bike wheel is 0.15 m). */
    public static final double MIN_WHEEL_RADIUS_M = 0.1;

    /** The largest wheel radius, m (a penny-farthing's front wheel is about 0.75 m). */
    public static final double MAX_WHEEL_RADIUS_M = 1;

    /** The lowest drivetrain efficiency (a worn, dry chain still passes 90 %). */
    public static final double MIN_EFFICIENCY = 0.5;

    /** @return the specification's default bike: Crr 0.004, 0.05 + 0.07 kg·m², r 0.7 m, 97.6 % */
    public static Bike getDefault() {
        return new Bike(
                Constants.DEFAULT_CRR,
                Constants.DEFAULT_INERTIA_FRONT,
                Constants.DEFAULT_INERTIA_REAR,
                Constants.DEFAULT_WHEEL_RADIUS,
                Constants.DEFAULT_DRIVETRAIN_EFFICIENCY);
    }

    /** @return rolling resistance coefficient */
    public double getCrr() {
        return crr;
    }

    /** @return front wheel inertia, kg·m² */
    public double getInertiaFront() {
        return inertiaFrontKgM2;
    }

    /** @return rear wheel inertia, kg·m² */
    public double getInertiaRear() {
        return inertiaRearKgM2;
    }

    /** @return wheel radius, metres */
    public double getWheelRadius() {
        return wheelRadiusM;
    }

    /** @return drivetrain efficiency in (0, 1] */
    public double getEfficiency() {
        return efficiency;
    }
}
