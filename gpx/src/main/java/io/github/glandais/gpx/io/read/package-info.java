/**
 * Reading GPX files: {@link io.github.glandais.gpx.io.read.GPXFileReader} (streaming StAX, GPX 1.0
 * and 1.1, strict or lenient), and Garmin TCX files: {@link
 * io.github.glandais.gpx.io.read.TcxFileReader} (Training Center Database v2, same conventions),
 * failing with {@link io.github.glandais.gpx.io.read.GPXParseException} (source, line, column).
 *
 * <pre>{@code
 * GPX gpx = new GPXFileReader().read(Path.of("ride.gpx"));
 * for (GPXPath path : gpx.getPaths()) {
 *     System.out.println(path.getName() + ": " + path.size() + " points, "
 *             + path.getTotalDistanceM() / 1000 + " km");
 * }
 * }</pre>
 */
package io.github.glandais.gpx.io.read;
