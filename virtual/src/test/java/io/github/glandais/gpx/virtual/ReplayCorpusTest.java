package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.testsupport.TestData;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * Replays the corpus rides named in issue 21 with their own power ({@code --power-from-data
 * --no-elevation-fix}, the default rider): each within ±10 % of its real moving time, median ≤ 5 %.
 */
class ReplayCorpusTest {

    static final List<String> RIDES = List.of(
            "fit/hr_power/bwr_San_Diego_Waffle_Ride.fit",
            "fit/hr_power/fitparse_2019-02-17-ELEMNT-ride.fit",
            "fit/hr_power/gc_Garmin1000_withFirstbeat.fit",
            "fit/hr_power/gc_Weather_XDATA_2016-02-06.fit",
            "fit/hr_power/gc_osynce_20130717_143733.fit");

    /** The error of a replay, percent of the real moving time, and its figures. */
    record Replay(String file, double movingS, double virtualS, double stalledS, int pauses) {
        double errorPct() {
            return 100 * (virtualS - movingS) / movingS;
        }
    }

    static Replay replay(Path file, RiderProfile profile) throws Exception {
        GPX gpx = TrackFiles.read(file);
        GPXPath path = gpx.getPaths().get(0);
        double moving = MovingTime.movingTimeS(path);
        Course course = CourseFactory.of(
                        profile,
                        Cyclist.getDefault(),
                        Bike.getDefault(),
                        new PowerProviderFromData(),
                        new WindProviderNone())
                .create(path, Instant.parse("2025-07-14T08:00:00Z"));
        QualityReport q = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .virtualizeWithReport(course, false);
        RideSummary s = RideSummary.of(path);
        return new Replay(
                file.getFileName().toString(),
                moving,
                s.movingTimeS(),
                s.stalledS(),
                q.pauses().map(PowerProviderFromData.Pauses::count).orElse(0));
    }

    @Test
    void theFiveCorpusRidesReplayWithinTenPercentMedianFive() throws Exception {
        List<String> off = new ArrayList<>();
        double[] errors = new double[RIDES.size()];
        for (int k = 0; k < RIDES.size(); k++) {
            Replay r = replay(TestData.file(RIDES.get(k)), RiderProfile.defaults());
            errors[k] = Math.abs(r.errorPct());
            System.out.printf(
                    Locale.ROOT,
                    "%s: moving %.0f s, virtual %.0f s, %+.1f %%, stalled %.0f s, %d pauses%n",
                    r.file(),
                    r.movingS(),
                    r.virtualS(),
                    r.errorPct(),
                    r.stalledS(),
                    r.pauses());
            if (errors[k] > 10) {
                off.add(r.file() + " " + String.format(Locale.ROOT, "%+.1f %%", r.errorPct()));
            }
        }
        Arrays.sort(errors);
        assertTrue(off.isEmpty(), off.toString());
        assertTrue(errors[errors.length / 2] <= 5, "median " + errors[errors.length / 2] + " %");
    }
}
