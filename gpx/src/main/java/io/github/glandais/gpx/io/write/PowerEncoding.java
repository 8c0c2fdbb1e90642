package io.github.glandais.gpx.io.write;

/** How {@link GPXFileWriter} writes the power of a point. */
public enum PowerEncoding {
    /**
     * Garmin PowerExtension v1: the schema's global element {@code <gpxpx:PowerInWatts>} directly
     * inside the point's {@code <extensions>} (namespace {@code
     * http://www.garmin.com/xmlschemas/PowerExtension/v1}, declared by Garmin's {@code
     * PowerExtensionv1.xsd}), a whole number of watts ({@code xsd:unsignedShort}). Valid against the
     * GPX 1.1 schema together with PowerExtension v1; the default. (The older form wrapping it in a
     * {@code <gpxpx:PowerExtension>} element, which that schema does not declare, is still read.)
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
