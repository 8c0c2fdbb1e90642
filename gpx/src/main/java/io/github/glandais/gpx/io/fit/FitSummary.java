package io.github.glandais.gpx.io.fit;

import io.github.glandais.gpx.elevation.ElevationGain;
import io.github.glandais.gpx.elevation.GainPreset;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import java.util.Arrays;

/**
 * The figures of a lap/session summary, computed once from the columns the writer encodes (model
 * units), the way devices compute them (see {@code docs/fit.md}, "Summaries"): timer time from the
 * {@link FitTimer}, ascent/descent with a hysteresis {@link GainPreset}, max speed from the records'
 * own speed or else the best {@value #MAX_SPEED_WINDOW_S} s average, averages over the points
 * recorded while the timer ran (cadence without zeros, power with them unless the options say
 * otherwise), normalized power ({@link #normalizedPowerW}), intensity factor and training stress
 * score when a threshold power is known, calories from the work. Power values the {@link
 * PowerSpikeFilter} flags, and position steps {@link GpsSpikeFilter} calls impossible, are left out
 * of every figure. {@code NaN} where no point has the value.
 */
final class FitSummary {

    /** Window of the max-speed average when the records have no speed of their own, seconds. */
    static final double MAX_SPEED_WINDOW_S = 3.0;

    /** Window of the rolling mean of normalized power, seconds (samples of the 1 Hz series). */
    static final int NP_WINDOW_S = 30;

    /**
     * Longest stretch before a record that the record's power stands for in the 1 Hz series of
     * normalized power, seconds: a longer gap while the timer runs is left out beyond it.
     */
    static final long NP_MAX_HOLD_S = 30;

    /** A speed above this is impossible ({@link GpsSpikeFilter#DEFAULT_MAX_SPEED_KMH}), m/s. */
    static final double MAX_PLAUSIBLE_SPEED_MS = GpsSpikeFilter.DEFAULT_MAX_SPEED_KMH / 3.6;

    private static final PowerSpikeFilter POWER_SPIKES = new PowerSpikeFilter();

    long startFitS = FitRecords.NO_TIME;
    long endFitS = FitRecords.NO_TIME;
    /** Last timed point minus first, seconds. */
    double elapsedS = Double.NaN;
    /** Time the timer ran, seconds. */
    double timerS = Double.NaN;

    double distanceM;
    double ascentM = Double.NaN;
    double descentM = Double.NaN;
    double avgSpeedMs = Double.NaN;
    double maxSpeedMs = Double.NaN;
    double avgHrBpm = Double.NaN;
    double maxHrBpm = Double.NaN;
    double avgCadenceRpm = Double.NaN;
    double maxCadenceRpm = Double.NaN;
    double avgPowerW = Double.NaN;
    double maxPowerW = Double.NaN;
    double avgTemperatureC = Double.NaN;
    double maxTemperatureC = Double.NaN;
    /** Normalized power, W. */
    double normalizedPowerW = Double.NaN;
    /** The threshold power the intensity factor and stress score are computed from, W. */
    double thresholdPowerW = Double.NaN;
    /** Normalized power over the threshold power. */
    double intensityFactor = Double.NaN;
    /** Training stress score: timer time × NP × IF / (FTP × 3600) × 100. */
    double trainingStressScore = Double.NaN;
    /** How many power values were left out as spikes. */
    int powerSpikes;
    /** Mechanical work while the timer ran, kJ. */
    double workKj = Double.NaN;

    double caloriesKcal = Double.NaN;

    /** The columns, FIT seconds ascending (every point timed). */
    record Columns(
            long[] fitTime,
            double[] distM,
            double[] eleM,
            double[] speedMs,
            double[] hr,
            double[] cad,
            double[] power,
            double[] temp) {}

