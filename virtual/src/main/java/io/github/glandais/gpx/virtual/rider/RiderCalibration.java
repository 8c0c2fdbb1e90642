package io.github.glandais.gpx.virtual.rider;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.Bike;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.CourseFactory;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.ElevationStep;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.HeartRateModel;
import io.github.glandais.gpx.virtual.MovingTime;
import io.github.glandais.gpx.virtual.RideSummary;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import java.time.Instant;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;

/**
 * Makes a {@link RiderProfile} from a recorded ride with power ({@code gpx2web calibrate}).
 *
 * <ul>
 *   <li>{@link Method#TIMEMATCH}: re-rides the ride with its own power through the engine ({@link
 *       GPXEnhancer} with the file's elevations, {@link PowerProviderFromData}, no wind) and solves
 *       for the resistance factor (multiplying Cd·A and Crr) whose virtual moving time equals the
 *       real one ({@link MovingTime}); a bracketed root find (Illinois regula falsi) on [{@value
 *       RiderProfile#MIN_FACTOR}, {@value RiderProfile#MAX_FACTOR}], to 0.05 % of the time.
 *   <li>{@link Method#VE}: Chung's virtual elevation with Crr fixed: over the riding intervals, the
 *       elevation the power balance implies, {@code Δh = (η·P·dt − ½·m·Δ(v²) − m·g·Crr·v·dt −
 *       ½·ρ·CdA·v³·dt) / (m·g)}, is linear in CdA; CdA is its least-squares fit to the recorded
 *       elevation (intervals that are pauses take the recorded elevation change), also on each half
 *       of the ride.
 * </ul>
 *
 * <p>Mass and Crr are inputs (ordinary rides cannot identify them). The profile carries the figures
 * and warnings in its {@link RiderProfile.Calibration}: halves whose CdA differ by more than {@value
 *     #MAX_HALF_SPREAD_M2} m², a virtual-elevation RMSE over {@value #MAX_VE_RMSE_M} m, a value on a
 * bound, a replay that cannot reach the real time, power dropouts over {@value #MAX_DROPOUT_SHARE}
 * of the moving time ({@link #dropouts}; the replay rides them at the recorded speed, so they do not
 * move the factor). Stateless and thread-safe.
 */
public final class RiderCalibration {

    /** The calibration method. */
    public enum Method {
        /** Time match of the resistance factor. */
        TIMEMATCH,
        /** Chung's virtual elevation, Crr fixed. */
        VE;

        /** @return the command line's and the profile's name */
        public String id() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /** CdA of the two halves differing by more than this is a doubtful calibration, m². */
    public static final double MAX_HALF_SPREAD_M2 = 0.05;

    /** A virtual elevation further than this from the recorded one (RMSE) is doubtful, metres. */
    public static final double MAX_VE_RMSE_M = 5;

    /**
     * Power dropouts over this share of the moving time make a warning (they are ridden at the
     * recorded speed and do not inform the factor).
     */
    public static final double MAX_DROPOUT_SHARE = 0.05;

    /** The least moving time a calibration needs, seconds. */
    public static final double MIN_MOVING_S = 600;

    /** Relative tolerance of the time match. */
    static final double TIME_TOLERANCE = 5e-4;

    /** The smallest CdA the virtual elevation reports, m². */
    public static final double MIN_VE_CDA_M2 = 0.05;

    private static final Instant START = Instant.parse("2025-01-01T08:00:00Z");

    private final GPXEnhancer enhancer;

    /** With the file's elevations smoothed, no heart rate. */
    public RiderCalibration() {
        this.enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
    }

