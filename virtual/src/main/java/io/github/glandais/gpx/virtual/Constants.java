package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.Geo;

/**
 * The specification's default table for the virtual cyclist and physical constants.
 *
 * <p>All values are the specification's. Note {@link #DEFAULT_WHEEL_RADIUS}: the specification gives
 * 0.7 m ("700c + tire"), which is in fact a diameter (a 700c wheel with a 25 mm tyre has a radius of
 * about 0.335 m). The value is kept as specified because it only enters the wheels' equivalent mass
 * {@code (I_front + I_rear) / r²} (0.245 kg with 0.7 m, 1.07 kg with 0.335 m, on an 80 kg rider);
 * {@link Bike} and the CLI option {@code --wheel-radius} let users set the real radius.
 */
public final class Constants {

    private Constants() {}

    /** Gravitational acceleration used throughout, m/s² (the specification's 9.8). */
    public static final double G = 9.8;

    /** Circumference of the Earth used by the local metric projection, metres (2πR, R = 6 378 137 m). */
    public static final double CIRC = Geo.CIRCUMFERENCE_M;

    /** Rolling resistance coefficient (dimensionless). */
    public static final double DEFAULT_CRR = 0.004;

    /** Front wheel rotational inertia, kg·m². */
    public static final double DEFAULT_INERTIA_FRONT = 0.05;

    /** Rear wheel rotational inertia, kg·m². */
    public static final double DEFAULT_INERTIA_REAR = 0.07;

    /** Wheel radius, metres: the specification's value (see the class comment). */
    public static final double DEFAULT_WHEEL_RADIUS = 0.7;

    /** Drivetrain efficiency, the fraction of the pedal power that reaches the wheel. */
    public static final double DEFAULT_DRIVETRAIN_EFFICIENCY = 0.976;

    /** Air density at sea level (ISO standard atmosphere, 15 °C), kg/m³. */
    public static final double DEFAULT_AIR_DENSITY = 1.225;

    /** Total mass, cyclist and bike, kg. */
    public static final double DEFAULT_CYCLIST_MASS_KG = 80;

    /** Sustained (optimal) cyclist power, watts at the pedals. */
    public static final double DEFAULT_CYCLIST_POWER_W = 280;

    /** Maximum braking deceleration, in g. */
    public static final double DEFAULT_MAX_BRAKE_G = 0.6;

    /** Aerodynamic drag coefficient (dimensionless). */
    public static final double DEFAULT_DRAG_COEFFICIENT = 0.7;

    /** Frontal area, m². */
    public static final double DEFAULT_FRONTAL_AREA = 0.5;

    /** Maximum lean angle in corners, degrees. */
    public static final double DEFAULT_MAX_LEAN_ANGLE_DEG = 35;

    /** Maximum speed, km/h. */
    public static final double DEFAULT_MAX_SPEED_KMH = 100;

    /** Minimal simulated speed, m/s (2 km/h): the ride never stops, so time always advances. */
    public static final double MINIMAL_SPEED = 2.0 / 3.6;

    /** Simulation time step, seconds. */
    public static final double DT = 1.0;

    /** Speed the path's last point must be reached at, m/s (the braking pass's target). */
    public static final double FINAL_SPEED_MS = 2.0;

    /** Radius margin added to every corner for trajectory imperfection, metres. */
    public static final double CORNER_RADIUS_MARGIN_M = 2.0;
}
