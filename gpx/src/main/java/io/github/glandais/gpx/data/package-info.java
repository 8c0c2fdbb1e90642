/**
 * The track model: {@link io.github.glandais.gpx.data.GPX} documents made of {@link
 * io.github.glandais.gpx.data.GPXPath} tracks/routes (column-oriented primitive storage) and {@link
 * io.github.glandais.gpx.data.GPXWaypoint}s.
 *
 * <pre>{@code
 * GPXPath path = new GPXPath("ride", PathType.TRACK);
 * int i = path.addPoint(45.0, 6.0);
 * path.set(PropertyKeys.ele, i, 1200.0);
 * path.computeArrays();
 * double km = path.getTotalDistanceM() / 1000;
 * }</pre>
 *
 * <p>Missing values are {@code NaN}, never 0.
 */
package io.github.glandais.gpx.data;
