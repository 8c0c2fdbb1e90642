package io.github.glandais.gpx.filter;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;

/**
 * Replaces every column of a path in place with new arrays of a new length ({@link
 * GPXPath#replaceAll}: taken over, never copied, so the peak is the old columns plus the new ones).
 * Used by the resamplers, which build their output column by column. A column that was {@linkplain
 * GPXPath#isDerived(PropertyKeys) derived} stays derived.
 */
final class PathColumns {

    private PathColumns() {}

    /**
     * @param path the path to rewrite
     * @param newSize the new number of points
     * @param columns per {@link PropertyKeys#ordinal()}, the new values ({@code newSize} long), or
     *     {@code null} to drop that column (lat and lon must be present)
     * @param segments the new segment index of every point
     */
    static void replace(GPXPath path, int newSize, double[][] columns, int[] segments) {
        // the new columns are taken over as they are: the old ones are never grown to the new size
        path.replaceAll(newSize, columns, segments);
        path.computeArrays();
    }

    /** Linear interpolation of a longitude, the short way round the antimeridian, in [-180, 180]. */
    static double interpolateLon(double a, double b, double f) {
        double d = b - a;
        if (d > 180) {
            d -= 360;
        } else if (d < -180) {
            d += 360;
        }
        double r = a + d * f;
        if (r > 180) {
            r -= 360;
        } else if (r < -180) {
            r += 360;
        }
        return r;
    }
}
