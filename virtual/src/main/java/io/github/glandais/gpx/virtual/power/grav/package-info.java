/**
 * Gravity: {@link io.github.glandais.gpx.virtual.power.grav.GravPowerProvider}, {@code
 * -sin(atan(grade))·m·g·v}.
 *
 * <pre>{@code
 * double w = GravPowerProvider.powerW(80, 0.08, 5); // about -312.8 W climbing 8 % at 18 km/h
 * }</pre>
 */
package io.github.glandais.gpx.virtual.power.grav;
