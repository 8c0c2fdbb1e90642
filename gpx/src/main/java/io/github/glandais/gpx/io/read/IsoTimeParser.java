package io.github.glandais.gpx.io.read;

import java.time.DateTimeException;
import java.time.LocalDateTime;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;

/**
 * Parses ISO-8601 / XML Schema {@code dateTime} values into UTC epoch seconds and nanoseconds.
 *
 * <p>The common form {@code YYYY-MM-DDTHH:MM:SS[.f…](Z|±HH:MM)} is decoded by hand (no allocation);
 * {@code 24:00:00} is the end of the day; anything else (signed or 5-digit years, other shapes) falls back to {@code
 * java.time}. A value without a zone designator is taken as UTC, which is what GPX prescribes.
 * Fractional seconds are kept to the nanosecond. One instance per parse (not thread-safe).
 */
final class IsoTimeParser {

    /** Seconds since the epoch of the last successful parse. */
    long epochSecond;
    /** Nanoseconds of the last successful parse, in [0, 1e9). */
    int nanos;

    /**
     * @param c characters
     * @param off first index
     * @param len length
     * @return whether the trimmed range is a valid date-time; on success {@link #epochSecond} and
     *     {@link #nanos} are set
     */
    boolean parse(char[] c, int off, int len) {
        int i = off;
        int end = off + len;
        while (i < end && NumberParser.isXmlWhitespace(c[i])) {
            i++;
        }
        while (end > i && NumberParser.isXmlWhitespace(c[end - 1])) {
            end--;
        }
        if (i == end) {
            return false;
        }
        if (fast(c, i, end)) {
            return true;
        }
        return slow(new String(c, i, end - i));
    }

    private boolean fast(char[] c, int s, int end) {
        if (end - s < 19
                || c[s + 4] != '-'
                || c[s + 7] != '-'
                || (c[s + 10] != 'T' && c[s + 10] != 't')
                || c[s + 13] != ':'
                || c[s + 16] != ':') {
            return false;
        }
        int year = digits(c, s, 4);
        int month = digits(c, s + 5, 2);
        int day = digits(c, s + 8, 2);
        int hour = digits(c, s + 11, 2);
        int minute = digits(c, s + 14, 2);
        int second = digits(c, s + 17, 2);
        if (year < 0 || month < 1 || month > 12 || day < 1 || day > monthLength(year, month)) {
            return false;
        }
        if (hour < 0 || hour > 24 || minute < 0 || minute > 59 || second < 0 || second > 59) {
            return false;
        }
        boolean endOfDay = hour == 24;
        if (endOfDay && (minute != 0 || second != 0)) {
            return false;
        }
        int i = s + 19;
        int nano = 0;
        if (i < end && c[i] == '.') {
            i++;
            int digits = 0;
            int scale = 100_000_000;
            while (i < end && c[i] >= '0' && c[i] <= '9') {
                if (digits < 9) {
                    nano += (c[i] - '0') * scale;
                    scale /= 10;
                }
                digits++;
                i++;
            }
            if (digits == 0 || (endOfDay && nano != 0)) {
                return false;
            }
        }
        int offsetSeconds;
        if (i == end) {
            offsetSeconds = 0;
        } else if ((c[i] == 'Z' || c[i] == 'z') && i + 1 == end) {
            offsetSeconds = 0;
        } else if ((c[i] == '+' || c[i] == '-') && i + 6 == end && c[i + 3] == ':') {
            int oh = digits(c, i + 1, 2);
            int om = digits(c, i + 4, 2);
            if (oh < 0 || oh > 18 || om < 0 || om > 59) {
                return false;
            }
            offsetSeconds = (oh * 3600 + om * 60) * (c[i] == '-' ? -1 : 1);
        } else {
            return false;
        }
        long days = daysFromCivil(year, month, day);
        epochSecond = days * 86_400L + hour * 3600L + minute * 60L + second - offsetSeconds;
        nanos = nano;
        return true;
    }

    private boolean slow(String s) {
        for (int i = 0; i < s.length(); i++) {
            if (s.charAt(i) == '.' && (i + 1 == s.length() || s.charAt(i + 1) < '0' || s.charAt(i + 1) > '9')) {
                return false;
            }
        }
        try {
            OffsetDateTime odt = OffsetDateTime.parse(s, DateTimeFormatter.ISO_OFFSET_DATE_TIME);
            epochSecond = odt.toEpochSecond();
            nanos = odt.getNano();
            return true;
        } catch (DateTimeException e) {
            // try without an offset below
        }
        try {
            LocalDateTime ldt = LocalDateTime.parse(s, DateTimeFormatter.ISO_LOCAL_DATE_TIME);
            epochSecond = ldt.toEpochSecond(ZoneOffset.UTC);
            nanos = ldt.getNano();
            return true;
        } catch (DateTimeException e) {
            return false;
        }
    }