    /**
     * Checks that a ride can calibrate: timed, with a distance, with power on at least half of its
     * points, and at least {@value #MIN_MOVING_S} s of moving time.
     *
     * @param ride the recorded ride (derived columns computed)
     * @param name the ride's name for messages
     * @throws IllegalArgumentException in one line saying what is missing
     */
    public static void checkRide(GPXPath ride, String name) {
        if (ride.isEmpty() || ride.getStartTime().isEmpty() || ride.count(PropertyKeys.time) < 2) {
            throw new IllegalArgumentException(name + ": the ride has no time: calibration needs a recorded ride");
        }
        if (!(ride.getTotalDistanceM() > 0)) {
            throw new IllegalArgumentException(name + ": the ride has no distance (no positions)");
        }
        PropertyKeys key = ride.has(PropertyKeys.powerRecorded) ? PropertyKeys.powerRecorded : PropertyKeys.power;
        if (ride.count(key) < ride.size() / 2.0) {
            throw new IllegalArgumentException(name + ": the ride has power on " + ride.count(key) + " of its "
                    + ride.size() + " points: calibration needs recorded power");
        }
        double moving = MovingTime.movingTimeS(ride);
        if (moving < MIN_MOVING_S) {
            throw new IllegalArgumentException(String.format(
                    Locale.ROOT,
                    "%s: %.0f s of moving time, calibration needs at least %.0f s",
                    name,
                    moving,
                    MIN_MOVING_S));
        }
    }

    /**
     * Calibrates a profile on a ride.
     *
     * @param ride the recorded ride, not changed
     * @param name the ride's name (a file name), for the sources and messages
     * @param base the profile to start from (mass, Crr, CdA, efficiency, air density), not {@code null}
     * @param method the method, not {@code null}
     * @return {@code base} with the calibrated value, its source, and the calibration's figures and
     *     warnings
     * @throws IllegalArgumentException when the ride cannot calibrate ({@link #checkRide})
     */
    public RiderProfile calibrate(GPXPath ride, String name, RiderProfile base, Method method) {
        Objects.requireNonNull(base, "base");
        Objects.requireNonNull(method, "method");
        checkRide(ride, name);
        RiderProfile calibrated =
                method == Method.TIMEMATCH ? timeMatch(ride, name, base) : virtualElevation(ride, name, base);
        return withPowersOf(ride, name, calibrated);
    }

    /**
     * Fills a profile's unknown max and threshold power from a ride: max power the best {@value
     * BestPower#MAX_POWER_WINDOW_S} s mean power ({@link BestPower}), threshold power {@value
     * BestPower#THRESHOLD_SHARE} × the best {@value BestPower#THRESHOLD_WINDOW_S} s mean power. A
     * value the profile already has (from an earlier profile or an option) is kept.
     *
     * @param ride the recorded ride
     * @param name the ride's name, for the sources
     * @param profile the profile
     * @return the profile with the values it lacked and the ride gives
     */
    static RiderProfile withPowersOf(GPXPath ride, String name, RiderProfile profile) {
        RiderProfile out = profile;
        if (Double.isNaN(out.maxPowerW())) {
            double best = BestPower.bestMeanW(ride, BestPower.MAX_POWER_WINDOW_S);
            if (best > 0) {
                out = out.withMaxPowerW(
                        round(best, 0), "calibrate: best " + BestPower.MAX_POWER_WINDOW_S + " s power of " + name);
            }
        }
        if (Double.isNaN(out.thresholdPowerW())) {
            double best = BestPower.bestMeanW(ride, BestPower.THRESHOLD_WINDOW_S);
            if (best > 0) {
                out = out.withThresholdPowerW(
                        round(BestPower.THRESHOLD_SHARE * best, 0),
                        "calibrate: 95 % of the best 20 min power of " + name);
            }
        }
        return out;
    }

    /**
     * The virtual moving time of the ride replayed by a profile (the engine run of the time match).
     *
     * @param ride the recorded ride, not changed
     * @param profile the rider
     * @return the virtual moving time, seconds
     */
    public double replayMovingTimeS(GPXPath ride, RiderProfile profile) {
        return RideSummary.of(replay(ride, profile)).movingTimeS();
    }

    /**
     * The ride replayed by a profile with its own power (the engine run of the time match, as {@code
     * virtualize --power-from-data --no-elevation-fix --rider}).
     *
     * @param ride the recorded ride, not changed
     * @param profile the rider
     * @return the virtual ride (a new path)
     */
    public GPXPath replay(GPXPath ride, RiderProfile profile) {
        GPXPath copy = ride.copy();
        Course course = CourseFactory.of(
                        profile,
                        Cyclist.getDefault(),
                        Bike.getDefault(),
                        new PowerProviderFromData(),
                        new WindProviderNone())
                .create(copy, START);
        enhancer.virtualizeWithReport(course, false);
        return copy;
    }

