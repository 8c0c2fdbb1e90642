package io.github.glandais.gpx.hr;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.util.AtomicFiles;
import io.github.glandais.gpx.util.Checks;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;

/**
 * A rider's own heart-rate model: a first-order response to power, simulated in 1 s steps of
 * elapsed time from the first recorded heart rate,
 *
 * <pre>
 *   HR' = (HRss − HR) / τ,   τ = tauUpS while HRss &gt; HR, tauDownS otherwise,
 *   HRss = restBpm + bpmPerW · ((1 − slowWeight) · P + slowWeight · P̄),
 * </pre>
 *
 * where P is the power over the last second and P̄ its exponential mean with a {@value #SLOW_MEAN_S} s
 * time constant (starting at 0 W: the rider starts rested), and HR is clamped to [60, 220] bpm. Each
 * step is the exact solution over 1 s with HRss held: {@code HR += (HRss − HR)·(1 − e^(−1/τ))}. Power
 * above {@value #MAX_POWER_W} W, negative or missing is interpolated over from the valid values.
 * Fitted by {@link PersonalHRCalibrator} on a recorded ride; stored as JSON (format {@value #FORMAT},
 * version {@value #FORMAT_VERSION}) on its own or inside a rider profile (the record binds with
 * Jackson as it is). Immutable and thread-safe.
 *
 * @param format always {@value #FORMAT}
 * @param version always {@value #FORMAT_VERSION}
 * @param restBpm a: the steady heart rate at 0 W, bpm, in [40, 150]
 * @param bpmPerW b: the steady-state slope, bpm per W, in [0.05, 0.8]
 * @param tauUpS the time constant while the heart rate rises, s, in [8, 150]
 * @param tauDownS the time constant while it falls, s, in [8, 240]
 * @param slowWeight w: the weight of the slow power mean P̄ in [0, 0.9]
 * @param calibration how it was fitted, {@code null} for a model given by hand
 */