    /** @return the value of {@code n} decimal digits, or -1 if one is not a digit */
    private static int digits(char[] c, int off, int n) {
        int v = 0;
        for (int i = off; i < off + n; i++) {
            int d = c[i] - '0';
            if (d < 0 || d > 9) {
                return -1;
            }
            v = v * 10 + d;
        }
        return v;
    }

    private static int monthLength(int year, int month) {
        switch (month) {
            case 2:
                boolean leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
                return leap ? 29 : 28;
            case 4:
            case 6:
            case 9:
            case 11:
                return 30;
            default:
                return 31;
        }
    }

    /** Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's algorithm). */
    static long daysFromCivil(int year, int month, int day) {
        long y = month <= 2 ? year - 1 : year;
        long era = Math.floorDiv(y, 400);
        long yoe = y - era * 400;
        long doy = (153L * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
        long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
        return era * 146_097L + doe - 719_468L;
    }

    /**
     * As {@link #parse(char[], int, int)} on ASCII bytes (the same algorithm, so the same result).
     *
     * @param c bytes, ASCII only
     * @param off first index
     * @param len length
     * @return whether the trimmed range is a valid date-time; on success {@link #epochSecond} and
     *     {@link #nanos} are set
     */
    boolean parse(byte[] c, int off, int len) {
        int i = off;
        int end = off + len;
        while (i < end && NumberParser.isXmlWhitespace(c[i])) {
            i++;
        }
        while (end > i && NumberParser.isXmlWhitespace(c[end - 1])) {
            end--;
        }
        if (i == end) {
            return false;
        }
        if (fast(c, i, end)) {
            return true;
        }
        return slow(new String(c, i, end - i, java.nio.charset.StandardCharsets.ISO_8859_1));
    }

    private boolean fast(byte[] c, int s, int end) {
        if (end - s < 19
                || c[s + 4] != '-'
                || c[s + 7] != '-'
                || (c[s + 10] != 'T' && c[s + 10] != 't')
                || c[s + 13] != ':'
                || c[s + 16] != ':') {
            return false;
        }
        int year = digits(c, s, 4);
        int month = digits(c, s + 5, 2);
        int day = digits(c, s + 8, 2);
        int hour = digits(c, s + 11, 2);
        int minute = digits(c, s + 14, 2);
        int second = digits(c, s + 17, 2);
        if (year < 0 || month < 1 || month > 12 || day < 1 || day > monthLength(year, month)) {
            return false;
        }
        if (hour < 0 || hour > 24 || minute < 0 || minute > 59 || second < 0 || second > 59) {
            return false;
        }
        boolean endOfDay = hour == 24;
        if (endOfDay && (minute != 0 || second != 0)) {
            return false;
        }
        int i = s + 19;
        int nano = 0;
        if (i < end && c[i] == '.') {
            i++;
            int digits = 0;
            int scale = 100_000_000;
            while (i < end && c[i] >= '0' && c[i] <= '9') {
                if (digits < 9) {
                    nano += (c[i] - '0') * scale;
                    scale /= 10;
                }
                digits++;
                i++;
            }
            if (digits == 0 || (endOfDay && nano != 0)) {
                return false;
            }
        }
        int offsetSeconds;
        if (i == end) {
            offsetSeconds = 0;
        } else if ((c[i] == 'Z' || c[i] == 'z') && i + 1 == end) {
            offsetSeconds = 0;
        } else if ((c[i] == '+' || c[i] == '-') && i + 6 == end && c[i + 3] == ':') {
            int oh = digits(c, i + 1, 2);
            int om = digits(c, i + 4, 2);
            if (oh < 0 || oh > 18 || om < 0 || om > 59) {
                return false;
            }
            offsetSeconds = (oh * 3600 + om * 60) * (c[i] == '-' ? -1 : 1);
        } else {
            return false;
        }
        long days = daysFromCivil(year, month, day);
        epochSecond = days * 86_400L + hour * 3600L + minute * 60L + second - offsetSeconds;
        nanos = nano;
        return true;
    }

    private static int digits(byte[] c, int off, int n) {
        int v = 0;
        for (int i = off; i < off + n; i++) {
            int d = c[i] - '0';
            if (d < 0 || d > 9) {
                return -1;
            }
            v = v * 10 + d;
        }
        return v;
    }
}