    private RiderProfile timeMatch(GPXPath ride, String name, RiderProfile base) {
        double real = MovingTime.movingTimeS(ride);
        List<String> warnings = new ArrayList<>();
        double lo = RiderProfile.MIN_FACTOR;
        double hi = RiderProfile.MAX_FACTOR;
        int runs = 0;
        double f0 = 1.0;
        double g0 = replayMovingTimeS(ride, base.withResistanceFactor(f0, "calibrate")) - real;
        runs++;
        // bracket: the time grows with the factor
        double a;
        double ga;
        double b;
        double gb;
        if (g0 < 0) {
            a = f0;
            ga = g0;
            b = f0;
            gb = g0;
            while (gb < 0 && b < hi) {
                a = b;
                ga = gb;
                b = Math.min(hi, b * 1.5);
                gb = replayMovingTimeS(ride, base.withResistanceFactor(b, "calibrate")) - real;
                runs++;
            }
        } else {
            a = f0;
            ga = g0;
            b = f0;
            gb = g0;
            while (ga > 0 && a > lo) {
                b = a;
                gb = ga;
                a = Math.max(lo, a / 1.5);
                ga = replayMovingTimeS(ride, base.withResistanceFactor(a, "calibrate")) - real;
                runs++;
            }
        }
        double f;
        double g;
        if (ga > 0) {
            f = a;
            g = ga;
            warnings.add(String.format(
                    Locale.ROOT,
                    "the replay is slower than the ride even with the smallest resistance factor %.2f (%+.1f %%):"
                            + " check the mass, the power meter or the elevations",
                    a,
                    100 * ga / real));
        } else if (gb < 0) {
            f = b;
            g = gb;
            warnings.add(String.format(
                    Locale.ROOT,
                    "the replay is faster than the ride even with the largest resistance factor %.2f (%+.1f %%):"
                            + " check the mass, the power meter or the elevations",
                    b,
                    100 * gb / real));
        } else {
            // Illinois regula falsi on [a, b], ga <= 0 <= gb
            f = a;
            g = ga;
            int side = 0;
            for (int k = 0; k < 40 && Math.abs(g) > TIME_TOLERANCE * real && b - a > 1e-4; k++) {
                f = gb == ga ? (a + b) / 2 : b - gb * (b - a) / (gb - ga);
                if (!(f > a && f < b)) {
                    f = (a + b) / 2;
                }
                g = replayMovingTimeS(ride, base.withResistanceFactor(f, "calibrate")) - real;
                runs++;
                if (g < 0) {
                    a = f;
                    ga = g;
                    if (side == -1) {
                        gb /= 2;
                    }
                    side = -1;
                } else {
                    b = f;
                    gb = g;
                    if (side == 1) {
                        ga /= 2;
                    }
                    side = 1;
                }
            }
        }
        Map<String, Double> figures = new LinkedHashMap<>();
        figures.put("realMovingTimeS", round(real, 1));
        figures.put("virtualMovingTimeS", round(real + g, 1));
        figures.put("errorPct", round(100 * g / real, 3));
        figures.put("timeAtFactor1S", round(real + g0, 1));
        figures.put("resistanceFactor", round(f, 4));
        figures.put("engineRuns", (double) runs);
        PowerDropouts dropouts = dropouts(ride);
        figures.put("powerDropouts", (double) dropouts.runs());
        figures.put("powerDropoutS", round(dropouts.seconds(), 1));
        if (dropouts.seconds() > MAX_DROPOUT_SHARE * real) {
            warnings.add(String.format(
                    Locale.ROOT,
                    "the power has %d dropouts while riding (%.0f s, %.0f %% of the moving time), ridden at the"
                            + " recorded speed: the factor rests on the rest of the ride",
                    dropouts.runs(),
                    dropouts.seconds(),
                    100 * dropouts.seconds() / real));
        }
        String source = "calibrate timematch on " + name;
        return base.withResistanceFactor(f, source)
                .withCalibration(new RiderProfile.Calibration(Method.TIMEMATCH.id(), name, figures, warnings));
    }