    /**
     * How power is summarised.
     *
     * @param thresholdPowerW the rider's threshold power (FTP), W, {@code NaN} when unknown (no IF,
     *     no TSS)
     * @param averageIncludesZeros whether zero power counts in the average power
     */
    record PowerRules(double thresholdPowerW, boolean averageIncludesZeros) {
        static final PowerRules DEFAULT = new PowerRules(Double.NaN, true);
    }

    /**
     * @param c the columns
     * @param timer when the timer ran
     * @param gain the elevation-gain rule
     * @param ownSpeed the records' own speed per point (a FIT source's), whose max is the max speed;
     *     {@code null}: the best 3 s average
     */
    static FitSummary of(Columns c, FitTimer timer, GainPreset gain, double[] ownSpeed) {
        return of(c, timer, gain, ownSpeed, PowerRules.DEFAULT);
    }

    /**
     * @param c the columns
     * @param timer when the timer ran
     * @param gain the elevation-gain rule
     * @param ownSpeed the records' own speed per point (a FIT source's), whose max is the max speed;
     *     {@code null}: the best 3 s average
     * @param rules threshold power and zero averaging
     */
    static FitSummary of(Columns c, FitTimer timer, GainPreset gain, double[] ownSpeed, PowerRules rules) {
        FitSummary s = new FitSummary();
        long[] t = c.fitTime();
        int n = t.length;
        s.distanceM = c.distM()[n - 1] - c.distM()[0];
        s.startFitS = t[0];
        s.endFitS = t[n - 1];
        s.elapsedS = s.endFitS - s.startFitS;
        s.timerS = timer.timerS();
        if (s.timerS > 0) {
            s.avgSpeedMs = s.distanceM / s.timerS;
        }
        ElevationGain g = gain(c.distM(), c.eleM(), gain);
        if (g != null) {
            s.ascentM = g.ascentM();
            s.descentM = g.descentM();
        }
        int[] iv = timer.intervalOf(t);
        s.maxSpeedMs =
                ownSpeed != null ? stats(plausibleSpeeds(ownSpeed), iv, false)[1] : bestAverageSpeed(t, c.distM(), iv);
        if (Double.isNaN(s.avgSpeedMs)) {
            s.avgSpeedMs = stats(c.speedMs(), iv, false)[0];
        }
        double[] st = stats(c.hr(), iv, false);
        s.avgHrBpm = st[0];
        s.maxHrBpm = st[1];
        st = stats(c.cad(), iv, true);
        s.avgCadenceRpm = st[0];
        s.maxCadenceRpm = st[1];
        double[] power = c.power();
        boolean[] spikes = POWER_SPIKES.flags(power, c.cad());
        if (spikes != null) {
            power = power.clone();
            for (int i = 0; i < power.length; i++) {
                if (spikes[i]) {
                    power[i] = Double.NaN;
                    s.powerSpikes++;
                }
            }
        }
        st = stats(power, iv, !rules.averageIncludesZeros());
        s.avgPowerW = st[0];
        s.maxPowerW = st[1];
        st = stats(c.temp(), iv, false);
        s.avgTemperatureC = st[0];
        s.maxTemperatureC = st[1];
        s.workKj = workKj(t, power, iv);
        s.caloriesKcal = FitUnits.workKjToKcal(s.workKj);
        s.normalizedPowerW = normalizedPowerW(t, power, iv);
        double ftp = rules.thresholdPowerW();
        if (ftp > 0 && !Double.isNaN(s.normalizedPowerW)) {
            s.thresholdPowerW = ftp;
            s.intensityFactor = s.normalizedPowerW / ftp;
            s.trainingStressScore = trainingStressScore(s.timerS, s.normalizedPowerW, ftp);
        } else if (ftp > 0) {
            s.thresholdPowerW = ftp;
        }
        return s;
    }

