package io.github.glandais.gpx.data;

import io.github.glandais.gpx.util.Checks;

/**
 * How many outputs one input document may give: the budget of the operations that write one file
 * (or ride) per path, such as FIT conversion (a FIT file holds one path) and the virtual ride (a GPX
 * and a FIT per path). A 1 MB file of 10 000 one-point tracks would otherwise give 20 000 files; past
 * the limit the document is refused before anything is computed or written.
 *
 * <pre>{@code
 * OutputLimits.defaults().checkPaths("the virtual ride", "ride.gpx", 10_000);
 * // LimitExceededException: ride.gpx: the virtual ride would write one output per path for
 * // 10 000 paths, more than the limit of 100 (OutputLimits.maxPathsPerDocument)
 * }</pre>
 *
 * @param maxPathsPerDocument the most non-empty paths (tracks and routes) of one document that an
 *     operation writing one output per path accepts, {@code >= 1}; default {@value
 *     #DEFAULT_MAX_PATHS_PER_DOCUMENT} (a three-week stage race is 21 tracks, a long tour a few dozen)
 */
public record OutputLimits(int maxPathsPerDocument) {

    /** Default {@link #maxPathsPerDocument()}. */
    public static final int DEFAULT_MAX_PATHS_PER_DOCUMENT = 100;

    private static final OutputLimits DEFAULTS = new OutputLimits(DEFAULT_MAX_PATHS_PER_DOCUMENT);

    /** Validates the limit. */
    public OutputLimits {
        Checks.atLeast("maxPathsPerDocument", maxPathsPerDocument, 1);
    }

    /** @return {@value #DEFAULT_MAX_PATHS_PER_DOCUMENT} paths per document */
    public static OutputLimits defaults() {
        return DEFAULTS;
    }

    /**
     * @param maxPathsPerDocument the most paths per document, {@code >= 1}
     * @return a copy with that limit
     */
    public OutputLimits withMaxPathsPerDocument(int maxPathsPerDocument) {
        return new OutputLimits(maxPathsPerDocument);
    }

    /**
     * Refuses a document with more non-empty paths than the limit.
     *
     * @param operation what would write one output per path, e.g. {@code "FIT conversion"}
     * @param document the document's name or file, may be {@code null}
     * @param paths the number of non-empty paths
     * @throws LimitExceededException when {@code paths > maxPathsPerDocument()}
     */
    public void checkPaths(String operation, String document, long paths) {
        if (paths > maxPathsPerDocument) {
            throw new LimitExceededException(
                    (document == null ? "" : document + ": ") + operation
                            + " would write one output per path for " + LimitExceededException.amountOf(paths)
                            + " paths, more than the limit of " + LimitExceededException.amountOf(maxPathsPerDocument)
                            + " (OutputLimits.maxPathsPerDocument)",
                    "paths",
                    paths,
                    maxPathsPerDocument);
        }
    }

    /**
     * @param gpx a document
     * @return the number of its paths with at least one point
     */
    public static int nonEmptyPaths(GPX gpx) {
        int n = 0;
        for (GPXPath p : gpx.getPaths()) {
            if (!p.isEmpty()) {
                n++;
            }
        }
        return n;
    }
}
