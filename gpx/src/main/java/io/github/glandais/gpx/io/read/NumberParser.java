package io.github.glandais.gpx.io.read;

/**
 * Parses XML Schema decimal/double lexical forms ({@code [+-]?(d+(.d*)?|.d+)([eE][+-]?d+)?},
 * surrounding XML whitespace allowed) from a character range without allocating in the common
 * case.
 *
 * <p>Plain decimals whose digits fit in 2<sup>53</sup> with at most 22 fractional digits are
 * converted as {@code mantissa / 10^k}: both operands are exact doubles, so the single IEEE division
 * gives the correctly rounded result, identical to {@link Double#parseDouble}. Other valid inputs
 * (exponents, long mantissas) go to {@link Double#parseDouble} after the grammar check, so Java-only
 * forms such as {@code "1d"}, {@code "0x1p3"}, {@code "NaN"} or {@code "Infinity"} are rejected.
 */
final class NumberParser {

    private static final double[] POW10 = {
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
        1e20, 1e21, 1e22
    };
    private static final long MAX_EXACT = 1L << 53;
    /** Mantissas are accumulated while below this bound (no long overflow). */
    private static final long ACCUMULATE_LIMIT = 100_000_000_000_000_000L;

    /** Returned for text that is not a number (a valid number is never NaN). */
    static final double INVALID = Double.NaN;

    private NumberParser() {}

    /**
     * The value of a plain decimal already split by the caller, as {@link #parse(byte[], int, int)}
     * computes it: {@code [-]digits[.digits]} with at most 15 digits in all (so the mantissa is exact).
     *
     * @param mantissa the digits without the point, as an integer
     * @param fracDigits how many of them follow the point, in [0, 15]
     * @param negative whether a minus sign precedes them
     * @return the value, bit for bit the one {@link #parse(byte[], int, int)} returns for that text
     */
    static double plainDecimal(long mantissa, int fracDigits, boolean negative) {
        double v = fracDigits == 0 ? (double) mantissa : mantissa / POW10[fracDigits];
        return negative ? -v : v;
    }

    /** @return whether {@code c} is XML whitespace (space, tab, CR, LF) */
    static boolean isXmlWhitespace(int c) {
        return c == ' ' || c == '\n' || c == '\r' || c == '\t';
    }

    /**
     * @param c bytes
     * @param off first index
     * @param len number of bytes
     * @return whether the range is empty or XML whitespace only
     */
    static boolean isBlank(byte[] c, int off, int len) {
        for (int i = off; i < off + len; i++) {
            if (!isXmlWhitespace(c[i])) {
                return false;
            }
        }
        return true;
    }

    /**
     * @param c characters
     * @param off first index
     * @param len number of characters
     * @return whether the range is empty or XML whitespace only
     */
    static boolean isBlank(char[] c, int off, int len) {
        for (int i = off; i < off + len; i++) {
            if (!isXmlWhitespace(c[i])) {
                return false;
            }
        }
        return true;
    }

    /**
     * @param c characters
     * @param off first index
     * @param len number of characters
     * @return the value, or {@link #INVALID} (NaN) when the trimmed range is not a decimal number
     */
    static double parse(char[] c, int off, int len) {
        int i = off;
        int end = off + len;
        while (i < end && isXmlWhitespace(c[i])) {
            i++;
        }
        while (end > i && isXmlWhitespace(c[end - 1])) {
            end--;
        }
        if (i == end) {
            return INVALID;
        }
        int start = i;
        boolean negative = false;
        if (c[i] == '-' || c[i] == '+') {
            negative = c[i] == '-';
            i++;
        }
        long mantissa = 0;
        boolean exact = true;
        int intDigits = 0;
        while (i < end && c[i] >= '0' && c[i] <= '9') {
            if (mantissa < ACCUMULATE_LIMIT) {
                mantissa = mantissa * 10 + (c[i] - '0');
            } else {
                exact = false;
            }
            intDigits++;
            i++;
        }
        int fracDigits = 0;
        int fracSeen = 0;
        if (i < end && c[i] == '.') {
            i++;
            while (i < end && c[i] >= '0' && c[i] <= '9') {
                if (mantissa < ACCUMULATE_LIMIT) {
                    mantissa = mantissa * 10 + (c[i] - '0');
                    fracDigits++;
                } else if (c[i] != '0') {
                    // a significant digit that does not fit: let the JDK round it
                    exact = false;
                }
                fracSeen++;
                i++;
            }
        }
        if (intDigits == 0 && fracSeen == 0) {
            return INVALID;
        }
        if (i < end && (c[i] == 'e' || c[i] == 'E')) {
            i++;
            if (i < end && (c[i] == '-' || c[i] == '+')) {
                i++;
            }
            int expDigits = 0;
            while (i < end && c[i] >= '0' && c[i] <= '9') {
                expDigits++;
                i++;
            }
            if (expDigits == 0 || i != end) {
                return INVALID;
            }
            return slow(c, start, end);
        }
        if (i != end) {
            return INVALID;
        }
        if (!exact || mantissa >= MAX_EXACT || fracDigits >= POW10.length) {
            return slow(c, start, end);
        }
        double v = fracDigits == 0 ? (double) mantissa : mantissa / POW10[fracDigits];
        return negative ? -v : v;
    }

