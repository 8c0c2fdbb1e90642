/**
 * The virtual cyclist: a {@link io.github.glandais.gpx.virtual.Course} (path, start time, {@link
 * io.github.glandais.gpx.virtual.Cyclist}, {@link io.github.glandais.gpx.virtual.Bike}, power, wind
 * and aerodynamic providers), the physics of {@link io.github.glandais.gpx.virtual.PowerComputer},
 * the cornering and braking limits of {@link io.github.glandais.gpx.virtual.MaxSpeedComputer}, the
 * second-by-second ride of {@link io.github.glandais.gpx.virtual.VirtualizeService} and the
 * seven-step {@link io.github.glandais.gpx.virtual.GPXEnhancer} pipeline. Units: SI (kg, m, s, W,
 * m/s), angles in radians unless a name says {@code Deg}.
 *
 * <pre>{@code
 * GPX gpx = new GPXFileReader().read(Path.of("route.gpx"));
 * GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
 * enhancer.virtualize(gpx, Instant.parse("2025-07-14T08:00:00Z"), Course::getDefault, false);
 * RideSummary summary = RideSummary.of(gpx.getPaths().get(0)); // time, speed, power…
 * }</pre>
 */
package io.github.glandais.gpx.virtual;
