/**
 * The power balance of the virtual ride: {@link io.github.glandais.gpx.virtual.power.PowerProvider}
 * terms summed by {@link io.github.glandais.gpx.virtual.PowerComputer}. Resistances live in {@code
 * rolling} (wheel bearings, rolling resistance), {@code grav} (gravity) and {@code aero} (drag, with
 * the wind providers in {@code aero.wind}); the cyclist's own power in {@code cyclist}.
 *
 * <pre>{@code
 * PowerProvider rolling = new RollingResistancePowerProvider();
 * double w = rolling.getPowerW(course, point); // e.g. -31.4 W at 10 m/s on the flat
 * }</pre>
 */
package io.github.glandais.gpx.virtual.power;
