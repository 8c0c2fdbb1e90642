package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.Arrays;

/** Where a ride is sampled for training and evaluation (every 5 s where HR and power were recorded). */
final class Samples {

    /** Sampling step, seconds of elapsed time. */
    static final double STEP_S = 5.0;

    /** The recorded point nearest to a sample time must be at most this far, seconds. */
    static final double MAX_OFFSET_S = STEP_S / 2;

    /** Recorded heart rates below this are sensor dropouts (0 = no contact), bpm. */
    static final double MIN_VALID_HR_BPM = 30.0;

    private Samples() {}

    /**
     * Makes sure the path has elapsed times (computing the derived columns if only times are there).
     *
     * @param path a path
     * @param label how to name the path in an error message
     * @throws IllegalArgumentException if no point of the path has a time
     */
    static void requireTimed(GPXPath path, String label) {
        if (path.rawColumn(PropertyKeys.elapsed) == null || path.count(PropertyKeys.elapsed) == 0) {
            if (path.count(PropertyKeys.time) == 0) {
                throw new IllegalArgumentException(label + " has no time: heart rate needs timed points");
            }
            path.computeArrays();
        }
    }

    /** @return how many points have a valid recorded heart rate (≥ 30 bpm) */
    static int countValidHr(GPXPath path) {
        double[] hr = path.rawColumn(PropertyKeys.heartRate);
        int n = 0;
        if (hr != null) {
            for (int i = 0; i < path.size(); i++) {
                if (hr[i] >= MIN_VALID_HR_BPM) {
                    n++;
                }
            }
        }
        return n;
    }

    /** @return the first valid recorded heart rate (≥ 30 bpm) in point order, NaN when none */
    static double firstValidHr(GPXPath path) {
        double[] hr = path.rawColumn(PropertyKeys.heartRate);
        if (hr != null) {
            for (int i = 0; i < path.size(); i++) {
                if (hr[i] >= MIN_VALID_HR_BPM) {
                    return hr[i];
                }
            }
        }
        return Double.NaN;
    }

    /**
     * The sample times of a ride: 0, 5, 10, … s of elapsed time up to the last timed point, keeping a
     * time when the recorded point nearest to it (among the points with a time, in time order) is at
     * most {@value #MAX_OFFSET_S} s away and has a power and a heart rate ≥ {@value #MIN_VALID_HR_BPM}
     * bpm.
     *
     * @param path a path with elapsed times (see {@link #requireTimed})
     * @return the kept times, elapsed seconds, ascending
     */
    static double[] sampleTimesS(GPXPath path) {
        int n = path.size();
        double[] elapsed = path.rawColumn(PropertyKeys.elapsed);
        double[] hr = path.rawColumn(PropertyKeys.heartRate);
        double[] power = path.rawColumn(PropertyKeys.power);
        if (elapsed == null || hr == null || power == null || n == 0) {
            return new double[0];
        }
        // the timed points in time order (as GPXPath.getAverage sees them)
        double[] t = new double[n];
        boolean[] ok = new boolean[n];
        int m = 0;
        for (int i = 0; i < n; i++) {
            double e = elapsed[i];
            if (!Double.isNaN(e) && (m == 0 || e >= t[m - 1])) {
                t[m] = e;
                ok[m] = hr[i] >= MIN_VALID_HR_BPM && !Double.isNaN(power[i]);
                m++;
            }
        }
        if (m == 0) {
            return new double[0];
        }
        double last = t[m - 1];
        double[] out = new double[(int) Math.floor(Math.max(0, last) / STEP_S) + 1];
        int count = 0;
        int j = 0;
        for (int k = 0; k * STEP_S <= last; k++) {
            double s = k * STEP_S;
            while (j + 1 < m && t[j + 1] <= s) {
                j++;
            }
            // nearest of t[j] (<= s, or the first point) and t[j + 1] (> s)
            int nearest = j;
            if (j + 1 < m && Math.abs(t[j + 1] - s) < Math.abs(s - t[j])) {
                nearest = j + 1;
            }
            if (Math.abs(t[nearest] - s) <= MAX_OFFSET_S && ok[nearest]) {
                out[count++] = s;
            }
        }
        return Arrays.copyOf(out, count);
    }
}
