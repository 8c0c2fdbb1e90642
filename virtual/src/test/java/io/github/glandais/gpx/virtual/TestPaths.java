package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;

/** Synthetic paths with known geometry for the physics tests. */
final class TestPaths {

    static final double LAT0 = 45.0;
    static final double LON0 = 6.0;
    /** Metres per radian on the model's sphere. */
    static final double R = Geo.EARTH_RADIUS_M;

    private TestPaths() {}

    /**
     * A straight road due north (or south when {@code north} is false) of constant grade: points
     * every {@code stepM} metres along the meridian (exact haversine distances), ele = grade × dist.
     */
    static GPXPath straight(double lengthM, double stepM, double grade, boolean north) {
        GPXPath path = new GPXPath("straight", PathType.TRACK);
        int n = (int) Math.round(lengthM / stepM) + 1;
        for (int i = 0; i < n; i++) {
            double d = i * stepM;
            double lat = LAT0 + Math.toDegrees((north ? d : -d) / R);
            int k = path.addPoint(lat, LON0);
            path.set(PropertyKeys.ele, k, 1000 + grade * d);
        }
        path.computeArrays();
        return path;
    }

    /** Laps of a flat circle of radius {@code radiusM} in the local tangent plane. */
    static GPXPath circle(double radiusM, int laps, int pointsPerLap) {
        GPXPath path = new GPXPath("circle", PathType.TRACK);
        double cosLat = Math.cos(Math.toRadians(LAT0));
        for (int i = 0; i <= laps * pointsPerLap; i++) {
            double phi = 2 * Math.PI * i / pointsPerLap;
            double east = radiusM * Math.sin(phi);
            double north = radiusM * Math.cos(phi);
            double lat = LAT0 + Math.toDegrees(north / R);
            double lon = LON0 + Math.toDegrees(east / (R * cosLat));
            int k = path.addPoint(lat, lon);
            path.set(PropertyKeys.ele, k, 500.0);
        }
        path.computeArrays();
        return path;
    }

    /**
     * A flat hairpin: {@code inM} metres north on one line, an apex, then {@code outM} metres south on
     * a parallel line {@code gapM} metres east; points every {@code stepM} metres. The apex is at
     * index {@code inM / stepM}.
     */
    static GPXPath hairpin(double inM, double outM, double stepM, double gapM) {
        GPXPath path = new GPXPath("hairpin", PathType.TRACK);
        double cosLat = Math.cos(Math.toRadians(LAT0));
        int nIn = (int) Math.round(inM / stepM);
        for (int i = 0; i <= nIn; i++) {
            int k = path.addPoint(LAT0 + Math.toDegrees(i * stepM / R), LON0);
            path.set(PropertyKeys.ele, k, 200.0);
        }
        double lonOut = LON0 + Math.toDegrees(gapM / (R * cosLat));
        int nOut = (int) Math.round(outM / stepM);
        for (int i = 1; i <= nOut; i++) {
            int k = path.addPoint(LAT0 + Math.toDegrees((nIn - i) * stepM / R), lonOut);
            path.set(PropertyKeys.ele, k, 200.0);
        }
        path.computeArrays();
        return path;
    }

    /**
     * The steady speed on a constant grade solved independently by bisection of
     * {@code P·η = v·m·g·(sin θ + Crr·cos θ) + v·(91 + 8.7·v)/1000 + k·v³}.
     */
    static double steadySpeed(double powerW, double eta, double massKg, double crr, double grade, double k) {
        return solve(
                v -> {
                    double theta = Math.atan(grade);
                    return v * massKg * 9.8 * (Math.sin(theta) + crr * Math.cos(theta))
                            + v * (91 + 8.7 * v) / 1000
                            + k * v * v * v;
                },
                powerW * eta);
    }

    interface Resistance {
        double watts(double v);
    }

    /** Bisection of resistance(v) = target on (0, 200) m/s, assuming one crossing. */
    static double solve(Resistance resistance, double target) {
        double lo = 0;
        double hi = 200;
        for (int i = 0; i < 200; i++) {
            double mid = (lo + hi) / 2;
            if (resistance.watts(mid) < target) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return (lo + hi) / 2;
    }

    /** The index of the first point whose distance is at least {@code d}. */
    static int indexAtDist(GPXPath path, double d) {
        for (int i = 0; i < path.size(); i++) {
            if (path.get(PropertyKeys.dist, i) >= d) {
                return i;
            }
        }
        return path.size() - 1;
    }
}
