package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Fits a {@link PersonalHRModel} on a recorded ride with heart rate and power.
 *
 * <p>The <em>free-running</em> simulation (from the ride's first recorded heart rate, never reading
 * the later ones) is compared with the recorded heart rate every 5 s of the calibration window
 * (its first {@code windowS} seconds of recorded time from the first heart rate: intervals between
 * points of at most {@value PersonalHRModel#MAX_RECORD_INTERVAL_S} s, so pauses do not count; samples where the nearest point, at most 2.5 s away, has a heart rate
 * ≥ 30 bpm and a power of 0–{@value PersonalHRModel#MAX_POWER_W} W). The five parameters minimise the
 * robust soft-L1 loss {@code Σ 2s²(√(1 + (r/s)²) − 1)} with {@code s} = {@value #LOSS_SCALE_BPM} bpm,
 * within their bounds, by a projected Levenberg–Marquardt (iteratively reweighted Gauss–Newton on
 * parameters scaled to [0, 1], central-difference Jacobian, bound-active parameters held) from four
 * deterministic starts (one from a straight-line fit of heart rate on the minute's mean power); the
 * lowest loss wins.
 *
 * <p>Guards: a window shorter than {@value #MIN_WINDOW_S} s (or a shorter ride) or with fewer than
 * {@value #MIN_COVERAGE_S} s of samples is refused. When the slope's standard error (Gauss–Newton,
 * {@code σ²(JᵀJ)⁻¹} with {@code σ² = Σr²/(n − 5)} at the optimum) exceeds {@value
 * #MAX_SLOPE_STANDARD_ERROR_BPM_PER_W} bpm/W, the slope is fixed at the population median {@value
 * #POPULATION_BPM_PER_W} bpm/W and the four others are refitted. The model's calibration warns when
 * its own mean absolute error exceeds {@value #WARN_ERROR_BPM} bpm, a parameter ends on a bound, the
 * slope was fixed, or the ride lasts more than {@value #WARN_RIDE_S} s. When the window's heart rate
 * does not follow its power (own error above {@value #UNTRUSTED_ERROR_BPM} bpm on a window of at
 * most an hour, or above {@value #WARN_ERROR_BPM} bpm with the slope fixed or on its lower bound), its
 * trustworthy part is fitted instead (minutes 5–20, else 10–20, when that fit is good); without one,
 * a heart rate that does not respond to the power (the second case) gives the {@link
 * #populationFallback population's} model, flagged in its calibration and warned.
 *
 * <p>Deterministic and thread-safe (stateless).
 */
public final class PersonalHRCalibrator {

    /** Default calibration window: the first 20 minutes, s. */
    public static final double DEFAULT_WINDOW_S = 20 * 60.0;

    /** Shortest calibration window (and ride), s. */
    public static final double MIN_WINDOW_S = 20 * 60.0;

    /** Least time of samples with both heart rate and power inside the window, s. */
    public static final double MIN_COVERAGE_S = 15 * 60.0;

    /** Scale of the soft-L1 loss, bpm. */
    public static final double LOSS_SCALE_BPM = 4.0;

    /** Above this standard error the slope is fixed, bpm/W. */
    public static final double MAX_SLOPE_STANDARD_ERROR_BPM_PER_W = 0.07;

    /** The slope used when it is poorly determined: the population median, bpm/W. */
    public static final double POPULATION_BPM_PER_W = 0.28;

    /** A calibration's own mean absolute error above this is a warning, bpm. */
    public static final double WARN_ERROR_BPM = 4.5;

    /**
     * A calibration's own mean absolute error above this (twice {@link #WARN_ERROR_BPM}) on a window of
     * at most {@link #MAX_LATE_PART_WINDOW_S}, or above {@link #WARN_ERROR_BPM} with the slope not
     * identifiable (fixed) or on its lower bound, makes the calibration try the window's trustworthy
     * part (minutes 5–20, else 10–20); when there is none and the heart rate does not respond to the
     * power (the second case), {@link #populationFallback} replaces the fit, bpm.
     */
    public static final double UNTRUSTED_ERROR_BPM = 9.0;

    /** The longest window whose trustworthy part is looked for, s. */
    public static final double MAX_LATE_PART_WINDOW_S = 3600;

    /** Where the trustworthy part of an untrusted window may start, s of recorded time. */
    private static final double[] LATE_PART_STARTS_S = {300, 600};

    /** Least time of samples in the trustworthy part of an untrusted window, s. */
    public static final double MIN_LATE_PART_S = 10 * 60.0;

    /** The median rise time constant of the corpus riders' 20-minute fits, s. */
    public static final double POPULATION_TAU_UP_S = 37;

    /** The median fall time constant of the corpus riders' 20-minute fits, s. */
    public static final double POPULATION_TAU_DOWN_S = 50;

    /** The median slow weight of the corpus riders' 20-minute fits (rounded up from 0.05). */
    public static final double POPULATION_SLOW_WEIGHT = 0.1;

    /** A ride longer than this is a warning (the model has no drift), s. */
    public static final double WARN_RIDE_S = 4 * 3600.0;

    private static final int P = 5;
    private static final double[] LO = {
        PersonalHRModel.MIN_REST_BPM,
        PersonalHRModel.MIN_BPM_PER_W,
        PersonalHRModel.MIN_TAU_UP_S,
        PersonalHRModel.MIN_TAU_DOWN_S,
        PersonalHRModel.MIN_SLOW_WEIGHT
    };
    private static final double[] HI = {
        PersonalHRModel.MAX_REST_BPM,
        PersonalHRModel.MAX_BPM_PER_W,
        PersonalHRModel.MAX_TAU_UP_S,
        PersonalHRModel.MAX_TAU_DOWN_S,
        PersonalHRModel.MAX_SLOW_WEIGHT
    };
    private static final String[] NAMES = {"restBpm", "bpmPerW", "tauUpS", "tauDownS", "slowWeight"};
    private static final int B = 1;
    private static final int MAX_ITERATIONS = 200;
    private static final double JACOBIAN_STEP = 1e-4;

    /** A stateless calibrator. */
    public PersonalHRCalibrator() {}

    /**
     * Calibrates on the first {@code windowS} seconds of a ride.
     *
     * @param ride a timed ride with heart rate and power (not modified)
     * @param label how to name the ride in messages and in the calibration (file and track)
     * @param windowS the window, seconds of recorded time from the first heart rate ({@code
     *     Double.POSITIVE_INFINITY}: the whole ride), at least {@value #MIN_WINDOW_S}
     * @return the fitted model with its {@link PersonalHRModel.Calibration}
     * @throws IllegalArgumentException if the ride has no time, power or heart rate, the window (or the
     *     ride's recorded time from its first heart rate) is shorter than {@value #MIN_WINDOW_S} s, or it has less than {@value #MIN_COVERAGE_S} s with
     *     both heart rate and power (one line naming the ride)
     */
    public PersonalHRModel calibrate(GPXPath ride, String label, double windowS) {
        if (Double.isNaN(windowS) || windowS < MIN_WINDOW_S) {
            throw new IllegalArgumentException(String.format(
                    Locale.ROOT,
                    "%s: a heart-rate calibration window of %.1f min is too short (at least %.0f min)",
                    label,
                    windowS / 60,
                    MIN_WINDOW_S / 60));
        }
        RideSeries s = RideSeries.of(ride.copy(), label);
        if (Double.isNaN(s.firstHr)) {
            throw new IllegalArgumentException(label + ": no heart rate to calibrate on");
        }
        double recorded = s.recordedS();
        if (recorded < MIN_WINDOW_S) {
            throw new IllegalArgumentException(String.format(
                    Locale.ROOT,
                    "%s: %.1f min of recording from the first heart rate, a heart-rate calibration needs at"
                            + " least %.0f min",
                    label,
                    recorded / 60,
                    MIN_WINDOW_S / 60));
        }
        double window = Math.min(windowS, recorded);
        double windowEnd = window >= recorded ? s.lastS : s.elapsedAtRecorded(window);
        int n = 0;
        while (n < s.sampleS.length && s.sampleS[n] <= windowEnd) {
            n++;
        }
        if (n * Samples.STEP_S < MIN_COVERAGE_S) {
            throw new IllegalArgumentException(String.format(
                    Locale.ROOT,
                    "%s: only %.1f min with both heart rate and power in the %.0f min calibration window"
                            + " (at least %.0f min)",
                    label,
                    n * Samples.STEP_S / 60,
                    window / 60,
                    MIN_COVERAGE_S / 60));
        }
        Problem pb = new Problem(s, n, windowEnd);
        double[] u = pb.bestOfStarts(null, null);
        Double se = pb.slopeStandardError(u);
        boolean fixed = se == null || se > MAX_SLOPE_STANDARD_ERROR_BPM_PER_W;
        List<String> warnings = new ArrayList<>();
        if (fixed) {
            double[] fixedU = new double[P];
            fixedU[B] = scale(B, POPULATION_BPM_PER_W);
            u = pb.bestOfStarts(fixedU, slopeOnly());
            warnings.add(String.format(
                    Locale.ROOT,
                    "slope poorly determined (standard error %s bpm/W > %.2f): fixed at the population median"
                            + " %.2f bpm/W",
                    se == null ? "not computable" : String.format(Locale.ROOT, "%.3f", se),
                    MAX_SLOPE_STANDARD_ERROR_BPM_PER_W,
                    POPULATION_BPM_PER_W));
        }
        double[] theta = unscale(u);
        ErrorMetrics err = pb.errors(u);
        boolean noResponse = (fixed || u[B] <= 1e-3) && err.maeBpm() > WARN_ERROR_BPM;
        if ((noResponse || err.maeBpm() > UNTRUSTED_ERROR_BPM) && window <= MAX_LATE_PART_WINDOW_S) {
            PersonalHRModel late = latePart(s, label, window, windowEnd, n, err);
            if (late != null) {
                return late;
            }
        }
        if (noResponse) {
            return untrusted(s, pb, label, window, windowEnd, n, err, se, fixed, theta, warnings);
        }
        if (err.maeBpm() > WARN_ERROR_BPM) {
            warnings.add(String.format(
                    Locale.ROOT,
                    "the model misses its own calibration window by %.1f bpm on average (more than %.1f):"
                            + " expect larger errors",
                    err.maeBpm(),
                    WARN_ERROR_BPM));
        }
        for (int j = 0; j < P; j++) {
            if (fixed && j == B) {
                continue;
            }
            if (u[j] <= 1e-3 || u[j] >= 1 - 1e-3) {
                warnings.add(String.format(
                        Locale.ROOT,
                        "%s ended on its bound (%s, range %s to %s)",
                        NAMES[j],
                        fmt(theta[j]),
                        fmt(LO[j]),
                        fmt(HI[j])));
            }
        }
        if (s.lastS > WARN_RIDE_S) {
            warnings.add(String.format(
                    Locale.ROOT,
                    "the ride lasts %.1f h (more than %.0f h): the model has no cardiac drift, late errors grow",
                    s.lastS / 3600,
                    WARN_RIDE_S / 3600));
        }
        PersonalHRModel.Calibration cal =
                new PersonalHRModel.Calibration(label, window, windowEnd, s.lastS, n, err, se, fixed, warnings);
        return new PersonalHRModel(theta[0], theta[1], theta[2], theta[3], theta[4], cal);
    }

    /**
     * Fits the parameters on the samples up to {@code windowEndS} with some held.
     *
     * @param s the ride
     * @param windowEndS the last elapsed time fitted, s
     * @param fixedTheta the values of the held parameters (others ignored), null when none is held
     * @param held which parameters are held, null when none
     * @return the parameters (a, b, τ↑, τ↓, w), null when there are fewer than 10 samples
     */
    static double[] fitTheta(RideSeries s, double windowEndS, double[] fixedTheta, boolean[] held) {
        int n = 0;
        while (n < s.sampleS.length && s.sampleS[n] <= windowEndS) {
            n++;
        }
        if (n < 10) {
            return null;
        }
        Problem pb = new Problem(s, n, windowEndS);
        double[] fixedU = null;
        if (held != null) {
            fixedU = new double[P];
            for (int j = 0; j < P; j++) {
                fixedU[j] = held[j] ? scale(j, fixedTheta[j]) : 0;
            }
        }
        return unscale(pb.bestOfStarts(fixedU, held));
    }

    /**
     * The window is not trusted as a whole: the fit on its part after minute 5, else 10, of recorded
     * time when that part is trustworthy (own error at most {@link #WARN_ERROR_BPM}, a slope standard
     * error at most {@link #MAX_SLOPE_STANDARD_ERROR_BPM_PER_W}, the slope off its lower bound, at
     * least {@value #MIN_LATE_PART_S} s of samples), else {@code null}.
     */
    private static PersonalHRModel latePart(
            RideSeries s, String label, double window, double windowEnd, int n, ErrorMetrics wholeError) {
        for (double fromRecorded : LATE_PART_STARTS_S) {
            double from = s.elapsedAtRecorded(fromRecorded);
            int first = 0;
            while (first < n && s.sampleS[first] < from) {
                first++;
            }
            if ((n - first) * Samples.STEP_S < MIN_LATE_PART_S) {
                continue;
            }
            Problem pb = new Problem(s, first, n, windowEnd);
            double[] u = pb.bestOfStarts(null, null);
            Double se = pb.slopeStandardError(u);
            ErrorMetrics err = pb.errors(u);
            if (se == null
                    || se > MAX_SLOPE_STANDARD_ERROR_BPM_PER_W
                    || u[B] <= 1e-3
                    || err.maeBpm() > WARN_ERROR_BPM) {
                continue;
            }
            double[] theta = unscale(u);
            List<String> warnings = new ArrayList<>();
            warnings.add(String.format(
                    Locale.ROOT,
                    "the heart rate of the first %.0f min of the calibration window does not follow its power"
                            + " (a fit of the whole window misses it by %.1f bpm on average): calibrated on"
                            + " minutes %.0f-%.0f only (%d samples, from the heart rate recorded at minute"
                            + " %.0f)",
                    fromRecorded / 60,
                    wholeError.maeBpm(),
                    fromRecorded / 60,
                    window / 60,
                    n - first,
                    fromRecorded / 60));
            for (int j = 0; j < P; j++) {
                if (u[j] <= 1e-3 || u[j] >= 1 - 1e-3) {
                    warnings.add(String.format(
                            Locale.ROOT,
                            "%s ended on its bound (%s, range %s to %s)",
                            NAMES[j],
                            fmt(theta[j]),
                            fmt(LO[j]),
                            fmt(HI[j])));
                }
            }
            if (s.lastS > WARN_RIDE_S) {
                warnings.add(String.format(
                        Locale.ROOT,
                        "the ride lasts %.1f h (more than %.0f h): the model has no cardiac drift, late errors"
                                + " grow",
                        s.lastS / 3600,
                        WARN_RIDE_S / 3600));
            }
            PersonalHRModel.Calibration cal = new PersonalHRModel.Calibration(
                    label, window, windowEnd, s.lastS, n - first, err, se, false, warnings, false);
            return new PersonalHRModel(theta[0], theta[1], theta[2], theta[3], theta[4], cal);
        }
        return null;
    }

    /**
     * The window's heart rate does not follow its power: the population's parameters replace the fit.
     */
    private static PersonalHRModel untrusted(
            RideSeries s,
            Problem pb,
            String label,
            double window,
            double windowEnd,
            int n,
            ErrorMetrics fitError,
            Double se,
            boolean fixed,
            double[] fitted,
            List<String> warnings) {
        PersonalHRModel pop = populationFallback(HRModel.defaultModel());
        double[] theta = {pop.restBpm(), pop.bpmPerW(), pop.tauUpS(), pop.tauDownS(), pop.slowWeight()};
        double[] u = new double[P];
        for (int j = 0; j < P; j++) {
            u[j] = scale(j, theta[j]);
        }
        ErrorMetrics err = pb.errors(u);
        warnings.add(String.format(
                Locale.ROOT,
                "the heart rate of the calibration window does not follow its power (the best fit misses it"
                        + " by %.1f bpm on average%s; a fit: a %.0f, b %.3f, tau up %.0f s, tau down %.0f s, w"
                        + " %.2f): the window is not trusted (a strap with poor contact, dropouts?), the model"
                        + " is the population's level and slope (a %.1f bpm, b %.3f bpm/W) with the corpus"
                        + " riders' median dynamics, %.1f bpm from the window's heart rate; calibrate on"
                        + " another ride",
                fitError.maeBpm(),
                fixed
                        ? ", with the slope fixed"
                                + (se == null ? "" : String.format(Locale.ROOT, ", its standard error %.3f bpm/W", se))
                        : "",
                fitted[0],
                fitted[1],
                fitted[2],
                fitted[3],
                fitted[4],
                theta[0],
                theta[1],
                err.maeBpm()));
        if (s.lastS > WARN_RIDE_S) {
            warnings.add(String.format(
                    Locale.ROOT,
                    "the ride lasts %.1f h (more than %.0f h): the model has no cardiac drift, late errors grow",
                    s.lastS / 3600,
                    WARN_RIDE_S / 3600));
        }
        PersonalHRModel.Calibration cal =
                new PersonalHRModel.Calibration(label, window, windowEnd, s.lastS, n, err, se, fixed, warnings, true);
        return new PersonalHRModel(theta[0], theta[1], theta[2], theta[3], theta[4], cal);
    }

    /**
     * The personal model a rider gets when there is nothing trustworthy to calibrate on: the
     * population model's steady state (its intercept and the sum of its power coefficients; with
     * heart-rate features, the fixed point {@code (c₀ + Σc_p·P) / (1 − Σc_hr)}; an elapsed-time term
     * is left out) as {@code restBpm} and {@code bpmPerW}, clamped to their bounds, with the median
     * dynamics of the corpus riders' fits ({@value #POPULATION_TAU_UP_S} s, {@value
     * #POPULATION_TAU_DOWN_S} s, w {@value #POPULATION_SLOW_WEIGHT}).
     *
     * @param population the population model (e.g. {@link HRModel#defaultModel()})
     * @return the model, without calibration
     * @throws IllegalArgumentException if the population model's heart-rate coefficients sum to 1 or
     *     more (no steady state)
     */
    public static PersonalHRModel populationFallback(HRModel population) {
        double hrSum = 0;
        double powerSum = 0;
        double[] c = population.coefficients();
        List<Field> f = population.features();
        for (int i = 0; i < f.size(); i++) {
            if (f.get(i).propertyKey() == PropertyKeys.heartRate) {
                hrSum += c[i];
            } else if (f.get(i).propertyKey() == PropertyKeys.power) {
                powerSum += c[i];
            }
        }
        if (!(hrSum < 1)) {
            throw new IllegalArgumentException("the population model " + population.name()
                    + " has no steady state (heart-rate coefficients sum to " + hrSum + ")");
        }
        double a = population.intercept() / (1 - hrSum);
        double b = powerSum / (1 - hrSum);
        return new PersonalHRModel(
                Math.max(LO[0], Math.min(HI[0], a)),
                Math.max(LO[1], Math.min(HI[1], b)),
                POPULATION_TAU_UP_S,
                POPULATION_TAU_DOWN_S,
                POPULATION_SLOW_WEIGHT,
                null);
    }

    private static boolean[] slopeOnly() {
        boolean[] held = new boolean[P];
        held[B] = true;
        return held;
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.4g", v);
    }

    private static double scale(int j, double v) {
        return (v - LO[j]) / (HI[j] - LO[j]);
    }

    private static double[] unscale(double[] u) {
        double[] t = new double[P];
        for (int j = 0; j < P; j++) {
            t[j] = LO[j] + Math.max(0, Math.min(1, u[j])) * (HI[j] - LO[j]);
        }
        return t;
    }

    /** The least-squares problem of one ride's window. */
    private static final class Problem {
        private final double[] power;
        private final int steps;
        private final int[] idx;
        private final double[] y;
        private final double startHr;
        private final int start;
        private final double[] grid;

        Problem(RideSeries s, int n, double window) {
            this(s, 0, n, window);
        }

        /**
         * The samples {@code [first, n)}; from the first heart rate when {@code first} is 0, else from
         * the recorded heart rate of sample {@code first} at its time (the slow power mean still runs
         * from elapsed 0).
         */
        Problem(RideSeries s, int first, int n, double window) {
            this.steps = Math.min(s.power1s.length, (int) Math.ceil(window) + 1);
            this.power = s.power1s;
            this.idx = new int[n - first];
            this.y = new double[n - first];
            for (int i = first; i < n; i++) {
                idx[i - first] = Math.min(steps - 1, (int) Math.round(s.sampleS[i]));
                y[i - first] = s.sampleHr[i];
            }
            this.startHr = first == 0 ? s.firstHr : s.sampleHr[first];
            this.start = PersonalHRModel.startIndex(first == 0 ? s.firstHrS : s.sampleS[first]);
            this.grid = new double[steps];
        }

        void residuals(double[] u, double[] r) {
            double[] t = unscale(u);
            PersonalHRModel.simulateGrid(t[0], t[1], t[2], t[3], t[4], power, startHr, start, steps, grid);
            for (int i = 0; i < idx.length; i++) {
                r[i] = grid[idx[i]] - y[i];
            }
        }

        static double loss(double[] r) {
            double s2 = LOSS_SCALE_BPM * LOSS_SCALE_BPM;
            double c = 0;
            for (double v : r) {
                c += 2 * s2 * (Math.sqrt(1 + v * v / s2) - 1);
            }
            return c;
        }

        ErrorMetrics errors(double[] u) {
            double[] r = new double[idx.length];
            residuals(u, r);
            ErrorMetrics.Accumulator a = new ErrorMetrics.Accumulator();
            for (int i = 0; i < r.length; i++) {
                a.add(r[i] + y[i], y[i]);
            }
            return a.result();
        }

        /**
         * Starts: one from a straight line of heart rate on the last minute's power, three fixed.
         *
         * @param fixedU the scaled values of the held parameters (others ignored), null when none
         * @param held which parameters are held at {@code fixedU}, null when none
         */
        double[] bestOfStarts(double[] fixedU, boolean[] held) {
            List<double[]> starts = new ArrayList<>();
            double[] line = lineStart();
            if (line != null) {
                starts.add(new double[] {line[0], line[1], 30, 60, 0.2});
            }
            starts.add(new double[] {75, POPULATION_BPM_PER_W, 30, 60, 0.2});
            starts.add(new double[] {95, 0.2, 60, 120, 0.5});
            starts.add(new double[] {60, 0.45, 15, 40, 0.0});
            double[] best = null;
            double bestLoss = Double.POSITIVE_INFINITY;
            for (double[] st : starts) {
                double[] u = new double[P];
                for (int j = 0; j < P; j++) {
                    u[j] = Math.max(0, Math.min(1, scale(j, st[j])));
                }
                if (held != null) {
                    for (int j = 0; j < P; j++) {
                        if (held[j]) {
                            u[j] = fixedU[j];
                        }
                    }
                }
                double[] res = levenbergMarquardt(u, held);
                double[] r = new double[idx.length];
                residuals(res, r);
                double l = loss(r);
                if (l < bestLoss) {
                    bestLoss = l;
                    best = res;
                }
            }
            return best;
        }

        /** Least squares of the recorded heart rate on the mean power of the last 60 s, after 2 min. */
        private double[] lineStart() {
            double[] prefix = new double[steps];
            for (int k = 1; k < steps; k++) {
                prefix[k] = prefix[k - 1] + power[k];
            }
            double sx = 0, sy = 0, sxx = 0, sxy = 0;
            int m = 0;
            for (int i = 0; i < idx.length; i++) {
                int k = idx[i];
                if (k < 120) {
                    continue;
                }
                double x = (prefix[k] - prefix[k - 60]) / 60;
                sx += x;
                sy += y[i];
                sxx += x * x;
                sxy += x * y[i];
                m++;
            }
            if (m < 10) {
                return null;
            }
            double vx = sxx - sx * sx / m;
            if (vx <= 1e-9 * Math.max(1, sxx)) {
                return null;
            }
            double b = (sxy - sx * sy / m) / vx;
            double a = (sy - b * sx) / m;
            return new double[] {Math.max(LO[0], Math.min(HI[0], a)), Math.max(LO[1], Math.min(HI[1], b))};
        }

        /** Projected Levenberg–Marquardt on the robust loss (IRLS weights), parameters scaled to [0, 1]. */
        double[] levenbergMarquardt(double[] u0, boolean[] heldParams) {
            int n = idx.length;
            double[] u = u0.clone();
            double[] r = new double[n];
            double[] rt = new double[n];
            double[][] jac = new double[P][n];
            residuals(u, r);
            double cost = loss(r);
            double lambda = 1e-2;
            double s2 = LOSS_SCALE_BPM * LOSS_SCALE_BPM;
            double[] wgt = new double[n];
            for (int iter = 0; iter < MAX_ITERATIONS; iter++) {
                for (int i = 0; i < n; i++) {
                    wgt[i] = 1 / Math.sqrt(1 + r[i] * r[i] / s2);
                }
                jacobian(u, jac, r, heldParams);
                double[] g = new double[P];
                double[][] h = new double[P][P];
                for (int a = 0; a < P; a++) {
                    for (int i = 0; i < n; i++) {
                        g[a] += jac[a][i] * wgt[i] * r[i];
                    }
                    for (int b = 0; b <= a; b++) {
                        double sum = 0;
                        for (int i = 0; i < n; i++) {
                            sum += jac[a][i] * wgt[i] * jac[b][i];
                        }
                        h[a][b] = sum;
                        h[b][a] = sum;
                    }
                }
                boolean[] free = new boolean[P];
                int nf = 0;
                for (int j = 0; j < P; j++) {
                    boolean held =
                            (heldParams != null && heldParams[j]) || (u[j] <= 0 && g[j] > 0) || (u[j] >= 1 && g[j] < 0);
                    free[j] = !held && h[j][j] > 0;
                    if (free[j]) {
                        nf++;
                    }
                }
                if (nf == 0) {
                    break;
                }
                boolean accepted = false;
                double[] trial = new double[P];
                double newCost = cost;
                while (lambda < 1e10) {
                    double[] delta = solveDamped(h, g, free, lambda);
                    if (delta == null) {
                        lambda *= 4;
                        continue;
                    }
                    for (int j = 0; j < P; j++) {
                        trial[j] = free[j] ? Math.max(0, Math.min(1, u[j] + delta[j])) : u[j];
                    }
                    residuals(trial, rt);
                    newCost = loss(rt);
                    if (newCost < cost) {
                        accepted = true;
                        break;
                    }
                    lambda *= 4;
                }
                if (!accepted) {
                    break;
                }
                double maxStep = 0;
                for (int j = 0; j < P; j++) {
                    maxStep = Math.max(maxStep, Math.abs(trial[j] - u[j]));
                }
                double gain = (cost - newCost) / Math.max(cost, 1e-12);
                System.arraycopy(trial, 0, u, 0, P);
                System.arraycopy(rt, 0, r, 0, n);
                cost = newCost;
                lambda = Math.max(lambda / 3, 1e-9);
                if (gain < 1e-10 || maxStep < 1e-9) {
                    break;
                }
            }
            return u;
        }

        /** Central differences inside [0, 1], one-sided at the bounds; held parameters get 0. */
        private void jacobian(double[] u, double[][] jac, double[] r, boolean[] heldParams) {
            int n = idx.length;
            double[] up = new double[n];
            double[] dn = new double[n];
            double[] v = u.clone();
            for (int j = 0; j < P; j++) {
                if (heldParams != null && heldParams[j]) {
                    Arrays.fill(jac[j], 0);
                    continue;
                }
                double hi = Math.min(1, u[j] + JACOBIAN_STEP);
                double lo = Math.max(0, u[j] - JACOBIAN_STEP);
                v[j] = hi;
                residuals(v, up);
                if (lo < u[j]) {
                    v[j] = lo;
                    residuals(v, dn);
                } else {
                    System.arraycopy(r, 0, dn, 0, n);
                }
                v[j] = u[j];
                double d = hi - lo;
                for (int i = 0; i < n; i++) {
                    jac[j][i] = (up[i] - dn[i]) / d;
                }
            }
        }

        /**
         * The slope's standard error at the optimum, bpm/W: {@code σ²(JᵀJ)⁻¹} on all five parameters,
         * {@code σ² = Σr²/(n − 5)}; {@code null} when {@code JᵀJ} is singular.
         */
        Double slopeStandardError(double[] u) {
            int n = idx.length;
            double[] r = new double[n];
            residuals(u, r);
            double[][] jac = new double[P][n];
            jacobian(u, jac, r, null);
            double[][] h = new double[P][P];
            for (int a = 0; a < P; a++) {
                for (int b = 0; b < P; b++) {
                    double sum = 0;
                    for (int i = 0; i < n; i++) {
                        sum += jac[a][i] * jac[b][i];
                    }
                    h[a][b] = sum;
                }
            }
            double rss = 0;
            for (double v : r) {
                rss += v * v;
            }
            double sigma2 = rss / Math.max(1, n - P);
            double[] e = new double[P];
            e[B] = 1;
            boolean[] all = {true, true, true, true, true};
            double[] col = solve(h, e, all);
            if (col == null || !(col[B] > 0)) {
                return null;
            }
            double se = Math.sqrt(sigma2 * col[B]) * (HI[B] - LO[B]);
            return Double.isFinite(se) ? se : null;
        }
    }

    /** Solves (H + λ·diag(H)) δ = −g on the free parameters. */
    private static double[] solveDamped(double[][] h, double[] g, boolean[] free, double lambda) {
        double[][] m = new double[P][P];
        double[] rhs = new double[P];
        for (int a = 0; a < P; a++) {
            for (int b = 0; b < P; b++) {
                m[a][b] = h[a][b];
            }
            m[a][a] = h[a][a] * (1 + lambda) + 1e-12;
            rhs[a] = -g[a];
        }
        return solve(m, rhs, free);
    }

    /** Gaussian elimination with partial pivoting on the rows and columns marked in {@code use}. */
    private static double[] solve(double[][] m, double[] rhs, boolean[] use) {
        int[] map = new int[P];
        int k = 0;
        for (int j = 0; j < P; j++) {
            if (use[j]) {
                map[k++] = j;
            }
        }
        double[][] a = new double[k][k + 1];
        double scale = 0;
        for (int i = 0; i < k; i++) {
            for (int j = 0; j < k; j++) {
                a[i][j] = m[map[i]][map[j]];
                scale = Math.max(scale, Math.abs(a[i][j]));
            }
            a[i][k] = rhs[map[i]];
        }
        for (int c = 0; c < k; c++) {
            int piv = c;
            for (int i = c + 1; i < k; i++) {
                if (Math.abs(a[i][c]) > Math.abs(a[piv][c])) {
                    piv = i;
                }
            }
            if (Math.abs(a[piv][c]) <= 1e-14 * Math.max(scale, 1e-300)) {
                return null;
            }
            double[] tmp = a[c];
            a[c] = a[piv];
            a[piv] = tmp;
            for (int i = c + 1; i < k; i++) {
                double f = a[i][c] / a[c][c];
                for (int j = c; j <= k; j++) {
                    a[i][j] -= f * a[c][j];
                }
            }
        }
        double[] x = new double[k];
        for (int i = k - 1; i >= 0; i--) {
            double s = a[i][k];
            for (int j = i + 1; j < k; j++) {
                s -= a[i][j] * x[j];
            }
            x[i] = s / a[i][i];
        }
        double[] out = new double[P];
        for (int i = 0; i < k; i++) {
            out[map[i]] = x[i];
        }
        for (double v : out) {
            if (!Double.isFinite(v)) {
                return null;
            }
        }
        return out;
    }

    /**
     * The fallback when there is no personal model: the population model's mean error over minutes
     * 5–20 of a ride, to add to its simulation.
     *
     * @param population the population model (e.g. {@link HRModel#defaultModel()})
     * @param ride a timed ride with power and recorded heart rate (not modified)
     * @return the mean of (recorded − simulated) over the samples of minutes 5–20 of recorded time
     *     from the first heart rate (as the calibration window counts it), bpm; NaN when there is no
     *     sample there
     * @throws IllegalArgumentException if the ride has no time or no power
     */
    public static double populationOffsetBpm(HRModel population, GPXPath ride) {
        GPXPath sim = ride.copy();
        new HRSimulator(population).simulateHeartRate(sim);
        RideSeries rec = RideSeries.of(ride.copy(), "ride");
        double from = rec.elapsedAtRecorded(OFFSET_FROM_S);
        double to = rec.elapsedAtRecorded(OFFSET_TO_S);
        double sum = 0;
        int n = 0;
        for (int i = 0; i < rec.sampleS.length; i++) {
            double t = rec.sampleS[i];
            if (t >= from && t <= to) {
                sum += rec.sampleHr[i] - sim.getAverage(t, t, PropertyKeys.heartRate);
                n++;
            }
        }
        return n == 0 ? Double.NaN : sum / n;
    }

    /** Start of the population model's offset window, s of recorded time from the first heart rate. */
    public static final double OFFSET_FROM_S = 300;

    /** End of the population model's offset window, s of recorded time from the first heart rate. */
    public static final double OFFSET_TO_S = 1200;
}
