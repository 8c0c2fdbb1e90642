package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.elevation.SmoothService;

/**
 * The elevation step of {@link GPXEnhancer}, run on the 10 m resampled path: normally the Mapterhorn
 * fixer ({@code new GPXElevationFixer(config)::fixElevation}, which replaces the elevations with
 * the terrain's and smooths them over 150 m), or {@link #smoothFileElevations()} to keep the file's
 * elevations. Implementations must be thread-safe and recompute the path's derived columns.
 */
@FunctionalInterface
public interface ElevationStep {

    /**
     * @param path the path, modified in place
     */
    void fixElevation(GPXPath path);

    /**
     * Keeps the file's elevations, smoothed over distance with the same 150 m triangular kernel as the
     * fixer ({@link SmoothService#ELE_HALF_WIDTH_M}); points without elevation stay without (the ride
     * takes them as flat).
     *
     * @return the step
     */
    static ElevationStep smoothFileElevations() {
        SmoothService smoothService = new SmoothService();
        return path -> smoothService.smoothEle(path, SmoothService.ELE_HALF_WIDTH_M);
    }
}
