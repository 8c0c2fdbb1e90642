/**
 * The cyclist's own power, at the wheel (pedal power × drivetrain efficiency): {@link
 * io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant} (an optimal power with the
 * optimal-speed band), {@link
 * io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstantWithTiring}, {@link
 * io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData} (the recorded power), {@link
 * io.github.glandais.gpx.virtual.power.cyclist.PowerProviderByDistance} (a power curve), and {@link
 * io.github.glandais.gpx.virtual.power.cyclist.PowerProviderHarmonics} to add seeded harmonics to any of them.
 *
 * <pre>{@code
 * Course course = new Course(path, start, Cyclist.getDefault(), Bike.getDefault(),
 *         new PowerProviderConstant(250), new WindProviderNone(), new AeroProviderConstant());
 * }</pre>
 */
package io.github.glandais.gpx.virtual.power.cyclist;
