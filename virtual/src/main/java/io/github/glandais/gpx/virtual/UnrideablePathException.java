package io.github.glandais.gpx.virtual;

/**
 * A path that cannot be ridden (one point, or every point at one position: the ride would last 0 s).
 * When a document has other paths, {@link GPXEnhancer#virtualizeWithReport(io.github.glandais.gpx.data.GPX,
 * java.time.Instant, CourseFactory, boolean)} leaves this one out (emptied, with an {@link
 * QualityReport.Check#UNRIDEABLE} finding in its report) and rides the others; it throws this only
 * when no path of the document can be ridden.
 */
public final class UnrideablePathException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    /** @param message one line naming the path and why it cannot be ridden */
    public UnrideablePathException(String message) {
        super(message);
    }
}
