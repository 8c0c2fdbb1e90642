package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.ArrayList;
import java.util.List;

/**
 * One training sample of the specification's heart-rate model, taken at elapsed time {@code t}: the
 * target {@code hr} (heart rate at {@code t}), the heart-rate lags {@code hr5}, {@code hr10}, {@code
 * hr30} (5, 10 and 30 s earlier) and the mean power over the last 5, 10 and 60 s ({@code p5}, {@code
 * p10}, {@code p60}). Heart rates in bpm, clamped to [60, 220]; powers in watts. See {@link #FIELDS}
 * for the exact windows.
 *
 * @param hr heart rate at {@code t}, bpm (the target)
 * @param hr5 heart rate at {@code t − 5 s}, bpm
 * @param hr10 heart rate at {@code t − 10 s}, bpm
 * @param hr30 heart rate at {@code t − 30 s}, bpm
 * @param p5 mean power over {@code [t − 5 s, t]}, W
 * @param p10 mean power over {@code [t − 10 s, t]}, W
 * @param p60 mean power over {@code [t − 60 s, t]}, W
 */
public record DataPoint(double hr, double hr5, double hr10, double hr30, double p5, double p10, double p60) {

    /** The target: heart rate at the sample time. */
    public static final Field TARGET = new Field("hr", PropertyKeys.heartRate, 0.0);

    /** The specification's features, in model order (the target excluded). */
    public static final List<Field> FEATURES = List.of(
            new Field("hr5", PropertyKeys.heartRate, 5.0),
            new Field("hr10", PropertyKeys.heartRate, 10.0),
            new Field("hr30", PropertyKeys.heartRate, 30.0),
            new Field("p5", PropertyKeys.power, 0.0, 5.0),
            new Field("p10", PropertyKeys.power, 0.0, 10.0),
            new Field("p60", PropertyKeys.power, 0.0, 60.0));

    /** {@link #TARGET} followed by {@link #FEATURES}: the columns of {@link #toArray()}. */
    public static final List<Field> FIELDS = concat(TARGET, FEATURES);

    /** Sampling step of the training data, seconds of elapsed time. */
    public static final double SAMPLE_STEP_S = Samples.STEP_S;

    /**
     * The features of a path at one elapsed time.
     *
     * @param path a timed path with heart rate and power
     * @param tS elapsed seconds
     * @return the data point (components NaN where the path lacks the property)
     */
    public static DataPoint of(GPXPath path, double tS) {
        double[] v = new double[FIELDS.size()];
        for (int k = 0; k < v.length; k++) {
            v[k] = FIELDS.get(k).getValue(path, tS);
        }
        return new DataPoint(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    }

    /**
     * The training samples of a path: one every 5 s of elapsed time (0, 5, 10, …), skipping the times
     * without a recorded heart rate and power: a time is kept when the recorded point nearest to it is
     * at most 2.5 s away and has a power and a heart rate of at least 30 bpm (lower values, often 0,
     * are sensor dropouts). Recording gaps (pauses) are therefore skipped.
     *
     * @param out where the samples are appended
     * @param path a timed path
     * @throws IllegalArgumentException if the path has no time
     */
    public static void getDataPoints(List<DataPoint> out, GPXPath path) {
        for (double t : Samples.sampleTimesS(path)) {
            out.add(of(path, t));
        }
    }

    /**
     * @param path a timed path
     * @return its training samples (see {@link #getDataPoints(List, GPXPath)})
     */
    public static List<DataPoint> getDataPoints(GPXPath path) {
        List<DataPoint> out = new ArrayList<>();
        getDataPoints(out, path);
        return out;
    }

    /** @return {@code {hr, hr5, hr10, hr30, p5, p10, p60}}, the order of {@link #FIELDS} */
    public double[] toArray() {
        return new double[] {hr, hr5, hr10, hr30, p5, p10, p60};
    }

    /** @return the features only, {@code {hr5, hr10, hr30, p5, p10, p60}}, the order of {@link #FEATURES} */
    public double[] features() {
        return new double[] {hr5, hr10, hr30, p5, p10, p60};
    }

    private static List<Field> concat(Field first, List<Field> rest) {
        List<Field> all = new ArrayList<>(rest.size() + 1);
        all.add(first);
        all.addAll(rest);
        return List.copyOf(all);
    }
}
