package io.github.glandais.gpx.io.write;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.time.Instant;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class FormatsTest {

    @ParameterizedTest
    @CsvSource({
        "0, 7, false, 0.0000000",
        "-0.0, 1, false, 0.0",
        "-0.00000001, 7, false, 0.0000000",
        "-3.1E-4, 7, false, -0.0003100",
        "-3.1E-4, 1, false, 0.0",
        "1.0E-5, 3, true, 0",
        "-3.25, 1, false, -3.3",
        "3.25, 1, false, 3.3",
        "2.5, 0, false, 3",
        "-117.1572408, 7, false, -117.1572408",
        "188.2, 1, false, 188.2",
        "21.50, 2, true, 21.5",
        "20.0, 2, true, 20",
        "123456789.0004, 3, true, 123456789",
        "147573952589676412928.0, 1, false, 147573952589676412928.0",
    })
    void plainDecimals(double v, int decimals, boolean strip, String expected) {
        assertEquals(expected, Formats.decimal(v, decimals, strip));
    }

    @Test
    void hugeValuesUseTheSlowPlainPath() {
        assertEquals(new BigDecimal(-1e300).toPlainString(), Formats.decimal(-1e300, 0, true));
        assertEquals("100000000000000000.0", Formats.decimal(1e17, 1, false));
        assertEquals("100000000000000000", Formats.decimal(1e17, 3, true));
    }

    @Test
    void fastPathAgreesWithBigDecimalHalfUp() {
        SplittableRandom random = new SplittableRandom(3);
        for (int i = 0; i < 100_000; i++) {
            double v = (random.nextDouble() - 0.5) * 400;
            // values exactly representable with 7 decimals, as read from files
            double read = new BigDecimal(v)
                    .setScale(random.nextInt(0, 8), RoundingMode.HALF_EVEN)
                    .doubleValue();
            String expected = new BigDecimal(Double.toString(read))
                    .setScale(7, RoundingMode.HALF_UP)
                    .toPlainString();
            if (expected.startsWith("-") && new BigDecimal(expected).signum() == 0) {
                expected = expected.substring(1);
            }
            assertEquals(expected, Formats.decimal(read, 7, false), Double.toString(read));
        }
    }

    @ParameterizedTest
    @CsvSource({
        "0, 1970-01-01T00:00:00Z",
        "1716018600, 2024-05-18T07:50:00Z",
        "1716018600.25, 2024-05-18T07:50:00.250Z",
        "1716018600.0004, 2024-05-18T07:50:00Z",
        "1716018600.9996, 2024-05-18T07:50:01Z",
        "-2147483647.7926563, 1901-12-13T20:45:52.207Z",
        "-23225875200, 1234-01-01T00:00:00Z",
        "253402300799.999, 9999-12-31T23:59:59.999Z",
        "253402300800, +10000-01-01T00:00:00Z",
        "-62167219200.5, -0001-12-31T23:59:59.500Z",
    })
    void isoTimes(double epochSeconds, String expected) {
        assertEquals(expected, Formats.time(epochSeconds));
    }

    @Test
    void timeFastPathAgreesWithInstant() {
        SplittableRandom random = new SplittableRandom(5);
        for (int i = 0; i < 100_000; i++) {
            long ms = random.nextLong(-60_000_000_000_000L, 250_000_000_000_000L);
            double t = Math.floorDiv(ms, 1000L) + Math.floorMod(ms, 1000L) / 1000.0;
            assertEquals(Instant.ofEpochMilli(ms).toString(), Formats.time(t), Long.toString(ms));
        }
    }

    @ParameterizedTest
    @CsvSource({
        "20, 20",
        "20.7000007629395, 20.7000007629395",
        "-3.5, -3.5",
        "1.0E-5, 0.00001",
        "1.0E21, 1000000000000000000000"
    })
    void shortestReadsBackExactly(double v, String expected) {
        assertEquals(expected, Formats.shortest(v));
        assertEquals(v, Double.parseDouble(expected));
    }
}
