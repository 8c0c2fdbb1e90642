package io.github.glandais.gpx.io.fit;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import java.util.Arrays;

/**
 * Normalized power of a ride, computed exactly as the session of a FIT file we write carries it
 * (the same code: {@code FitSummary}, see {@code docs/fit.md}, "Summaries"): the 1 Hz power series of
 * the time the timer runs, its {@value #WINDOW_S} s rolling mean (full windows only), the fourth root
 * of the mean of that mean's fourth power. Power values the {@link PowerSpikeFilter} flags are left
 * out, as are pauses (segment breaks and gaps over {@link FitWriteOptions#DEFAULT_PAUSE_THRESHOLD_S}).
 * Stateless.
 */
public final class NormalizedPower {

    /** Window of the rolling mean, seconds. */
    public static final int WINDOW_S = FitSummary.NP_WINDOW_S;

    private static final PowerSpikeFilter POWER_SPIKES = new PowerSpikeFilter();

    private NormalizedPower() {}

    /**
     * The normalized power of a timed path's {@link PropertyKeys#power} column, as {@link
     * FitFileWriter} would write it in the session of an activity of this path (times rounded to
     * whole seconds the way the writer does; points without a time are left out).
     *
     * @param path a path, not {@code null}
     * @return watts, {@code NaN} when the path has no power, no time, or fewer than {@value #WINDOW_S}
     *     seconds of power
     */
    public static double ofPath(GPXPath path) {
        if (!path.has(PropertyKeys.power) || !path.has(PropertyKeys.time)) {
            return Double.NaN;
        }
        int n = path.size();
        double[] time = new double[n];
        double[] power = new double[n];
        double[] cadence = path.has(PropertyKeys.cadence) ? new double[n] : null;
        int[] segment = new int[n];
        for (int i = 0; i < n; i++) {
            time[i] = path.get(PropertyKeys.time, i);
            power[i] = path.get(PropertyKeys.power, i);
            if (cadence != null) {
                cadence[i] = path.get(PropertyKeys.cadence, i);
            }
            segment[i] = path.getSegment(i);
        }
        return of(time, power, cadence, segment);
    }

    /**
     * {@link #ofPath} of columns.
     *
     * @param unixTimeS time of each point, seconds since the Unix epoch (NaN: the point is left out)
     * @param powerW power of each point, watts (NaN: no power)
     * @param cadenceRpm cadence of each point, rpm, or {@code null} (for the spike rule)
     * @param segment segment of each point (a segment break pauses the timer)
     * @return watts, {@code NaN} with fewer than {@value #WINDOW_S} seconds of power
     * @throws IllegalArgumentException when the arrays differ in length
     */
    public static double of(double[] unixTimeS, double[] powerW, double[] cadenceRpm, int[] segment) {
        int n = unixTimeS.length;
        if (powerW.length != n || segment.length != n || (cadenceRpm != null && cadenceRpm.length != n)) {
            throw new IllegalArgumentException("columns of different lengths");
        }
        long[] t = new long[n];
        double[] power = new double[n];
        double[] cadence = new double[n];
        int[] seg = new int[n];
        int m = 0;
        long last = Long.MIN_VALUE;
        for (int i = 0; i < n; i++) {
            double unix = unixTimeS[i];
            if (!Double.isFinite(unix)) {
                continue;
            }
            // ascending as the writer makes them
            last = Math.max(last, FitUnits.unixToFitSeconds(unix));
            t[m] = last;
            power[m] = powerW[i];
            cadence[m] = cadenceRpm == null ? Double.NaN : cadenceRpm[i];
            seg[m] = segment[i];
            m++;
        }
        if (m == 0) {
            return Double.NaN;
        }
        if (m < n) {
            t = Arrays.copyOf(t, m);
            power = Arrays.copyOf(power, m);
            cadence = Arrays.copyOf(cadence, m);
            seg = Arrays.copyOf(seg, m);
        }
        boolean[] spikes = POWER_SPIKES.flags(power, cadence);
        if (spikes != null) {
            for (int i = 0; i < m; i++) {
                if (spikes[i]) {
                    power[i] = Double.NaN;
                }
            }
        }
        FitTimer timer = FitTimer.fromGaps(t, seg, FitWriteOptions.DEFAULT_PAUSE_THRESHOLD_S);
        return FitSummary.normalizedPowerW(t, power, timer.intervalOf(t));
    }

    /**
     * The normalized power of a 1 Hz series, without pauses.
     *
     * @param perSecondW power of each second, watts ({@code NaN}: a second without power, left out)
     * @return watts, {@code NaN} with fewer than {@value #WINDOW_S} seconds of power
     */
    public static double ofSeconds(double[] perSecondW) {
        int n = perSecondW.length;
        long[] t = new long[n];
        int[] iv = new int[n];
        for (int i = 0; i < n; i++) {
            t[i] = i;
        }
        return FitSummary.normalizedPowerW(t, perSecondW, iv);
    }
}
