/**
 * FIT files: {@link io.github.glandais.gpx.io.fit.FitFileReader} reads activity and course files
 * into a {@link io.github.glandais.gpx.data.GPX}; {@link io.github.glandais.gpx.io.fit.FitFileWriter}
 * writes one {@link io.github.glandais.gpx.data.GPXPath} as a {@link
 * io.github.glandais.gpx.io.fit.FitFileType#COURSE} or an {@link
 * io.github.glandais.gpx.io.fit.FitFileType#ACTIVITY} that Garmin Connect and Strava import.
 *
 * <pre>{@code
 * GPX gpx = new FitFileReader().read(Path.of("ride.fit"));
 * GPXPath ride = gpx.getPaths().get(0);
 * new FitFileWriter().writeActivity(ride, Path.of("copy.fit"));
 * new FitFileWriter().writeCourse(ride, Path.of("course.fit"));
 * }</pre>
 *
 * <p>This is the only package that uses the Garmin FIT SDK ({@code com.garmin.fit}); its units
 * (semicircles, FIT epoch seconds, scaled integers) are converted here, once, to the model's
 * (degrees, Unix seconds, metres, m/s). Unreadable input raises {@link
 * io.github.glandais.gpx.io.fit.FitFormatException} with the byte offset; a path that cannot be
 * written raises {@link IllegalArgumentException}.
 */
package io.github.glandais.gpx.io.fit;
