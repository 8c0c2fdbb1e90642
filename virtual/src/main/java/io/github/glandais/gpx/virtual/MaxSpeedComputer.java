package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;

/**
 * The maximum safe speed at every point of a course ({@link PropertyKeys#speedMax}, m/s), in two
 * passes.
 *
 * <ol>
 *   <li>Forward, cornering: the circle through each point and its two neighbours (in local metres,
 *       the point at the origin: {@code x = Δλ/(2π)·CIRC·cos φ}, {@code y = Δφ/(2π)·CIRC}) has a
 *       radius r; with a 2 m margin, the lean-angle limit is {@code v = √(g·(r + 2)·tan θmax)}, capped
 *       at the cyclist's maximum speed. Collinear points ({@code |G| < 0.001}) get the maximum speed.
 *       The first point gets the maximum speed, the last {@link Constants#FINAL_SPEED_MS} (2 m/s);
 *       so does each segment's first and last point (the ride stops at a segment break, {@link
 *       VirtualizeService}), and a corner is only measured inside a segment.
 *   <li>Backward, braking: with {@code a = −maxBrakeG·g}, whenever the previous point's limit v0
 *       exceeds the next one's vf by more than the braking distance allows ({@code v0·t + a·t²/2 >
 *       d}, {@code t = (vf − v0)/a}), it is lowered to {@code √(vf² − 2·a·d)}.
 * </ol>
 *
 * <p>One correction to the specification: three points where the path turns straight back (the
 * middle point is a spike, the neighbours coincide or the path reverses along a line) are collinear
 * for the circle formula, which would allow the maximum speed through a 180° turn; they get the
 * tightest radius instead (r = 0, so {@code √(g·2·tan θmax)}, 3.7 m/s with the defaults).
 *
 * <p>Stateless and thread-safe; O(n).
 */
public final class MaxSpeedComputer {

    /** Collinearity threshold on the circle determinant G, m². */
    private static final double COLLINEAR_G = 0.001;

    /** A stateless computer. */
    public MaxSpeedComputer() {}

    /**
     * Fills {@link PropertyKeys#speedMax} of the course's path (computing its arrays first when they
     * are missing).
     *
     * @param course the course (path and cyclist)
     */
    public void computeMaxSpeeds(Course course) {
        GPXPath path = course.getPath();
        int n = path.size();
        if (n == 0) {
            return;
        }
        if (path.rawColumn(PropertyKeys.dist) == null) {
            path.computeArrays();
        }
        Cyclist cyclist = course.getCyclist();
        double[] speedMax = new double[n];
        firstPass(path, cyclist, speedMax);
        secondPass(path, path.rawColumn(PropertyKeys.dist), cyclist, speedMax);
        path.setValues(PropertyKeys.speedMax, speedMax);
    }

    private void firstPass(GPXPath path, Cyclist cyclist, double[] speedMax) {
        int n = path.size();
        double[] lat = path.rawColumn(PropertyKeys.lat);
        double[] lon = path.rawColumn(PropertyKeys.lon);
        double maxSpeedMs = cyclist.getMaxSpeedMs();
        double tanMaxAngle = cyclist.getTanMaxAngle();
        speedMax[0] = maxSpeedMs;
        for (int i = 1; i < n - 1; i++) {
            if (path.isSegmentStart(i)) {
                speedMax[i] = maxSpeedMs;
            } else if (path.isSegmentStart(i + 1)) {
                speedMax[i] = Constants.FINAL_SPEED_MS;
            } else {
                double radius = getRadiusM(lat[i - 1], lon[i - 1], lat[i], lon[i], lat[i + 1], lon[i + 1]);
                speedMax[i] = computeMaxSpeedByIncline(radius, tanMaxAngle, maxSpeedMs);
            }
        }
        speedMax[n - 1] = Constants.FINAL_SPEED_MS;
    }

