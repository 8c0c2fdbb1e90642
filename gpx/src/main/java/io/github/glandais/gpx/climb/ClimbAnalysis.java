package io.github.glandais.gpx.climb;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.ElevationProfile;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.filter.GPXPerDistance;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;

/**
 * The one preparation of a path for climb analysis, as the original computes it: resample every
 * {@value #STEP_M} m, then an elevation step (by default the file's elevations smoothed over
 * {@value #SMOOTH_HALF_WIDTH_M} m with the cut window; the Mapterhorn fixer, which smooths by
 * itself, can take its place), then {@link ClimbDetector}. The virtual-ride pipeline ({@code
 * GPXEnhancer}), the elevation profile picture ({@code ElevationProfileProducer}) and the {@code
 * climbs} command all prepare their paths here.
 *
 * <pre>{@code
 * ClimbAnalysis.Result r = ClimbAnalysis.analyse(path);      // path unchanged
 * for (Climb c : r.climbs()) { ... }
 * }</pre>
 *
 * <p>Stateless and thread-safe.
 */
public final class ClimbAnalysis {

    /** Resampling step, metres. */
    public static final double STEP_M = 10.0;

    /** Elevation smoothing half-width of the default elevation step, metres. */
    public static final double SMOOTH_HALF_WIDTH_M = SmoothService.ELE_HALF_WIDTH_M;

    private static final SmoothService SMOOTH = new SmoothService();

    private ClimbAnalysis() {}

    /**
     * The prepared profile of a path and its climbs.
     *
     * @param profile the resampled, smoothed (or fixed) elevation profile
     * @param climbs its climbs with the default rules, sorted by start
     * @param distanceM the length of the resampled path, metres
     */
    public record Result(ElevationProfile profile, List<Climb> climbs, double distanceM) {
        /** @throws IllegalArgumentException if a component is {@code null} */
        public Result {
            if (profile == null || climbs == null) {
                throw new IllegalArgumentException("profile and climbs must not be null");
            }
            climbs = List.copyOf(climbs);
        }
    }

    /**
     * The default elevation step: the file's elevations smoothed over {@value #SMOOTH_HALF_WIDTH_M}
     * m ({@link SmoothService#smoothEle(GPXPath, double)}, cut window), grades recomputed.
     *
     * @param path the path, modified in place
     */
    public static void smoothElevation(GPXPath path) {
        SMOOTH.smoothEle(path, SMOOTH_HALF_WIDTH_M);
    }

    /**
     * Prepares a path in place with the default elevation step.
     *
     * @param path the path, resampled and smoothed in place
     * @return the same path
     */
    public static GPXPath prepare(GPXPath path) {
        return prepare(path, new GPXPerDistance(), ClimbAnalysis::smoothElevation);
    }

    /**
     * Prepares a path in place: resampling every {@value #STEP_M} m, then {@code elevationStep}.
     *
     * @param path the path, modified in place
     * @param resampler the resampler
     * @param elevationStep replaces or smooths the elevations and recomputes the derived columns,
     *     e.g. {@link #smoothElevation(GPXPath)} or a Mapterhorn fixer
     * @return the same path
     */
    public static GPXPath prepare(GPXPath path, GPXPerDistance resampler, Consumer<GPXPath> elevationStep) {
        Objects.requireNonNull(resampler, "resampler");
        Objects.requireNonNull(elevationStep, "elevationStep");
        resampler.computeOnePointPerDistance(path, STEP_M);
        elevationStep.accept(path);
        return path;
    }

    /**
     * The climbs of a path with the default preparation; the path is not modified.
     *
     * @param path the path (unchanged)
     * @return the prepared profile and its climbs
     */
    public static Result analyse(GPXPath path) {
        return analyse(path, ClimbAnalysis::smoothElevation, ClimbParameters.defaults());
    }

    /**
     * The climbs of a path prepared on a copy; the path is not modified.
     *
     * @param path the path (unchanged)
     * @param elevationStep the elevation step, see {@link #prepare(GPXPath, GPXPerDistance, Consumer)}
     * @param parameters the detection rules
     * @return the prepared profile and its climbs
     */
    public static Result analyse(GPXPath path, Consumer<GPXPath> elevationStep, ClimbParameters parameters) {
        // bounded memory: the copy holds only what the preparation reads (positions, elevations,
        // segments), and it is released before the detection, which needs only the profile
        GPXPath copy = prepare(positionsAndElevations(path), new GPXPerDistance(), elevationStep);
        ElevationProfile profile = ElevationProfile.of(copy);
        // no climb across a gap between segments: each segment's profile on its own
        List<ElevationProfile> segments =
                copy.getGapCount() == 0 ? List.of(profile) : ElevationProfile.ofSegments(copy);
        double totalDistanceM = copy.getTotalDistanceM();
        copy = null;
        List<Climb> climbs = ClimbDetector.getClimbs(segments, parameters);
        return new Result(profile, climbs, totalDistanceM);
    }

    /** A copy of a path with its lat, lon and ele columns and segments only (the derived ones computed). */
    static GPXPath positionsAndElevations(GPXPath path) {
        GPXPath c = new GPXPath(path.getName(), path.getType());
        c.setActivityType(path.getActivityType());
        int n = path.size();
        if (n == 0) {
            return c;
        }
        double[][] columns = new double[PropertyKeys.COUNT][];
        columns[PropertyKeys.lat.ordinal()] = path.values(PropertyKeys.lat);
        columns[PropertyKeys.lon.ordinal()] = path.values(PropertyKeys.lon);
        if (path.hasColumn(PropertyKeys.ele)) {
            columns[PropertyKeys.ele.ordinal()] = path.values(PropertyKeys.ele);
        }
        int[] segments = new int[n];
        for (int i = 0; i < n; i++) {
            segments[i] = path.getSegment(i);
        }
        c.replaceAll(n, columns, segments);
        c.computeArrays();
        return c;
    }
}