    /**
     * @param s a string
     * @return the value, or {@link #INVALID} (NaN) when the trimmed string is not a decimal number
     */
    static double parse(String s) {
        char[] c = s.toCharArray();
        return parse(c, 0, c.length);
    }

    private static double slow(char[] c, int start, int end) {
        // the grammar was checked: Double.parseDouble accepts every such string
        return Double.parseDouble(new String(c, start, end - start));
    }

    /**
     * As {@link #parse(char[], int, int)} on ASCII bytes (the same algorithm, so the same value).
     *
     * @param c bytes
     * @param off first index
     * @param len number of bytes
     * @return the value, or {@link #INVALID} (NaN) when the trimmed range is not a decimal number
     */
    static double parse(byte[] c, int off, int len) {
        int i = off;
        int end = off + len;
        while (i < end && isXmlWhitespace(c[i])) {
            i++;
        }
        while (end > i && isXmlWhitespace(c[end - 1])) {
            end--;
        }
        if (i == end) {
            return INVALID;
        }
        int start = i;
        boolean negative = false;
        if (c[i] == '-' || c[i] == '+') {
            negative = c[i] == '-';
            i++;
        }
        long mantissa = 0;
        boolean exact = true;
        int intDigits = 0;
        while (i < end && c[i] >= '0' && c[i] <= '9') {
            if (mantissa < ACCUMULATE_LIMIT) {
                mantissa = mantissa * 10 + (c[i] - '0');
            } else {
                exact = false;
            }
            intDigits++;
            i++;
        }
        int fracDigits = 0;
        int fracSeen = 0;
        if (i < end && c[i] == '.') {
            i++;
            while (i < end && c[i] >= '0' && c[i] <= '9') {
                if (mantissa < ACCUMULATE_LIMIT) {
                    mantissa = mantissa * 10 + (c[i] - '0');
                    fracDigits++;
                } else if (c[i] != '0') {
                    // a significant digit that does not fit: let the JDK round it
                    exact = false;
                }
                fracSeen++;
                i++;
            }
        }
        if (intDigits == 0 && fracSeen == 0) {
            return INVALID;
        }
        if (i < end && (c[i] == 'e' || c[i] == 'E')) {
            i++;
            if (i < end && (c[i] == '-' || c[i] == '+')) {
                i++;
            }
            int expDigits = 0;
            while (i < end && c[i] >= '0' && c[i] <= '9') {
                expDigits++;
                i++;
            }
            if (expDigits == 0 || i != end) {
                return INVALID;
            }
            return slow(c, start, end);
        }
        if (i != end) {
            return INVALID;
        }
        if (!exact || mantissa >= MAX_EXACT || fracDigits >= POW10.length) {
            return slow(c, start, end);
        }
        double v = fracDigits == 0 ? (double) mantissa : mantissa / POW10[fracDigits];
        return negative ? -v : v;
    }

    private static double slow(byte[] c, int start, int end) {
        // the grammar was checked: Double.parseDouble accepts every such string
        return Double.parseDouble(new String(c, start, end - start, java.nio.charset.StandardCharsets.ISO_8859_1));
    }
}
