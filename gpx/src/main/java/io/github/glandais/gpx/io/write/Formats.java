package io.github.glandais.gpx.io.write;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.nio.charset.StandardCharsets;
import java.time.Instant;
import java.time.temporal.ChronoUnit;

/**
 * Locale-independent number and time formatting straight into ASCII bytes: plain decimals (never an
 * exponent, never a decimal comma, no {@code "-0"}) and ISO-8601 UTC times with milliseconds when
 * present. The fast paths allocate nothing; values outside them fall back to {@link BigDecimal}
 * and {@link Instant}.
 */
final class Formats {

    /** Room the fast paths may use, in bytes. */
    static final int MAX_FAST_LENGTH = 40;

    private static final long[] POW10 = {
        1L, 10L, 100L, 1_000L, 10_000L, 100_000L, 1_000_000L, 10_000_000L, 100_000_000L, 1_000_000_000L, 10_000_000_000L
    };
    private static final double[] POW10D = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10};
    private static final double FAST_LIMIT = 4e15;

    private Formats() {}

    /**
     * Writes {@code v} rounded half away from zero to {@code decimals} decimals.
     *
     * @param out the buffer, with at least {@link #MAX_FAST_LENGTH} bytes free from {@code pos}
     * @param pos where to write
     * @param v a finite value
     * @param decimals 0 to 10
     * @param stripZeros whether to drop trailing fractional zeros (and a then useless point)
     * @return the position after the number, or -1 when {@code v} is too large for the fast path
     *     (use {@link #slowDecimal})
     */
    static int decimal(byte[] out, int pos, double v, int decimals, boolean stripZeros) {
        double scaled = v * POW10D[decimals];
        if (!(Math.abs(scaled) < FAST_LIMIT)) {
            return -1;
        }
        // half away from zero, like BigDecimal's HALF_UP in the slow path
        long m = Math.round(Math.abs(scaled));
        if (m != 0 && scaled < 0) {
            out[pos++] = '-';
        }
        long unit = POW10[decimals];
        long ip = m / unit;
        long fp = m - ip * unit;
        pos = positive(out, pos, ip);
        if (decimals > 0) {
            int digits = decimals;
            if (stripZeros) {
                while (digits > 0 && fp % 10 == 0) {
                    fp /= 10;
                    digits--;
                }
            }
            if (digits > 0) {
                out[pos++] = '.';
                for (int i = digits - 1; i >= 0; i--) {
                    out[pos + i] = (byte) ('0' + fp % 10);
                    fp /= 10;
                }
                pos += digits;
            }
        }
        return pos;
    }

    /**
     * @param v a finite value
     * @param decimals 0 to 10
     * @param stripZeros as {@link #decimal(byte[], int, double, int, boolean)}
     * @return the plain decimal text of any finite value
     */
    static String slowDecimal(double v, int decimals, boolean stripZeros) {
        BigDecimal b = new BigDecimal(v).setScale(decimals, RoundingMode.HALF_UP);
        if (stripZeros) {
            b = b.stripTrailingZeros();
            if (b.scale() < 0) {
                b = b.setScale(0, RoundingMode.UNNECESSARY);
            }
        }
        String s = b.toPlainString();
        return s.startsWith("-") && b.signum() == 0 ? s.substring(1) : s;
    }

    /**
     * @param v a finite value
     * @param decimals 0 to 10
     * @param stripZeros whether to drop trailing fractional zeros
     * @return the plain decimal text, {@code Locale.ROOT} style
     */
    static String decimal(double v, int decimals, boolean stripZeros) {
        byte[] b = new byte[MAX_FAST_LENGTH];
        int n = decimal(b, 0, v, decimals, stripZeros);
        return n < 0 ? slowDecimal(v, decimals, stripZeros) : new String(b, 0, n, StandardCharsets.ISO_8859_1);
    }

    /**
     * @param v a finite value
     * @return the shortest plain decimal text that reads back as exactly {@code v} (whole numbers
     *     without a point)
     */
    static String shortest(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return Long.toString((long) v);
        }
        String s = Double.toString(v);
        if (s.indexOf('E') >= 0) {
            s = new BigDecimal(s).stripTrailingZeros().toPlainString();
        }
        return s;
    }

    /** Writes a non-negative long. */
    static int positive(byte[] out, int pos, long v) {
        if (v < 10) {
            out[pos] = (byte) ('0' + v);
            return pos + 1;
        }
        int digits = 1;
        for (long t = v / 10; t > 0; t /= 10) {
            digits++;
        }
        for (int i = pos + digits - 1; i >= pos; i--) {
            out[i] = (byte) ('0' + v % 10);
            v /= 10;
        }
        return pos + digits;
    }

    /**
     * Writes an ISO-8601 UTC time {@code YYYY-MM-DDTHH:MM:SS[.mmm]Z}, rounded to the millisecond,
     * the fraction only when it is not zero.
     *
     * @param out the buffer, with at least {@link #MAX_FAST_LENGTH} bytes free from {@code pos}
     * @param pos where to write
     * @param epochSeconds finite seconds since the epoch
     * @return the position after the time, or -1 for years outside 0000–9999 (use {@link
     *     #slowTime})
     */
    static int time(byte[] out, int pos, double epochSeconds) {
        double msD = epochSeconds * 1000.0;
        if (!(Math.abs(msD) < 2.5e14)) {
            return -1;
        }
        long ms = Math.round(msD);
        long secs = Math.floorDiv(ms, 1000L);
        int millis = (int) Math.floorMod(ms, 1000L);
        long days = Math.floorDiv(secs, 86_400L);
        int sod = (int) Math.floorMod(secs, 86_400L);
        // civil from days (H. Hinnant)
        long z = days + 719_468L;
        long era = Math.floorDiv(z, 146_097L);
        long doe = z - era * 146_097L;
        long yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
        long y = yoe + era * 400;
        long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
        long mp = (5 * doy + 2) / 153;
        int d = (int) (doy - (153 * mp + 2) / 5 + 1);
        int m = (int) (mp < 10 ? mp + 3 : mp - 9);
        if (m <= 2) {
            y++;
        }
        if (y < 0 || y > 9999) {
            return -1;
        }
        pos = two(out, two(out, pos, (int) (y / 100)), (int) (y % 100));
        out[pos++] = '-';
        pos = two(out, pos, m);
        out[pos++] = '-';
        pos = two(out, pos, d);
        out[pos++] = 'T';
        pos = two(out, pos, sod / 3600);
        out[pos++] = ':';
        pos = two(out, pos, sod / 60 % 60);
        out[pos++] = ':';
        pos = two(out, pos, sod % 60);
        if (millis != 0) {
            out[pos++] = '.';
            out[pos++] = (byte) ('0' + millis / 100);
            out[pos++] = (byte) ('0' + millis / 10 % 10);
            out[pos++] = (byte) ('0' + millis % 10);
        }
        out[pos++] = 'Z';
        return pos;
    }

    /**
     * @param epochSeconds finite seconds since the epoch
     * @return the ISO-8601 UTC text of any representable time, to the millisecond
     */
    static String slowTime(double epochSeconds) {
        long ms = Math.round(epochSeconds * 1000.0);
        return Instant.ofEpochMilli(ms).truncatedTo(ChronoUnit.MILLIS).toString();
    }

    /**
     * @param epochSeconds finite seconds since the epoch
     * @return the ISO-8601 UTC text, milliseconds when not zero
     */
    static String time(double epochSeconds) {
        byte[] b = new byte[MAX_FAST_LENGTH];
        int n = time(b, 0, epochSeconds);
        return n < 0 ? slowTime(epochSeconds) : new String(b, 0, n, StandardCharsets.ISO_8859_1);
    }

    private static int two(byte[] out, int pos, int v) {
        out[pos] = (byte) ('0' + v / 10);
        out[pos + 1] = (byte) ('0' + v % 10);
        return pos + 2;
    }
}
