package io.github.glandais.gpx.io.fit;

import com.garmin.fit.SubSport;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.elevation.GainPreset;
import java.time.Instant;
import java.time.ZoneId;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * How {@link FitFileWriter} writes one file beyond the path itself: course points, the times of an
 * untimed course, pauses, the elevation-gain rule, the time zone, the sub-sport label and the FIT
 * source of a FIT → FIT rewrite. Immutable; every {@code with…} method returns a copy.
 *
 * <table>
 *   <caption>Defaults</caption>
 *   <tr><th>option</th><th>default</th></tr>
 *   <tr><td>{@link #withWaypoints(List) waypoints}</td><td>none (a course gets one course point per
 *       waypoint given)</td></tr>
 *   <tr><td>{@link #withClimbCoursePoints(boolean) climb course points}</td><td>off</td></tr>
 *   <tr><td>{@link #withCourseSpeedMs(double) course speed}</td><td>{@value #DEFAULT_COURSE_SPEED_MS} m/s
 *       (20 km/h) for an untimed course</td></tr>
 *   <tr><td>{@link #withCourseStart(Instant) course start}</td><td>the writer's clock</td></tr>
 *   <tr><td>{@link #withPauseThresholdS(double) pause threshold}</td><td>{@value #DEFAULT_PAUSE_THRESHOLD_S} s</td></tr>
 *   <tr><td>{@link #withGainPreset(GainPreset) gain preset}</td><td>{@link GainPreset#BAROMETRIC} with a
 *       FIT source, {@link GainPreset#GPS} otherwise</td></tr>
 *   <tr><td>{@link #withZone(ZoneId) zone}</td><td>the source's local offset, else UTC</td></tr>
 *   <tr><td>{@link #withSubSport(String) sub-sport}</td><td>{@code virtual_activity} when the path's
 *       activity type is {@code VirtualRide}, else {@code generic}</td></tr>
 *   <tr><td>{@link #withSource(FitSource) source}</td><td>none</td></tr>
 *   <tr><td>{@link #withThresholdPowerW(double) threshold power}</td><td>none ({@code NaN}): the FIT
 *       source's {@code threshold_power} when it has one, else no IF/TSS</td></tr>
 *   <tr><td>{@link #withAveragePowerIncludingZeros(boolean) average power}</td><td>zeros included</td></tr>
 *   <tr><td>{@link #withCoursePointMaxDistanceM(double) course point distance}</td><td>{@value
 *       #DEFAULT_COURSE_POINT_MAX_DISTANCE_M} m</td></tr>
 *   <tr><td>{@link #withCourseTiming(CourseTiming) course timing}</td><td>{@link CourseTiming#MOVING}</td></tr>
 *   <tr><td>{@link #withCourseName(String) course name}</td><td>none: an unnamed path gives "Course"</td></tr>
 * </table>
 */
public final class FitWriteOptions {

    /** Speed of the virtual partner on an untimed course: 20 km/h, m/s. */
    public static final double DEFAULT_COURSE_SPEED_MS = 20.0 / 3.6;

    /**
     * A gap between two points of one segment longer than this, seconds, is a pause (the timer is
     * stopped over it), as a device's auto-pause would have done.
     */
    public static final double DEFAULT_PAUSE_THRESHOLD_S = 30.0;

    /**
     * A waypoint farther than this from the path, metres, is not pinned as a course point (a device
     * would prompt it at the nearest point of the route, kilometres away from it): 200 m.
     */
    public static final double DEFAULT_COURSE_POINT_MAX_DISTANCE_M = 200.0;

    /**
     * How a COURSE made from a timed path is timed (an untimed path, or one whose times say it is
     * untimed, is always timed at the {@link #courseSpeedMs() course speed}).
     */
    public enum CourseTiming {
        /**
         * The recorded times with the stops taken out (the default): a step slower than {@link
         * #STOP_SPEED_MS} takes the time of the path's moving speed over its distance, so the virtual
         * partner never waits where the rider stopped.
         */
        MOVING,
        /** The recorded times as they are, stops included. */
        RECORDED,
        /** The recorded times ignored: the course is timed at the constant course speed. */
        SPEED;

        /** A step slower than this, m/s (1.8 km/h), is a stop for {@link #MOVING}. */
        public static final double STOP_SPEED_MS = 0.5;
    }

    /** Upper bound of a threshold power, W (FIT's {@code threshold_power} is a uint16). */
    public static final double MAX_THRESHOLD_POWER_W = 65_535;

    private static final FitWriteOptions DEFAULTS = new FitWriteOptions(
            List.of(),
            false,
            DEFAULT_COURSE_SPEED_MS,
            null,
            DEFAULT_PAUSE_THRESHOLD_S,
            null,
            null,
            null,
            null,
            Double.NaN,
            true,
            DEFAULT_COURSE_POINT_MAX_DISTANCE_M,
            CourseTiming.MOVING,
            null);

    private final List<GPXWaypoint> waypoints;
    private final boolean climbCoursePoints;
    private final double courseSpeedMs;
    private final Instant courseStart;
    private final double pauseThresholdS;
    private final GainPreset gainPreset;
    private final ZoneId zone;
    private final String subSport;
    private final FitSource source;
    private final double thresholdPowerW;
    private final boolean averagePowerIncludesZeros;
    private final double coursePointMaxDistanceM;
    private final CourseTiming courseTiming;
    private final String courseName;

    private FitWriteOptions(
            List<GPXWaypoint> waypoints,
            boolean climbCoursePoints,
            double courseSpeedMs,
            Instant courseStart,
            double pauseThresholdS,
            GainPreset gainPreset,
            ZoneId zone,
            String subSport,
            FitSource source,
            double thresholdPowerW,
            boolean averagePowerIncludesZeros,
            double coursePointMaxDistanceM,
            CourseTiming courseTiming,
            String courseName) {
        this.waypoints = List.copyOf(waypoints);
        this.climbCoursePoints = climbCoursePoints;
        this.courseSpeedMs = courseSpeedMs;
        this.courseStart = courseStart;
        this.pauseThresholdS = pauseThresholdS;
        this.gainPreset = gainPreset;
        this.zone = zone;
        this.subSport = subSport;
        this.source = source;
        this.thresholdPowerW = thresholdPowerW;
        this.averagePowerIncludesZeros = averagePowerIncludesZeros;
        this.coursePointMaxDistanceM = coursePointMaxDistanceM;
        this.courseTiming = courseTiming;
        this.courseName = courseName;
    }

    /** @return the defaults (see the class documentation) */
    public static FitWriteOptions defaults() {
        return DEFAULTS;
    }

    /**
     * @param waypoints waypoints that a COURSE writes as course points, each at the nearest point of
     *     the path (ignored for an ACTIVITY)
     * @return a copy with these waypoints
     */
    public FitWriteOptions withWaypoints(List<GPXWaypoint> waypoints) {
        Objects.requireNonNull(waypoints, "waypoints");
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param on whether a COURSE also gets a course point at the start and at the summit of every
     *     climb ({@link io.github.glandais.gpx.climb.ClimbDetector})
     * @return a copy
     */
    public FitWriteOptions withClimbCoursePoints(boolean on) {
        return new FitWriteOptions(
                waypoints,
                on,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param speedMs the constant speed at which an untimed course is timed, m/s, finite and {@code >
     *     0}
     * @return a copy
     * @throws IllegalArgumentException when the speed is not finite and positive
     */
    public FitWriteOptions withCourseSpeedMs(double speedMs) {
        if (!(speedMs > 0) || Double.isInfinite(speedMs)) {
            throw new IllegalArgumentException("course speed must be finite and > 0 m/s, got " + speedMs);
        }
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                speedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param start the start time of an untimed course, {@code null} for the writer's clock
     * @return a copy
     */
    public FitWriteOptions withCourseStart(Instant start) {
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                start,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param seconds a gap inside a segment longer than this is a pause, seconds, {@code > 0}
     *     ({@code Double.POSITIVE_INFINITY}: only segment breaks are pauses)
     * @return a copy
     * @throws IllegalArgumentException when not {@code > 0}
     */
    public FitWriteOptions withPauseThresholdS(double seconds) {
        if (!(seconds > 0)) {
            throw new IllegalArgumentException("pause threshold must be > 0 s, got " + seconds);
        }
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                seconds,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param preset the rule of the summaries' total ascent/descent, {@code null} for the default
     *     (barometric for a FIT source, GPS otherwise)
     * @return a copy
     */
    public FitWriteOptions withGainPreset(GainPreset preset) {
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                preset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param zone the time zone of {@code activity.local_timestamp}, {@code null} for the default (the
     *     source's offset, else UTC)
     * @return a copy
     */
    public FitWriteOptions withZone(ZoneId zone) {
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param subSport a FIT sub-sport name, case-insensitive ({@code "virtual_activity"}, {@code
     *     "road"}, {@code "generic"}, …), {@code null} for the default
     * @return a copy
     * @throws IllegalArgumentException for a name FIT does not define
     */
    public FitWriteOptions withSubSport(String subSport) {
        String key = subSport == null ? null : subSportOf(subSport).name();
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                key,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param source what the FIT file the path was read from said (timer events, devices, local
     *     offset), {@code null} for none
     * @return a copy
     */
    public FitWriteOptions withSource(FitSource source) {
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param watts the rider's threshold power (FTP), W, finite and {@code > 0}, or {@code NaN} for
     *     none (the default: a FIT source's session {@code threshold_power} when it has one); with one,
     *     an activity's session gets {@code threshold_power}, {@code intensity_factor} (NP / FTP) and
     *     {@code training_stress_score}
     * @return a copy
     * @throws IllegalArgumentException when not {@code NaN} and not finite and positive
     */
    public FitWriteOptions withThresholdPowerW(double watts) {
        if (!Double.isNaN(watts) && !(watts > 0 && watts < MAX_THRESHOLD_POWER_W)) {
            throw new IllegalArgumentException(
                    "threshold power must be > 0 and < " + (int) MAX_THRESHOLD_POWER_W + " W, got " + watts);
        }
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                watts,
                averagePowerIncludesZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /**
     * @param includeZeros whether zero power (coasting) counts in the summaries' average power
     *     (default {@code true}, what 5 of the 7 corpus rides with a device average show; {@code false}: the mean of
     *     the non-zero values, a device's "exclude zeros" setting). Max power, normalized power and
     *     work are the same either way.
     * @return a copy
     */
    public FitWriteOptions withAveragePowerIncludingZeros(boolean includeZeros) {
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                includeZeros,
                coursePointMaxDistanceM,
                courseTiming,
                courseName);
    }

    /** @return the threshold power, W, {@code NaN} when none was given */
    public double thresholdPowerW() {
        return thresholdPowerW;
    }

    /** @return whether zero power counts in the average power */
    public boolean averagePowerIncludesZeros() {
        return averagePowerIncludesZeros;
    }

    /** @return the waypoints to write as course points */
    public List<GPXWaypoint> waypoints() {
        return waypoints;
    }

    /** @return whether climbs become course points */
    public boolean climbCoursePoints() {
        return climbCoursePoints;
    }

    /** @return the speed of an untimed course, m/s */
    public double courseSpeedMs() {
        return courseSpeedMs;
    }

    /** @return the start of an untimed course, {@code null} for the writer's clock */
    public Instant courseStart() {
        return courseStart;
    }

    /** @return the pause threshold, seconds */
    public double pauseThresholdS() {
        return pauseThresholdS;
    }

    /** @return the gain preset, {@code null} for the default */
    public GainPreset gainPreset() {
        return gainPreset;
    }

    /** @return the time zone, {@code null} for the default */
    public ZoneId zone() {
        return zone;
    }

    /** @return the sub-sport name (upper case, as FIT names it), {@code null} for the default */
    public String subSport() {
        return subSport;
    }

    /** @return the FIT source, {@code null} when none */
    public FitSource source() {
        return source;
    }

    /**
     * @param metres the farthest a waypoint may be from the path to become a course point, metres,
     *     {@code >= 0} (infinity: every waypoint); farther ones are left out with a warning
     * @return a copy
     * @throws IllegalArgumentException when the distance is negative or NaN
     */
    public FitWriteOptions withCoursePointMaxDistanceM(double metres) {
        if (!(metres >= 0)) {
            throw new IllegalArgumentException("course point distance must be >= 0 m, got " + metres);
        }
        return copy(metres, courseTiming, courseName);
    }

    /**
     * @param timing how a COURSE made from a timed path is timed
     * @return a copy
     */
    public FitWriteOptions withCourseTiming(CourseTiming timing) {
        return copy(coursePointMaxDistanceM, Objects.requireNonNull(timing, "timing"), courseName);
    }

    /**
     * @param name the name of a COURSE whose path has none (such as the input file's base name),
     *     {@code null} for {@code "Course"}
     * @return a copy
     */
    public FitWriteOptions withCourseName(String name) {
        return copy(coursePointMaxDistanceM, courseTiming, name == null || name.isBlank() ? null : name);
    }

    /** @return the farthest a waypoint may be from the path to become a course point, metres */
    public double coursePointMaxDistanceM() {
        return coursePointMaxDistanceM;
    }

    /** @return how a COURSE made from a timed path is timed */
    public CourseTiming courseTiming() {
        return courseTiming;
    }

    /** @return the name of a COURSE whose path has none, {@code null} when not given */
    public String courseName() {
        return courseName;
    }

    private FitWriteOptions copy(double maxDistanceM, CourseTiming timing, String name) {
        return new FitWriteOptions(
                waypoints,
                climbCoursePoints,
                courseSpeedMs,
                courseStart,
                pauseThresholdS,
                gainPreset,
                zone,
                subSport,
                source,
                thresholdPowerW,
                averagePowerIncludesZeros,
                maxDistanceM,
                timing,
                name);
    }

    static SubSport subSportOf(String name) {
        String key = name.trim().toUpperCase(Locale.ROOT).replace(' ', '_').replace('-', '_');
        for (SubSport s : SubSport.values()) {
            if (s != SubSport.INVALID && s.name().equals(key)) {
                return s;
            }
        }
        throw new IllegalArgumentException("unknown FIT sub-sport '" + name
                + "': expected a FIT sub_sport name such as virtual_activity, road, indoor_cycling or generic");
    }

    @Override
    public String toString() {
        return "FitWriteOptions{waypoints=" + waypoints.size() + ", climbCoursePoints=" + climbCoursePoints
                + ", courseSpeedMs=" + courseSpeedMs + ", courseStart=" + courseStart + ", pauseThresholdS="
                + pauseThresholdS + ", gainPreset=" + gainPreset + ", zone=" + zone + ", subSport=" + subSport
                + ", source=" + source + ", thresholdPowerW=" + thresholdPowerW + ", averagePowerIncludesZeros="
                + averagePowerIncludesZeros + ", coursePointMaxDistanceM=" + coursePointMaxDistanceM
                + ", courseTiming=" + courseTiming + ", courseName=" + courseName + '}';
    }
}