    /**
     * The power dropouts of a ride while it moves.
     *
     * @param runs runs of riding intervals without power
     * @param seconds their recorded duration, seconds
     */
    public record PowerDropouts(int runs, double seconds) {}

    /**
     * The power dropouts of a ride while it moves ({@link MovingTime}): missing power, and the
     * recorded 0 W that {@link PowerProviderFromData#markZeroDropouts} finds to be dropouts (the
     * replay rides both at the recorded speed when they are longer than the bridge).
     *
     * @param ride a recorded ride with derived columns, not changed
     * @return its dropouts (none on an untimed ride or one without power)
     */
    public static PowerDropouts dropouts(GPXPath ride) {
        GPXPath copy = ride.copy();
        PowerProviderFromData.markZeroDropouts(copy);
        double[] time = copy.rawColumn(PropertyKeys.time);
        PropertyKeys key = copy.has(PropertyKeys.powerRecorded) ? PropertyKeys.powerRecorded : PropertyKeys.power;
        double[] power = copy.rawColumn(key);
        if (time == null || power == null) {
            return new PowerDropouts(0, 0);
        }
        boolean[] moving = MovingTime.movingIntervals(copy);
        int runs = 0;
        double seconds = 0;
        boolean in = false;
        for (int i = 1; i < moving.length; i++) {
            boolean missing = moving[i] && Double.isNaN(power[i - 1]);
            if (missing) {
                seconds += time[i] - time[i - 1];
                if (!in) {
                    runs++;
                }
            }
            in = missing;
        }
        return new PowerDropouts(runs, seconds);
    }

    // ---- virtual elevation ----------------------------------------------------------------------

    /** The sums of a least-squares fit of CdA on a stretch of intervals. */
    private static final class VeFit {
        double sbb;
        double sba;
        double saa;
        int count;

        double cdA() {
            return sbb > 0 ? sba / sbb : Double.NaN;
        }

        double rmse(double cdA) {
            if (count == 0) {
                return Double.NaN;
            }
            double sse = saa - 2 * cdA * sba + cdA * cdA * sbb;
            return Math.sqrt(Math.max(0, sse) / count);
        }
    }

