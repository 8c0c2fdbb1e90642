package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Instant;
import java.time.OffsetDateTime;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class IsoTimeParserTest {

    private static Instant parse(String s) {
        IsoTimeParser p = new IsoTimeParser();
        char[] c = s.toCharArray();
        assertTrue(p.parse(c, 0, c.length), s);
        return Instant.ofEpochSecond(p.epochSecond, p.nanos);
    }

    @ParameterizedTest
    @CsvSource({
        "2022-04-30T14:23:46Z, 2022-04-30T14:23:46Z",
        "2015-12-11T15:43:13.000+01:00, 2015-12-11T14:43:13Z",
        "2015-12-11T15:43:13.5-02:30, 2015-12-11T18:13:13.500Z",
        "1901-12-13T20:45:52.2073437Z, 1901-12-13T20:45:52.207343700Z",
        "2023-12-31T23:06:40.567Z, 2023-12-31T23:06:40.567Z",
        "1234-05-06T07:08:09.123Z, 1234-05-06T07:08:09.123Z",
        "4096-01-01T00:00:00Z, 4096-01-01T00:00:00Z",
        "2000-02-29T12:00:00z, 2000-02-29T12:00:00Z",
        "2009-05-19T04:00:30, 2009-05-19T04:00:30Z",
        "2020-01-01T00:00:00.123456789123Z, 2020-01-01T00:00:00.123456789Z",
        "'  2020-01-01T00:00:00Z\n', 2020-01-01T00:00:00Z",
        "+12020-01-01T00:00:00Z, +12020-01-01T00:00:00Z",
        "2020-06-30T24:00:00Z, 2020-07-01T00:00:00Z"
    })
    void parsesToUtc(String text, String expected) {
        assertEquals(Instant.parse(expected), parse(text));
    }

    @ParameterizedTest
    @ValueSource(
            strings = {
                "",
                "2020",
                "2020-13-01T00:00:00Z",
                "2021-02-29T00:00:00Z",
                "2020-01-01T25:00:00Z",
                "2020-01-01 00:00:00Z",
                "yesterday",
                "2020-01-01T00:00:00.Z",
                "2020-01-01T00:00:00+1",
                "2020-01-01T00:60:00Z"
            })
    void rejectsInvalidDates(String s) {
        IsoTimeParser p = new IsoTimeParser();
        assertFalse(p.parse(s.toCharArray(), 0, s.length()), s);
    }

    @Test
    void fastPathAgreesWithJavaTime() {
        SplittableRandom random = new SplittableRandom(7);
        for (int i = 0; i < 100_000; i++) {
            long s = random.nextLong(-5_000_000_000L, 10_000_000_000L);
            int ms = random.nextInt(1000);
            int offsetMin = random.nextInt(-14 * 60, 14 * 60 + 1);
            Instant instant = Instant.ofEpochSecond(s, ms * 1_000_000L);
            String text = OffsetDateTime.ofInstant(instant, java.time.ZoneOffset.ofTotalSeconds(offsetMin * 60))
                    .toString();
            assertEquals(instant, parse(text), text);
        }
    }

    /**
     * One parser read many times, as a reader does: the byte version remembers the last valid date,
     * so a sequence mixing the same date with other dates, other times and invalid texts must give
     * what a fresh parser gives on each text.
     */
    @Test
    void byteParserReusedAgreesWithFreshCharParser() {
        SplittableRandom random = new SplittableRandom(11);
        String[] fixed = {
            "2022-04-30T14:23:46Z",
            "2022-04-30T25:00:00Z",
            "2022-04-31T14:23:46Z",
            "2022-04-30T14:60:46Z",
            "2022-04-3xT14:23:46Z",
            "2022-04-30T24:00:00Z",
            "2022-04-30t14:23:46.5+02:00",
            "2021-02-29T00:00:00Z",
            "2020-02-29T00:00:00Z",
            "2022-04-30 14:23:46Z",
            "2022-04-30T14:23:4"
        };
        IsoTimeParser reused = new IsoTimeParser();
        for (int i = 0; i < 50_000; i++) {
            String text;
            if (random.nextInt(3) == 0) {
                text = fixed[random.nextInt(fixed.length)];
            } else {
                long s = 1_651_000_000L + random.nextLong(3 * 86_400L);
                text = Instant.ofEpochSecond(s).toString();
            }
            byte[] b = text.getBytes(java.nio.charset.StandardCharsets.ISO_8859_1);
            IsoTimeParser fresh = new IsoTimeParser();
            char[] c = text.toCharArray();
            boolean expected = fresh.parse(c, 0, c.length);
            assertEquals(expected, reused.parse(b, 0, b.length), text);
            if (expected) {
                assertEquals(fresh.epochSecond, reused.epochSecond, text);
                assertEquals(fresh.nanos, reused.nanos, text);
            }
        }
    }

    @Test
    void daysFromCivilMatchesEpochDays() {
        assertEquals(0, IsoTimeParser.daysFromCivil(1970, 1, 1));
        assertEquals(java.time.LocalDate.of(1600, 3, 1).toEpochDay(), IsoTimeParser.daysFromCivil(1600, 3, 1));
        assertEquals(java.time.LocalDate.of(2400, 2, 29).toEpochDay(), IsoTimeParser.daysFromCivil(2400, 2, 29));
    }
}
