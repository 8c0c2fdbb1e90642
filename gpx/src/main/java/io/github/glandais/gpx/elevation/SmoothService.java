package io.github.glandais.gpx.elevation;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathSeries;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.Checks;
import java.util.Arrays;

/**
 * Triangular-kernel smoothing of a path's properties, and its total elevation gain.
 *
 * <p><b>Kernel.</b> The smoothed value at a point is the weighted mean of the values within {@code
 * W} of it, weight {@code 1 − |Δ|/W} where {@code Δ} is the difference of position (distance along
 * the path for elevation, elapsed time for power, speed and heart rate). Near the ends of the path
 * the window keeps its full half-width and is simply cut by the ends ({@link SmoothingEdge#CUT}, the
 * original library's rule and the default of every method), so the first and last values are
 * one-sided averages. The overloads taking a {@link SmoothingEdge} offer {@link
 * SmoothingEdge#SHRINK} instead: the half-width shrinks to the distance to the nearer end, the kernel
 * stays symmetric, the first and last values are kept and a constant slope is left unchanged. O(n)
 * time whatever {@code W} (sliding window sums, see {@link #smooth(double[], double[], double)}).
 *
 * <p><b>Missing values.</b> Points whose value is NaN are skipped: they keep NaN and do not
 * contribute to their neighbours. For time smoothing, points without a time, or whose time goes
 * backwards, are skipped the same way (their value is left unchanged).
 *
 * <p><b>Windows used by the pipeline.</b> {@link #smoothEle(GPXPath)}: 150 m; {@link
 * #smoothPower(GPXPath)}: 5 s; {@link #smoothSpeed(GPXPath)}: 10 s; {@link #smoothHr(GPXPath)}: 10
 * s (heart rate cannot follow changes faster than about ten seconds, so this removes the
 * prediction noise of a simulated HR without delaying its response to an effort).
 *
 * <p><b>Total elevation.</b> {@link #getTotalElevation(GPXPath)} is the original library's figure:
 * sum of the positive and of the negative deltas of the profile smoothed over 150 m. {@link
 * #getElevationGain(GPXPath, GainPreset)} is a hysteresis gain: a rise counts once the profile has
 * gone up by a threshold since the last low (see {@link GainPreset}).
 *
 * <p>Stateless and thread-safe.
 *
 * <pre>{@code
 * SmoothService smooth = new SmoothService();
 * smooth.smoothEle(path, 150.0);
 * ElevationGain original = smooth.getTotalElevation(path);
 * ElevationGain hysteresis = smooth.getElevationGain(path, GainPreset.GPS);
 * }</pre>
 */
public final class SmoothService {

    /** Elevation smoothing half-width of the pipeline, metres. */
    public static final double ELE_HALF_WIDTH_M = 150.0;

    /** Power smoothing half-width, seconds. */
    public static final double POWER_HALF_WIDTH_S = 5.0;

    /** Speed smoothing half-width, seconds. */
    public static final double SPEED_HALF_WIDTH_S = 10.0;

    /** Heart-rate smoothing half-width, seconds. */
    public static final double HR_HALF_WIDTH_S = 10.0;

    /** A stateless service. */
    public SmoothService() {}

    /**
     * Smooths the elevation over distance with the pipeline's {@value #ELE_HALF_WIDTH_M} m half-width.
     *
     * @param path the path, modified in place (elevation, then the derived columns)
     */
    public void smoothEle(GPXPath path) {
        smoothEle(path, ELE_HALF_WIDTH_M);
    }

    /**
     * Smooths the elevation over distance, then recomputes the derived columns (grade).
     *
     * @param path the path, modified in place; missing elevations stay missing
     * @param halfWidthM the kernel half-width, metres, finite and {@code >= 0} (0 leaves the values)
     * @throws IllegalArgumentException if {@code halfWidthM} is negative, NaN or infinite
     */
    public void smoothEle(GPXPath path, double halfWidthM) {
        smoothEle(path, halfWidthM, SmoothingEdge.DEFAULT);
    }

    /**
     * Smooths the elevation over distance with a chosen edge rule, then recomputes the derived
     * columns (grade).
     *
     * @param path the path, modified in place; missing elevations stay missing
     * @param halfWidthM the kernel half-width, metres, finite and {@code >= 0} (0 leaves the values)
     * @param edge the rule near the ends of the profile
     * @throws IllegalArgumentException if {@code halfWidthM} is negative, NaN or infinite
     */
    public void smoothEle(GPXPath path, double halfWidthM, SmoothingEdge edge) {
        smooth(path, PropertyKeys.ele, PropertyKeys.dist, halfWidthM, edge);
        path.updateGrades();
    }

