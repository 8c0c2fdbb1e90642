package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.util.Checks;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroPowerProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import io.github.glandais.gpx.virtual.power.grav.GravPowerProvider;
import io.github.glandais.gpx.virtual.power.rolling.RollingResistancePowerProvider;
import io.github.glandais.gpx.virtual.power.rolling.WheelBearingsPowerProvider;
import java.time.Instant;
import java.util.List;
import java.util.Objects;

/**
 * One virtual ride: the path to ride, the start time, the rider, the bike, the cyclist's power
 * provider, the wind and aerodynamic providers, the list of resistance providers and the air
 * density. The course's {@link OptimalSpeeds} solver is built once here.
 *
 * <p>Everything but the path is immutable; the path is modified in place by {@link
 * MaxSpeedComputer#computeMaxSpeeds(Course)} and {@link VirtualizeService#virtualizeTrack(Course)}.
 * A course is therefore meant for one ride at a time; use {@link #withPath(GPXPath, Instant)} for
 * another path.
 */
public final class Course {

    private final GPXPath path;
    private final Instant start;
    private final Cyclist cyclist;
    private final Bike bike;
    private final PowerProvider cyclistPowerProvider;
    private final WindProvider windProvider;
    private final AeroProvider aeroProvider;
    private final List<PowerProvider> powerProviders;
    private final PowerProvider[] powerProviderArray;
    private final double rhoKgM3;
    private final OptimalSpeeds optimalSpeeds;

    /**
     * The specification's constructor: the four standard resistances (rolling, bearings, gravity,
     * drag) and the default air density {@link Constants#DEFAULT_AIR_DENSITY}.
     *
     * @param path the path to ride, not {@code null}
     * @param start the time of the first point, not {@code null}
     * @param cyclist the rider, not {@code null}
     * @param bike the bike, not {@code null}
     * @param cyclistPowerProvider the cyclist's power at the wheel, not {@code null}
     * @param windProvider the wind, not {@code null}
     * @param aeroProvider the aerodynamic coefficient, not {@code null}
     */
    public Course(
            GPXPath path,
            Instant start,
            Cyclist cyclist,
            Bike bike,
            PowerProvider cyclistPowerProvider,
            WindProvider windProvider,
            AeroProvider aeroProvider) {
        this(
                path,
                start,
                cyclist,
                bike,
                cyclistPowerProvider,
                windProvider,
                aeroProvider,
                defaultPowerProviders(),
                Constants.DEFAULT_AIR_DENSITY);
    }

    /**
     * The full constructor.
     *
     * @param path the path to ride, not {@code null}
     * @param start the time of the first point, not {@code null}
     * @param cyclist the rider, not {@code null}
     * @param bike the bike, not {@code null}
     * @param cyclistPowerProvider the cyclist's power at the wheel, not {@code null}
     * @param windProvider the wind, not {@code null}
     * @param aeroProvider the aerodynamic coefficient, not {@code null}
     * @param powerProviders the resistances summed by {@link PowerComputer#getNewPower}, copied, no
     *     {@code null} element (may be empty)
     * @param rhoKgM3 air density, kg/m³, finite and {@code >= 0}
     * @throws NullPointerException when an argument is {@code null}
     * @throws IllegalArgumentException when the air density is negative or not finite
     */
    public Course(
            GPXPath path,
            Instant start,
            Cyclist cyclist,
            Bike bike,
            PowerProvider cyclistPowerProvider,
            WindProvider windProvider,
            AeroProvider aeroProvider,
            List<PowerProvider> powerProviders,
            double rhoKgM3) {
        this.path = Objects.requireNonNull(path, "path");
        this.start = Objects.requireNonNull(start, "start");
        this.cyclist = Objects.requireNonNull(cyclist, "cyclist");
        this.bike = Objects.requireNonNull(bike, "bike");
        this.cyclistPowerProvider = Objects.requireNonNull(cyclistPowerProvider, "cyclistPowerProvider");
        this.windProvider = Objects.requireNonNull(windProvider, "windProvider");
        this.aeroProvider = Objects.requireNonNull(aeroProvider, "aeroProvider");
        this.powerProviders = List.copyOf(powerProviders);
        this.powerProviderArray = this.powerProviders.toArray(new PowerProvider[0]);
        Checks.nonNegative("course rhoKgM3", rhoKgM3);
        this.rhoKgM3 = rhoKgM3;
        this.optimalSpeeds = new OptimalSpeeds(this);
    }

