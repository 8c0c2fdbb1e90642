package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.time.Instant;
import org.junit.jupiter.api.Test;

/** Stops, recording gaps and coasts of a recorded ride replayed with its own power. */
class ReplayPausesTest {

    private static final double T0 = 1_700_000_000;
    private static final double M_PER_DEG = Math.PI * io.github.glandais.gpx.data.Geo.EARTH_RADIUS_M / 180;

    /**
     * 1 Hz: 600 s at 8 m/s and 200 W, a 120 s stop with 0.3 m of jitter per second, 600 s at 8 m/s, a
     * 60 s recording gap over 400 m, then 600 s at 8 m/s.
     */
    private static GPXPath recorded() {
        GPXPath p = new GPXPath("ride", PathType.TRACK);
        double x = 0;
        double t = T0;
        for (int phase = 0; phase < 5; phase++) {
            int seconds = phase == 1 ? 120 : phase == 3 ? 1 : 600;
            for (int s = 0; s < seconds; s++) {
                if (phase == 1) {
                    x += (s % 2 == 0 ? 0.3 : -0.3);
                } else if (phase == 3) {
                    x += 400;
                    t += 59;
                } else {
                    x += 8;
                }
                t += 1;
                int k = p.addPoint(45.0 + x / M_PER_DEG, 6.0);
                p.set(PropertyKeys.time, k, t);
                p.set(PropertyKeys.power, k, phase == 1 ? 0 : 200);
                p.set(PropertyKeys.ele, k, 100);
            }
        }
        p.computeArrays();
        return p;
    }

    @Test
    void movingTimeLeavesOutTheStopAndTheGap() {
        GPXPath p = recorded();
        // 1 800 riding seconds, and the few seconds at the stop's edges whose ±5 s window still advances
        double moving = MovingTime.movingTimeS(p);
        assertTrue(moving > 1_790 && moving < 1_815, "moving " + moving);
    }

    @Test
    void theReplayPausesAtTheStopAndTheGapAndRidesTheRest() {
        GPXPath p = recorded();
        PowerProviderFromData.Pauses pauses = PowerProviderFromData.dropPauses(p.copy());
        assertEquals(1, pauses.stops(), pauses.toString());
        assertEquals(1, pauses.gaps(), pauses.toString());
        assertTrue(pauses.pausedS() > 170 && pauses.pausedS() < 200, pauses.toString());

        Course course = CourseFactory.of(
                        RiderProfile.defaults(),
                        Cyclist.getDefault(),
                        Bike.getDefault(),
                        new PowerProviderFromData(),
                        new WindProviderNone())
                .create(p, Instant.parse("2025-07-14T08:00:00Z"));
        QualityReport q = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .virtualizeWithReport(course, false);
        assertEquals(2, q.pauses().orElseThrow().count());
        assertTrue(
                q.warnings().stream().anyMatch(w -> w.contains("1 stop and 1 recording gap not ridden")), q.toString());
        RideSummary s = RideSummary.of(p);
        // the three riding stretches at the default rider's 9.0 m/s for 200 W on the flat
        assertEquals(9.0, s.distanceM() / s.movingTimeS(), 0.3, s.toString());
        // the pauses keep their recorded length, and the distance of the gap is not ridden
        assertTrue(s.stoppedS() > 170, s.toString());
        assertTrue(s.distanceM() < 3 * 600 * 8 + 50, s.toString());
        assertTrue(s.stalledS() < 10, s.toString());
    }

    @Test
    void aRecordingThatCoastsIsNotCrawledByALateRider() {
        // 300 s at 200 W up 8 % (the virtual rider is slower than the recording there), a 30 s coast at
        // 0 W up 3 %, then 300 s at 200 W on the flat
        GPXPath p = new GPXPath("coast", PathType.TRACK);
        double x = 0;
        double ele = 100;
        for (int s = 1; s <= 630; s++) {
            x += 8;
            ele += s <= 300 ? 0.64 : s <= 330 ? 0.24 : 0;
            int k = p.addPoint(45.0 + x / M_PER_DEG, 6.0);
            p.set(PropertyKeys.time, k, T0 + s);
            p.set(PropertyKeys.power, k, s > 300 && s <= 330 ? 0 : 200);
            p.set(PropertyKeys.ele, k, ele);
        }
        p.computeArrays();
        Course course = CourseFactory.of(
                        RiderProfile.defaults(),
                        Cyclist.getDefault(),
                        Bike.getDefault(),
                        new PowerProviderFromData(),
                        new WindProviderNone())
                .create(p, Instant.parse("2025-07-14T08:00:00Z"));
        new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .virtualizeWithReport(course, false);
        RideSummary s = RideSummary.of(p);
        // without the lag rule the 240 m coast is crawled at 2 km/h (about 430 s below 1 m/s)
        assertTrue(s.stalledS() < 5, s.toString());
    }
}
