package io.github.glandais.gpx.analysis;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.Checks;

/**
 * The gaps of a path: the straight lines from each segment's last point to the next segment's first
 * point, which the travel distance leaves out (DESIGN §3 "Reading GPX", {@link
 * GPXPath#computeArrays()}). A track of six {@code <trkseg>} has five gaps; a FIT ride has one per
 * timer stop/start.
 *
 * @param count the number of gaps (segment breaks), {@code >= 0}
 * @param longestM the longest gap's great-circle length, metres; 0 without gaps
 * @param totalM the sum of the gaps' lengths, metres; 0 without gaps
 * @param longestIndex the index of the point after the longest gap (the first point of its
 *     segment), -1 without gaps
 * @param totalS the time the gaps span, seconds: the sum over the gaps whose two ends are timed; 0
 *     when none is
 */
public record PathGaps(int count, double longestM, double totalM, int longestIndex, double totalS) {

    /** No gap. */
    public static final PathGaps NONE = new PathGaps(0, 0, 0, -1, 0);

    /** Validates. */
    public PathGaps {
        Checks.atLeast("count", count, 0);
        Checks.nonNegative("longestM", longestM);
        Checks.nonNegative("totalM", totalM);
        Checks.nonNegative("totalS", totalS);
        if ((count == 0) != (longestIndex < 0)) {
            throw new IllegalArgumentException("longestIndex " + longestIndex + " with " + count + " gaps");
        }
    }

    /**
     * @param path a path (unchanged)
     * @return its gaps; {@link #NONE} for a path of one segment
     */
    public static PathGaps of(GPXPath path) {
        int n = path.size();
        int count = 0;
        double longest = 0;
        double total = 0;
        int longestIndex = -1;
        double totalS = 0;
        for (int i = 1; i < n; i++) {
            if (!path.isSegmentStart(i)) {
                continue;
            }
            double d = Geo.distanceM(
                    path.get(PropertyKeys.lat, i - 1),
                    path.get(PropertyKeys.lon, i - 1),
                    path.get(PropertyKeys.lat, i),
                    path.get(PropertyKeys.lon, i));
            count++;
            total += d;
            if (longestIndex < 0 || d > longest) {
                longest = d;
                longestIndex = i;
            }
            double dt = path.get(PropertyKeys.time, i) - path.get(PropertyKeys.time, i - 1);
            if (dt > 0) {
                totalS += dt;
            }
        }
        return count == 0 ? NONE : new PathGaps(count, longest, total, longestIndex, totalS);
    }
}