    /**
     * The lean-angle speed limit of a corner.
     *
     * @param radiusM corner radius, metres, {@code +∞} for a straight line
     * @param tanMaxAngle tan of the maximum lean angle
     * @param maxSpeedMs absolute maximum speed, m/s
     * @return {@code min(maxSpeed, √(g·(r + 2)·tan θ))}, m/s
     */
    public static double computeMaxSpeedByIncline(double radiusM, double tanMaxAngle, double maxSpeedMs) {
        if (radiusM == Double.POSITIVE_INFINITY) {
            return maxSpeedMs;
        }
        double radius = radiusM + Constants.CORNER_RADIUS_MARGIN_M;
        double vmax = Math.sqrt(Constants.G * radius * tanMaxAngle);
        return Math.min(maxSpeedMs, vmax);
    }

    private static void secondPass(GPXPath path, double[] dist, Cyclist cyclist, double[] speedMax) {
        double a = -cyclist.getMaxBrakeMs2();
        for (int i = speedMax.length - 1; i > 0; i--) {
            if (path.isSegmentStart(i)) {
                continue; // no braking across a gap: the ride stops before it
            }
            double d = dist[i] - dist[i - 1];
            speedMax[i - 1] = computeMaxSpeedByBraking(speedMax[i - 1], speedMax[i], d, a);
        }
    }

    /**
     * The braking limit on the speed at the start of a step.
     *
     * @param v0 current limit at the start, m/s
     * @param vf limit at the end, m/s
     * @param distM length of the step, metres
     * @param a braking acceleration, m/s², negative
     * @return {@code v0}, or {@code √(vf² − 2·a·d)} when braking from v0 to vf needs more than d
     */
    public static double computeMaxSpeedByBraking(double v0, double vf, double distM, double a) {
        if (!(v0 > vf)) {
            return v0;
        }
        double t = (vf - v0) / a;
        double dBrake = v0 * t + (a * t * t) / 2;
        if (dBrake > distM) {
            return Math.sqrt(vf * vf - 2 * a * distM);
        }
        return v0;
    }

    /**
     * The radius of the circle through three points, in local metres around the middle one.
     *
     * @return the radius, metres; {@code +∞} for collinear points going on, 0 when the path turns
     *     straight back
     */
    static double getRadiusM(double latA, double lonA, double latB, double lonB, double latC, double lonC) {
        double refLatRad = Math.toRadians(latB);
        double cosRef = Math.cos(refLatRad);
        double ax = x(lonA, lonB, cosRef);
        double ay = y(latA, latB);
        double cx = x(lonC, lonB, cosRef);
        double cy = y(latC, latB);
        // b is at the origin
        double bx = 0;
        double by = 0;
        double aa = bx - ax;
        double bb = by - ay;
        double cc = cx - ax;
        double dd = cy - ay;
        double e = aa * (ax + bx) + bb * (ay + by);
        double f = cc * (ax + cx) + dd * (ay + cy);
        double g = 2 * (aa * (cy - by) - bb * (cx - bx));
        if (Math.abs(g) < COLLINEAR_G) {
            // collinear: straight on, or back along the same line
            double dot = (bx - ax) * (cx - bx) + (by - ay) * (cy - by);
            return dot < 0 ? 0.0 : Double.POSITIVE_INFINITY;
        }
        double px = (dd * e - bb * f) / g;
        double py = (aa * f - cc * e) / g;
        return Math.hypot(px, py);
    }

    private static double x(double lonDeg, double refLonDeg, double cosRef) {
        double dLon = Math.toRadians(lonDeg - refLonDeg);
        if (dLon > Math.PI) {
            dLon -= 2 * Math.PI;
        } else if (dLon < -Math.PI) {
            dLon += 2 * Math.PI;
        }
        return (dLon / (2 * Math.PI)) * Constants.CIRC * cosRef;
    }

    private static double y(double latDeg, double refLatDeg) {
        return (Math.toRadians(latDeg - refLatDeg) / (2 * Math.PI)) * Constants.CIRC;
    }
}
