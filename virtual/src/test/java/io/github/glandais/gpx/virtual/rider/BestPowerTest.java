package io.github.glandais.gpx.virtual.rider;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import org.junit.jupiter.api.Test;

/** Best mean power over a window, and the max and threshold power a calibration fills from it. */
class BestPowerTest {

    private static final double T0 = 1_700_000_000;

    /**
     * 1 Hz for 2 400 s: 200 W, then 1 200 s at 300 W from second 600, a 30 s sprint at 700 W at second
     * 1 900, a 5 000 W spike at second 2 000, and a 120 s recording gap at second 2 100.
     */
    private static GPXPath ride() {
        GPXPath p = new GPXPath("ride", PathType.TRACK);
        double t = T0;
        for (int s = 0; s < 2_400; s++) {
            t += s == 2_100 ? 121 : 1;
            int k = p.addPoint(45.0 + s * 7e-5, 6.0);
            p.set(PropertyKeys.time, k, t);
            double w = 200;
            if (s >= 600 && s < 1_800) {
                w = 300;
            } else if (s >= 1_900 && s < 1_930) {
                w = 700;
            } else if (s == 2_000) {
                w = 5_000;
            }
            p.set(PropertyKeys.power, k, w);
        }
        p.computeArrays();
        return p;
    }

    @Test
    void theBestWindowsOfARide() {
        GPXPath p = ride();
        assertEquals(700, BestPower.bestMeanW(p, 30), 1e-9);
        // 30 s at 700 W and 30 s at 200 W; the spike is no power, never the best
        assertEquals(450, BestPower.bestMeanW(p, 60), 1e-9);
        // 1 070 s at 300 W, 100 s at 200 W and the sprint beat the 300 W block alone
        assertEquals((1_070 * 300 + 100 * 200 + 30 * 700) / 1_200.0, BestPower.bestMeanW(p, 1_200), 1e-9);
        assertEquals(700, BestPower.bestMeanW(p, 1), 1e-9);
    }

    @Test
    void aWindowNeedsPowerOnNinetyPercentOfItsSeconds() {
        GPXPath p = ride();
        // the 120 s gap leaves no 130 s window after second 1 930 without power for > 10 %
        double best = BestPower.bestMeanW(p, 2_400);
        assertTrue(Double.isNaN(best) || best < 300, "best " + best);
        assertTrue(Double.isNaN(BestPower.bestMeanW(p, 100_000)));
        assertThrows(IllegalArgumentException.class, () -> BestPower.bestMeanW(p, 0));
    }

    @Test
    void calibrationFillsOnlyWhatTheProfileLacks() {
        GPXPath p = ride();
        RiderProfile filled = RiderCalibration.withPowersOf(p, "ride.fit", RiderProfile.defaults());
        assertEquals(450, filled.maxPowerW(), 1e-9);
        assertEquals(Math.round(0.95 * 362_000 / 1_200.0), filled.thresholdPowerW(), 1e-9);
        assertTrue(
                filled.sources().get("maxPowerW").contains("best 60 s power of ride.fit"), filled.sources()::toString);
        assertTrue(filled.sources().get("thresholdPowerW").contains("20 min"), filled.sources()::toString);

        RiderProfile own = RiderProfile.defaults().withMaxPowerW(800, "option").withThresholdPowerW(250, "option");
        RiderProfile kept = RiderCalibration.withPowersOf(p, "ride.fit", own);
        assertEquals(800, kept.maxPowerW(), 1e-9);
        assertEquals(250, kept.thresholdPowerW(), 1e-9);
    }
}
