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
        return distanceM(lat1, Math.cos(lat1), lat2, Math.cos(lat2), Math.toRadians(lon2Deg - lon1Deg));
    }

    /**
     * {@link #distanceM(double, double, double, double)} from the latitudes' radians and cosines
     * (computed once per point by a caller walking a path): the same operations in the same order, so
     * bit for bit the same result.
     *
     * @param lat1 latitude of the first point, radians ({@code Math.toRadians} of the degrees)
     * @param cosLat1 {@code Math.cos(lat1)}
     * @param lat2 latitude of the second point, radians
     * @param cosLat2 {@code Math.cos(lat2)}
     * @param dLon {@code Math.toRadians(lon2Deg - lon1Deg)}
     * @return the distance in metres, {@code >= 0}
     */
    static double distanceM(double lat1, double cosLat1, double lat2, double cosLat2, double dLon) {
        double dLat = lat2 - lat1;
        double sinLat = Math.sin(dLat / 2);
        double sinLon = Math.sin(dLon / 2);
        double a = sinLat * sinLat + cosLat1 * cosLat2 * sinLon * sinLon;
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
        return bearingRad(
                Math.sin(lat1), Math.cos(lat1), Math.sin(lat2), Math.cos(lat2), Math.toRadians(lon2Deg - lon1Deg));
    }

    /**
     * {@link #bearingRad(double, double, double, double)} from the latitudes' sines and cosines
     * (computed once per point by a caller walking a path): the same operations in the same order, so
     * bit for bit the same result.
     *
     * @param sinLat1 sine of the first point's latitude (radians)
     * @param cosLat1 its cosine
     * @param sinLat2 sine of the second point's latitude
     * @param cosLat2 its cosine
     * @param dLon {@code Math.toRadians(lon2Deg - lon1Deg)}
     * @return radians clockwise from north, in [0, 2π); 0 when the points coincide
     */
    static double bearingRad(double sinLat1, double cosLat1, double sinLat2, double cosLat2, double dLon) {
        double y = Math.sin(dLon) * cosLat2;
        double x = cosLat1 * sinLat2 - sinLat1 * cosLat2 * Math.cos(dLon);
        if (x == 0 && y == 0) {
            return 0;
        }
        double b = Math.atan2(y, x);
        return b < 0 ? b + 2 * Math.PI : b;
    }
}
