/**
 * Aerodynamic drag: {@link io.github.glandais.gpx.virtual.power.aero.AeroPowerProvider} ({@code
 * -k·v³} in still air, Isvan's model with wind), with the coefficient {@code k = Cd·A·ρ/2} from an
 * {@link io.github.glandais.gpx.virtual.power.aero.AeroProvider} such as {@link
 * io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant}. Wind providers are in {@code
 * aero.wind}.
 *
 * <pre>{@code
 * // 10 m/s into a 5 m/s headwind (wind from the north, riding north), k = 0.214 kg/m
 * double w = AeroPowerProvider.computePAirWithWind(0.214, 10, 0, 5, 0); // -481.5 W
 * }</pre>
 */
package io.github.glandais.gpx.virtual.power.aero;