    /**
     * The specification's default course: default cyclist and bike, constant power, no wind,
     * constant aerodynamics.
     *
     * @param path the path, not {@code null}
     * @param start the start time, not {@code null}
     * @return the course
     */
    public static Course getDefault(GPXPath path, Instant start) {
        return new Course(
                path,
                start,
                Cyclist.getDefault(),
                Bike.getDefault(),
                new PowerProviderConstant(),
                new WindProviderNone(),
                new AeroProviderConstant());
    }

    /** @return rolling resistance, wheel bearings, gravity and aerodynamic drag, in that order */
    public static List<PowerProvider> defaultPowerProviders() {
        return List.of(
                new RollingResistancePowerProvider(),
                new WheelBearingsPowerProvider(),
                new GravPowerProvider(),
                new AeroPowerProvider());
    }

    /**
     * @param newPath another path
     * @param newStart its start time
     * @return a course with the same rider, bike and providers on another path
     */
    public Course withPath(GPXPath newPath, Instant newStart) {
        return new Course(
                newPath,
                newStart,
                cyclist,
                bike,
                cyclistPowerProvider,
                windProvider,
                aeroProvider,
                powerProviders,
                rhoKgM3);
    }

    /**
     * @param provider another cyclist power provider (power at the wheel), not {@code null}
     * @return a copy of this course, on the same path, ridden by that provider (e.g. a {@link
     *     io.github.glandais.gpx.virtual.power.cyclist.PowerProviderPaced paced} rider)
     * @throws NullPointerException when {@code provider} is null
     */
    public Course withCyclistPowerProvider(PowerProvider provider) {
        return new Course(path, start, cyclist, bike, provider, windProvider, aeroProvider, powerProviders, rhoKgM3);
    }

    /**
     * @param providers the new resistance providers
     * @return a copy of this course with other resistances (e.g. gravity only, for tests)
     */
    public Course withPowerProviders(List<PowerProvider> providers) {
        return new Course(
                path, start, cyclist, bike, cyclistPowerProvider, windProvider, aeroProvider, providers, rhoKgM3);
    }

    /** @return the path ridden (modified in place by the simulation) */
    public GPXPath getPath() {
        return path;
    }

    /** @return the time of the first point */
    public Instant getStart() {
        return start;
    }

    /** @return the rider */
    public Cyclist getCyclist() {
        return cyclist;
    }

    /** @return the bike */
    public Bike getBike() {
        return bike;
    }

    /** @return the cyclist's power provider (power at the wheel) */
    public PowerProvider getCyclistPowerProvider() {
        return cyclistPowerProvider;
    }

    /** @return the wind provider */
    public WindProvider getWindProvider() {
        return windProvider;
    }

    /** @return the aerodynamic coefficient provider */
    public AeroProvider getAeroProvider() {
        return aeroProvider;
    }

    /** @return the resistance providers, immutable */
    public List<PowerProvider> getPowerProviders() {
        return powerProviders;
    }

    /** The resistance providers as an array for the hot loop (shared: do not modify). */
    PowerProvider[] powerProviderArray() {
        return powerProviderArray;
    }

    /** @return air density, kg/m³ */
    public double getRho() {
        return rhoKgM3;
    }

    /** @return the course's optimal-speed solver, built once with the course */
    public OptimalSpeeds getOptimalSpeeds() {
        return optimalSpeeds;
    }

    @Override
    public String toString() {
        return "Course{path=" + path + ", start=" + start + ", cyclist=" + cyclist + ", bike=" + bike + '}';
    }
}
