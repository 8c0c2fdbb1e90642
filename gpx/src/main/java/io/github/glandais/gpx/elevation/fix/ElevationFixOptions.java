package io.github.glandais.gpx.elevation.fix;

import io.github.glandais.gpx.util.Checks;
import java.time.Duration;
import java.util.Objects;

/**
 * What {@link GPXElevationFixer} does besides looking elevations up.
 *
 * @param smooth whether to smooth the new elevations afterwards (as the original library does)
 * @param smoothHalfWidthM half-width of the triangular smoothing kernel over distance, metres,
 *     positive and finite (150 m by default, the original's value); ignored when {@code smooth} is
 *     false
 * @param densifyMaxStepM when positive, points are first inserted (every property interpolated
 *     linearly) so that no two consecutive points of a segment are more than this many metres apart,
 *     and a long straight segment over a ridge or through a valley follows the terrain instead of
 *     joining its two ends. 0 (the default) keeps the path's points as they are: the pipeline and
 *     {@code climbs} resample every 10 m before fixing, and a user fixing a file usually wants the
 *     same points back
 * @param maxTilesPerDocument the most distinct terrain tiles one call of {@link
 *     GPXElevationFixer#fixElevation(io.github.glandais.gpx.data.GPX)} (all its paths and waypoints)
 *     or {@link GPXElevationFixer#fixElevation(io.github.glandais.gpx.data.GPXPath)} may need, in [1,
 *     {@value #MAX_TILES_PER_DOCUMENT_LIMIT}]; counted before any tile is fetched, past it a {@link
 *     io.github.glandais.gpx.data.LimitExceededException}. Default {@value
 *     #DEFAULT_MAX_TILES_PER_DOCUMENT}: what a 2 000 km ride needs at zoom 12 (docs/elevation.md);
 *     raise it with the zoom (×4 per zoom level)
 * @param documentDeadline the longest one call may spend getting its tiles, positive (default 5
 *     minutes); past it the fix fails with an {@link java.io.UncheckedIOException} naming the deadline,
 *     the tiles still being fetched are abandoned
 */
public record ElevationFixOptions(
        boolean smooth,
        double smoothHalfWidthM,
        double densifyMaxStepM,
        int maxTilesPerDocument,
        Duration documentDeadline) {

    /**
     * Default cap on distinct tiles per document: a 2 000 km ride at zoom 12 (512 px tiles, 4.9 km a
     * side at 60° N) crosses at most √2 × 2 000 / 4.9 ≈ 578 tiles, doubled for the neighbour tiles
     * read within half a pixel of a tile edge.
     */
    public static final int DEFAULT_MAX_TILES_PER_DOCUMENT = 1200;

    /** Largest accepted {@link #maxTilesPerDocument()}. */
    public static final int MAX_TILES_PER_DOCUMENT_LIMIT = 1_000_000;

    /** Default {@link #documentDeadline()}: 5 minutes. */
    public static final Duration DEFAULT_DOCUMENT_DEADLINE = Duration.ofMinutes(5);

    /** The original's smoothing half-width, metres. */
    public static final double DEFAULT_SMOOTH_HALF_WIDTH_M = 150.0;

    /**
     * The options of earlier versions: the default tile cap and deadline.
     *
     * @param smooth whether to smooth
     * @param smoothHalfWidthM smoothing half-width, metres
     * @param densifyMaxStepM densification step, metres (0 = off)
     */
    public ElevationFixOptions(boolean smooth, double smoothHalfWidthM, double densifyMaxStepM) {
        this(smooth, smoothHalfWidthM, densifyMaxStepM, DEFAULT_MAX_TILES_PER_DOCUMENT, DEFAULT_DOCUMENT_DEADLINE);
    }

    /** Validates the distances, the tile cap and the deadline. */
    public ElevationFixOptions {
        Checks.inRange("maxTilesPerDocument", maxTilesPerDocument, 1, MAX_TILES_PER_DOCUMENT_LIMIT);
        Objects.requireNonNull(documentDeadline, "documentDeadline");
        Checks.positive("documentDeadline", documentDeadline);
        Checks.positive("smoothHalfWidthM", smoothHalfWidthM);
        Checks.check(
                densifyMaxStepM >= 0 && Double.isFinite(densifyMaxStepM),
                "densifyMaxStepM",
                "0 (off) or a positive finite distance in metres",
                densifyMaxStepM);
        Checks.check(
                !(densifyMaxStepM > 0 && densifyMaxStepM < 0.5),
                "densifyMaxStepM",
                ">= 0.5 m when set",
                densifyMaxStepM);
    }

    /** @return smoothing over 150 m, no densification, 1 200 tiles and 5 minutes per document */
    public static ElevationFixOptions defaults() {
        return new ElevationFixOptions(
                true, DEFAULT_SMOOTH_HALF_WIDTH_M, 0, DEFAULT_MAX_TILES_PER_DOCUMENT, DEFAULT_DOCUMENT_DEADLINE);
    }

    /** @return a copy with smoothing on or off */
    public ElevationFixOptions withSmooth(boolean smooth) {
        return new ElevationFixOptions(
                smooth, smoothHalfWidthM, densifyMaxStepM, maxTilesPerDocument, documentDeadline);
    }

    /** @return a copy with another smoothing half-width, metres */
    public ElevationFixOptions withSmoothHalfWidthM(double smoothHalfWidthM) {
        return new ElevationFixOptions(
                smooth, smoothHalfWidthM, densifyMaxStepM, maxTilesPerDocument, documentDeadline);
    }

    /** @return a copy with another densification step, metres (0 = off) */
    public ElevationFixOptions withDensifyMaxStepM(double densifyMaxStepM) {
        return new ElevationFixOptions(
                smooth, smoothHalfWidthM, densifyMaxStepM, maxTilesPerDocument, documentDeadline);
    }

    /** @return a copy allowing that many distinct tiles per document */
    public ElevationFixOptions withMaxTilesPerDocument(int maxTilesPerDocument) {
        return new ElevationFixOptions(
                smooth, smoothHalfWidthM, densifyMaxStepM, maxTilesPerDocument, documentDeadline);
    }

    /** @return a copy with another deadline for getting a document's tiles */
    public ElevationFixOptions withDocumentDeadline(Duration documentDeadline) {
        return new ElevationFixOptions(
                smooth, smoothHalfWidthM, densifyMaxStepM, maxTilesPerDocument, documentDeadline);
    }
}