    /**
     * Normalized power, W: the 1 Hz power series of the time the timer ran, its {@value #NP_WINDOW_S} s
     * rolling mean (full windows only), the mean of that mean's fourth power, its fourth root.
     *
     * <p>The 1 Hz series: a record stands for the whole seconds since the previous record of the same
     * timer interval ({@code t[i-1] < s <= t[i]}, at most {@value #NP_MAX_HOLD_S} of them; the first
     * record of an interval for its own second), with its power, so a sparser recording (smart
     * recording, 2–10 s) is held as a device's 1 Hz samples would have been, and a duplicate timestamp
     * adds nothing. Pauses (the timer stopped) are left out and the running stretches joined, as a
     * device that does not sample while paused. Seconds whose record has no power ({@code NaN}: a
     * sensor drop-out, a spike left out) are left out too, never taken as 0 W.
     *
     * @param t point times, seconds, ascending
     * @param power power per point, W, {@code NaN} where missing or excluded
     * @param iv per point the timer interval, {@code -1} while stopped ({@link FitTimer#intervalOf})
     * @return the normalized power, {@code NaN} with fewer than {@value #NP_WINDOW_S} seconds of power
     */
    static double normalizedPowerW(long[] t, double[] power, int[] iv) {
        double[] ring = new double[NP_WINDOW_S];
        long samples = 0;
        double windowSum = 0;
        double fourthSum = 0;
        long windows = 0;
        for (int i = 0; i < t.length; i++) {
            double p = power[i];
            if (iv[i] < 0 || Double.isNaN(p)) {
                continue;
            }
            long seconds = i > 0 && iv[i - 1] == iv[i] ? Math.min(t[i] - t[i - 1], NP_MAX_HOLD_S) : 1;
            for (long k = 0; k < seconds; k++) {
                int slot = (int) (samples % NP_WINDOW_S);
                windowSum += p - ring[slot];
                ring[slot] = p;
                samples++;
                if (samples >= NP_WINDOW_S) {
                    double mean = Math.max(0, windowSum / NP_WINDOW_S);
                    double sq = mean * mean;
                    fourthSum += sq * sq;
                    windows++;
                }
            }
        }
        return windows == 0 ? Double.NaN : Math.sqrt(Math.sqrt(fourthSum / windows));
    }

    /**
     * @param timerS the time the timer ran, seconds
     * @param normalizedPowerW normalized power, W
     * @param thresholdPowerW threshold power, W, {@code > 0}
     * @return the training stress score, {@code timerS · NP · IF / (FTP · 3600) · 100} with {@code IF =
     *     NP / FTP}
     */
    static double trainingStressScore(double timerS, double normalizedPowerW, double thresholdPowerW) {
        double intensity = normalizedPowerW / thresholdPowerW;
        return timerS * normalizedPowerW * intensity / (thresholdPowerW * 3600) * 100;
    }

    /** The records' own speeds with the impossible ones (above {@link #MAX_PLAUSIBLE_SPEED_MS}) as NaN. */
    private static double[] plausibleSpeeds(double[] speedMs) {
        double[] out = speedMs;
        for (int i = 0; i < speedMs.length; i++) {
            if (speedMs[i] > MAX_PLAUSIBLE_SPEED_MS) {
                if (out == speedMs) {
                    out = speedMs.clone();
                }
                out[i] = Double.NaN;
            }
        }
        return out;
    }

    /** Ascent and descent of the points with an elevation, by the preset; null when none has one. */
    static ElevationGain gain(double[] distM, double[] eleM, GainPreset preset) {
        int n = eleM.length;
        double[] d = new double[n];
        double[] e = new double[n];
        int m = 0;
        for (int i = 0; i < n; i++) {
            if (!Double.isNaN(eleM[i]) && !Double.isNaN(distM[i]) && (m == 0 || distM[i] >= d[m - 1])) {
                d[m] = distM[i];
                e[m] = eleM[i];
                m++;
            }
        }
        if (m == 0) {
            return null;
        }
        d = Arrays.copyOf(d, m);
        e = Arrays.copyOf(e, m);
        if (preset.smoothingM() > 0) {
            e = SmoothService.smooth(d, e, preset.smoothingM());
        }
        return SmoothService.hysteresisGain(e, preset.thresholdM());
    }

