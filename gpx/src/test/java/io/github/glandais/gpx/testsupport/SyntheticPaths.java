package io.github.glandais.gpx.testsupport;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.function.DoubleUnaryOperator;

/** Generated paths for tests: straight lines along a meridian with computed properties. */
public final class SyntheticPaths {

    /** Metres per degree of latitude on the library's sphere. */
    public static final double M_PER_DEG = Geo.EARTH_RADIUS_M * Math.PI / 180;

    private SyntheticPaths() {}

    /**
     * A path northwards along the meridian 6°E from 45°N, point {@code i} at {@code distM[i]} metres
     * from the start, elevation {@code eleOfDist(d)} (NaN allowed), untimed.
     */
    public static GPXPath alongMeridian(double[] distM, DoubleUnaryOperator eleOfDist) {
        GPXPath path = new GPXPath("synthetic", PathType.TRACK);
        for (double d : distM) {
            int i = path.addPoint(45.0 + d / M_PER_DEG, 6.0);
            path.set(PropertyKeys.ele, i, eleOfDist.applyAsDouble(d));
        }
        path.computeArrays();
        return path;
    }

    /** {@code n} points {@code stepM} apart along the meridian. */
    public static GPXPath regular(int n, double stepM, DoubleUnaryOperator eleOfDist) {
        double[] d = new double[n];
        for (int i = 0; i < n; i++) {
            d[i] = i * stepM;
        }
        return alongMeridian(d, eleOfDist);
    }

    /** A path from an elevation profile: point {@code i} at {@code distM[i]} with {@code eleM[i]}. */
    public static GPXPath profile(double[] distM, double[] eleM) {
        GPXPath path = new GPXPath("profile", PathType.TRACK);
        for (int k = 0; k < distM.length; k++) {
            int i = path.addPoint(45.0 + distM[k] / M_PER_DEG, 6.0);
            path.set(PropertyKeys.ele, i, eleM[k]);
        }
        path.computeArrays();
        return path;
    }
}
