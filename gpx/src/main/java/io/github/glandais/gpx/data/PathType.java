package io.github.glandais.gpx.data;

/** Whether a {@link GPXPath} came from a GPX {@code <trk>} or a {@code <rte>}. */
public enum PathType {
    /** A recorded or planned track ({@code <trk>}, FIT activity or course records). */
    TRACK,
    /** A route ({@code <rte>}): written back as a route. */
    ROUTE
}
