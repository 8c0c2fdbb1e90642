package io.github.glandais.gpx.io.write;

/** How {@link GPXFileWriter} writes the power of a point. */
public enum PowerEncoding {
    /**
     * Garmin PowerExtension v1: {@code <gpxpx:PowerExtension><gpxpx:PowerInWatts>} (namespace {@code
     * http://www.garmin.com/xmlschemas/PowerExtension/v1}), a whole number of watts. Valid against
     * the GPX 1.1 schema; the default.
     */
    GARMIN_POWER_EXTENSION,
    /**
     * Strava's bare {@code <power>} element in the GPX namespace directly inside {@code
     * <extensions>}, as Strava exports and reads it. <b>Outside the GPX 1.1 schema</b> (its {@code
     * <extensions>} only admits elements of other namespaces), so a validating consumer rejects it;
     * use it for Strava uploads.
     */
    STRAVA_POWER
}
