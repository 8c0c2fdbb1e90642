package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.Arrays;

/**
 * A ride as the personal heart-rate model sees it: the power on a 1 s grid of elapsed time and the
 * recorded heart rate at the 5 s sample times. Inside a recording gap (consecutive points more than
 * {@value PersonalHRModel#MAX_RECORD_INTERVAL_S} s apart) the power is 0 W: the rider is stopped. Power above {@value PersonalHRModel#MAX_POWER_W} W, negative
 * or NaN is missing; heart rates below {@value Samples#MIN_VALID_HR_BPM} bpm are dropouts. Points
 * without a time or going back in time are skipped, as {@link GPXPath#getAverage} skips them.
 */
final class RideSeries {

    /** Power per grid second k (mean of the interpolated power over [k − 1, k]), W; {@code [0]} at 0. */
    final double[] power1s;

    /** The last elapsed time of the ride, s. */
    final double lastS;

    /** Sample times (multiples of 5 s) where the nearest point has both a heart rate and a power. */
    final double[] sampleS;

    /** The recorded heart rate at each sample time (interpolated among valid ones), bpm. */
    final double[] sampleHr;

    /** The first valid recorded heart rate, bpm, NaN when none. */
    final double firstHr;

    /** The elapsed time of the first valid recorded heart rate, s (0 when none). */
    final double firstHrS;

    /** The timed points' elapsed times, in time order. */
    private final double[] times;

    private RideSeries(
            double[] power1s,
            double lastS,
            double[] sampleS,
            double[] sampleHr,
            double firstHr,
            double firstHrS,
            double[] times) {
        this.power1s = power1s;
        this.lastS = lastS;
        this.sampleS = sampleS;
        this.sampleHr = sampleHr;
        this.firstHr = firstHr;
        this.firstHrS = firstHrS;
        this.times = times;
    }

    /**
     * Recorded time counts the intervals between consecutive points of at most {@value
     * PersonalHRModel#MAX_RECORD_INTERVAL_S} s from the first heart rate on: pauses and recording gaps
     * do not count.
     *
     * @param recordedS a recorded time from the first heart rate, s
     * @return the elapsed time at which it is reached, s; +∞ when the ride has less recorded time
     */
    double elapsedAtRecorded(double recordedS) {
        if (recordedS <= 0) {
            return firstHrS;
        }
        double acc = 0;
        for (int i = 1; i < times.length; i++) {
            if (times[i] <= firstHrS) {
                continue;
            }
            double from = Math.max(times[i - 1], firstHrS);
            double d = times[i] - from;
            if (times[i] - times[i - 1] <= PersonalHRModel.MAX_RECORD_INTERVAL_S) {
                if (acc + d >= recordedS) {
                    return from + (recordedS - acc);
                }
                acc += d;
            }
        }
        return Double.POSITIVE_INFINITY;
    }

    /** @return the recorded time from the first heart rate to the end, s */
    double recordedS() {
        double acc = 0;
        for (int i = 1; i < times.length; i++) {
            if (times[i] > firstHrS && times[i] - times[i - 1] <= PersonalHRModel.MAX_RECORD_INTERVAL_S) {
                acc += times[i] - Math.max(times[i - 1], firstHrS);
            }
        }
        return acc;
    }

    static boolean validPower(double p) {
        return p >= 0 && p <= PersonalHRModel.MAX_POWER_W;
    }