    /**
     * Smooths the power over time with a {@value #POWER_HALF_WIDTH_S} s half-width.
     *
     * @param path the path, modified in place; missing values stay missing
     * @throws IllegalArgumentException if the path has power values but no time
     */
    public void smoothPower(GPXPath path) {
        smooth(path, PropertyKeys.power, PropertyKeys.elapsed, POWER_HALF_WIDTH_S);
    }

    /**
     * Smooths the speed over time with a {@value #SPEED_HALF_WIDTH_S} s half-width.
     *
     * @param path the path, modified in place; missing values stay missing
     * @throws IllegalArgumentException if the path has speed values but no time
     */
    public void smoothSpeed(GPXPath path) {
        smooth(path, PropertyKeys.speed, PropertyKeys.elapsed, SPEED_HALF_WIDTH_S);
    }

    /**
     * Smooths the heart rate over time with a {@value #HR_HALF_WIDTH_S} s half-width.
     *
     * @param path the path, modified in place; missing values stay missing
     * @throws IllegalArgumentException if the path has heart-rate values but no time
     */
    public void smoothHr(GPXPath path) {
        smooth(path, PropertyKeys.heartRate, PropertyKeys.elapsed, HR_HALF_WIDTH_S);
    }

    /**
     * Smooths one property of a path over another (normally {@link PropertyKeys#dist} or {@link
     * PropertyKeys#elapsed}). Does not recompute the derived columns. A path without any value of
     * {@code key} is left unchanged.
     *
     * @param path the path, modified in place; points where {@code key} or {@code position} is NaN,
     *     or where {@code position} is smaller than at the previous point used, keep their value and
     *     do not contribute (the rule of {@link PathSeries})
     * @param key the property to smooth
     * @param position the property giving each point's position (metres or seconds)
     * @param halfWidth the kernel half-width, in {@code position}'s unit, finite and {@code >= 0}
     * @throws IllegalArgumentException if {@code halfWidth} is invalid, {@code key == position}, or
     *     the path has values of {@code key} but no position at all (an untimed path for time
     *     smoothing)
     */
    public void smooth(GPXPath path, PropertyKeys key, PropertyKeys position, double halfWidth) {
        smooth(path, key, position, halfWidth, SmoothingEdge.DEFAULT);
    }

    /**
     * {@link #smooth(GPXPath, PropertyKeys, PropertyKeys, double)} with a chosen edge rule.
     *
     * @param path the path, modified in place
     * @param key the property to smooth
     * @param position the property giving each point's position (metres or seconds)
     * @param halfWidth the kernel half-width, in {@code position}'s unit, finite and {@code >= 0}
     * @param edge the rule near the ends of the profile
     * @throws IllegalArgumentException as {@link #smooth(GPXPath, PropertyKeys, PropertyKeys,
     *     double)}, or if {@code edge} is {@code null}
     */
    public void smooth(GPXPath path, PropertyKeys key, PropertyKeys position, double halfWidth, SmoothingEdge edge) {
        Checks.nonNegative("halfWidth", halfWidth);
        checkEdge(edge);
        if (key == position) {
            throw new IllegalArgumentException("cannot smooth " + key + " over itself");
        }
        if (path.isEmpty() || !path.has(key)) {
            return;
        }
        if ((position == PropertyKeys.dist || position == PropertyKeys.elapsed) && !path.hasColumn(position)) {
            path.computeArrays();
        }
        if (!path.has(position)) {
            throw new IllegalArgumentException("smoothing " + key + " over " + position + " needs "
                    + (position == PropertyKeys.elapsed ? "a timed path" : position + " values") + "; path '"
                    + path.getName() + "' has none");
        }
        PathSeries series = PathSeries.of(path, position, key);
        int m = series.size();
        double[] out = new double[m];
        double[] pos = series.positions();
        double[] val = series.values();
        if (path.getGapCount() == 0) {
            TriangularKernel.smooth(pos, val, m, halfWidth, edge, out);
        } else {
            // segment by segment: the kernel never reaches across a gap (each segment has its ends)
            int a = 0;
            for (int k = 1; k <= m; k++) {
                if (k == m || path.getSegment(series.index(k)) != path.getSegment(series.index(k - 1))) {
                    double[] part = new double[k - a];
                    TriangularKernel.smooth(
                            Arrays.copyOfRange(pos, a, k), Arrays.copyOfRange(val, a, k), k - a, halfWidth, edge, part);
                    System.arraycopy(part, 0, out, a, k - a);
                    a = k;
                }
            }
        }
        double[] values = path.values(key);
        for (int k = 0; k < m; k++) {
            values[series.index(k)] = out[k];
        }
        path.replaceValues(key, values);
    }

