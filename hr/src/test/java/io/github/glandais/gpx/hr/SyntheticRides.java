package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.Random;
import java.util.function.IntToDoubleFunction;

/** Generated rides for the heart-rate tests: timed points along a meridian, power per point. */
final class SyntheticRides {

    static final double T0 = 1_700_000_000.0;

    private SyntheticRides() {}

    /**
     * @param n number of points
     * @param stepS seconds between points
     * @param powerW power of point i
     * @return a timed path (about 8 m/s) with power and no heart rate
     */
    static GPXPath ride(int n, double stepS, IntToDoubleFunction powerW) {
        GPXPath path = new GPXPath("synthetic", PathType.TRACK);
        double[] time = new double[n];
        double[] power = new double[n];
        for (int i = 0; i < n; i++) {
            path.addPoint(45.0 + i * stepS * 8.0 / 111_000, 6.0);
            time[i] = T0 + i * stepS;
            power[i] = powerW.applyAsDouble(i);
        }
        path.setValues(PropertyKeys.time, time);
        path.setValues(PropertyKeys.power, power);
        path.computeArrays();
        return path;
    }

    /** @return a 1 Hz ride of {@code n} s with a random power (seeded), piecewise constant over 20 s */
    static GPXPath randomPowerRide(int n, long seed) {
        Random r = new Random(seed);
        double[] levels = new double[n / 20 + 1];
        for (int k = 0; k < levels.length; k++) {
            levels[k] = 50 + 300 * r.nextDouble();
        }
        double[] noise = new double[n];
        for (int i = 0; i < n; i++) {
            noise[i] = 40 * r.nextGaussian();
        }
        return ride(n, 1.0, i -> Math.max(0, levels[i / 20] + noise[i]));
    }

    /**
     * Writes a heart rate that is an exact linear function of the specification's features ({@code
     * hr = c + a5·hr5 + a10·hr10 + a30·hr30 + b5·p5 + b10·p10 + b60·p60}) into a 1 Hz ride: the lags
     * land on points, and lags before the start read the first value, as {@link GPXPath#getAverage}
     * clamps them. The first value is the fixed point of the formula, so it holds at {@code t = 0} too.
     *
     * @param path a 1 Hz ride with power
     * @param c the intercept followed by the six coefficients, in {@link DataPoint#FEATURES} order
     */
    static void writeLinearHr(GPXPath path, double[] c) {
        int n = path.size();
        double[] p5 = new double[n];
        double[] p10 = new double[n];
        double[] p60 = new double[n];
        for (int i = 0; i < n; i++) {
            double t = path.get(PropertyKeys.elapsed, i);
            p5[i] = path.getAverage(t, t - 5, PropertyKeys.power);
            p10[i] = path.getAverage(t, t - 10, PropertyKeys.power);
            p60[i] = path.getAverage(t, t - 60, PropertyKeys.power);
        }
        double[] hr = new double[n];
        hr[0] = (c[0] + (c[4] + c[5] + c[6]) * p5[0]) / (1 - c[1] - c[2] - c[3]);
        for (int i = 1; i < n; i++) {
            hr[i] = c[0]
                    + c[1] * hr[Math.max(0, i - 5)]
                    + c[2] * hr[Math.max(0, i - 10)]
                    + c[3] * hr[Math.max(0, i - 30)]
                    + c[4] * p5[i]
                    + c[5] * p10[i]
                    + c[6] * p60[i];
        }
        path.setValues(PropertyKeys.heartRate, hr);
    }
}
