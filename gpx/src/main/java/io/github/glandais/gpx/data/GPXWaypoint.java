package io.github.glandais.gpx.data;

import io.github.glandais.gpx.util.Checks;
import java.time.Instant;

/**
 * A named point of interest ({@code <wpt>}).
 *
 * @param name the name, may be {@code null}
 * @param latDeg latitude, degrees, in [-90, 90]
 * @param lonDeg longitude, degrees, in [-180, 180]
 * @param eleM elevation, metres, {@code NaN} when missing
 * @param time the time, {@code null} when missing
 * @param description the description ({@code <desc>}), may be {@code null}
 * @param symbol the symbol name ({@code <sym>}), may be {@code null}
 * @param type the classification ({@code <type>}, e.g. {@code rest_area}), may be {@code null}
 */
public record GPXWaypoint(
        String name,
        double latDeg,
        double lonDeg,
        double eleM,
        Instant time,
        String description,
        String symbol,
        String type) {

    /** Validates the coordinates. */
    public GPXWaypoint {
        Checks.inRange("waypoint latitude", latDeg, -90, 90);
        Checks.inRange("waypoint longitude", lonDeg, -180, 180);
    }

    /** A waypoint without a type ({@code <type>}). */
    public GPXWaypoint(
            String name, double latDeg, double lonDeg, double eleM, Instant time, String description, String symbol) {
        this(name, latDeg, lonDeg, eleM, time, description, symbol, null);
    }

    /** A waypoint with a name and a position only. */
    public GPXWaypoint(String name, double latDeg, double lonDeg) {
        this(name, latDeg, lonDeg, Double.NaN, null, null, null, null);
    }
}