    /**
     * Smooths a profile given as arrays (the algorithm of every method of this class).
     *
     * @param positions non-decreasing positions, no NaN
     * @param values the values at those positions, no NaN
     * @param halfWidth the kernel half-width, in the positions' unit, finite and {@code >= 0}
     * @return a new array of smoothed values
     * @throws IllegalArgumentException if the arrays differ in length, contain NaN, the positions
     *     decrease, or {@code halfWidth} is invalid
     */
    public static double[] smooth(double[] positions, double[] values, double halfWidth) {
        return smooth(positions, values, halfWidth, SmoothingEdge.DEFAULT);
    }

    /**
     * {@link #smooth(double[], double[], double)} with a chosen edge rule.
     *
     * @param positions non-decreasing positions, no NaN
     * @param values the values at those positions, no NaN
     * @param halfWidth the kernel half-width, in the positions' unit, finite and {@code >= 0}
     * @param edge the rule near the ends of the profile
     * @return a new array of smoothed values
     * @throws IllegalArgumentException as {@link #smooth(double[], double[], double)}, or if {@code
     *     edge} is {@code null}
     */
    public static double[] smooth(double[] positions, double[] values, double halfWidth, SmoothingEdge edge) {
        Checks.nonNegative("halfWidth", halfWidth);
        checkEdge(edge);
        int n = positions.length;
        if (values.length != n) {
            throw new IllegalArgumentException("positions and values differ in length: " + n + " vs " + values.length);
        }
        for (int i = 0; i < n; i++) {
            if (Double.isNaN(positions[i]) || Double.isNaN(values[i])) {
                throw new IllegalArgumentException("NaN at index " + i);
            }
            if (i > 0 && positions[i] < positions[i - 1]) {
                throw new IllegalArgumentException(
                        "positions decrease at index " + i + ": " + positions[i - 1] + " then " + positions[i]);
            }
        }
        double[] out = new double[n];
        TriangularKernel.smooth(positions, values, n, halfWidth, edge, out);
        return out;
    }

    /**
     * The original library's total elevation: the path's elevation profile (not modified) smoothed
     * over distance with a {@value #ELE_HALF_WIDTH_M} m half-width, then the sum of its positive
     * deltas (ascent) and of its negative deltas (descent, as a positive number). Missing elevations
     * are skipped. For a path already smoothed by {@link #smoothEle(GPXPath)} use {@link
     * #getElevationGain(GPXPath, GainPreset)} with {@link GainPreset#RAW}.
     *
     * @param path the path (unchanged)
     * @return ascent and descent, metres; zero for fewer than two elevations
     */
    public ElevationGain getTotalElevation(GPXPath path) {
        return getElevationGain(path, new GainPreset("original", 0.0, ELE_HALF_WIDTH_M));
    }

    /**
     * @param path the path (unchanged)
     * @return the ascent of {@link #getTotalElevation(GPXPath)}, metres
     */
    public double getTotalAscentM(GPXPath path) {
        return getTotalElevation(path).ascentM();
    }

    /**
     * @param path the path (unchanged)
     * @return the descent of {@link #getTotalElevation(GPXPath)}, metres, {@code >= 0}
     */
    public double getTotalDescentM(GPXPath path) {
        return getTotalElevation(path).descentM();
    }

    /**
     * The hysteresis elevation gain with a preset: the elevation profile (not modified) smoothed
     * over distance with {@link GainPreset#smoothingM()}, then {@link #hysteresisGain(double[],
     * double)} with {@link GainPreset#thresholdM()}. Missing elevations are skipped.
     *
     * @param path the path (unchanged)
     * @param preset the threshold and smoothing, e.g. {@link GainPreset#DEFAULT}
     * @return ascent and descent, metres; zero for fewer than two elevations
     */
    public ElevationGain getElevationGain(GPXPath path, GainPreset preset) {
        return getElevationGain(path, preset, SmoothingEdge.DEFAULT);
    }

