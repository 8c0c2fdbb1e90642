package io.github.glandais.gpx.virtual.rider;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.Cyclist;
import java.util.Arrays;

/**
 * Best mean power of a recorded ride over a window (the "mean maximal power" of training software),
 * from which {@link RiderCalibration} fills a profile's max and threshold power when they are
 * unknown.
 *
 * <p>The ride's recorded power is laid on a 1 Hz grid of its elapsed time: each point's power holds
 * until the next point, unless the two are more than {@value #MAX_HOLD_S} s apart or in different
 * segments (a pause: those seconds have no power). A value above {@value Cyclist#MAX_POWER_W} W is a
 * spike and counts as no power. A window counts only when at least {@value #MIN_COVERAGE} of its
 * seconds have power; its mean is over those seconds. Stateless.
 */
public final class BestPower {

    /** Longest interval over which a point's power holds, seconds. */
    public static final double MAX_HOLD_S = 10;

    /** Share of a window's seconds that must have power. */
    public static final double MIN_COVERAGE = 0.9;

    /** Window of the max power a profile gets from a ride, seconds. */
    public static final int MAX_POWER_WINDOW_S = 60;

    /** Window of the threshold estimate, seconds (the 20-minute test). */
    public static final int THRESHOLD_WINDOW_S = 1200;

    /** Threshold power as a share of the best 20-minute power (the usual 95 % rule). */
    public static final double THRESHOLD_SHARE = 0.95;

    private BestPower() {}

    /**
     * The best mean power of a ride over a window.
     *
     * @param ride a timed ride with recorded power ({@link PropertyKeys#powerRecorded} when present,
     *     else {@link PropertyKeys#power}), not changed
     * @param windowS the window, seconds, at least 1
     * @return watts, {@code NaN} when no window of that length has enough power
     * @throws IllegalArgumentException when {@code windowS < 1}
     * @throws LimitExceededException when the ride lasts longer than {@link Limits#DEFAULT_MAX_DURATION_S}
     */
    public static double bestMeanW(GPXPath ride, int windowS) {
        if (windowS < 1) {
            throw new IllegalArgumentException("window must be at least 1 s, got " + windowS);
        }
        PropertyKeys key = ride.has(PropertyKeys.powerRecorded) ? PropertyKeys.powerRecorded : PropertyKeys.power;
        int n = ride.size();
        if (n < 2 || !ride.has(key) || !ride.has(PropertyKeys.time)) {
            return Double.NaN;
        }
        double t0 = Double.NaN;
        double tEnd = Double.NaN;
        for (int i = 0; i < n; i++) {
            double t = ride.get(PropertyKeys.time, i);
            if (Double.isFinite(t)) {
                t0 = Double.isNaN(t0) ? t : Math.min(t0, t);
                tEnd = Double.isNaN(tEnd) ? t : Math.max(tEnd, t);
            }
        }
        if (!(tEnd > t0)) {
            return Double.NaN;
        }
        double span = tEnd - t0;
        if (span > Limits.DEFAULT_MAX_DURATION_S) {
            throw new LimitExceededException(
                    "the best-power search", ride.getName(), "seconds", span, Limits.DEFAULT_MAX_DURATION_S);
        }
        int seconds = (int) Math.ceil(span) + 1;
        if (seconds < windowS) {
            return Double.NaN;
        }
        // prefix sums of power and of covered seconds on the 1 Hz grid
        double[] sum = new double[seconds + 1];
        int[] covered = new int[seconds + 1];
        double[] perSecond = new double[seconds];
        Arrays.fill(perSecond, Double.NaN);
        for (int i = 0; i + 1 < n; i++) {
            double ta = ride.get(PropertyKeys.time, i);
            double tb = ride.get(PropertyKeys.time, i + 1);
            double p = ride.get(key, i);
            if (!Double.isFinite(ta)
                    || !Double.isFinite(tb)
                    || !(tb > ta)
                    || tb - ta > MAX_HOLD_S
                    || ride.isSegmentStart(i + 1)
                    || !Double.isFinite(p)
                    || p < 0
                    || p > Cyclist.MAX_POWER_W) {
                continue;
            }
            int from = (int) Math.ceil(ta - t0);
            int to = (int) Math.ceil(tb - t0);
            for (int s = Math.max(0, from); s < Math.min(seconds, to); s++) {
                perSecond[s] = p;
            }
        }
        for (int s = 0; s < seconds; s++) {
            boolean has = !Double.isNaN(perSecond[s]);
            sum[s + 1] = sum[s] + (has ? perSecond[s] : 0);
            covered[s + 1] = covered[s] + (has ? 1 : 0);
        }
        int need = (int) Math.ceil(MIN_COVERAGE * windowS);
        double best = Double.NaN;
        for (int s = windowS; s <= seconds; s++) {
            int c = covered[s] - covered[s - windowS];
            if (c >= need) {
                double mean = (sum[s] - sum[s - windowS]) / c;
                if (Double.isNaN(best) || mean > best) {
                    best = mean;
                }
            }
        }
        return best;
    }
}
