package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.io.fit.FitWriteOptions;
import java.time.DateTimeException;
import java.time.ZoneId;
import picocli.CommandLine.Option;

/**
 * How the FIT output is written beyond the path: course points, course speed, pauses, time zone,
 * sub-sport, threshold power and power averaging, declared once and shared by {@code convert} and {@code virtualize} ({@code @Mixin}).
 */
final class FitOutputOptions {

    @Option(
            names = "--climb-points",
            description = "FIT course: also a course point at the start and at the summit of every climb")
    boolean climbPoints;

    @Option(
            names = "--course-speed",
            paramLabel = "KMH",
            description = "FIT course: the speed at which an untimed route (or one whose times say so: all one"
                    + " instant, or stepping back) is timed, km/h (default: 20)")
    @OptionRange(min = 0, minExclusive = true, max = 100, unit = "km/h")
    Double courseSpeedKmh;

    @Option(
            names = "--course-timing",
            paramLabel = "HOW",
            description = "FIT course of a timed track: moving (the recorded times without the stops, so that the"
                    + " virtual partner never waits), recorded (stops included) or speed (at --course-speed);"
                    + " default: moving")
    CourseTiming courseTiming;

    /** {@link FitWriteOptions.CourseTiming}, as typed on the command line. */
    enum CourseTiming {
        moving,
        recorded,
        speed;

        FitWriteOptions.CourseTiming library() {
            return FitWriteOptions.CourseTiming.valueOf(name().toUpperCase(java.util.Locale.ROOT));
        }
    }

    @Option(
            names = "--course-point-max-distance",
            paramLabel = "M",
            description = "FIT course: a waypoint farther than this from the route is not made a course point"
                    + " (said on stderr), metres (default: 200)")
    @OptionRange(min = 0, max = 1_000_000, unit = "m")
    Double coursePointMaxDistanceM;

    @Option(
            names = "--pause-threshold",
            paramLabel = "S",
            description = "FIT activity: a gap longer than this inside a segment is a pause (timer stopped),"
                    + " seconds (default: 30; a FIT source's own timer events take precedence)")
    @OptionRange(min = 0, minExclusive = true, max = 86_400, unit = "s")
    Double pauseThresholdS;

    @Option(
            names = "--time-zone",
            paramLabel = "ZONE",
            description = "FIT activity: time zone of the local time (Europe/Paris, +02:00, UTC); default: the"
                    + " offset of --start (virtualize), else the FIT source's, else UTC")
    String timeZone;

    @Option(
            names = "--fit-sub-sport",
            paramLabel = "NAME",
            description = "FIT sub_sport (virtual_activity, road, indoor_cycling, generic…); default:"
                    + " virtual_activity for the activity type VirtualRide, generic otherwise")
    String subSport;

    @Option(
            names = "--ftp",
            paramLabel = "W",
            description = "FIT activity: the rider's threshold power, W: the session gets threshold_power, intensity"
                    + " factor (NP / FTP) and TSS (default: a FIT source's threshold_power, else none)")
    @OptionRange(min = 0, minExclusive = true, max = 2500, unit = "W")
    Double ftpW;

    @Option(
            names = "--exclude-power-zeros",
            description = "FIT activity: average power over the non-zero values only (by default zeros count, as"
                    + " devices average unless set to exclude them)")
    boolean excludePowerZeros;

    /**
     * @param defaultZone the zone when {@code --time-zone} is not given, may be null
     * @return the writer options these flags choose
     * @throws IllegalArgumentException for an invalid value, naming the option
     */
    FitWriteOptions options(ZoneId defaultZone) {
        FitWriteOptions o = FitWriteOptions.defaults().withClimbCoursePoints(climbPoints);
        if (courseSpeedKmh != null) {
            if (!(courseSpeedKmh > 0) || courseSpeedKmh.isInfinite()) {
                throw new IllegalArgumentException("--course-speed must be > 0 km/h, got " + courseSpeedKmh);
            }
            o = o.withCourseSpeedMs(courseSpeedKmh / 3.6);
        }
        if (courseTiming != null) {
            o = o.withCourseTiming(courseTiming.library());
        }
        if (coursePointMaxDistanceM != null) {
            // in [0, 1 000 000] m (@OptionRange, checked before the command runs)
            o = o.withCoursePointMaxDistanceM(coursePointMaxDistanceM);
        }
        if (pauseThresholdS != null) {
            if (!(pauseThresholdS > 0)) {
                throw new IllegalArgumentException("--pause-threshold must be > 0 s, got " + pauseThresholdS);
            }
            o = o.withPauseThresholdS(pauseThresholdS);
        }
        ZoneId zone = defaultZone;
        if (timeZone != null) {
            try {
                zone = ZoneId.of(timeZone);
            } catch (DateTimeException e) {
                throw new IllegalArgumentException("--time-zone: not a time zone or offset: " + timeZone, e);
            }
        }
        o = o.withZone(zone);
        if (ftpW != null) {
            // in (0, 2500] W (@OptionRange, checked before the command runs)
            o = o.withThresholdPowerW(ftpW);
        }
        o = o.withAveragePowerIncludingZeros(!excludePowerZeros);
        if (subSport != null) {
            try {
                o = o.withSubSport(subSport);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("--fit-sub-sport: " + e.getMessage(), e);
            }
        }
        return o;
    }

    /** @return the options given on the command line, by name (they do not apply to a FIT → FIT edit) */
    java.util.List<String> givenOptions() {
        java.util.List<String> given = new java.util.ArrayList<>();
        if (climbPoints) {
            given.add("--climb-points");
        }
        if (courseSpeedKmh != null) {
            given.add("--course-speed");
        }
        if (courseTiming != null) {
            given.add("--course-timing");
        }
        if (coursePointMaxDistanceM != null) {
            given.add("--course-point-max-distance");
        }
        if (pauseThresholdS != null) {
            given.add("--pause-threshold");
        }
        if (timeZone != null) {
            given.add("--time-zone");
        }
        if (subSport != null) {
            given.add("--fit-sub-sport");
        }
        return given;
    }
}
