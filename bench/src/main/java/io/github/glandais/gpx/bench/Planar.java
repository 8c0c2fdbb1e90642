package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;

/** Conversions of a path for JTS, which works on planar coordinates. */
final class Planar {

    private static final double R = 6_378_137.0;

    private Planar() {}

    /**
     * The path as a JTS line string in metres: an equirectangular projection around its first point
     * (x east, y north, z the elevation), accurate to a few centimetres over a ride.
     *
     * @param path a path
     * @return the line string
     */
    static LineString lineString(GPXPath path) {
        int n = path.size();
        double lat0 = Math.toRadians(path.get(PropertyKeys.lat, 0));
        double lon0 = Math.toRadians(path.get(PropertyKeys.lon, 0));
        double cos0 = Math.cos(lat0);
        Coordinate[] c = new Coordinate[n];
        for (int i = 0; i < n; i++) {
            double lat = Math.toRadians(path.get(PropertyKeys.lat, i));
            double lon = Math.toRadians(path.get(PropertyKeys.lon, i));
            c[i] = new Coordinate((lon - lon0) * cos0 * R, (lat - lat0) * R, path.get(PropertyKeys.ele, i));
        }
        return new GeometryFactory().createLineString(c);
    }
}
