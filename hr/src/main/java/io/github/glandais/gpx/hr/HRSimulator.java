package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.util.Checks;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * Simulates a heart rate from a path's power with a trained {@link HRModel}, and trains such models.
 *
 * <pre>{@code
 * HRSimulator simulator = HRSimulator.withDefaultModel();
 * simulator.simulateHeartRate(path);   // path: timed, with power; fills PropertyKeys.heartRate
 * }</pre>
 *
 * <p><b>Simulation.</b> The model is run free: on a regular grid of {@value #SIMULATION_STEP_S} s of
 * elapsed time from 0 to the last point, each step's heart rate is predicted from the path's power
 * averages and from the heart rates <em>simulated</em> at the earlier steps (never the recorded
 * ones). The first step is the starting heart rate: the path's first recorded heart rate when it has
 * one (≥ 30 bpm), otherwise {@value #DEFAULT_START_HR_BPM} bpm, or the value given to {@link
 * #simulateHeartRate(GPXPath, double)}. Before the start the heart rate is taken as constant. A
 * model without heart-rate features starts there through its start transient ({@link
 * HRModel#startTransientS()}).
 * Every point then gets the grid's heart rate at its elapsed time (linear interpolation), whatever
 * the path's sampling; points without a time get none (NaN). Results are clamped to [60, 220] bpm.
 * Finally {@link SmoothService#smoothHr(GPXPath)} smooths the heart rate (triangular kernel over
 * ±{@value SmoothService#HR_HALF_WIDTH_S} s of elapsed time).
 *
 * <p><b>Training.</b> {@link #train(List)} fits the specification's model ({@link DataPoint}: {@code
 * hr ~ hr5 + hr10 + hr30 + p5 + p10 + p60}) by ordinary least squares with Smile on samples taken
 * every 5 s of the given rides; {@link HRModelTrainer} fits other feature sets.
 *
 * <p>Thread-safe: the model is immutable and {@link #train(List)} replaces it atomically.
 */
public final class HRSimulator {

    /** Step of the free-running simulation grid, seconds. */
    public static final double SIMULATION_STEP_S = 1.0;

    /** Starting heart rate when the path has no recorded heart rate, bpm. */
    public static final double DEFAULT_START_HR_BPM = 90.0;

    private final SmoothService smoothService = new SmoothService();
    private volatile HRModel model;
    private double outputOffsetBpm;

    /** A simulator without a model: call {@link #train(List)} before simulating. */
    public HRSimulator() {
        this.model = null;
    }

    /** @param model the model to simulate with */
    public HRSimulator(HRModel model) {
        this.model = Objects.requireNonNull(model, "model");
    }

    /**
     * The fallback of a rider without a personal model: a population model shifted by the rider's
     * offset. For a model without heart-rate features (the shipped one) the offset is added to its
     * intercept, so the simulation still starts at the starting heart rate and reaches the shifted
     * level through the start transient; for a model with heart-rate lags it is added to the
     * simulated heart rate (clamped to [60, 220] bpm).
     *
     * @param model the population model
     * @param offsetBpm added to its heart rate, bpm (finite)
     * @return the simulator
     * @throws IllegalArgumentException if the offset is not finite
     */
    public static HRSimulator withOffset(HRModel model, double offsetBpm) {
        Checks.finite("heart-rate offset", offsetBpm);
        if (offsetBpm == 0) {
            return new HRSimulator(model);
        }
        if (!model.usesHeartRate()) {
            return new HRSimulator(new HRModel(
                    model.name(),
                    model.description(),
                    model.features(),
                    model.coefficients(),
                    model.intercept() + offsetBpm,
                    model.startTransientS(),
                    model.training(),
                    model.metrics()));
        }
        HRSimulator s = new HRSimulator(model);
        s.outputOffsetBpm = offsetBpm;
        return s;
    }

    /**
     * @return a simulator with the shipped model ({@link HRModel#defaultModel()})
     * @throws IllegalStateException if the shipped model is missing or malformed
     */
    public static HRSimulator withDefaultModel() {
        return new HRSimulator(HRModel.defaultModel());
    }

    /**
     * Fits the specification's model (features {@link DataPoint#FEATURES}) by OLS on rides with
     * recorded heart rate and power, and uses it from now on.
     *
     * @param samples the training rides (timed paths with heart rate and power)
     * @return the fitted model
     * @throws IllegalArgumentException if there is no ride, a ride has no time, no heart rate or no
     *     power (the message names the ride), or the rides give too few samples
     * @throws IllegalStateException if the OpenBLAS natives that Smile's OLS needs are not on the class
     *     path (optional dependencies of {@code hr}; the message names {@link
     *     HRModelTrainer#NATIVES_DEPENDENCY}); simulating never needs them
     */
    public HRModel train(List<GPXPath> samples) {
        return train(samples, HRModelTrainer.Variant.SPEC);
    }

    /**
     * Fits a variant (see {@link HRModelTrainer.Variant}) on rides with recorded heart rate and power,
     * and uses it from now on.
     *
     * @param samples the training rides (timed paths with heart rate and power)
     * @param variant the features to fit
     * @return the fitted model
     * @throws IllegalArgumentException as {@link #train(List)}
     * @throws IllegalStateException as {@link #train(List)}
     */
    public HRModel train(List<GPXPath> samples, HRModelTrainer.Variant variant) {
        List<HRModelTrainer.Ride> rides = new ArrayList<>();
        for (int i = 0; i < samples.size(); i++) {
            GPXPath p = samples.get(i);
            // named "#1 [track name]" in the model file and in error messages ("ride #2 [x] has no power")
            rides.add(new HRModelTrainer.Ride("#" + (i + 1), p.getName(), p));
        }
        HRModel fitted = new HRModelTrainer().fit(rides, variant);
        this.model = fitted;
        return fitted;
    }

    /** @return the current model, or {@code null} before training */
    public HRModel getModel() {
        return model;
    }

    /**
     * Replaces the path's heart rate by a simulated one, starting from its first recorded heart rate
     * (≥ 30 bpm) or {@value #DEFAULT_START_HR_BPM} bpm when it has none (see the class comment).
     *
     * @param gpxPath a timed path with power; modified in place ({@link PropertyKeys#heartRate})
     * @throws IllegalArgumentException if the path has no time or lacks a property the model reads
     *     (power)
     * @throws IllegalStateException if this simulator has no model yet
     */
    public void simulateHeartRate(GPXPath gpxPath) {
        Samples.requireTimed(gpxPath, pathLabel(gpxPath));
        simulateHeartRate(gpxPath, startHr(gpxPath));
    }

    /**
     * Replaces the path's heart rate by a simulated one starting from {@code startHrBpm}.
     *
     * @param gpxPath a timed path with power; modified in place ({@link PropertyKeys#heartRate})
     * @param startHrBpm the heart rate at the first point, bpm (clamped to [60, 220])
     * @throws IllegalArgumentException if the path has no time, lacks a property the model reads, or
     *     {@code startHrBpm} is not finite
     * @throws IllegalStateException if this simulator has no model yet
     */
    public void simulateHeartRate(GPXPath gpxPath, double startHrBpm) {
        HRModel m = model;
        if (m == null) {
            throw new IllegalStateException("HRSimulator has no model: train it or use HRSimulator.withDefaultModel()");
        }
        double[] hr = simulate(m, gpxPath, startHrBpm);
        if (outputOffsetBpm != 0) {
            for (int i = 0; i < hr.length; i++) {
                hr[i] = Field.clampHr(hr[i] + outputOffsetBpm);
            }
        }
        gpxPath.setValues(PropertyKeys.heartRate, hr);
        smoothService.smoothHr(gpxPath);
    }

    /**
     * @param path a path
     * @return its first recorded heart rate ≥ 30 bpm (clamped to [60, 220]), else {@value
     *     #DEFAULT_START_HR_BPM}
     */
    public static double startHr(GPXPath path) {
        double first = Samples.firstValidHr(path);
        return Double.isNaN(first) ? DEFAULT_START_HR_BPM : Field.clampHr(first);
    }

    /**
     * The free-running simulation (no smoothing): one heart rate per point.
     *
     * @param m the model
     * @param path a path (its elapsed times are computed if missing)
     * @param startHrBpm the heart rate at elapsed 0
     * @return per point the simulated heart rate, NaN for points without a time
     */
    static double[] simulate(HRModel m, GPXPath path, double startHrBpm) {
        Samples.requireTimed(path, pathLabel(path));
        Checks.finite("starting heart rate", startHrBpm);
        List<Field> fields = m.features();
        for (Field f : fields) {
            if (!f.isHeartRate() && path.count(f.propertyKey()) == 0) {
                throw new IllegalArgumentException(pathLabel(path) + " has no " + f.propertyKey()
                        + ": the heart-rate model needs it (feature " + f.name() + ")");
            }
        }
        int n = path.size();
        double[] elapsed = path.rawColumn(PropertyKeys.elapsed);
        double lastS = 0;
        for (int i = 0; i < n; i++) {
            if (elapsed[i] > lastS) {
                lastS = elapsed[i];
            }
        }
        double maxS = Limits.defaults().maxDurationS();
        if (lastS > maxS) {
            throw new LimitExceededException("the heart-rate simulation", path.getName(), "seconds", lastS, maxS);
        }
        Grid grid = run(m, path, startHrBpm, lastS);
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            double e = elapsed[i];
            out[i] = Double.isNaN(e) ? Double.NaN : grid.valueAt(Math.max(0, e));
        }
        return out;
    }

    /** Runs the model on the grid 0, dt, 2·dt, … covering [0, lastS]. */
    private static Grid run(HRModel m, GPXPath path, double startHrBpm, double lastS) {
        double dt = SIMULATION_STEP_S;
        int steps = (int) Math.ceil(lastS / dt) + 1;
        Grid g = new Grid(steps, dt);
        List<Field> fields = m.features();
        int nf = fields.size();
        boolean[] hrField = new boolean[nf];
        PropertyKeys[] keys = new PropertyKeys[nf];
        double[] start = new double[nf];
        double[] end = new double[nf];
        for (int f = 0; f < nf; f++) {
            Field field = fields.get(f);
            hrField[f] = field.isHeartRate();
            keys[f] = field.propertyKey();
            start[f] = field.startS();
            end[f] = field.endS();
        }
        PropertySeries[] series = new PropertySeries[nf];
        PropertySeries.Cursor[] cursors = new PropertySeries.Cursor[nf];
        for (int f = 0; f < nf; f++) {
            if (!hrField[f]) {
                series[f] = PropertySeries.of(path, keys[f]);
                cursors[f] = series[f].new Cursor();
            }
        }
        double[] x = new double[nf];
        g.h[0] = Field.clampHr(startHrBpm);
        g.known = 1;
        double tau = m.startTransientS();
        double offset = 0;
        if (tau > 0) {
            // no heart-rate feature here: the features at 0 only read the path
            for (int f = 0; f < nf; f++) {
                x[f] = series[f].new Cursor().average(-end[f], -start[f]);
            }
            double p0 = m.predictRaw(x);
            offset = Double.isNaN(p0) ? 0 : g.h[0] - p0;
        }
        for (int k = 1; k < steps; k++) {
            double t = k * dt;
            for (int f = 0; f < nf; f++) {
                x[f] = hrField[f] ? g.average(t - end[f], t - start[f]) : cursors[f].average(t - end[f], t - start[f]);
            }
            double hr = tau > 0 ? Field.clampHr(m.predictRaw(x) + offset * Math.exp(-t / tau)) : m.predict(x);
            g.h[k] = Double.isNaN(hr) ? g.h[k - 1] : hr;
            g.integral[k] = g.integral[k - 1] + dt * (g.h[k - 1] + g.h[k]) / 2;
            g.known = k + 1;
        }
        return g;
    }

    private static String pathLabel(GPXPath path) {
        return path.getName() == null ? "path" : "path '" + path.getName() + "'";
    }

    /** The simulated heart rate on a regular grid, with its running integral. */
    private static final class Grid {
        final double dt;
        final double[] h;
        final double[] integral;
        /** Number of grid values computed so far. */
        int known;

        Grid(int steps, double dt) {
            this.dt = dt;
            this.h = new double[steps];
            this.integral = new double[steps];
        }

        /** Linear interpolation at x ≥ 0 among the known values (the last one beyond them). */
        double valueAt(double x) {
            double u = x / dt;
            int i = (int) u;
            if (i >= known - 1) {
                return h[known - 1];
            }
            return h[i] + (h[i + 1] - h[i]) * (u - i);
        }

        private double integralTo(double x) {
            double u = x / dt;
            int i = (int) u;
            if (i >= known - 1) {
                return integral[known - 1] + (x - (known - 1) * dt) * h[known - 1];
            }
            return integral[i] + (x - i * dt) * (h[i] + valueAt(x)) / 2;
        }

        /**
         * The time-weighted average over [a, b] with the window clamped to start at 0, as {@link
         * GPXPath#getAverage} clamps it to the first sample.
         */
        double average(double a, double b) {
            double lo = Math.max(0, a);
            double hi = Math.max(0, b);
            if (hi - lo <= 0) {
                return valueAt(lo);
            }
            return (integralTo(hi) - integralTo(lo)) / (hi - lo);
        }
    }
}
