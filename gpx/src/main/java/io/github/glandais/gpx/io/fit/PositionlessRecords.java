package io.github.glandais.gpx.io.fit;

/**
 * What {@link FitFileReader} does with a {@code record} message that has no (valid) position: a
 * {@link io.github.glandais.gpx.data.GPXPath} point always has one.
 */
public enum PositionlessRecords {
    /**
     * The record is dropped and counted ({@link FitReadResult#skippedRecords()}). This matches
     * GPSBabel's FIT to GPX conversion. The default.
     */
    SKIP,
    /**
     * The record becomes a point at the last known position (records before the first fix take the
     * first fix), so its time and sensor values are kept and the distance does not advance (GPS
     * dropouts in tunnels, pauses). Records of a path that has no position at all (indoor rides)
     * are still dropped and counted.
     */
    HOLD_LAST_POSITION
}
