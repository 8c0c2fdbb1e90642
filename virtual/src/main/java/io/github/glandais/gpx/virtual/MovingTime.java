package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;

/**
 * The moving time of a recorded ride, the figure a replay is judged by: the sum of the record
 * intervals of at most {@value #MAX_INTERVAL_S} s whose window of ±{@value #HALF_WINDOW_S} s around
 * the interval's middle advances more than {@value #MIN_SPEED_MS} m/s of recorded distance (the
 * path's distance column). Other intervals are pauses: stops (GPS jitter while standing) and
 * recording gaps (the device paused or lost). Stateless.
 */
public final class MovingTime {

    /** The slowest riding speed, m/s. */
    public static final double MIN_SPEED_MS = 1.0;

    /** The longest record interval that is riding, seconds: a longer one is a recording gap. */
    public static final double MAX_INTERVAL_S = 10.0;

    /** Half the window the speed is measured on, seconds. */
    public static final double HALF_WINDOW_S = 5.0;

    private MovingTime() {}

    /**
     * @param path a path with derived columns (untimed points make their intervals pauses)
     * @return per point i, whether the interval from point i − 1 to i is riding ({@code [0]} false);
     *     an untimed path gives all false
     */
    public static boolean[] movingIntervals(GPXPath path) {
        int n = path.size();
        boolean[] moving = new boolean[n];
        double[] time = path.rawColumn(PropertyKeys.time);
        double[] dist = path.rawColumn(PropertyKeys.dist);
        if (time == null || dist == null || n < 2) {
            return moving;
        }
        // two monotone pointers (amortised O(n)); the window never crosses an interval over 10 s
        int lo = 0;
        int hi = 0;
        int runStart = 0;
        for (int i = 1; i < n; i++) {
            double dt = time[i] - time[i - 1];
            if (!(dt >= 0 && dt <= MAX_INTERVAL_S)) {
                runStart = i;
            }
            if (!(dt > 0 && dt <= MAX_INTERVAL_S)) {
                continue;
            }
            double mid = (time[i] + time[i - 1]) / 2;
            while (lo + 1 <= i - 1 && time[lo + 1] <= mid - HALF_WINDOW_S) {
                lo++;
            }
            int from = Math.max(lo, runStart);
            if (hi < i) {
                hi = i;
            }
            while (hi + 1 < n && time[hi] < mid + HALF_WINDOW_S) {
                double next = time[hi + 1] - time[hi];
                if (!(next >= 0 && next <= MAX_INTERVAL_S)) {
                    break;
                }
                hi++;
            }
            double span = time[hi] - time[from];
            double advance = dist[hi] - dist[from];
            moving[i] = span > 0 && advance / span > MIN_SPEED_MS;
        }
        return moving;
    }

    /**
     * @param path a recorded ride with derived columns
     * @return its moving time, seconds (0 for an untimed path)
     */
    public static double movingTimeS(GPXPath path) {
        boolean[] moving = movingIntervals(path);
        double[] time = path.rawColumn(PropertyKeys.time);
        double s = 0;
        for (int i = 1; i < moving.length; i++) {
            if (moving[i]) {
                s += time[i] - time[i - 1];
            }
        }
        return s;
    }
}
