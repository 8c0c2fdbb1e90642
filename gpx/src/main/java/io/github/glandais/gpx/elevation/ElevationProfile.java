package io.github.glandais.gpx.elevation;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathSeries;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.Checks;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * An immutable elevation profile: distances along the way and elevations, built once from a path
 * (the points with both a distance and an elevation, in order, see {@link PathSeries}) or from
 * arrays. Pure functions on it give the smoothed profile, the gains and (with {@code
 * ClimbDetector.getClimbs(ElevationProfile)}) the climbs; the in-place methods of {@link
 * SmoothService} on a {@link GPXPath} are thin wrappers over the same functions.
 *
 * <pre>{@code
 * ElevationProfile profile = ElevationProfile.of(path).smoothed(150.0);
 * ElevationGain gain = profile.sumOfDeltas();
 * List<Climb> climbs = ClimbDetector.getClimbs(profile, ClimbParameters.defaults());
 * }</pre>
 *
 * <p>Thread-safe (immutable; accessors return copies).
 */
public final class ElevationProfile {

    private final double[] distM;
    private final double[] eleM;
    private final int[] pathIndex;

    private ElevationProfile(double[] distM, double[] eleM, int[] pathIndex) {
        this.distM = distM;
        this.eleM = eleM;
        this.pathIndex = pathIndex;
    }

    /**
     * The profile of a path: the points with both a distance and an elevation, in order. The path is
     * not modified (a missing distance column is computed for the profile only).
     *
     * @param path the path
     * @return its profile, empty when no point has an elevation
     */
    public static ElevationProfile of(GPXPath path) {
        return of(PathSeries.of(path, PropertyKeys.dist, PropertyKeys.ele));
    }

    /**
     * The profiles of a path's segments, in order: {@link #of(GPXPath)} cut at every segment break,
     * so that nothing computed on a profile (smoothing, gains, climbs) bridges the gap between two
     * segments (DESIGN §3 "Reading GPX"). The distances are the path's travel distances; {@link
     * #sourceIndex(int)} gives the path's point indexes. A segment without elevation gives no profile.
     *
     * @param path the path (unchanged)
     * @return one profile per segment with elevations; one profile (equal to {@link #of(GPXPath)})
     *     for a path of one segment; empty when no point has an elevation
     */
    public static List<ElevationProfile> ofSegments(GPXPath path) {
        ElevationProfile all = of(path);
        int m = all.size();
        if (m == 0) {
            return List.of();
        }
        if (path.getGapCount() == 0) {
            return List.of(all);
        }
        List<ElevationProfile> parts = new ArrayList<>();
        int a = 0;
        for (int k = 1; k <= m; k++) {
            if (k == m || path.getSegment(all.pathIndex[k]) != path.getSegment(all.pathIndex[k - 1])) {
                parts.add(new ElevationProfile(
                        Arrays.copyOfRange(all.distM, a, k),
                        Arrays.copyOfRange(all.eleM, a, k),
                        Arrays.copyOfRange(all.pathIndex, a, k)));
                a = k;
            }
        }
        return List.copyOf(parts);
    }

    /**
     * The profile of the valid points of two arrays: points where the distance or the elevation is
     * NaN, or whose distance is smaller than the previous kept one's, are skipped.
     *
     * @param distM distances, metres
     * @param eleM elevations, metres, as many as {@code distM}
     * @return the profile
     * @throws IllegalArgumentException if the arrays differ in length
     */
    public static ElevationProfile ofValid(double[] distM, double[] eleM) {
        return of(PathSeries.of(distM, eleM));
    }

    /**
     * A profile of exactly these points.
     *
     * @param distM distances, metres, finite, non-decreasing
     * @param eleM elevations, metres, finite, as many as {@code distM}
     * @return the profile (of copies)
     * @throws IllegalArgumentException if the arrays differ in length, hold NaN or infinities, or
     *     the distances decrease
     */
    public static ElevationProfile of(double[] distM, double[] eleM) {
        int n = distM.length;
        if (eleM.length != n) {
            throw new IllegalArgumentException("distM and eleM differ in length: " + n + " vs " + eleM.length);
        }
        int[] index = new int[n];
        for (int i = 0; i < n; i++) {
            if (!Double.isFinite(distM[i]) || !Double.isFinite(eleM[i])) {
                throw new IllegalArgumentException(
                        "profile point " + i + " is not finite: dist " + distM[i] + ", ele " + eleM[i]);
            }
            if (i > 0 && distM[i] < distM[i - 1]) {
                throw new IllegalArgumentException(
                        "distances decrease at point " + i + ": " + distM[i - 1] + " then " + distM[i]);
            }
            index[i] = i;
        }
        return new ElevationProfile(distM.clone(), eleM.clone(), index);
    }