    /**
     * The best average speed over {@value #MAX_SPEED_WINDOW_S} s: for every point, the distance to
     * the first later point at least that much later in the same timer interval, over the time.
     * Windows that contain a step faster than what {@link GpsSpikeFilter} calls impossible ({@link
     * GpsSpikeFilter#DEFAULT_MAX_SPEED_KMH} over at least {@link GpsSpikeFilter#MIN_DT_S}, however
     * short: the filter only drops jumps of more than {@link GpsSpikeFilter#MIN_TIMED_JUMP_M} that
     * come back, a summary must not take a 57 m jump in one second for a speed), or whose own
     * average is above that speed, are left out.
     */
    static double bestAverageSpeed(long[] t, double[] d, int[] iv) {
        double best = Double.NaN;
        int n = t.length;
        int[] badSteps = new int[n]; // badSteps[i]: impossible steps among (0,1) ... (i-1,i)
        for (int i = 1; i < n; i++) {
            double step = d[i] - d[i - 1];
            boolean bad = step / Math.max(t[i] - t[i - 1], GpsSpikeFilter.MIN_DT_S) > MAX_PLAUSIBLE_SPEED_MS;
            badSteps[i] = badSteps[i - 1] + (bad ? 1 : 0);
        }
        int j = 0;
        for (int i = 0; i < n; i++) {
            j = Math.max(j, i + 1);
            while (j < n && t[j] - t[i] < MAX_SPEED_WINDOW_S) {
                j++;
            }
            if (j >= n) {
                break;
            }
            if (iv[i] < 0 || iv[j] != iv[i]) {
                continue;
            }
            double v = (d[j] - d[i]) / (t[j] - t[i]);
            if (badSteps[j] != badSteps[i] || v > MAX_PLAUSIBLE_SPEED_MS) {
                continue;
            }
            if (!Double.isNaN(v) && (Double.isNaN(best) || v > best)) {
                best = v;
            }
        }
        return best;
    }

    /** Σ power × Δt over consecutive points of the same timer interval (the power of the later point), kJ. */
    static double workKj(long[] t, double[] power, int[] iv) {
        double j = 0;
        boolean any = false;
        for (int i = 1; i < t.length; i++) {
            if (iv[i] >= 0 && iv[i] == iv[i - 1] && !Double.isNaN(power[i])) {
                j += Math.max(0, power[i]) * (t[i] - t[i - 1]);
                any = true;
            }
        }
        return any ? j / 1000 : Double.NaN;
    }

    /**
     * @param skipZeros whether zero values are left out of the mean (not of the max)
     * @return {mean, max} of the non-NaN values of the points recorded while the timer ran (all
     *     points when none did), NaNs when there is none
     */
    private static double[] stats(double[] v, int[] iv, boolean skipZeros) {
        double[] r = stats(v, iv, skipZeros, true);
        return Double.isNaN(r[1]) ? stats(v, iv, skipZeros, false) : r;
    }

    private static double[] stats(double[] v, int[] iv, boolean skipZeros, boolean runningOnly) {
        double sum = 0;
        double max = Double.NEGATIVE_INFINITY;
        int count = 0;
        boolean any = false;
        for (int i = 0; i < v.length; i++) {
            double x = v[i];
            if (Double.isNaN(x) || (runningOnly && iv[i] < 0)) {
                continue;
            }
            any = true;
            max = Math.max(max, x);
            if (!(skipZeros && x == 0)) {
                sum += x;
                count++;
            }
        }
        if (!any) {
            return new double[] {Double.NaN, Double.NaN};
        }
        return new double[] {count == 0 ? 0 : sum / count, max};
    }
}
