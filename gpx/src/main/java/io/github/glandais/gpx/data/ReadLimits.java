package io.github.glandais.gpx.data;

import io.github.glandais.gpx.util.Checks;

/**
 * The bounds of what one document may hold when it is read: the readers ({@code GPXFileReader},
 * strict and lenient, and {@code FitFileReader}) count while they stream and stop at the first
 * limit passed with a {@link LimitExceededException} naming the source, what was counted, the
 * limit (by its name here, e.g. {@code ReadLimits.maxPathsPerDocument}) and where: line and column
 * for XML, byte offset (and record index) for FIT. The check always comes <em>before</em> the memory
 * is spent: a 100 MB comment is refused after 64 KiB, a file of 200 000 one-point tracks at its 10
 * 001st track, a FIT header declaring 3 GB of data before a byte of it is read. So whatever a file
 * holds, reading it costs at most about what a real ride at the limits costs, and a JVM with a 256
 * MB heap refuses it with one clear line instead of running out of memory.
 *
 * <p>The defaults are sized from real rides with a wide margin; every limit can be raised (or
 * lowered, for a backend with a small heap) with its {@code with…} method:
 *
 * <table>
 *   <caption>Read limits</caption>
 *   <tr><th>limit</th><th>default</th><th>what it counts</th><th>real files</th></tr>
 *   <tr><td>{@link #maxDocumentBytes()}</td><td>512 MiB</td><td>bytes of one GPX document
 *       (streamed, never held)</td><td>a 1 000 km ride at 1 Hz is about 30 MB</td></tr>
 *   <tr><td>{@link #maxFitBytes()}</td><td>64 MiB</td><td>bytes of one FIT input (its chained files
 *       together), checked against each header's data size before the data is read; a FIT input is
 *       decoded in memory</td><td>a 1 M-record activity with every field is about 40 MB</td></tr>
 *   <tr><td>{@link #maxPointsPerPath()}</td><td>1 000 000</td><td>points of one track or route (FIT:
 *       records of one session)</td><td>a 1 000 km ride at 1 Hz is 150 000</td></tr>
 *   <tr><td>{@link #maxPointsPerDocument()}</td><td>1 000 000</td><td>points of all paths together
 *       (FIT: records)</td><td>as above; {@link Limits#DEFAULT_MAX_POINTS}</td></tr>
 *   <tr><td>{@link #maxPathsPerDocument()}</td><td>10 000</td><td>tracks and routes (FIT:
 *       sessions)</td><td>1 to a few dozen; route collections a few hundred</td></tr>
 *   <tr><td>{@link #maxWaypointsPerDocument()}</td><td>100 000</td><td>waypoints (FIT: course
 *       points)</td><td>tens; large POI exports a few thousand</td></tr>
 *   <tr><td>{@link #maxMessagesPerDocument()}</td><td>2 000 000</td><td>FIT messages of any
 *       kind</td><td>about one per record, plus a few hundred</td></tr>
 *   <tr><td>{@link #maxAttributeBytes()}</td><td>64 KiB</td><td>one XML start tag from {@code <} to
 *       {@code >}: the element's attributes together</td><td>the largest, a {@code <gpx>} root with
 *       its namespaces and schema locations, about 1 KB</td></tr>
 *   <tr><td>{@link #maxCommentBytes()}</td><td>64 KiB</td><td>one XML comment from {@code <!--} to
 *       {@code -->}</td><td>a few hundred bytes</td></tr>
 *   <tr><td>{@link #maxProcessingInstructionBytes()}</td><td>64 KiB</td><td>one processing
 *       instruction (the XML declaration included) from {@code <?} to {@code ?>}</td><td>under 100
 *       bytes</td></tr>
 *   <tr><td>{@link #maxTextChars()}</td><td>1 MiB</td><td>the text of one element the reader keeps
 *       (a name, a description, a number), characters; and one CDATA section, bytes; any run of
 *       text between two markups, kept or not, is bounded at twice this (UTF-8: bytes)</td><td>a long
 *       description is a few KB</td></tr>
 *   <tr><td>{@link #maxElementDepth()}</td><td>1 000</td><td>XML element nesting</td><td>8 in a
 *       point's extensions</td></tr>
 * </table>
 *
 * <p>Sizes in bytes are those of the file for UTF-8 documents (the usual case) and characters for
 * documents in another encoding (decoded before the guard). Comments, processing instructions,
 * start tags and CDATA sections are bounded by a byte-level guard in front of the XML parser, which
 * would otherwise buffer each of them whole; element text is streamed by the parser in chunks and
 * bounded where the reader collects it.
 *
 * <pre>{@code
 * ReadLimits small = ReadLimits.defaults().withMaxPointsPerDocument(200_000).withMaxPathsPerDocument(100);
 * GPX gpx = new GPXFileReader().withReadLimits(small).read(Path.of("upload.gpx"));
 * GPX any = TrackFiles.read(Path.of("upload.fit"), small);
 * }</pre>
 *
 * @param maxDocumentBytes the most bytes of one GPX document, {@code >= 1}
 * @param maxFitBytes the most bytes of one FIT input, {@code >= 14}
 * @param maxPointsPerPath the most points of one path, {@code >= 1}
 * @param maxPointsPerDocument the most points of one document, {@code >= 1}
 * @param maxPathsPerDocument the most tracks and routes (FIT sessions) of one document, {@code >= 1}
 * @param maxWaypointsPerDocument the most waypoints (FIT course points) of one document, {@code >= 0}
 * @param maxMessagesPerDocument the most FIT messages of one input, {@code >= 1}
 * @param maxAttributeBytes the most bytes of one XML start tag (its attributes together), {@code >=
 *     64}
 * @param maxCommentBytes the most bytes of one XML comment, {@code >= 7}
 * @param maxProcessingInstructionBytes the most bytes of one processing instruction, {@code >= 64}
 * @param maxTextChars the most characters of one element's text (bytes of one CDATA section), {@code
 *     >= 64}
 * @param maxElementDepth the deepest element nesting, {@code >= 8} (a GPX point's extensions)
 */
