package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.fit.NormalizedPower;
import java.util.Arrays;

/**
 * Figures of a timed ride. A ride of several segments (the virtual ride pauses at each segment
 * break, {@link VirtualizeService}) is moving inside its segments only: the pauses count in {@code
 * totalTimeS}, not in {@code movingTimeS}, and the averages are over the moving time.
 *
 * @param totalTimeS time from the first to the last point, seconds (pauses included)
 * @param distanceM travel distance (inside segments), metres
 * @param avgSpeedMs average moving speed (distance / moving time), m/s; NaN for a zero moving time
 * @param maxSpeedMs maximum of the points' speed, m/s; NaN when no point has a speed
 * @param avgPowerW time-weighted average power over the moving time, watts; NaN when the ride has no
 *     power
 * @param avgHrBpm time-weighted average heart rate over the moving time, bpm; NaN when the ride has
 *     no heart rate
 * @param movingTimeS time inside segments, seconds: {@code totalTimeS} minus the pauses between
 *     segments (equal to it for one segment)
 * @param stalledS time within segments below {@link MovingTime#MIN_SPEED_MS} (both ends of an
 *     interval, by their speed), seconds: a rider crawling at the 2 km/h floor; the recorded stops a
 *     replay did not ride are in {@link QualityReport#pauses()}
 * @param normalizedPowerW normalized power, watts, as the ride's FIT session carries it ({@link
 *     NormalizedPower#ofPath}: 30 s rolling mean, fourth-power mean, pauses left out); NaN without
 *     power or with fewer than 30 s of it
 */
public record RideSummary(
        double totalTimeS,
        double distanceM,
        double avgSpeedMs,
        double maxSpeedMs,
        double avgPowerW,
        double avgHrBpm,
        double movingTimeS,
        double stalledS,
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
        double[] elapsed = path.derivedValues(PropertyKeys.elapsed);
        double[][] runs = movingRuns(path, elapsed);
        double moving = 0;
        for (double[] r : runs) {
            moving += r[1] - r[0];
        }
        double avgSpeed = moving > 0 ? distance / moving : Double.NaN;
        double avgPower = average(path, PropertyKeys.power, runs, moving);
        double avgHr = average(path, PropertyKeys.heartRate, runs, moving);
        double stalled = 0;
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] speed = path.rawColumn(PropertyKeys.speed);
        for (int i = 1; i < path.size() && speed != null; i++) {
            double dt = time[i] - time[i - 1];
            if (dt > 0
                    && !path.isSegmentStart(i)
                    && speed[i] < MovingTime.MIN_SPEED_MS
                    && speed[i - 1] < MovingTime.MIN_SPEED_MS) {
                stalled += dt;
            }
        }
        return new RideSummary(
                total, distance, avgSpeed, maxSpeed, avgPower, avgHr, moving, stalled, NormalizedPower.ofPath(path));
    }

    /** @return the pauses between segments, {@code totalTimeS − movingTimeS}, seconds */
    public double stoppedS() {
        return totalTimeS - movingTimeS;
    }

    /** Per segment: its first and last elapsed time (segments without a time are left out). */
    private static double[][] movingRuns(GPXPath path, double[] elapsed) {
        int n = path.size();
        int count = path.getGapCount() + 1;
        double[][] runs = new double[count][];
        int r = 0;
        double first = Double.NaN;
        double last = Double.NaN;
        for (int i = 0; i <= n; i++) {
            if (i == n || (i > 0 && path.isSegmentStart(i))) {
                if (!Double.isNaN(first)) {
                    runs[r++] = new double[] {first, last};
                }
                first = Double.NaN;
                last = Double.NaN;
                if (i == n) {
                    break;
                }
            }
            double t = elapsed[i];
            if (!Double.isNaN(t)) {
                if (Double.isNaN(first)) {
                    first = t;
                }
                last = Math.max(last, t);
                if (Double.isNaN(last)) {
                    last = t;
                }
            }
        }
        return Arrays.copyOf(runs, r);
    }

    private static double average(GPXPath path, PropertyKeys key, double[][] runs, double moving) {
        if (!path.has(key)) {
            return Double.NaN;
        }
        if (runs.length == 1 || !(moving > 0)) {
            return path.getAverage(runs[0][0], runs[runs.length - 1][1], key);
        }
        double sum = 0;
        for (double[] r : runs) {
            if (r[1] > r[0]) {
                sum += path.getAverage(r[0], r[1], key) * (r[1] - r[0]);
            }
        }
        return sum / moving;
    }
}
