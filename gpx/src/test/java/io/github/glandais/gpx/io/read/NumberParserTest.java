package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class NumberParserTest {

    @ParameterizedTest
    @ValueSource(
            strings = {
                "0",
                "-0",
                "1",
                "+1",
                "48.8788889100",
                "-117.1572408",
                "188.2",
                ".5",
                "5.",
                "-.25",
                "0.000475423",
                "-0.000000000",
                "147573952589676412928.000000",
                "-37050536.000000000",
                "1e3",
                "1.5E-4",
                "-3.1E-4",
                "123456789012345678901234567890",
                "0.1234567890123456789012345",
                "4325376.000000",
                "9007199254740993",
                "  42.5\n",
                "\t-1\r\n",
                "1.7976931348623157E308"
            })
    void agreesWithTheJdkOnValidDecimals(String s) {
        assertEquals(Double.parseDouble(s.strip()), NumberParser.parse(s), s);
    }

    @ParameterizedTest
    @ValueSource(
            strings = {
                "",
                " ",
                "16.dfd",
                "abc",
                ".",
                "-",
                "+",
                "1..2",
                "1.2.3",
                "1e",
                "1e+",
                "NaN",
                "Infinity",
                "-Infinity",
                "1d",
                "2f",
                "0x1p3",
                "1,5",
                "1 2",
                "--1",
                "1e5x",
                "e5"
            })
    void rejectsWhatIsNotAnXmlDecimal(String s) {
        assertTrue(Double.isNaN(NumberParser.parse(s)), s);
    }

    @Test
    void randomCoordinatesAreCorrectlyRounded() {
        SplittableRandom random = new SplittableRandom(42);
        for (int i = 0; i < 200_000; i++) {
            double v = (random.nextDouble() - 0.5) * 360;
            int decimals = random.nextInt(0, 16);
            String s = new java.math.BigDecimal(v)
                    .setScale(decimals, java.math.RoundingMode.HALF_EVEN)
                    .toPlainString();
            assertEquals(Double.parseDouble(s), NumberParser.parse(s), s);
        }
    }

    @Test
    void rangeOverloadParsesInsideABuffer() {
        char[] c = "xx12.5yy".toCharArray();
        assertEquals(12.5, NumberParser.parse(c, 2, 4));
        assertTrue(NumberParser.isBlank(" \n\t\r".toCharArray(), 0, 4));
        assertFalse(NumberParser.isBlank(" a".toCharArray(), 0, 2));
    }
}
