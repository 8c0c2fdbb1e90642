/**
 * Losses at the wheels: {@link io.github.glandais.gpx.virtual.power.rolling.WheelBearingsPowerProvider}
 * ({@code -v(91 + 8.7v)/1000}) and {@link
 * io.github.glandais.gpx.virtual.power.rolling.RollingResistancePowerProvider} ({@code
 * -cos(atan(grade))·m·g·v·Crr}).
 *
 * <pre>{@code
 * double w = RollingResistancePowerProvider.powerW(80, 0.004, 0.0, 10); // -31.36 W
 * }</pre>
 */
package io.github.glandais.gpx.virtual.power.rolling;
