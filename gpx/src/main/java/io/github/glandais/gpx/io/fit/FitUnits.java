package io.github.glandais.gpx.io.fit;

/**
 * The one place where FIT units meet the model's units (STYLE 3): semicircles, FIT epoch seconds
 * and the raw ranges of the record fields. Pure functions, no SDK types.
 */
final class FitUnits {

    /** Seconds between the Unix epoch and the FIT epoch (1989-12-31T00:00:00Z). */
    static final long FIT_EPOCH_UNIX_S = 631_065_600L;

    /**
     * FIT {@code date_time} values below this are device-relative "system time" (seconds since the
     * device was switched on), not UTC (FIT protocol, {@code date_time} type; {@code DateTime.MIN}
     * in the SDK).
     */
    static final long MIN_UTC_FIT_S = 0x10000000L;

    /** The largest valid {@code date_time} (0xFFFFFFFF is the invalid value). */
    static final long MAX_FIT_S = 0xFFFFFFFEL;

    private static final double SEMICIRCLES_PER_DEGREE = 2147483648.0 / 180.0;

    /** {@code altitude}/{@code enhanced_altitude}: raw = (metres + 500) × 5. */
    static final double ALTITUDE_OFFSET_M = 500.0;

    static final double ALTITUDE_SCALE = 5.0;

    /** {@code distance}: raw = metres × 100. */
    static final double DISTANCE_SCALE = 100.0;

    /** {@code speed}/{@code enhanced_speed}: raw = m/s × 1000. */
    static final double SPEED_SCALE = 1000.0;

    /** The largest speed a 16-bit {@code speed}/{@code avg_speed}/{@code max_speed} holds, m/s. */
    static final double MAX_SPEED16_MS = 0xFFFE / SPEED_SCALE;

    /** Largest {@code intensity_factor} FIT holds (uint16, scale 1000). */
    static final double MAX_INTENSITY_FACTOR = 0xFFFE / 1000.0;

    /** Largest {@code training_stress_score} FIT holds (uint16, scale 10). */
    static final double MAX_TRAINING_STRESS_SCORE = 0xFFFE / 10.0;

    /** The longest {@code total_elapsed_time}/{@code total_timer_time} (uint32, ms): about 49.7 days, seconds. */
    static final double MAX_DURATION_S = 0xFFFFFFFEL / 1000.0;

    /** Largest valid raw values of the unsigned types (the next value is FIT's invalid marker). */
    static final long UINT8_MAX = 0xFE;

    static final long UINT16_MAX = 0xFFFE;

    static final long UINT32_MAX = 0xFFFFFFFEL;

    /**
     * kcal burnt per kJ of mechanical work at the pedals: 1 / (4.184 kJ/kcal × 0.24), a gross
     * efficiency of 24 % (the usual cycling figure; it makes "1 kJ ≈ 1 kcal").
     */
    static final double KCAL_PER_KJ_OF_WORK = 1.0 / (4.184 * 0.24);

    private FitUnits() {}

    /**
     * @param semicircles a FIT position, semicircles (2^31 semicircles = 180°)
     * @return degrees
     */
    static double semicirclesToDeg(int semicircles) {
        return semicircles / SEMICIRCLES_PER_DEGREE;
    }

    /**
     * Rounds to the nearest semicircle (about 8.4e-8°, so at most 4.2e-8° of error), clamped to the
     * sint32 range (+180° is written as the largest semicircle value, 0x7FFFFFFE, 0x7FFFFFFF being
     * FIT's invalid marker).
     *
     * @param deg degrees, finite
     * @return semicircles
     */
    static int degToSemicircles(double deg) {
        long s = Math.round(deg * SEMICIRCLES_PER_DEGREE);
        return (int) Math.max(-0x7FFFFFFFL, Math.min(0x7FFFFFFEL, s));
    }

    /**
     * @param fitSeconds a UTC FIT timestamp (seconds since 1989-12-31T00:00:00Z)
     * @return seconds since the Unix epoch
     */
    static double fitToUnixSeconds(long fitSeconds) {
        return fitSeconds + FIT_EPOCH_UNIX_S;
    }

    /**
     * Rounds a model time to the whole FIT second (FIT record timestamps are whole seconds): the
     * nearest second, halves rounded up.
     *
     * @param unixSeconds seconds since the Unix epoch, finite
     * @return FIT seconds, possibly outside the representable range (check with {@link
     *     #isRepresentable(long)})
     */
    static long unixToFitSeconds(double unixSeconds) {
        return (long) Math.floor(unixSeconds + 0.5) - FIT_EPOCH_UNIX_S;
    }

    /** @return whether a FIT timestamp is a UTC value a FIT reader will take as UTC */
    static boolean isRepresentable(long fitSeconds) {
        return fitSeconds >= MIN_UTC_FIT_S && fitSeconds <= MAX_FIT_S;
    }

    /** @return raw {@code enhanced_altitude} (uint32) for metres, clamped to [-500 m, the field's max] */
    static long altitudeRaw32(double m) {
        return clampRound((m + ALTITUDE_OFFSET_M) * ALTITUDE_SCALE, 0, UINT32_MAX);
    }

    /** @return raw {@code altitude} (uint16) for metres, clamped to [-500, 12 607] m */
    static int altitudeRaw16(double m) {
        return (int) clampRound((m + ALTITUDE_OFFSET_M) * ALTITUDE_SCALE, 0, UINT16_MAX);
    }

    /** @return raw {@code distance} (uint32) for metres */
    static long distanceRaw(double m) {
        return clampRound(m * DISTANCE_SCALE, 0, UINT32_MAX);
    }

    /** @return raw {@code enhanced_speed} (uint32) for m/s */
    static long speedRaw32(double ms) {
        return clampRound(ms * SPEED_SCALE, 0, UINT32_MAX);
    }

    /** @return raw {@code speed} (uint16) for m/s, clamped to 65.534 m/s */
    static int speedRaw16(double ms) {
        return (int) clampRound(ms * SPEED_SCALE, 0, UINT16_MAX);
    }

    /** @return a uint8 value (heart rate, cadence), rounded and clamped to [0, 254] */
    static short uint8(double v) {
        return (short) clampRound(v, 0, UINT8_MAX);
    }

    /** @return a uint16 value (power, ascent), rounded and clamped to [0, 65 534] */
    static int uint16(double v) {
        return (int) clampRound(v, 0, UINT16_MAX);
    }

    /** @return a sint8 value (temperature), rounded and clamped to [-127, 127] */
    static byte sint8(double v) {
        return (byte) clampRound(v, -127, 127);
    }

    /**
     * @param kj mechanical work, kJ, or NaN
     * @return the energy burnt, kcal ({@link #KCAL_PER_KJ_OF_WORK}), NaN for NaN
     */
    static double workKjToKcal(double kj) {
        return kj * KCAL_PER_KJ_OF_WORK;
    }

    /**
     * Rounds and clamps a value into an unsigned/signed integer range.
     *
     * @param value finite value
     * @param min smallest valid raw value
     * @param max largest valid raw value (the type's invalid marker excluded)
     * @return the clamped, rounded value
     */
    static long clampRound(double value, long min, long max) {
        long v = Math.round(value);
        return Math.max(min, Math.min(max, v));
    }
}
