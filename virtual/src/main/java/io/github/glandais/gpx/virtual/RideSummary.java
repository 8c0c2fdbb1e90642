package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.fit.NormalizedPower;

/**
 * Figures of a timed ride.
 *
 * @param totalTimeS time from the first to the last point, seconds
 * @param distanceM distance, metres
 * @param avgSpeedMs average speed (distance / time), m/s; NaN for a zero duration
 * @param maxSpeedMs maximum of the points' speed, m/s; NaN when no point has a speed
 * @param avgPowerW time-weighted average power, watts; NaN when the ride has no power
 * @param avgHrBpm time-weighted average heart rate, bpm; NaN when the ride has no heart rate
 * @param normalizedPowerW normalized power, watts, as the ride's FIT session carries it ({@link
 *     NormalizedPower#ofPath}: 30 s rolling mean, fourth-power mean); NaN without power or with
 *     fewer than 30 s of it
 */
public record RideSummary(
        double totalTimeS,
        double distanceM,
        double avgSpeedMs,
        double maxSpeedMs,
        double avgPowerW,
        double avgHrBpm,
        double normalizedPowerW) {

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
        return new RideSummary(total, distance, avgSpeed, maxSpeed, avgPower, avgHr, NormalizedPower.ofPath(path));
    }

    private static double average(GPXPath path, PropertyKeys key, double total) {
        if (!path.has(key)) {
            return Double.NaN;
        }
        return path.getAverage(0, total, key);
    }
}