    /**
     * @param path a path
     * @param label how to name it in errors
     * @return its series
     * @throws IllegalArgumentException if it has no time or no valid power
     * @throws LimitExceededException if it lasts more than {@link Limits#maxDurationS()} (defaults)
     */
    static RideSeries of(GPXPath path, String label) {
        Samples.requireTimed(path, label);
        int n = path.size();
        double[] elapsed = path.rawColumn(PropertyKeys.elapsed);
        double[] power = path.rawColumn(PropertyKeys.power);
        double[] hr = path.rawColumn(PropertyKeys.heartRate);
        // timed points in time order
        double[] t = new double[n];
        double[] p = new double[n];
        double[] h = new double[n];
        int m = 0;
        for (int i = 0; i < n; i++) {
            double e = elapsed[i];
            if (!Double.isNaN(e) && (m == 0 || e >= t[m - 1])) {
                t[m] = e;
                p[m] = power == null ? Double.NaN : power[i];
                h[m] = hr == null ? Double.NaN : hr[i];
                m++;
            }
        }
        double lastS = m == 0 ? 0 : Math.max(0, t[m - 1]);
        double maxS = Limits.defaults().maxDurationS();
        if (lastS > maxS) {
            throw new LimitExceededException("the heart-rate simulation", path.getName(), "seconds", lastS, maxS);
        }
        // power: piecewise linear through the valid values, with its running integral
        double[] pt = new double[m];
        double[] pv = new double[m];
        int mp = 0;
        for (int i = 0; i < m; i++) {
            if (validPower(p[i])) {
                pt[mp] = t[i];
                pv[mp] = p[i];
                mp++;
            }
        }
        if (mp == 0) {
            throw new IllegalArgumentException(label + " has no power (0 to " + PersonalHRModel.MAX_POWER_W
                    + " W): the heart-rate model needs it");
        }
        double[] integral = new double[mp];
        for (int i = 1; i < mp; i++) {
            integral[i] = integral[i - 1] + (pt[i] - pt[i - 1]) * (pv[i] + pv[i - 1]) / 2;
        }
        int steps = (int) Math.ceil(lastS) + 1;
        double[] grid = new double[steps];
        Prefix prefix = new Prefix(pt, pv, integral, mp);
        double prev = prefix.integralTo(0);
        grid[0] = prefix.valueAt(0);
        for (int k = 1; k < steps; k++) {
            double cur = prefix.integralTo(k);
            grid[k] = cur - prev;
            prev = cur;
        }
        // the rider is stopped in a recording gap (timer paused): 0 W inside it
        for (int i = 1; i < m; i++) {
            if (t[i] - t[i - 1] > PersonalHRModel.MAX_RECORD_INTERVAL_S) {
                int from = (int) Math.floor(t[i - 1]) + 2;
                int to = Math.min(steps - 1, (int) Math.ceil(t[i]) - 1);
                for (int k = Math.max(1, from); k <= to; k++) {
                    grid[k] = 0;
                }
            }
        }
        // heart rate samples every 5 s
        double[] ht = new double[m];
        double[] hv = new double[m];
        int mh = 0;
        for (int i = 0; i < m; i++) {
            if (h[i] >= Samples.MIN_VALID_HR_BPM) {
                ht[mh] = t[i];
                hv[mh] = h[i];
                mh++;
            }
        }
        double firstHr = mh == 0 ? Double.NaN : hv[0];
        double firstHrS = mh == 0 ? 0 : Math.max(0, ht[0]);
        double[] ss = new double[(int) Math.floor(lastS / Samples.STEP_S) + 1];
        double[] sh = new double[ss.length];
        int count = 0;
        if (m > 0 && mh > 0) {
            int j = 0;
            int jh = 0;
            for (int k = 0; k * Samples.STEP_S <= lastS; k++) {
                double s = k * Samples.STEP_S;
                while (j + 1 < m && t[j + 1] <= s) {
                    j++;
                }
                int nearest = j;
                if (j + 1 < m && Math.abs(t[j + 1] - s) < Math.abs(s - t[j])) {
                    nearest = j + 1;
                }
                if (Math.abs(t[nearest] - s) > Samples.MAX_OFFSET_S
                        || !(h[nearest] >= Samples.MIN_VALID_HR_BPM)
                        || !validPower(p[nearest])) {
                    continue;
                }
                while (jh + 1 < mh && ht[jh + 1] <= s) {
                    jh++;
                }
                double v;
                if (jh + 1 < mh && ht[jh] <= s && ht[jh + 1] > ht[jh]) {
                    v = hv[jh] + (hv[jh + 1] - hv[jh]) * (s - ht[jh]) / (ht[jh + 1] - ht[jh]);
                } else {
                    v = hv[jh];
                }
                ss[count] = s;
                sh[count] = Field.clampHr(v);
                count++;
            }
        }
        return new RideSeries(
                grid,
                lastS,
                Arrays.copyOf(ss, count),
                Arrays.copyOf(sh, count),
                firstHr,
                firstHrS,
                Arrays.copyOf(t, m));
    }

    /** Piecewise-linear values clamped to the first and last samples, and their integral from t[0]. */
    private static final class Prefix {
        private final double[] t;
        private final double[] v;
        private final double[] integral;
        private final int m;
        private int i;

        Prefix(double[] t, double[] v, double[] integral, int m) {
            this.t = t;
            this.v = v;
            this.integral = integral;
            this.m = m;
        }

        /** Forward-only: x must not decrease from call to call (for valueAt, at the same x). */
        double integralTo(double x) {
            if (x <= t[0]) {
                return (x - t[0]) * v[0];
            }
            if (x >= t[m - 1]) {
                return integral[m - 1] + (x - t[m - 1]) * v[m - 1];
            }
            while (i + 1 < m && t[i + 1] <= x) {
                i++;
            }
            double vx = interpolate(x);
            return integral[i] + (x - t[i]) * (v[i] + vx) / 2;
        }

        double valueAt(double x) {
            if (x <= t[0]) {
                return v[0];
            }
            if (x >= t[m - 1]) {
                return v[m - 1];
            }
            int k = 0;
            while (k + 1 < m && t[k + 1] <= x) {
                k++;
            }
            return t[k + 1] == t[k] ? v[k] : v[k] + (v[k + 1] - v[k]) * (x - t[k]) / (t[k + 1] - t[k]);
        }

        private double interpolate(double x) {
            if (i + 1 >= m || t[i + 1] == t[i]) {
                return v[i];
            }
            return v[i] + (v[i + 1] - v[i]) * (x - t[i]) / (t[i + 1] - t[i]);
        }
    }
}
