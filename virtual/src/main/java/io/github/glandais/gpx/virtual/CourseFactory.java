package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderAirDensity;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import io.github.glandais.gpx.virtual.rider.AirDensityRule;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.time.Instant;
import java.util.Objects;

/**
 * Makes the {@link Course} of one path of a document (same rider, bike and providers for every
 * path). {@code Course::getDefault} is the specification's default course; {@link
 * #of(RiderProfile)} rides your own rider.
 */
@FunctionalInterface
public interface CourseFactory {

    /**
     * @param path the path to ride
     * @param start its start time
     * @return the course
     */
    Course create(GPXPath path, Instant start);

    /**
     * Courses ridden by a rider profile at the default power ({@link PowerProviderConstant}, 280 W)
     * without wind: {@link #of(RiderProfile, Cyclist, Bike, PowerProvider, WindProvider)} with the
     * defaults.
     *
     * @param profile the rider, not {@code null}
     * @return the factory
     */
    static CourseFactory of(RiderProfile profile) {
        return of(
                profile, Cyclist.getDefault(), Bike.getDefault(), new PowerProviderConstant(), new WindProviderNone());
    }

    /**
     * Courses ridden by a rider profile: the profile's mass, Cd·A and Crr (both times its resistance
     * factor), efficiency and air-density rule replace those of {@code cyclist} and {@code bike}; the
     * rest (power P*, braking, lean, top speed, wheels) comes from them. The drag area goes to the
     * cyclist as Cd = Cd·A / A with A = {@value Constants#DEFAULT_FRONTAL_AREA} m² (A = Cd·A / {@value
     * Cyclist#MAX_CD} above {@code 2 × 0.5} m²). The air density: {@link AirDensityRule.Mode#FIXED}
     * rides {@link AeroProviderConstant} at that density, {@link AirDensityRule.Mode#FILE} {@link
     * AeroProviderAirDensity} (the rule's density where a point has no temperature).
     *
     * @param profile the rider, not {@code null}
     * @param cyclist the rest of the rider, not {@code null}
     * @param bike the rest of the bike, not {@code null}
     * @param power the cyclist's power, not {@code null}
     * @param wind the wind, not {@code null}
     * @return the factory
     * @throws NullPointerException when an argument is {@code null}
     */
    static CourseFactory of(RiderProfile profile, Cyclist cyclist, Bike bike, PowerProvider power, WindProvider wind) {
        Objects.requireNonNull(profile, "profile");
        Objects.requireNonNull(cyclist, "cyclist");
        Objects.requireNonNull(bike, "bike");
        Objects.requireNonNull(power, "power");
        Objects.requireNonNull(wind, "wind");
        double cdA = profile.effectiveCdAM2();
        double area = cdA <= Cyclist.MAX_CD * Constants.DEFAULT_FRONTAL_AREA
                ? Constants.DEFAULT_FRONTAL_AREA
                : cdA / Cyclist.MAX_CD;
        Cyclist c = new Cyclist(
                profile.massKg(),
                cyclist.powerW(),
                cyclist.maxBrakeG(),
                cdA / area,
                area,
                cyclist.maxLeanDeg(),
                cyclist.maxSpeedKmh());
        Bike b = new Bike(
                profile.effectiveCrr(),
                bike.inertiaFrontKgM2(),
                bike.inertiaRearKgM2(),
                bike.wheelRadiusM(),
                profile.efficiency());
        AirDensityRule rule = profile.airDensity();
        AeroProvider aero =
                rule.mode() == AirDensityRule.Mode.FILE ? new AeroProviderAirDensity() : new AeroProviderConstant();
        double rho = rule.kgM3();
        return (path, start) -> new Course(path, start, c, b, power, wind, aero, Course.defaultPowerProviders(), rho);
    }
}
