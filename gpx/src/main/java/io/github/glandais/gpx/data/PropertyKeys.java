package io.github.glandais.gpx.data;

/**
 * The per-point properties a {@link GPXPath} can hold, each stored as one primitive {@code double}
 * column.
 *
 * <p>Units: {@link #lat}/{@link #lon} degrees (WGS-84), {@link #ele} metres, {@link #time} seconds
 * since the Unix epoch (UTC, fractional part kept), {@link #elapsed} seconds since the path's first
 * timed point, {@link #dist} metres along the path, {@link #grade} a ratio (0.05 = 5 %), {@link
 * #bearing} radians clockwise from north in [0, 2π), {@link #speed} and {@link #speedMax} m/s,
 * {@link #heartRate} bpm, {@link #power} and {@link #powerRecorded} watts, {@link #cadence} rpm,
 * {@link #temperature} °C.
 *
 * <p>A missing value is {@link Double#NaN}, never 0: a point without elevation has {@code ele =
 * NaN}, an untimed point {@code time = NaN}.
 */
public enum PropertyKeys {
    /** Latitude, degrees. Always present. */
    lat,
    /** Longitude, degrees. Always present. */
    lon,
    /** Elevation, metres above sea level. */
    ele,
    /** Time, seconds since 1970-01-01T00:00:00Z (fractional seconds kept). */
    time,
    /**
     * Cumulative travel distance from the first point, metres (computed): summed inside segments,
     * unchanged across the gap between two segments ({@link GPXPath#computeArrays()}).
     */
    dist,
    /** Seconds since the first timed point of the path (computed). */
    elapsed,
    /** Grade to the next point of the segment with a larger distance, ratio rise/run (computed). */
    grade,
    /**
     * Bearing to the next point of the segment with a larger distance, radians clockwise from north
     * (computed).
     */
    bearing,
    /** Speed, m/s: read from the file, computed from times, or simulated. */
    speed,
    /** Maximum safe speed at the point, m/s (cornering and braking limits of the virtual ride). */
    speedMax,
    /** Heart rate, beats per minute. */
    heartRate,
    /** Power, watts. In a virtual ride, the simulated cyclist power. */
    power,
    /** Power recorded in the input file, watts, kept when a simulated power replaces {@link #power}. */
    powerRecorded,
    /** Cadence, revolutions per minute. */
    cadence,
    /** Air temperature, °C. */
    temperature;

    private static final PropertyKeys[] VALUES = values();

    /** Number of keys, the length of a {@link Point}'s value array. */
    public static final int COUNT = VALUES.length;

    /** All keys, in declaration order (a shared array: do not modify). */
    static PropertyKeys[] all() {
        return VALUES;
    }

    /**
     * Returns the key with this exact name, or {@code null}.
     *
     * @param name a key name such as {@code "heartRate"}
     * @return the key, or {@code null} when no key has that name
     */
    public static PropertyKeys byName(String name) {
        for (PropertyKeys k : VALUES) {
            if (k.name().equals(name)) {
                return k;
            }
        }
        return null;
    }
}
