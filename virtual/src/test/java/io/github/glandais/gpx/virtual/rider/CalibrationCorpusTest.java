package io.github.glandais.gpx.virtual.rider;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.TestData;
import io.github.glandais.gpx.virtual.MovingTime;
import io.github.glandais.gpx.virtual.RideSummary;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Calibrates on each half of the corpus rides (cut as a GPX with time, elevation and power, as a
 * user would) and replays the other half with the profile.
 */
class CalibrationCorpusTest {

    static final List<String> RIDES = List.of(
            "fit/hr_power/bwr_San_Diego_Waffle_Ride.fit",
            "fit/hr_power/fitparse_2019-02-17-ELEMNT-ride.fit",
            "fit/hr_power/gc_Garmin1000_withFirstbeat.fit",
            "fit/hr_power/gc_Weather_XDATA_2016-02-06.fit",
            "fit/hr_power/gc_osynce_20130717_143733.fit");

    /** @return the two halves of a ride, each written as GPX and read back */
    static GPXPath[] halves(Path fit, Path dir) throws Exception {
        GPXPath path = TrackFiles.read(fit).getPaths().get(0);
        int n = path.size();
        GPXPath[] out = new GPXPath[2];
        for (int h = 0; h < 2; h++) {
            GPXPath c = path.copy();
            boolean[] keep = new boolean[n];
            for (int i = h == 0 ? 0 : n / 2; i < (h == 0 ? n / 2 : n); i++) {
                keep[i] = true;
            }
            c.retain(keep);
            Path gpx = dir.resolve(fit.getFileName() + "." + (h + 1) + ".gpx");
            new GPXFileWriter().write(c, gpx);
            out[h] = TrackFiles.read(gpx).getPaths().get(0);
        }
        return out;
    }

    @Test
    void calibratedOnOneHalfTheOtherIsWithinFivePercent(@TempDir Path dir) throws Exception {
        RiderCalibration calibration = new RiderCalibration();
        List<String> lines = new ArrayList<>();
        int within = 0;
        int total = 0;
        for (String ride : RIDES) {
            GPXPath[] half = halves(TestData.file(ride), dir);
            for (int h = 0; h < 2; h++) {
                RiderProfile p = calibration.calibrate(
                        half[h], "half " + (h + 1), RiderProfile.defaults(), RiderCalibration.Method.TIMEMATCH);
                GPXPath other = half[1 - h];
                double real = MovingTime.movingTimeS(other);
                GPXPath ridden = calibration.replay(other, p);
                double virtual = RideSummary.of(ridden).movingTimeS();
                double err = 100 * (virtual - real) / real;
                // the output scored by the real moving time's own definition gives the same figure
                double scored = 100 * (MovingTime.movingTimeS(ridden) - real) / real;
                assertEquals(err, scored, 1.0, ride + " half " + (h + 1));
                if (ride.contains("osynce") && h == 0) {
                    // the calibration says where its evidence is missing
                    assertEquals(19, p.calibration().figures().get("powerDropouts"), 1e-9);
                    assertEquals(576, p.calibration().figures().get("powerDropoutS"), 1);
                    assertTrue(
                            p.calibration().warnings().stream().anyMatch(w -> w.contains("19 dropouts")),
                            p.calibration().warnings().toString());
                }
                if (ride.contains("osynce")) {
                    // 19 dropouts in its first half (576 s): ridden at the recorded speed, -6.2 % before
                    assertTrue(Math.abs(err) <= 3.5, ride + " half " + (h + 1) + ": " + err);
                }
                double before = 100 * (calibration.replayMovingTimeS(other, RiderProfile.defaults()) - real) / real;
                total++;
                if (Math.abs(err) <= 5) {
                    within++;
                }
                lines.add(String.format(
                        Locale.ROOT,
                        "%s half %d -> %d: factor %.3f (self %+.2f %%), other half %+.1f %% (default rider %+.1f %%)",
                        ride,
                        h + 1,
                        2 - h,
                        p.resistanceFactor(),
                        p.calibration().figures().get("errorPct"),
                        err,
                        before));
                assertTrue(Math.abs(p.calibration().figures().get("errorPct")) < 0.1, lines.toString());
            }
        }
        lines.forEach(System.out::println);
        System.out.println(within + " of " + total + " halves within 5 %");
        // measured: 8 of the 10 halves (docs/virtual.md, "Calibration"); the Waffle Ride's halves are
        // -5.5 and +6.2 % off (its dirt sectors are not evenly spread)
        assertTrue(within >= 8, within + " of " + total + ": " + lines);
        for (String l : lines) {
            double err = Double.parseDouble(l.replaceAll(".*other half ([-+][0-9.]+) %.*", "$1"));
            assertTrue(Math.abs(err) <= 7, l);
        }
    }

    @Test
    void virtualElevationGivesACdAAndItsHalves() throws Exception {
        GPXPath ride = TrackFiles.read(TestData.file(RIDES.get(3))).getPaths().get(0);
        RiderProfile p =
                new RiderCalibration().calibrate(ride, "w.fit", RiderProfile.defaults(), RiderCalibration.Method.VE);
        System.out.println(p.toJson());
        assertTrue(p.cdAM2() > 0.1 && p.cdAM2() < 0.8, p.toString());
        assertTrue(p.calibration().figures().containsKey("cdAFirstHalfM2"));
        assertEquals("calibrate ve on w.fit", p.source("cdAM2"));
    }

    @Test
    void refusesARideWithoutPowerOrTime() throws Exception {
        GPXPath ride = TrackFiles.read(TestData.file(RIDES.get(3))).getPaths().get(0);
        GPXPath noPower = ride.copy();
        noPower.clear(PropertyKeys.power);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new RiderCalibration()
                .calibrate(noPower, "x.fit", RiderProfile.defaults(), RiderCalibration.Method.TIMEMATCH));
        assertTrue(e.getMessage().startsWith("x.fit: ") && e.getMessage().contains("power"), e.getMessage());
        assertFalse(e.getMessage().contains("\n"));
        GPXPath noTime = ride.copy();
        noTime.clear(PropertyKeys.time);
        e = assertThrows(IllegalArgumentException.class, () -> new RiderCalibration()
                .calibrate(noTime, "x.fit", RiderProfile.defaults(), RiderCalibration.Method.VE));
        assertTrue(e.getMessage().contains("no time"), e.getMessage());
    }
}