    private RiderProfile virtualElevation(GPXPath ride, String name, RiderProfile base) {
        int n = ride.size();
        double[] time = ride.rawColumn(PropertyKeys.time);
        double[] dist = ride.rawColumn(PropertyKeys.dist);
        double[] ele = ride.rawColumn(PropertyKeys.ele);
        double[] temp = ride.rawColumn(PropertyKeys.temperature);
        PropertyKeys key = ride.has(PropertyKeys.powerRecorded) ? PropertyKeys.powerRecorded : PropertyKeys.power;
        double[] power = ride.rawColumn(key);
        if (ele == null || ride.count(PropertyKeys.ele) < n / 2.0) {
            throw new IllegalArgumentException(name + ": the ride has no elevations: the virtual elevation needs them");
        }
        boolean[] moving = MovingTime.movingIntervals(ride);
        double m = base.massKg();
        double crr = base.crr();
        double eta = base.efficiency();
        double mg = m * Constants.G;
        // point speeds: the mean of the adjacent intervals' speeds
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            double s = 0;
            int c = 0;
            if (i > 0 && time[i] > time[i - 1]) {
                s += (dist[i] - dist[i - 1]) / (time[i] - time[i - 1]);
                c++;
            }
            if (i + 1 < n && time[i + 1] > time[i]) {
                s += (dist[i + 1] - dist[i]) / (time[i + 1] - time[i]);
                c++;
            }
            v[i] = c == 0 ? 0 : s / c;
        }
        int half = n / 2;
        VeFit whole = new VeFit();
        VeFit[] halves = {new VeFit(), new VeFit()};
        // A: the elevation the balance gives without drag; B: the drag's, per unit CdA; H: recorded
        double[] a = new double[3];
        double[] b = new double[3];
        double[] h = new double[3];
        double lastEle = Double.NaN;
        for (int i = 1; i < n; i++) {
            int k = i < half ? 0 : 1;
            if (i == half) {
                a[1] = 0;
                b[1] = 0;
                h[1] = 0;
            }
            double e1 = Double.isNaN(ele[i]) ? lastEle : ele[i];
            double e0 = Double.isNaN(ele[i - 1]) ? lastEle : ele[i - 1];
            lastEle = e1;
            if (Double.isNaN(e0) || Double.isNaN(e1)) {
                continue;
            }
            double dh = e1 - e0;
            double dt = time[i] - time[i - 1];
            double p = power[i - 1];
            if (!moving[i] || Double.isNaN(p) || !(dt > 0)) {
                // a pause, or no power: the recorded elevation change, nothing to fit
                for (int s : new int[] {2, k}) {
                    a[s] += dh;
                    h[s] += dh;
                }
                continue;
            }
            double vm = (dist[i] - dist[i - 1]) / dt;
            double rho = base.airDensity().mode() == AirDensityRule.Mode.FILE && temp != null
                    ? AirDensityRule.densityKgM3(temp[i], e1)
                    : Double.NaN;
            if (Double.isNaN(rho)) {
                rho = base.airDensity().kgM3();
            }
            double da = (eta * Math.max(0, p) * dt - 0.5 * m * (v[i] * v[i] - v[i - 1] * v[i - 1]) - mg * crr * vm * dt)
                    / mg;
            double db = 0.5 * rho * vm * vm * vm * dt / mg;
            for (int s : new int[] {2, k}) {
                a[s] += da;
                b[s] += db;
                h[s] += dh;
                VeFit fit = s == 2 ? whole : halves[s];
                // VE − H = (A − H) − CdA·B: least squares of B·CdA against A − H
                double r = a[s] - h[s];
                fit.sbb += b[s] * b[s];
                fit.sba += b[s] * r;
                fit.saa += r * r;
                fit.count++;
            }
        }
        double cdA = clampCdA(whole.cdA());
        double c1 = clampCdA(halves[0].cdA());
        double c2 = clampCdA(halves[1].cdA());
        double rmse = whole.rmse(cdA);
        List<String> warnings = new ArrayList<>();
        if (Double.isNaN(cdA)) {
            throw new IllegalArgumentException(name + ": no riding interval with power and elevation to fit");
        }
        if (Math.abs(c1 - c2) > MAX_HALF_SPREAD_M2) {
            warnings.add(String.format(
                    Locale.ROOT,
                    "the halves of the ride give CdA %.3f and %.3f m² (more than %.2f apart): wind, position or"
                            + " elevation errors",
                    c1,
                    c2,
                    MAX_HALF_SPREAD_M2));
        }
        if (rmse > MAX_VE_RMSE_M) {
            warnings.add(String.format(
                    Locale.ROOT,
                    "the virtual elevation is %.1f m (RMSE) from the recorded one (over %.0f m): the fit is doubtful",
                    rmse,
                    MAX_VE_RMSE_M));
        }
        double raw = whole.cdA();
        if (!(raw > MIN_VE_CDA_M2 && raw < RiderProfile.MAX_CDA_M2)) {
            warnings.add(String.format(
                    Locale.ROOT,
                    "CdA %.3f m² is on a bound of (%.2f, %.2f], kept at %.3f",
                    raw,
                    MIN_VE_CDA_M2,
                    RiderProfile.MAX_CDA_M2,
                    cdA));
        }
        Map<String, Double> figures = new LinkedHashMap<>();
        figures.put("cdAM2", round(cdA, 4));
        figures.put("cdAFirstHalfM2", round(c1, 4));
        figures.put("cdASecondHalfM2", round(c2, 4));
        figures.put("veRmseM", round(rmse, 2));
        figures.put("crr", crr);
        figures.put("massKg", m);
        figures.put("intervals", (double) whole.count);
        return base.withCdAM2(cdA, "calibrate ve on " + name)
                .withCalibration(new RiderProfile.Calibration(Method.VE.id(), name, figures, warnings));
    }

    private static double clampCdA(double c) {
        if (Double.isNaN(c)) {
            return Double.NaN;
        }
        return Math.max(MIN_VE_CDA_M2, Math.min(RiderProfile.MAX_CDA_M2, c));
    }

    private static double round(double v, int digits) {
        double s = Math.pow(10, digits);
        return Math.round(v * s) / s;
    }
}
