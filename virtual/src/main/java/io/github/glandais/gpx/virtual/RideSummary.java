package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;

/**
 * Figures of a timed ride.
 *
 * @param totalTimeS time from the first to the last point, seconds
 * @param distanceM distance, metres
 * @param avgSpeedMs average speed (distance / time), m/s; NaN for a zero duration
 * @param maxSpeedMs maximum of the points' speed, m/s; NaN when no point has a speed
 * @param avgPowerW time-weighted average power, watts; NaN when the ride has no power
 * @param avgHrBpm time-weighted average heart rate, bpm; NaN when the ride has no heart rate
 * @param stoppedS time between the ride's segments (a pause from one segment's last point to the
 *     next one's first), seconds; the recorded stops a replay did not ride are in {@link
 *     QualityReport#pauses()}
 * @param stalledS time within segments below {@link MovingTime#MIN_SPEED_MS} (both ends of an
 *     interval, by their speed), seconds: a rider crawling at the 2 km/h floor
 */
public record RideSummary(
        double totalTimeS,
        double distanceM,
        double avgSpeedMs,
        double maxSpeedMs,
        double avgPowerW,
        double avgHrBpm,
        double stoppedS,
        double stalledS) {

    /**
     * @param path a timed path (its derived columns computed)
     * @return its summary
     * @throws IllegalArgumentException when the path is empty or untimed
     */
    public static RideSummary of(GPXPath path) {
        if (path.isEmpty() || path.getStartTime().isEmpty()) {
            throw new IllegalArgumentException("a ride summary needs a timed, non-empty path: " + path);
        }
        double start = GPXPath.toEpochSeconds(path.getStartTime().get());
        double end = GPXPath.toEpochSeconds(path.getEndTime().orElseThrow());
        double total = end - start;
        double distance = path.getTotalDistanceM();
        double maxSpeed = Double.NaN;
        for (int i = 0; i < path.size(); i++) {
            double v = path.get(PropertyKeys.speed, i);
            if (!Double.isNaN(v) && !(v <= maxSpeed)) {
                maxSpeed = v;
            }
        }
        double avgSpeed = total > 0 ? distance / total : Double.NaN;
        double avgPower = average(path, PropertyKeys.power, total);
        double avgHr = average(path, PropertyKeys.heartRate, total);
        double stopped = 0;
        double stalled = 0;
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] speed = path.rawColumn(PropertyKeys.speed);
        for (int i = 1; i < path.size(); i++) {
            double dt = time[i] - time[i - 1];
            if (!(dt > 0)) {
                continue;
            }
            if (path.getSegment(i) != path.getSegment(i - 1)) {
                stopped += dt;
            } else if (speed != null && speed[i] < MovingTime.MIN_SPEED_MS && speed[i - 1] < MovingTime.MIN_SPEED_MS) {
                stalled += dt;
            }
        }
        return new RideSummary(total, distance, avgSpeed, maxSpeed, avgPower, avgHr, stopped, stalled);
    }

    /** @return the time riding, {@code totalTimeS − stoppedS}, seconds */
    public double movingTimeS() {
        return totalTimeS - stoppedS;
    }

    private static double average(GPXPath path, PropertyKeys key, double total) {
        if (!path.has(key)) {
            return Double.NaN;
        }
        return path.getAverage(0, total, key);
    }
}
