package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.testsupport.TestData;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/**
 * The personal model on the corpus rides with heart rate and power (docs/hr.md, "Personal model"):
 * asserts the targets the corpus reaches, and the exceptions it does not, so that a regression and an
 * unexplained change both fail.
 */
class PersonalHRCorpusTest {

    /** Same Edge 1000 (serial 3888124157): the 2016 ride is the earlier one of the same rider. */
    static final Map<String, String> PREVIOUS =
            Map.of("gc_Garmin1000_withFirstbeat.fit", "gc_Weather_XDATA_2016-02-06.fit");

    @Test
    void personalModelOnTheCorpus() throws Exception {
        Path corpus = TestData.corpus();
        List<HRModelTrainer.Ride> rides = new RideFiles()
                .find(List.of(corpus.resolve("fit/hr_power"), corpus.resolve("gpx/cycling")), s -> {})
                .rides();
        HRModel shipped = HRModel.defaultModel();
        PersonalHREvaluation.Report rep = new PersonalHREvaluation()
                .evaluate(rides, PersonalHREvaluation.populationLeaveOneOut(shipped, rides), PREVIOUS);
        String table = PersonalHREvaluation.table(rep);
        System.out.print(table);
        assertEquals(7, rep.rides().size(), table);
        double median = rep.median(PersonalHREvaluation.RideErrors::personalMaeBpm);
        assertTrue(median <= 5.0, "median " + median + "\n" + table);
        for (PersonalHREvaluation.RideErrors r : rep.rides()) {
            assertTrue(
                    r.personalMaeBpm() <= r.offsetMaeBpm() + 1.5,
                    r.ride() + ": personal worse than population + offset by more than 1.5 bpm\n" + table);
            boolean urban = r.ride().startsWith("gc_UrbanBiker");
            // only the Urban Biker's window (a strap reading 92-115 bpm at 60-430 W) is not trusted
            assertEquals(urban, r.personal().calibration().populationFallback(), r.ride() + "\n" + table);
            if (r.durationS() <= 3 * 3600 && !urban) {
                assertTrue(r.personalMaeBpm() <= 8.0, r.ride() + "\n" + table);
            }
            if (urban) {
                // the population's level and slope: better than the population model itself (12.5)
                assertTrue(r.personalMaeBpm() < 12.0, r.ride() + "\n" + table);
            }
        }
        PersonalHREvaluation.RideErrors g = rep.rides().stream()
                .filter(r -> r.ride().equals("gc_Garmin1000_withFirstbeat.fit"))
                .findFirst()
                .orElseThrow();
        assertTrue(g.previousMaeBpm() <= 5.0, "from the earlier ride: " + g.previousMaeBpm() + "\n" + table);
        // a whole 10 h ride misses itself by 9.5 bpm (no drift in the model), but its heart rate follows
        // its power: it is fitted, not replaced by the population (which misses it by 18.7)
        HRModelTrainer.Ride bwr = rides.stream()
                .filter(r -> r.label().startsWith("bwr_"))
                .findFirst()
                .orElseThrow();
        PersonalHRModel whole = new PersonalHRCalibrator().calibrate(bwr.path(), bwr.label(), Double.POSITIVE_INFINITY);
        assertTrue(
                !whole.calibration().populationFallback(), whole.calibration().toString());
        assertTrue(
                whole.calibration().error().maeBpm() > 9
                        && whole.calibration().error().maeBpm() < 11,
                whole.calibration().toString());
        // not reached, documented: the mean (6.65), because of the Urban Biker ride (nothing to calibrate
        // on: the population fallback, 11.4) and the 10 h BWR (11.5)
        double mean = rep.mean(PersonalHREvaluation.RideErrors::personalMaeBpm);
        assertTrue(mean > 6.0 && mean < 6.8, "mean " + mean + ": update docs/hr.md\n" + table);
    }
}
