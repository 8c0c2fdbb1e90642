/**
 * Writing paths: {@link io.github.glandais.gpx.io.write.GPXFileWriter} (schema-valid GPX 1.1 with
 * Garmin extensions, or Strava's bare {@code <power>} via {@link
 * io.github.glandais.gpx.io.write.PowerEncoding}), {@link io.github.glandais.gpx.io.write.PathJsonWriter}
 * and {@link io.github.glandais.gpx.io.write.PathCsvWriter}. File writes are atomic (temporary file
 * in the same folder, then moved).
 *
 * <pre>{@code
 * GPX gpx = new GPXFileReader().read(Path.of("ride.gpx"));
 * new GPXFileWriter(PowerEncoding.STRAVA_POWER).write(gpx, Path.of("strava.gpx"));
 * new PathCsvWriter(';').write(gpx.getPaths().get(0), Path.of("ride.csv"));
 * new PathJsonWriter().write(gpx.getPaths().get(0), Path.of("ride.json"));
 * }</pre>
 */
package io.github.glandais.gpx.io.write;
