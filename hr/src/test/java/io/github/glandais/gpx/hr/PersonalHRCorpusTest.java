package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.testsupport.TestData;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.Test;

class PersonalHRCorpusTest {

    @Test
    void corpus() throws Exception {
        Path corpus = TestData.corpus();
        RideFiles.Found found =
                new RideFiles().find(List.of(corpus.resolve("fit/hr_power"), corpus.resolve("gpx/cycling")), s -> {});
        List<HRModelTrainer.Ride> rides = new ArrayList<>(found.rides());
        HRModel def = HRModel.defaultModel();
        PersonalHREvaluation.Report rep = new PersonalHREvaluation()
                .evaluate(
                        rides, r -> def, Map.of("gc_Garmin1000_withFirstbeat.fit", "gc_Weather_XDATA_2016-02-06.fit"));
        for (PersonalHREvaluation.RideErrors r : rep.rides()) {
            System.out.printf(
                    Locale.ROOT,
                    "%-60s %5.2fh pop %5.1f off %5.1f pers %5.1f prev %5.1f %s%n",
                    r.ride(),
                    r.durationS() / 3600,
                    r.populationMaeBpm(),
                    r.offsetMaeBpm(),
                    r.personalMaeBpm(),
                    r.previousMaeBpm(),
                    r.personal() == null ? r.note() : r.personal().toString());
        }
        System.out.println(rep.skipped());
        System.out.printf(
                Locale.ROOT,
                "mean pop %.2f off %.2f pers %.2f median pers %.2f%n",
                rep.mean(PersonalHREvaluation.RideErrors::populationMaeBpm),
                rep.mean(PersonalHREvaluation.RideErrors::offsetMaeBpm),
                rep.mean(PersonalHREvaluation.RideErrors::personalMaeBpm),
                rep.median(PersonalHREvaluation.RideErrors::personalMaeBpm));
    }
}