    private static ElevationProfile of(PathSeries s) {
        return new ElevationProfile(s.positions(), s.values(), s.indexes());
    }

    /** @return the number of points */
    public int size() {
        return distM.length;
    }

    /** @return whether the profile has fewer than two points (no gain, no climb) */
    public boolean isEmpty() {
        return distM.length < 2;
    }

    /**
     * @param k a point, in [0, size)
     * @return its distance, metres
     */
    public double distM(int k) {
        return distM[k];
    }

    /**
     * @param k a point, in [0, size)
     * @return its elevation, metres
     */
    public double eleM(int k) {
        return eleM[k];
    }

    /**
     * @param k a point, in [0, size)
     * @return the index of that point in the path (or arrays) the profile was built from
     */
    public int sourceIndex(int k) {
        return pathIndex[k];
    }

    /** @return a copy of the distances, metres, non-decreasing */
    public double[] distancesM() {
        return distM.clone();
    }

    /** @return a copy of the elevations, metres */
    public double[] elevationsM() {
        return eleM.clone();
    }

    /**
     * The profile smoothed over distance with the default edge rule ({@link SmoothingEdge#CUT}).
     *
     * @param halfWidthM the kernel half-width, metres, finite and {@code >= 0}
     * @return a new profile (same points, smoothed elevations)
     */
    public ElevationProfile smoothed(double halfWidthM) {
        return smoothed(halfWidthM, SmoothingEdge.DEFAULT);
    }

    /**
     * The profile smoothed over distance (see {@link SmoothService}).
     *
     * @param halfWidthM the kernel half-width, metres, finite and {@code >= 0}
     * @param edge the rule near the ends
     * @return a new profile (same points, smoothed elevations)
     */
    public ElevationProfile smoothed(double halfWidthM, SmoothingEdge edge) {
        Checks.nonNegative("halfWidthM", halfWidthM);
        SmoothService.checkEdge(edge);
        double[] out = new double[eleM.length];
        TriangularKernel.smooth(distM, eleM, eleM.length, halfWidthM, edge, out);
        return new ElevationProfile(distM, out, pathIndex);
    }

    /** @return the sum of the positive and of the negative deltas (no threshold) */
    public ElevationGain sumOfDeltas() {
        return SmoothService.hysteresisGain(eleM, 0.0);
    }

    /**
     * @param thresholdM the hysteresis threshold, metres, finite and {@code >= 0}
     * @return the hysteresis gain of this profile (see {@link SmoothService#hysteresisGain})
     */
    public ElevationGain hysteresisGain(double thresholdM) {
        return SmoothService.hysteresisGain(eleM, thresholdM);
    }

    /**
     * The gain of a preset: this profile smoothed with the preset's half-width (default edge rule),
     * then the hysteresis gain with its threshold.
     *
     * @param preset the preset
     * @return ascent and descent, metres
     */
    public ElevationGain gain(GainPreset preset) {
        return gain(preset, SmoothingEdge.DEFAULT);
    }

    /**
     * @param preset the preset
     * @param edge the smoothing's rule near the ends
     * @return ascent and descent, metres
     */
    public ElevationGain gain(GainPreset preset, SmoothingEdge edge) {
        ElevationProfile p = preset.smoothingM() > 0 ? smoothed(preset.smoothingM(), edge) : this;
        return p.hysteresisGain(preset.thresholdM());
    }

    @Override
    public String toString() {
        return "ElevationProfile{points=" + size()
                + (size() > 0 ? ", " + distM[0] + " → " + distM[size() - 1] + " m" : "") + '}';
    }
}
