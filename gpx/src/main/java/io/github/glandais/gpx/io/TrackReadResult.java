package io.github.glandais.gpx.io;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.io.read.GPXReadResult;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * What {@link TrackFiles#readDetailed} read from a file of any format, with everything the reader
 * reported.
 *
 * @param format the format the content says ({@link TrackFiles#detect}), never {@code null}
 * @param gpx the document, never {@code null}
 * @param extensionWarning the warning of a file name whose extension says another format ({@link
 *     TrackFiles#extensionWarning}), {@code null} when the name agrees
 * @param warnings the extension warning first (when there is one), then the reader's warnings
 *     (lenient skips with their line and column, trackpoints or records without a position, GPS and
 *     power spikes, elevations read as missing), unmodifiable
 * @param xmlResult the GPX or TCX reader's result, {@code null} for FIT
 * @param fitResult the FIT reader's result, {@code null} for GPX and TCX
 */
public record TrackReadResult(
        TrackFiles.Format format,
        GPX gpx,
        String extensionWarning,
        List<String> warnings,
        GPXReadResult xmlResult,
        FitReadResult fitResult) {

    /** Validates and copies. */
    public TrackReadResult {
        Objects.requireNonNull(format, "format");
        Objects.requireNonNull(gpx, "gpx");
        warnings = List.copyOf(warnings);
        if ((format == TrackFiles.Format.FIT) != (fitResult != null) || (xmlResult == null) == (fitResult == null)) {
            throw new IllegalArgumentException("a FIT file has a FIT result, a GPX or TCX file an XML result: " + format
                    + ", xml " + (xmlResult != null) + ", fit " + (fitResult != null));
        }
    }

    static TrackReadResult of(TrackFiles.Format format, String extensionWarning, GPXReadResult r) {
        return new TrackReadResult(format, r.gpx(), extensionWarning, join(extensionWarning, r.warnings()), r, null);
    }

    static TrackReadResult of(String extensionWarning, FitReadResult r) {
        return new TrackReadResult(
                TrackFiles.Format.FIT, r.gpx(), extensionWarning, join(extensionWarning, r.warnings()), null, r);
    }

    private static List<String> join(String first, List<String> rest) {
        if (first == null) {
            return rest;
        }
        List<String> all = new ArrayList<>(rest.size() + 1);
        all.add(first);
        all.addAll(rest);
        return all;
    }

    /**
     * @return the points and waypoints a lenient GPX or TCX read left out as unreadable, 0 for FIT
     *     (see {@link FitReadResult#skippedRecords()} for records without a position)
     */
    public int skippedPoints() {
        return xmlResult == null ? 0 : xmlResult.skippedPoints();
    }

    /** @return whether a lenient GPX or TCX read stopped early at malformed XML */
    public boolean truncated() {
        return xmlResult != null && xmlResult.truncated();
    }
}
