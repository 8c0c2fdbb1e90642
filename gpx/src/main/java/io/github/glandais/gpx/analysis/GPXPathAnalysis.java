package io.github.glandais.gpx.analysis;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.Arrays;

/**
 * Geometric questions about a whole path: does it cross itself, which wind would blow most
 * against its rider, and where are the gaps between its segments.
 *
 * <p>Stateless and thread-safe; the path is never modified (its derived columns are computed if
 * absent).
 *
 * <pre>{@code
 * GPXPathAnalysis analysis = new GPXPathAnalysis();
 * boolean loops = analysis.isCrossing(path);
 * Headwind h = analysis.getHeadwind(path);   // h.directionDeg(): where that wind comes from
 * PathGaps gaps = analysis.getGaps(path);     // gaps.count(), gaps.longestM(), gaps.totalM()
 * }</pre>
 */
public final class GPXPathAnalysis {

    /** A stateless analysis. */
    public GPXPathAnalysis() {}

    /**
     * The gaps between the path's segments, which its travel distance leaves out.
     *
     * @param path the path (unchanged)
     * @return how many, the longest and the total length, see {@link PathGaps}
     */
    public PathGaps getGaps(GPXPath path) {
        return PathGaps.of(path);
    }

    /**
     * Whether the path crosses itself: two of its segments that are not consecutive share at least
     * one point (a proper crossing, a touch, or a stretch ridden twice, as on an out-and-back). The
     * last segment may touch the first at the shared end point of a closed loop without counting.
     * Consecutive duplicate points are merged first. Segments are straight in a local equirectangular
     * plane (longitudes unwrapped across the antimeridian), which is an affine image of the
     * latitude/longitude plane, so the answer is that of the lat/lon polyline.
     *
     * <p>Segments are bucketed into a uniform grid whose cell is at least the median segment length
     * (and large enough for at most about 4·n cells); only segments sharing a cell are compared, and
     * the search stops at the first crossing. Near-linear on real tracks; quadratic only when many
     * non-crossing segments pile up in one cell.
     *
     * @param path the path
     * @return {@code true} if it crosses or touches itself; {@code false} for fewer than four points
     */
    public boolean isCrossing(GPXPath path) {
        int n0 = path.size();
        if (n0 < 4) {
            return false;
        }
        double[] lat = path.rawColumn(PropertyKeys.lat);
        double[] lon = path.rawColumn(PropertyKeys.lon);
        double meanLat = 0;
        for (int i = 0; i < n0; i++) {
            meanLat += lat[i];
        }
        meanLat /= n0;
        double kx = Geo.EARTH_RADIUS_M * Math.toRadians(1) * Math.cos(Math.toRadians(meanLat));
        double ky = Geo.EARTH_RADIUS_M * Math.toRadians(1);
        double[] x = new double[n0];
        double[] y = new double[n0];
        int n = 0;
        double unwrapped = lon[0];
        for (int i = 0; i < n0; i++) {
            if (i > 0) {
                double d = lon[i] - lon[i - 1];
                if (d > 180) {
                    d -= 360;
                } else if (d < -180) {
                    d += 360;
                }
                unwrapped += d;
            }
            double px = (unwrapped - lon[0]) * kx;
            double py = (lat[i] - lat[0]) * ky;
            if (n > 0 && px == x[n - 1] && py == y[n - 1]) {
                continue;
            }
            x[n] = px;
            y[n] = py;
            n++;
        }
        int segments = n - 1;
        if (segments < 3) {
            return false;
        }
        boolean closed = x[0] == x[n - 1] && y[0] == y[n - 1];

        double minX = Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (int i = 0; i < n; i++) {
            minX = Math.min(minX, x[i]);
            maxX = Math.max(maxX, x[i]);
            minY = Math.min(minY, y[i]);
            maxY = Math.max(maxY, y[i]);
        }
        double[] lengths = new double[segments];
        for (int k = 0; k < segments; k++) {
            lengths[k] = Math.hypot(x[k + 1] - x[k], y[k + 1] - y[k]);
        }
        double[] sorted = lengths.clone();
        Arrays.sort(sorted);
        double width = maxX - minX;
        double height = maxY - minY;
        double cell = Math.max(sorted[segments / 2], Math.sqrt(width * height / (4.0 * segments)));
        cell = Math.max(cell, Math.max(width, height) / (4.0 * segments));
        if (!(cell > 0)) {
            cell = 1;
        }
        int gx = (int) Math.min(Integer.MAX_VALUE / 4, Math.floor(width / cell) + 1);
        int gy = (int) Math.min(Integer.MAX_VALUE / 4, Math.floor(height / cell) + 1);
        long cellCount = (long) gx * gy;

        // pass 1: count the cells of every segment; pass 2: fill (compressed rows)
        int[] counts = new int[(int) Math.min(cellCount + 1, Integer.MAX_VALUE - 8)];
        long total = 0;
        for (int k = 0; k < segments; k++) {
            total += visitCells(x, y, k, minX, minY, cell, gx, gy, counts, null, null);
        }
        if (total > Integer.MAX_VALUE - 8) {
            throw new IllegalStateException("isCrossing: path too large for the grid (" + total + " cell entries)");
        }
        int[] start = new int[counts.length];
        int acc = 0;
        for (int c = 0; c < counts.length; c++) {
            start[c] = acc;
            acc += counts[c];
        }
        int[] fill = start.clone();
        int[] entries = new int[acc];
        for (int k = 0; k < segments; k++) {
            visitCells(x, y, k, minX, minY, cell, gx, gy, null, fill, entries);
        }
        for (int c = 0; c < counts.length; c++) {
            int from = start[c];
            int to = from + counts[c];
            for (int a = from; a < to; a++) {
                int s = entries[a];
                for (int b = a + 1; b < to; b++) {
                    int t = entries[b];
                    int lo = Math.min(s, t);
                    int hi = Math.max(s, t);
                    if (hi - lo < 2 || (closed && lo == 0 && hi == segments - 1)) {
                        continue;
                    }
                    if (intersects(x[lo], y[lo], x[lo + 1], y[lo + 1], x[hi], y[hi], x[hi + 1], y[hi + 1])) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /**
     * Visits the grid cells a segment may touch: for every column its x-range spans, the rows of its
     * y-range within that column, widened by one cell on each side to be safe against rounding.
     * Counts them ({@code counts}) or records the segment ({@code fill}/{@code entries}).
     *
     * @return the number of cells visited
     */
    private static int visitCells(
            double[] x,
            double[] y,
            int k,
            double minX,
            double minY,
            double cell,
            int gx,
            int gy,
            int[] counts,
            int[] fill,
            int[] entries) {
        double x0 = (x[k] - minX) / cell;
        double y0 = (y[k] - minY) / cell;
        double x1 = (x[k + 1] - minX) / cell;
        double y1 = (y[k + 1] - minY) / cell;
        if (x1 < x0) {
            double t = x0;
            x0 = x1;
            x1 = t;
            t = y0;
            y0 = y1;
            y1 = t;
        }
        int c0 = clamp((int) Math.floor(x0), gx);
        int c1 = clamp((int) Math.floor(x1), gx);
        int visited = 0;
        for (int c = c0; c <= c1; c++) {
            // y-range of the segment within column c
            double ya;
            double yb;
            if (x1 == x0) {
                ya = y0;
                yb = y1;
            } else {
                double ta = Math.max(0, Math.min(1, (c - x0) / (x1 - x0)));
                double tb = Math.max(0, Math.min(1, (c + 1 - x0) / (x1 - x0)));
                ya = y0 + (y1 - y0) * ta;
                yb = y0 + (y1 - y0) * tb;
            }
            int r0 = clamp((int) Math.floor(Math.min(ya, yb)) - 1, gy);
            int r1 = clamp((int) Math.floor(Math.max(ya, yb)) + 1, gy);
            for (int r = r0; r <= r1; r++) {
                int cellIndex = c * gy + r;
                if (counts != null) {
                    counts[cellIndex]++;
                } else {
                    entries[fill[cellIndex]++] = k;
                }
                visited++;
            }
        }
        return visited;
    }

    private static int clamp(int v, int size) {
        return v < 0 ? 0 : (v >= size ? size - 1 : v);
    }

    /** Whether the closed segments p1–p2 and p3–p4 share a point. */
    static boolean intersects(double x1, double y1, double x2, double y2, double x3, double y3, double x4, double y4) {
        double d1 = orient(x3, y3, x4, y4, x1, y1);
        double d2 = orient(x3, y3, x4, y4, x2, y2);
        double d3 = orient(x1, y1, x2, y2, x3, y3);
        double d4 = orient(x1, y1, x2, y2, x4, y4);
        if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
            return true;
        }
        return (d1 == 0 && onSegment(x3, y3, x4, y4, x1, y1))
                || (d2 == 0 && onSegment(x3, y3, x4, y4, x2, y2))
                || (d3 == 0 && onSegment(x1, y1, x2, y2, x3, y3))
                || (d4 == 0 && onSegment(x1, y1, x2, y2, x4, y4));
    }

    private static double orient(double ax, double ay, double bx, double by, double cx, double cy) {
        return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    }

    private static boolean onSegment(double ax, double ay, double bx, double by, double px, double py) {
        return px >= Math.min(ax, bx) && px <= Math.max(ax, bx) && py >= Math.min(ay, by) && py <= Math.max(ay, by);
    }

    /**
     * The wind that blows most against the rider over the whole path. With a wind of speed {@code w}
     * coming from direction {@code θ}, the headwind component on a stretch of bearing {@code β} is
     * {@code w·cos(θ − β)} (positive against the rider, DESIGN §3: a rider heading into the wind has
     * {@code α = θ − β = 0}). Weighted by the stretch lengths, the total {@code Σ L·cos(θ − β)} is
     * largest for {@code θ} = the direction of the resultant {@code Σ L·(sin β, cos β)}, i.e. the
     * distance-weighted circular mean of the bearings (roughly the bearing from start to finish). This
     * linear measure ignores that drag grows with the square of the air speed; it is meant for
     * choosing a test wind, not for predicting times.
     *
     * @param path the path; its bearing and distance columns are used (computed if absent)
     * @return the direction and its exposure; direction NaN (exposure 0) for a path without length
     *     or whose stretches cancel exactly
     */
    public Headwind getHeadwind(GPXPath path) {
        int n = path.size();
        if (n < 2) {
            return new Headwind(Double.NaN, 0);
        }
        // a read: derived columns never computed are computed for this call only
        double[] dist = path.derivedValues(PropertyKeys.dist);
        double[] bearing = path.derivedValues(PropertyKeys.bearing);
        double east = 0;
        double north = 0;
        double total = 0;
        for (int i = 0; i < n - 1; i++) {
            double length = dist[i + 1] - dist[i];
            if (length > 0) {
                east += length * Math.sin(bearing[i]);
                north += length * Math.cos(bearing[i]);
                total += length;
            }
        }
        double resultant = Math.hypot(east, north);
        if (!(total > 0) || resultant <= total * 1e-12) {
            return new Headwind(Double.NaN, 0);
        }
        double direction = Math.atan2(east, north);
        if (direction < 0) {
            direction += 2 * Math.PI;
        }
        if (direction >= 2 * Math.PI) {
            direction = 0;
        }
        return new Headwind(direction, Math.min(1, resultant / total));
    }
}
