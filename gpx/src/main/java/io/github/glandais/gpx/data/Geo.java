package io.github.glandais.gpx.data;

/**
 * Spherical geometry used across the library: distances on a sphere of radius {@link
 * #EARTH_RADIUS_M} (the WGS-84 semi-major axis, as the original library) and initial bearings.
 */
public final class Geo {

    /** Sphere radius for distances, metres (WGS-84 semi-major axis). */
    public static final double EARTH_RADIUS_M = 6_378_137.0;

    /** Earth circumference on that sphere, metres. */
    public static final double CIRCUMFERENCE_M = 2 * Math.PI * EARTH_RADIUS_M;

    private Geo() {}

    /**
     * Great-circle (haversine) distance between two points.
     *
     * @param lat1Deg latitude of the first point, degrees
     * @param lon1Deg longitude of the first point, degrees
     * @param lat2Deg latitude of the second point, degrees
     * @param lon2Deg longitude of the second point, degrees
     * @return the distance in metres, {@code >= 0}
     */
    public static double distanceM(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg) {
        double lat1 = Math.toRadians(lat1Deg);
        double lat2 = Math.toRadians(lat2Deg);
        double dLat = lat2 - lat1;
        double dLon = Math.toRadians(lon2Deg - lon1Deg);
        double sinLat = Math.sin(dLat / 2);
        double sinLon = Math.sin(dLon / 2);
        double a = sinLat * sinLat + Math.cos(lat1) * Math.cos(lat2) * sinLon * sinLon;
        return 2 * EARTH_RADIUS_M * Math.asin(Math.min(1.0, Math.sqrt(a)));
    }

    /**
     * Initial bearing from the first point to the second.
     *
     * @return radians clockwise from north, in [0, 2π); 0 when the points coincide
     */
    public static double bearingRad(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg) {
        double lat1 = Math.toRadians(lat1Deg);
        double lat2 = Math.toRadians(lat2Deg);
        double dLon = Math.toRadians(lon2Deg - lon1Deg);
        double y = Math.sin(dLon) * Math.cos(lat2);
        double x = Math.cos(lat1) * Math.sin(lat2) - Math.sin(lat1) * Math.cos(lat2) * Math.cos(dLon);
        if (x == 0 && y == 0) {
            return 0;
        }
        double b = Math.atan2(y, x);
        return b < 0 ? b + 2 * Math.PI : b;
    }
}