    /**
     * {@link #getElevationGain(GPXPath, GainPreset)} with a chosen edge rule for the smoothing.
     *
     * @param path the path (unchanged)
     * @param preset the threshold and smoothing
     * @param edge the smoothing's rule near the ends of the profile
     * @return ascent and descent, metres; zero for fewer than two elevations
     */
    public ElevationGain getElevationGain(GPXPath path, GainPreset preset, SmoothingEdge edge) {
        checkEdge(edge);
        // segment by segment: the step from one segment's last elevation to the next one's first is
        // not climbed (it lies across a gap)
        double up = 0;
        double down = 0;
        for (ElevationProfile segment : ElevationProfile.ofSegments(path)) {
            ElevationGain g = segment.gain(preset, edge);
            up += g.ascentM();
            down += g.descentM();
        }
        return new ElevationGain(up, down);
    }

    /**
     * Sum of the positive and of the negative deltas of a profile (no threshold). NaN values are
     * skipped (the delta is taken between the neighbouring valid values).
     *
     * @param ele elevations, metres
     * @return ascent and descent, metres
     */
    public static ElevationGain sumOfDeltas(double[] ele) {
        return hysteresisGain(ele, 0.0);
    }

    /**
     * Hysteresis gain of a profile: a rise counts (in full, from the last low) once the profile has
     * gone up by at least {@code thresholdM} from that low; likewise for a drop. A final move smaller
     * than the threshold is not counted. With a threshold of 0 this is the sum of the deltas. NaN
     * values are skipped. A monotone profile whose rise is at least the threshold gains exactly its
     * rise.
     *
     * @param ele elevations in order, metres
     * @param thresholdM the threshold, metres, finite and {@code >= 0}
     * @return ascent and descent, metres
     * @throws IllegalArgumentException if the threshold is negative, NaN or infinite
     */
    public static ElevationGain hysteresisGain(double[] ele, double thresholdM) {
        Checks.nonNegative("thresholdM", thresholdM);
        double[] v = new double[ele.length];
        int m = 0;
        for (double e : ele) {
            if (!Double.isNaN(e)) {
                v[m++] = e;
            }
        }
        return hysteresis(v, m, thresholdM);
    }

    private static ElevationGain hysteresis(double[] v, int n, double threshold) {
        if (n < 2) {
            return ElevationGain.ZERO;
        }
        if (threshold == 0) {
            double up = 0;
            double down = 0;
            for (int i = 1; i < n; i++) {
                double d = v[i] - v[i - 1];
                if (d > 0) {
                    up += d;
                } else {
                    down -= d;
                }
            }
            return new ElevationGain(up, down);
        }
        double up = 0;
        double down = 0;
        int dir = 0; // 0 undecided, +1 rising, -1 falling
        double low = v[0];
        double high = v[0];
        double anchor = v[0]; // last turning point
        double extreme = v[0]; // running extreme since the anchor, in the current direction
        for (int i = 1; i < n; i++) {
            double e = v[i];
            if (dir == 0) {
                low = Math.min(low, e);
                high = Math.max(high, e);
                if (e - low >= threshold) {
                    dir = 1;
                    anchor = low;
                    extreme = e;
                } else if (high - e >= threshold) {
                    dir = -1;
                    anchor = high;
                    extreme = e;
                }
            } else if (dir > 0) {
                if (e > extreme) {
                    extreme = e;
                } else if (extreme - e >= threshold) {
                    up += extreme - anchor;
                    anchor = extreme;
                    extreme = e;
                    dir = -1;
                }
            } else {
                if (e < extreme) {
                    extreme = e;
                } else if (e - extreme >= threshold) {
                    down += anchor - extreme;
                    anchor = extreme;
                    extreme = e;
                    dir = 1;
                }
            }
        }
        if (dir > 0) {
            up += extreme - anchor;
        } else if (dir < 0) {
            down += anchor - extreme;
        }
        return new ElevationGain(up, down);
    }

    static void checkEdge(SmoothingEdge edge) {
        if (edge == null) {
            throw new IllegalArgumentException("the smoothing edge rule must not be null");
        }
    }
}
