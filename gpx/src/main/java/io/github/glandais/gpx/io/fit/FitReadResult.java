package io.github.glandais.gpx.io.fit;

import io.github.glandais.gpx.data.GPX;
import java.util.List;
import java.util.Objects;

/**
 * What {@link FitFileReader#readDetailed} read, with the counts a caller may want to report.
 *
 * @param gpx the document (never {@code null}; no path when the input has no usable record)
 * @param recordCount the number of {@code record} messages decoded, over every chained file
 * @param recordsWithoutPosition how many of them had no valid position
 * @param skippedRecords how many records did not become a point (positionless records under {@link
 *     PositionlessRecords#SKIP}, and those of paths without any position)
 * @param hrMessageCount the number of {@code hr} messages merged into the records
 * @param warnings problems skipped in lenient mode, each with its byte offset, then (both modes) the
 *     data-quality findings of each path (elevations read as missing, GPS spikes, positions at (0, 0),
 *     time glitches, position jumps; see {@link io.github.glandais.gpx.filter.GpsSpikeFilter})
 * @param sources per path of {@code gpx} (same order), what the FIT file said beyond the records:
 *     timer events, devices, local-time offset, the device's session totals (see {@link FitSource})
 * @param fitDocument the SDK's decoded messages when the reader {@linkplain
 *     FitFileReader#keepingDocument() keeps them}, {@code null} otherwise (see {@link #document()})
 */
public record FitReadResult(
        GPX gpx,
        int recordCount,
        int recordsWithoutPosition,
        int skippedRecords,
        int hrMessageCount,
        List<String> warnings,
        List<FitSource> sources,
        FitDocument fitDocument) {

    /** Validates the counts and copies the warnings. */
    public FitReadResult {
        Objects.requireNonNull(gpx, "gpx");
        if (recordCount < 0 || recordsWithoutPosition < 0 || skippedRecords < 0 || hrMessageCount < 0) {
            throw new IllegalArgumentException("counts must be >= 0, got records=" + recordCount
                    + ", withoutPosition=" + recordsWithoutPosition + ", skipped=" + skippedRecords + ", hr="
                    + hrMessageCount);
        }
        warnings = List.copyOf(warnings);
        sources = List.copyOf(sources);
        if (!sources.isEmpty() && sources.size() != gpx.getPaths().size()) {
            throw new IllegalArgumentException("sources must be empty or one per path: " + sources.size()
                    + " sources for " + gpx.getPaths().size() + " paths");
        }
    }

    /** A result without a document. */
    public FitReadResult(
            GPX gpx,
            int recordCount,
            int recordsWithoutPosition,
            int skippedRecords,
            int hrMessageCount,
            List<String> warnings,
            List<FitSource> sources) {
        this(gpx, recordCount, recordsWithoutPosition, skippedRecords, hrMessageCount, warnings, sources, null);
    }

    /** @return the decoded messages, when the reader kept them ({@link FitFileReader#keepingDocument()}) */
    public java.util.Optional<FitDocument> document() {
        return java.util.Optional.ofNullable(fitDocument);
    }

    /** A result without sources (none known). */
    public FitReadResult(
            GPX gpx,
            int recordCount,
            int recordsWithoutPosition,
            int skippedRecords,
            int hrMessageCount,
            List<String> warnings) {
        this(gpx, recordCount, recordsWithoutPosition, skippedRecords, hrMessageCount, warnings, List.of());
    }

    /**
     * @param pathIndex index of a path of {@link #gpx()}
     * @return what the FIT file said about that path, if known
     */
    public java.util.Optional<FitSource> source(int pathIndex) {
        return pathIndex >= 0 && pathIndex < sources.size()
                ? java.util.Optional.of(sources.get(pathIndex))
                : java.util.Optional.empty();
    }

    /** @return the number of points read, over all paths */
    public long pointCount() {
        return gpx.getPointCount();
    }
}
