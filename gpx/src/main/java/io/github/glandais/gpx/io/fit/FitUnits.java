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
