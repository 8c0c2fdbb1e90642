package io.github.glandais.gpx.filter;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.Checks;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * Detects, and on request removes, power values no rider produces (DESIGN §3 "Untrusted input"), the
 * power counterpart of {@link GpsSpikeFilter}: a power meter's radio glitch or a head unit's
 * decoding error gives records of tens of thousands of watts (an O-Synce of the corpus records four
 * of 21 733 W at 11 rpm in a ride whose own maximum is 446 W).
 *
 * <p><b>Rules</b> (defaults in {@link Options#defaults()}), per point with a power:
 *
 * <ul>
 *   <li>a power above {@link Options#maxPowerW()} ({@value #DEFAULT_MAX_POWER_W} W: the best track
 *       sprinters peak around 2 200–2 500 W for a second) is a spike;
 *   <li>a power above {@link Options#maxLowCadencePowerW()} ({@value #DEFAULT_MAX_LOW_CADENCE_POWER_W}
 *       W) at a recorded cadence above 0 and below {@link Options#lowCadenceRpm()} ({@value
 *       #DEFAULT_LOW_CADENCE_RPM} rpm) is a spike: 1 000 W at 20 rpm needs 477 N·m on the crank,
 *       about twice the peak torque of an elite sprinter. A cadence of exactly 0 is not used (a
 *       cadence sensor that drops out reads 0 while a hub or trainer power meter still measures).
 * </ul>
 *
 * <p>{@link #detect} only reports; {@link #drop} clears the power of the flagged points (sets it to
 * {@code NaN}: the point, its position and its other values stay). The summaries the FIT writer
 * computes leave flagged values out of averages, maxima, normalized power and work whether or not
 * they were dropped. One pass, O(n), no allocation when no power is above the lower of the two
 * limits.
 *
 * <p>Immutable and thread-safe.
 *
 * <pre>{@code
 * PowerSpikeFilter.Report r = new PowerSpikeFilter().drop(path);
 * r.describe().forEach(log::warn);   // "4 power spikes (first at point 812: 21733 W at 11 rpm), dropped"
 * }</pre>
 */
public final class PowerSpikeFilter {

    /** Default power above which a value is a spike, W. */
    public static final double DEFAULT_MAX_POWER_W = 2_500;

    /** Default cadence below which {@link #DEFAULT_MAX_LOW_CADENCE_POWER_W} applies, rpm. */
    public static final double DEFAULT_LOW_CADENCE_RPM = 20;

    /** Default power above which a value at a low cadence is a spike, W. */
    public static final double DEFAULT_MAX_LOW_CADENCE_POWER_W = 1_000;

    /**
     * The thresholds.
     *
     * @param maxPowerW power above which a value is a spike, W, finite, {@code > 0}
     * @param lowCadenceRpm cadence below which the low-cadence limit applies, rpm, finite, {@code >=
     *     0} (0: no low-cadence rule)
     * @param maxLowCadencePowerW power above which a value at a low cadence is a spike, W, finite,
     *     {@code > 0}
     */
    public record Options(double maxPowerW, double lowCadenceRpm, double maxLowCadencePowerW) {

        /** Validates. */
        public Options {
            Checks.positive("maxPowerW", maxPowerW);
            Checks.nonNegative("lowCadenceRpm", lowCadenceRpm);
            Checks.positive("maxLowCadencePowerW", maxLowCadencePowerW);
        }

        /** @return the defaults: 2 500 W, 1 000 W below 20 rpm */
        public static Options defaults() {
            return new Options(DEFAULT_MAX_POWER_W, DEFAULT_LOW_CADENCE_RPM, DEFAULT_MAX_LOW_CADENCE_POWER_W);
        }
    }

    /**
     * What {@link PowerSpikeFilter} found in one path. Indexes count from 0 and are those of the path as
     * examined.
     *
     * @param pathName the path's name, may be {@code null}
     * @param pointCount how many points the path had
     * @param spikes the points whose power is a spike; the amount is the first one's power, W
     * @param firstCadenceRpm the cadence of the first spike, rpm, {@code NaN} when it has none or
     *     there is no spike
     * @param dropped whether the spikes' power was cleared
     */
    public record Report(
            String pathName, int pointCount, SpikeReport.Finding spikes, double firstCadenceRpm, boolean dropped) {

        /** Validates. */
        public Report {
            Checks.atLeast("pointCount", pointCount, 0);
            Objects.requireNonNull(spikes, "spikes");
        }

        /** @return whether nothing was found */
        public boolean isClean() {
            return !spikes.found();
        }

        /**
         * @return one line when something was found, e.g. {@code "4 power spikes (first at point 812:
         *     21733 W at 11 rpm), dropped"}; empty when clean
         */
        public List<String> describe() {
            if (!spikes.found()) {
                return List.of();
            }
            return List.of(String.format(
                    Locale.ROOT,
                    "%d power spike%s (first at point %d: %.0f W%s), %s",
                    spikes.count(),
                    spikes.count() == 1 ? "" : "s",
                    spikes.firstIndex(),
                    spikes.firstAmount(),
                    Double.isNaN(firstCadenceRpm) ? "" : String.format(Locale.ROOT, " at %.0f rpm", firstCadenceRpm),
                    dropped ? "power dropped" : "kept (left out of computed totals)"));
        }
    }

    private final Options options;

    /** A filter with the default thresholds. */
    public PowerSpikeFilter() {
        this(Options.defaults());
    }

    /** @param options the thresholds */
    public PowerSpikeFilter(Options options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    /** @return the thresholds */
    public Options options() {
        return options;
    }

    /**
     * @param powerW power per point, W, {@code NaN} where missing
     * @param cadenceRpm cadence per point, rpm, {@code NaN} where missing; {@code null} when the path
     *     has none
     * @param i a point
     * @return whether point {@code i}'s power is a spike (never for a missing power)
     */
    public boolean isSpike(double[] powerW, double[] cadenceRpm, int i) {
        double p = powerW[i];
        if (!(p > options.maxLowCadencePowerW()) && !(p > options.maxPowerW())) {
            return false;
        }
        if (p > options.maxPowerW()) {
            return true;
        }
        double c = cadenceRpm == null ? Double.NaN : cadenceRpm[i];
        return c > 0 && c < options.lowCadenceRpm();
    }

    /**
     * @param powerW power per point, W ({@code NaN} where missing)
     * @param cadenceRpm cadence per point, rpm, or {@code null}
     * @return per point whether its power is a spike, {@code null} when none is
     */
    public boolean[] flags(double[] powerW, double[] cadenceRpm) {
        Objects.requireNonNull(powerW, "powerW");
        boolean[] out = null;
        for (int i = 0; i < powerW.length; i++) {
            if (isSpike(powerW, cadenceRpm, i)) {
                if (out == null) {
                    out = new boolean[powerW.length];
                }
                out[i] = true;
            }
        }
        return out;
    }

    /**
     * Finds the power spikes of a path without changing it.
     *
     * @param path the path
     * @return what was found, {@link Report#dropped()} false
     */
    public Report detect(GPXPath path) {
        return scan(path, false);
    }

    /**
     * Clears (sets to {@code NaN}) the power of the spikes of a path; every point stays.
     *
     * @param path the path, changed in place
     * @return what was found and cleared, {@link Report#dropped()} true
     */
    public Report drop(GPXPath path) {
        return scan(path, true);
    }

    private Report scan(GPXPath path, boolean drop) {
        Objects.requireNonNull(path, "path");
        int n = path.size();
        if (!path.hasColumn(PropertyKeys.power)) {
            return new Report(path.getName(), n, SpikeReport.Finding.NONE, Double.NaN, drop);
        }
        // the common case, no power above the lower limit, copies nothing
        double below = Math.min(options.maxLowCadencePowerW(), options.maxPowerW());
        int from = 0;
        while (from < n && !(path.get(PropertyKeys.power, from) > below)) {
            from++;
        }
        if (from == n) {
            return new Report(path.getName(), n, SpikeReport.Finding.NONE, Double.NaN, drop);
        }
        double[] power = path.rawColumn(PropertyKeys.power);
        double[] cad = path.rawColumn(PropertyKeys.cadence);
        int count = 0;
        int first = -1;
        double firstW = Double.NaN;
        double firstCad = Double.NaN;
        for (int i = from; i < n; i++) {
            if (isSpike(power, cad, i)) {
                if (count++ == 0) {
                    first = i;
                    firstW = power[i];
                    firstCad = cad == null ? Double.NaN : cad[i];
                }
                if (drop) {
                    path.set(PropertyKeys.power, i, Double.NaN);
                }
            }
        }
        SpikeReport.Finding f = count == 0 ? SpikeReport.Finding.NONE : new SpikeReport.Finding(count, first, firstW);
        return new Report(path.getName(), n, f, firstCad, drop);
    }
}
