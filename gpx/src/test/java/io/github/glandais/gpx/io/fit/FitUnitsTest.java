package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Instant;
import java.util.Random;
import org.junit.jupiter.api.Test;

class FitUnitsTest {

    @Test
    void semicirclesRoundTripWithinHalfASemicircle() {
        double half = 90.0 / 2147483648.0; // 180° / 2^31 / 2 ≈ 4.19e-8°
        Random random = new Random(1);
        double worst = 0;
        for (int i = 0; i < 100_000; i++) {
            double deg = -180 + 360 * random.nextDouble();
            double back = FitUnits.semicirclesToDeg(FitUnits.degToSemicircles(deg));
            worst = Math.max(worst, Math.abs(back - deg));
        }
        assertTrue(worst <= half + 1e-15, "worst " + worst);
        assertTrue(worst < 1e-7);
        assertEquals(0, FitUnits.degToSemicircles(0));
        assertEquals(1 << 30, FitUnits.degToSemicircles(90));
        assertEquals(-(1 << 30), FitUnits.degToSemicircles(-90));
        assertEquals(0x7FFFFFFE, FitUnits.degToSemicircles(180), "+180° clamped below the invalid marker");
        assertEquals(-0x7FFFFFFF, FitUnits.degToSemicircles(-180));
    }

    @Test
    void fitEpochIs19891231() {
        assertEquals(Instant.parse("1989-12-31T00:00:00Z").getEpochSecond(), FitUnits.FIT_EPOCH_UNIX_S);
        assertEquals(FitUnits.FIT_EPOCH_UNIX_S + 1000.0, FitUnits.fitToUnixSeconds(1000));
        double unix = Instant.parse("2024-05-01T08:00:00Z").getEpochSecond();
        assertEquals((long) unix - FitUnits.FIT_EPOCH_UNIX_S, FitUnits.unixToFitSeconds(unix + 0.4));
        assertEquals((long) unix - FitUnits.FIT_EPOCH_UNIX_S + 1, FitUnits.unixToFitSeconds(unix + 0.5));
        assertTrue(FitUnits.isRepresentable(FitUnits.unixToFitSeconds(unix)));
        // 0x10000000 s after the FIT epoch: earlier FIT times are read as device-relative
        long first = Instant.parse("1998-07-03T21:24:16Z").getEpochSecond();
        assertFalse(FitUnits.isRepresentable(FitUnits.unixToFitSeconds(first - 1)));
        assertTrue(FitUnits.isRepresentable(FitUnits.unixToFitSeconds(first)));
        long last = Instant.parse("2126-02-06T06:28:14Z").getEpochSecond();
        assertTrue(FitUnits.isRepresentable(FitUnits.unixToFitSeconds(last)));
        assertFalse(FitUnits.isRepresentable(FitUnits.unixToFitSeconds(last + 1)));
    }

    @Test
    void clampRoundStaysInTheFieldRange() {
        assertEquals(0, FitUnits.clampRound(-3.2, 0, 254));
        assertEquals(254, FitUnits.clampRound(300, 0, 254));
        assertEquals(100, FitUnits.clampRound(99.5, 0, 254));
        assertEquals(-127, FitUnits.clampRound(-1000, -127, 127));
    }
}