public record ReadLimits(
        long maxDocumentBytes,
        long maxFitBytes,
        int maxPointsPerPath,
        int maxPointsPerDocument,
        int maxPathsPerDocument,
        int maxWaypointsPerDocument,
        int maxMessagesPerDocument,
        int maxAttributeBytes,
        int maxCommentBytes,
        int maxProcessingInstructionBytes,
        int maxTextChars,
        int maxElementDepth) {

    /** Default {@link #maxDocumentBytes()}: 512 MiB. */
    public static final long DEFAULT_MAX_DOCUMENT_BYTES = 512L << 20;

    /** Default {@link #maxFitBytes()}: 64 MiB. */
    public static final long DEFAULT_MAX_FIT_BYTES = 64L << 20;

    /** Default {@link #maxPointsPerPath()}: {@value}, as {@link Limits#DEFAULT_MAX_POINTS}. */
    public static final int DEFAULT_MAX_POINTS_PER_PATH = Limits.DEFAULT_MAX_POINTS;

    /** Default {@link #maxPointsPerDocument()}: {@value}. */
    public static final int DEFAULT_MAX_POINTS_PER_DOCUMENT = Limits.DEFAULT_MAX_POINTS;

    /** Default {@link #maxPathsPerDocument()}: {@value}. */
    public static final int DEFAULT_MAX_PATHS_PER_DOCUMENT = 10_000;

    /** Default {@link #maxWaypointsPerDocument()}: {@value}. */
    public static final int DEFAULT_MAX_WAYPOINTS_PER_DOCUMENT = 100_000;

    /** Default {@link #maxMessagesPerDocument()}: {@value}. */
    public static final int DEFAULT_MAX_MESSAGES_PER_DOCUMENT = 2_000_000;

    /** Default {@link #maxAttributeBytes()}: {@value} (64 KiB). */
    public static final int DEFAULT_MAX_ATTRIBUTE_BYTES = 1 << 16;

    /** Default {@link #maxCommentBytes()}: {@value} (64 KiB). */
    public static final int DEFAULT_MAX_COMMENT_BYTES = 1 << 16;

    /** Default {@link #maxProcessingInstructionBytes()}: {@value} (64 KiB). */
    public static final int DEFAULT_MAX_PROCESSING_INSTRUCTION_BYTES = 1 << 16;

    /** Default {@link #maxTextChars()}: {@value} (1 MiB). */
    public static final int DEFAULT_MAX_TEXT_CHARS = 1 << 20;

    /** Default {@link #maxElementDepth()}: {@value}. */
    public static final int DEFAULT_MAX_ELEMENT_DEPTH = 1000;

    private static final ReadLimits DEFAULTS = new ReadLimits(
            DEFAULT_MAX_DOCUMENT_BYTES,
            DEFAULT_MAX_FIT_BYTES,
            DEFAULT_MAX_POINTS_PER_PATH,
            DEFAULT_MAX_POINTS_PER_DOCUMENT,
            DEFAULT_MAX_PATHS_PER_DOCUMENT,
            DEFAULT_MAX_WAYPOINTS_PER_DOCUMENT,
            DEFAULT_MAX_MESSAGES_PER_DOCUMENT,
            DEFAULT_MAX_ATTRIBUTE_BYTES,
            DEFAULT_MAX_COMMENT_BYTES,
            DEFAULT_MAX_PROCESSING_INSTRUCTION_BYTES,
            DEFAULT_MAX_TEXT_CHARS,
            DEFAULT_MAX_ELEMENT_DEPTH);

    /**
     * Validates the limits.
     *
     * @throws IllegalArgumentException when a limit is below its minimum
     */
    public ReadLimits {
        Checks.atLeast("maxDocumentBytes", maxDocumentBytes, 1L);
        Checks.atLeast("maxFitBytes", maxFitBytes, 14L);
        Checks.atLeast("maxPointsPerPath", maxPointsPerPath, 1);
        Checks.atLeast("maxPointsPerDocument", maxPointsPerDocument, 1);
        Checks.atLeast("maxPathsPerDocument", maxPathsPerDocument, 1);
        Checks.atLeast("maxWaypointsPerDocument", maxWaypointsPerDocument, 0);
        Checks.atLeast("maxMessagesPerDocument", maxMessagesPerDocument, 1);
        Checks.atLeast("maxAttributeBytes", maxAttributeBytes, 64);
        Checks.atLeast("maxCommentBytes", maxCommentBytes, 7);
        Checks.atLeast("maxProcessingInstructionBytes", maxProcessingInstructionBytes, 64);
        Checks.atLeast("maxTextChars", maxTextChars, 64);
        Checks.atLeast("maxElementDepth", maxElementDepth, 8);
    }

    /** @return the defaults of the table above */
    public static ReadLimits defaults() {
        return DEFAULTS;
    }

    /**
     * @param v the most bytes of one GPX document, {@code >= 1}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxDocumentBytes(long v) {
        return new ReadLimits(
                v,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most bytes of one FIT input, {@code >= 14}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxFitBytes(long v) {
        return new ReadLimits(
                maxDocumentBytes,
                v,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most points of one path, {@code >= 1}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxPointsPerPath(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                v,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most points of one document, {@code >= 1}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxPointsPerDocument(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                v,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most tracks and routes (FIT sessions) of one document, {@code >= 1}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxPathsPerDocument(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                v,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most waypoints (FIT course points) of one document, {@code >= 0}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxWaypointsPerDocument(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                v,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most FIT messages of one input, {@code >= 1}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxMessagesPerDocument(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                v,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most bytes of one XML start tag, {@code >= 64}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxAttributeBytes(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                v,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most bytes of one XML comment, {@code >= 7}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxCommentBytes(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                v,
                maxProcessingInstructionBytes,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most bytes of one processing instruction, {@code >= 64}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxProcessingInstructionBytes(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                v,
                maxTextChars,
                maxElementDepth);
    }

    /**
     * @param v the most characters of one element's text (bytes of one CDATA section), {@code >= 64}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxTextChars(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                v,
                maxElementDepth);
    }

    /**
     * @param v the deepest element nesting, {@code >= 8}
     * @return a copy with that limit
     * @throws IllegalArgumentException when out of range
     */
    public ReadLimits withMaxElementDepth(int v) {
        return new ReadLimits(
                maxDocumentBytes,
                maxFitBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxMessagesPerDocument,
                maxAttributeBytes,
                maxCommentBytes,
                maxProcessingInstructionBytes,
                maxTextChars,
                v);
    }
}