@JsonPropertyOrder({"format", "version", "restBpm", "bpmPerW", "tauUpS", "tauDownS", "slowWeight", "calibration"})
@JsonInclude(JsonInclude.Include.NON_NULL)
public record PersonalHRModel(
        @JsonProperty(required = true) String format,
        @JsonProperty(required = true) int version,
        @JsonProperty(required = true) double restBpm,
        @JsonProperty(required = true) double bpmPerW,
        @JsonProperty(required = true) double tauUpS,
        @JsonProperty(required = true) double tauDownS,
        @JsonProperty(required = true) double slowWeight,
        Calibration calibration) {

    /** The {@code format} value of the model's JSON. */
    public static final String FORMAT = "gpx2web-personal-hr-model";

    /** The {@code version} of the JSON written by this class. */
    public static final int FORMAT_VERSION = 1;

    /** Time constant of the slow power mean P̄, s. */
    public static final double SLOW_MEAN_S = 600.0;

    /** Consecutive points further apart than this are a recording gap (0 W inside), s. */
    public static final double MAX_RECORD_INTERVAL_S = 10.0;

    /** Powers above this are sensor errors, treated as missing, W. */
    public static final double MAX_POWER_W = 2500.0;

    /** Bounds of {@link #restBpm()}, bpm. */
    public static final double MIN_REST_BPM = 40, MAX_REST_BPM = 150;

    /** Bounds of {@link #bpmPerW()}, bpm/W. */
    public static final double MIN_BPM_PER_W = 0.05, MAX_BPM_PER_W = 0.8;

    /** Bounds of {@link #tauUpS()}, s. */
    public static final double MIN_TAU_UP_S = 8, MAX_TAU_UP_S = 150;

    /** Bounds of {@link #tauDownS()}, s. */
    public static final double MIN_TAU_DOWN_S = 8, MAX_TAU_DOWN_S = 240;

    /** Bounds of {@link #slowWeight()}. */
    public static final double MIN_SLOW_WEIGHT = 0, MAX_SLOW_WEIGHT = 0.9;

    private static final ObjectMapper MAPPER = new ObjectMapper()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .configure(JsonGenerator.Feature.AUTO_CLOSE_TARGET, false)
            .configure(JsonParser.Feature.AUTO_CLOSE_SOURCE, false);

    /**
     * @throws IllegalArgumentException if the format or version is not this class's, or a parameter
     *     is not finite or outside its bounds
     */
    public PersonalHRModel {
        if (!FORMAT.equals(format)) {
            throw new IllegalArgumentException("\"format\" must be \"" + FORMAT + "\", got "
                    + (format == null ? "nothing" : "\"" + format + "\""));
        }
        if (version != FORMAT_VERSION) {
            throw new IllegalArgumentException(
                    "unsupported \"version\" " + version + " (this library reads " + FORMAT_VERSION + ")");
        }
        Checks.inRange("restBpm", restBpm, MIN_REST_BPM, MAX_REST_BPM);
        Checks.inRange("bpmPerW", bpmPerW, MIN_BPM_PER_W, MAX_BPM_PER_W);
        Checks.inRange("tauUpS", tauUpS, MIN_TAU_UP_S, MAX_TAU_UP_S);
        Checks.inRange("tauDownS", tauDownS, MIN_TAU_DOWN_S, MAX_TAU_DOWN_S);
        Checks.inRange("slowWeight", slowWeight, MIN_SLOW_WEIGHT, MAX_SLOW_WEIGHT);
    }

    /**
     * A model given by its parameters (see the record's components for units and bounds).
     *
     * @param restBpm a, bpm
     * @param bpmPerW b, bpm/W
     * @param tauUpS rise time constant, s
     * @param tauDownS fall time constant, s
     * @param slowWeight w
     * @param calibration how it was fitted, may be {@code null}
     * @throws IllegalArgumentException if a parameter is not finite or outside its bounds
     */
    public PersonalHRModel(
            double restBpm,
            double bpmPerW,
            double tauUpS,
            double tauDownS,
            double slowWeight,
            Calibration calibration) {
        this(FORMAT, FORMAT_VERSION, restBpm, bpmPerW, tauUpS, tauDownS, slowWeight, calibration);
    }

    /**
     * How a model was calibrated, and how well it fits its own calibration window.
     *
     * @param ride the calibration ride (file and track)
     * @param windowS the calibration window, seconds of recorded time from the first heart rate
     *     (pauses and recording gaps over 10 s do not count); the ride's for a whole-ride calibration
     * @param windowEndS the elapsed time at which the window ends, s
     * @param rideDurationS the ride's elapsed duration, s
     * @param samples the number of 5 s samples fitted
     * @param error the free-running errors of the fitted model on those samples, bpm
     * @param slopeStandardErrorBpmPerW the standard error of the fitted slope from the Jacobian at the
     *     optimum, bpm/W; {@code null} when it cannot be computed (singular)
     * @param slopeFixed whether the slope was poorly determined and fixed at {@link
     *     PersonalHRCalibrator#POPULATION_BPM_PER_W}
     * @param warnings what the user should know about the fit (error above 4.5 bpm, a parameter on a
     *     bound, a ride over 4 h, a fixed slope, an untrusted window), may be empty
     * @param populationFallback whether the window's heart rate did not follow its power (see {@link
     *     PersonalHRCalibrator#UNTRUSTED_ERROR_BPM}) and the parameters are the population's ({@link
     *     PersonalHRCalibrator#populationFallback}) instead of a fit; {@code error} is then the
     *     fallback's error on the window. Absent (false) in files written before it existed.
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Calibration(
            String ride,
            double windowS,
            double windowEndS,
            double rideDurationS,
            int samples,
            ErrorMetrics error,
            Double slopeStandardErrorBpmPerW,
            boolean slopeFixed,
            List<String> warnings,
            @JsonInclude(JsonInclude.Include.NON_DEFAULT) Boolean populationFallback) {
        /**
         * A {@code null} {@code populationFallback} (absent from the JSON) is false.
         *
         * @throws IllegalArgumentException if a count or duration is negative
         */
        public Calibration {
            populationFallback = Boolean.TRUE.equals(populationFallback);
            Objects.requireNonNull(ride, "ride");
            Checks.nonNegative("windowS", windowS);
            Checks.nonNegative("windowEndS", windowEndS);
            Checks.nonNegative("rideDurationS", rideDurationS);
            Checks.atLeast("samples", samples, 0);
            warnings = warnings == null ? List.of() : List.copyOf(warnings);
        }

        /**
         * A fitted calibration (not a population fallback).
         *
         * @param ride the calibration ride
         * @param windowS the window, s of recorded time
         * @param windowEndS the elapsed time at which it ends, s
         * @param rideDurationS the ride's elapsed duration, s
         * @param samples the number of samples fitted
         * @param error the fit's own errors, bpm
         * @param slopeStandardErrorBpmPerW the slope's standard error, bpm/W, may be {@code null}
         * @param slopeFixed whether the slope was fixed
         * @param warnings the warnings, may be {@code null}
         * @throws IllegalArgumentException if a count or duration is negative
         */
        public Calibration(
                String ride,
                double windowS,
                double windowEndS,
                double rideDurationS,
                int samples,
                ErrorMetrics error,
                Double slopeStandardErrorBpmPerW,
                boolean slopeFixed,
                List<String> warnings) {
            this(
                    ride,
                    windowS,
                    windowEndS,
                    rideDurationS,
                    samples,
                    error,
                    slopeStandardErrorBpmPerW,
                    slopeFixed,
                    warnings,
                    false);
        }
    }

    /**
     * @param powerW a constant power, W
     * @return the heart rate this model settles at after a long time at that power, bpm (clamped to
     *     [60, 220])
     */
    public double steadyStateBpm(double powerW) {
        return Field.clampHr(restBpm + bpmPerW * powerW);
    }

    /**
     * The heart rate at which a simulation starts when the path has none: {@link #restBpm()}
     * (clamped to [60, 220]), the steady state at 0 W, since P̄ starts at 0 too.
     *
     * @param path a path
     * @return its first recorded heart rate ≥ 30 bpm (clamped to [60, 220]), else the rest level
     */
    public double startHr(GPXPath path) {
        double first = Samples.firstValidHr(path);
        return Field.clampHr(Double.isNaN(first) ? restBpm : first);
    }

    /**
     * Replaces the path's heart rate by the simulated one, then smooths it as {@link HRSimulator}
     * does ({@link SmoothService#smoothHr}). The simulation starts at the first point with a recorded
     * heart rate ≥ 30 bpm, from that heart rate (earlier points get it too; the slow power mean runs
     * from elapsed 0); a path without one starts at elapsed 0 from {@link #restBpm()}.
     *
     * @param path a timed path with power, modified in place ({@link PropertyKeys#heartRate})
     * @throws IllegalArgumentException if the path has no time or no valid power
     */
    public void simulateHeartRate(GPXPath path) {
        RideSeries series = RideSeries.of(path, label(path));
        if (Double.isNaN(series.firstHr)) {
            fill(path, series, restBpm, 0);
        } else {
            fill(path, series, series.firstHr, series.firstHrS);
        }
    }

    /**
     * Replaces the path's heart rate by the simulated one starting from {@code startHrBpm} at elapsed
     * 0, then smooths it. Points without a time get none (NaN).
     *
     * @param path a timed path with power, modified in place ({@link PropertyKeys#heartRate})
     * @param startHrBpm the heart rate at elapsed 0, bpm (clamped to [60, 220])
     * @throws IllegalArgumentException if the path has no time or no valid power, or the start is not
     *     finite
     */
    public void simulateHeartRate(GPXPath path, double startHrBpm) {
        Checks.finite("starting heart rate", startHrBpm);
        fill(path, RideSeries.of(path, label(path)), startHrBpm, 0);
    }

    private void fill(GPXPath path, RideSeries series, double startHrBpm, double startS) {
        double[] grid = simulateGrid(series.power1s, startHrBpm, startIndex(startS), series.power1s.length);
        double[] elapsed = path.rawColumn(PropertyKeys.elapsed);
        int n = path.size();
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            double e = elapsed[i];
            out[i] = Double.isNaN(e) ? Double.NaN : interpolate(grid, Math.max(0, e));
        }
        path.setValues(PropertyKeys.heartRate, out);
        new SmoothService().smoothHr(path);
    }

    /** @return the grid index where a simulation starting at elapsed {@code startS} starts */
    static int startIndex(double startS) {
        return (int) Math.round(Math.max(0, startS));
    }

    private static double interpolate(double[] grid, double x) {
        int i = (int) x;
        if (i >= grid.length - 1) {
            return grid[grid.length - 1];
        }
        return grid[i] + (grid[i + 1] - grid[i]) * (x - i);
    }

    /**
     * The free-running simulation on the 1 s grid.
     *
     * @param power1s power per second (index k: mean over [k − 1, k]), W
     * @param startHrBpm heart rate at the start index
     * @param start the grid index of the start (the heart rate is held before it)
     * @param steps how many grid values to compute (≤ {@code power1s.length})
     * @return the heart rate per second, bpm
     */
    double[] simulateGrid(double[] power1s, double startHrBpm, int start, int steps) {
        return simulateGrid(restBpm, bpmPerW, tauUpS, tauDownS, slowWeight, power1s, startHrBpm, start, steps, null);
    }

    /** The simulation with explicit parameters; into {@code out} when it is not null. */
    static double[] simulateGrid(
            double a,
            double b,
            double tauUp,
            double tauDown,
            double w,
            double[] power1s,
            double startHrBpm,
            int start,
            int steps,
            double[] out) {
        double[] h = out != null && out.length >= steps ? out : new double[steps];
        double fUp = -Math.expm1(-1.0 / tauUp);
        double fDown = -Math.expm1(-1.0 / tauDown);
        double fSlow = -Math.expm1(-1.0 / SLOW_MEAN_S);
        double fast = b * (1 - w);
        double slow = b * w;
        double hr = Field.clampHr(startHrBpm);
        double pSlow = 0;
        if (steps > 0) {
            h[0] = hr;
        }
        for (int k = 1; k < steps; k++) {
            double p = power1s[k];
            pSlow += (p - pSlow) * fSlow;
            if (k <= start) {
                h[k] = hr;
                continue;
            }
            double ss = a + fast * p + slow * pSlow;
            hr += (ss - hr) * (ss > hr ? fUp : fDown);
            if (hr < Field.MIN_HR_BPM) {
                hr = Field.MIN_HR_BPM;
            } else if (hr > Field.MAX_HR_BPM) {
                hr = Field.MAX_HR_BPM;
            }
            h[k] = hr;
        }
        return h;
    }

    private static String label(GPXPath path) {
        return path.getName() == null ? "path" : "path '" + path.getName() + "'";
    }

    // ---- JSON ----------------------------------------------------------------------------------

    /**
     * @param file a model file
     * @return the model
     * @throws java.nio.file.NoSuchFileException if the file does not exist
     * @throws HRModelFormatException if it is not a valid personal model (with line and column)
     * @throws IOException on other read errors
     */
    public static PersonalHRModel read(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            return read(in, file.toString());
        }
    }

    /**
     * @param in the JSON (not closed)
     * @param sourceName how to name the source in error messages
     * @return the model
     * @throws HRModelFormatException if it is not a valid personal model
     * @throws IOException on read errors
     */
    public static PersonalHRModel read(InputStream in, String sourceName) throws IOException {
        PersonalHRModel m;
        try {
            m = MAPPER.readValue(in, PersonalHRModel.class);
        } catch (JsonProcessingException e) {
            JsonLocation loc = e.getLocation();
            String where = loc == null ? "" : " at line " + loc.getLineNr() + ", column " + loc.getColumnNr();
            Throwable cause = e.getCause() instanceof IllegalArgumentException ? e.getCause() : e;
            String why = cause == e ? e.getOriginalMessage() : cause.getMessage();
            throw new HRModelFormatException(
                    sourceName, "not a valid personal heart-rate model" + where + ": " + why, e);
        }
        if (m == null) {
            throw new HRModelFormatException(sourceName, "empty personal heart-rate model file", null);
        }
        return m;
    }

    /**
     * Writes the model as JSON, atomically (a temporary file beside it, then a move).
     *
     * @param file the destination
     * @throws IOException on write errors
     */
    public void write(Path file) throws IOException {
        AtomicFiles.write(file, this::write);
    }

    /**
     * @param out where the JSON goes (not closed)
     * @throws IOException on write errors
     */
    public void write(OutputStream out) throws IOException {
        MAPPER.writeValue(out, this);
        out.write('\n');
    }

    /**
     * @return the model as a JSON tree (what a rider profile stores)
     */
    public com.fasterxml.jackson.databind.JsonNode toJsonNode() {
        return MAPPER.valueToTree(this);
    }

    /**
     * @param node a JSON tree as {@link #toJsonNode()} makes (e.g. a rider profile's heart-rate model)
     * @param sourceName how to name the source in error messages
     * @return the model
     * @throws HRModelFormatException if it is not a valid personal model
     */
    public static PersonalHRModel fromJsonNode(com.fasterxml.jackson.databind.JsonNode node, String sourceName)
            throws HRModelFormatException {
        try {
            PersonalHRModel m = MAPPER.treeToValue(node, PersonalHRModel.class);
            if (m == null) {
                throw new HRModelFormatException(sourceName, "empty personal heart-rate model", null);
            }
            return m;
        } catch (JsonProcessingException e) {
            Throwable cause = e.getCause() instanceof IllegalArgumentException ? e.getCause() : e;
            String why = cause == e ? e.getOriginalMessage() : cause.getMessage();
            throw new HRModelFormatException(sourceName, "not a valid personal heart-rate model: " + why, e);
        }
    }

    /** @return the model as pretty-printed JSON */
    public String toJson() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            write(out);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
        return out.toString(StandardCharsets.UTF_8);
    }
}
