/**
 * Wind for the aerodynamic model: a {@link io.github.glandais.gpx.virtual.power.aero.wind.Wind} is a
 * speed (m/s) and the direction it comes from (radians clockwise from north); {@link
 * io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone} and {@link
 * io.github.glandais.gpx.virtual.power.aero.wind.WindProviderConstant} provide it.
 *
 * <pre>{@code
 * WindProvider westerly = new WindProviderConstant(Wind.fromDegrees(5.0, 270)); // 5 m/s from the west
 * }</pre>
 */
package io.github.glandais.gpx.virtual.power.aero.wind;
