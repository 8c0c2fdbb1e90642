package io.github.glandais.gpx.data;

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
 */
public record GPXWaypoint(
        String name, double latDeg, double lonDeg, double eleM, Instant time, String description, String symbol) {

    /** Validates the coordinates. */
    public GPXWaypoint {
        if (!(latDeg >= -90 && latDeg <= 90)) {
            throw new IllegalArgumentException("waypoint latitude must be in [-90, 90], got " + latDeg);
        }
        if (!(lonDeg >= -180 && lonDeg <= 180)) {
            throw new IllegalArgumentException("waypoint longitude must be in [-180, 180], got " + lonDeg);
        }
    }

    /** A waypoint with a name and a position only. */
    public GPXWaypoint(String name, double latDeg, double lonDeg) {
        this(name, latDeg, lonDeg, Double.NaN, null, null, null);
    }
}
