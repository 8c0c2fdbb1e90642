package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.io.fit.FitWriteOptions;
import java.time.DateTimeException;
import java.time.ZoneId;
import picocli.CommandLine.Option;

/**
 * How the FIT output is written beyond the path: course points, course speed, pauses, time zone and
 * sub-sport, declared once and shared by {@code convert} and {@code virtualize} ({@code @Mixin}).
 */
final class FitOutputOptions {

    @Option(
            names = "--climb-points",
            description = "FIT course: also a course point at the start and at the summit of every climb")
    boolean climbPoints;

    @Option(
            names = "--course-speed",
            paramLabel = "KMH",
            description = "FIT course: the speed at which an untimed route is timed, km/h (default: 20)")
    Double courseSpeedKmh;

    @Option(
            names = "--pause-threshold",
            paramLabel = "S",
            description = "FIT activity: a gap longer than this inside a segment is a pause (timer stopped),"
                    + " seconds (default: 30; a FIT source's own timer events take precedence)")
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
