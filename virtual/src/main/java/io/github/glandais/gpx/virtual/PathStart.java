package io.github.glandais.gpx.virtual;

/**
 * When each path of a document starts in its virtual ride ({@link GPXEnhancer#withPathStart}). The
 * first non-empty path always starts at the given start.
 */
public enum PathStart {
    /**
     * The default: each path starts when the previous one's ride ended (the time of its last point),
     * so the paths of a document are ridden one after the other, as one long outing.
     */
    SEQUENTIAL,
    /** Every path starts at the given start (alternatives of one ride). */
    SAME,
    /**
     * Path number i (counting from 0 in the document's order, empty paths included) starts i days
     * after the given start: a multi-stage route as consecutive days (the original library's rule,
     * the specification's "sequential day offsets").
     */
    DAILY
}
