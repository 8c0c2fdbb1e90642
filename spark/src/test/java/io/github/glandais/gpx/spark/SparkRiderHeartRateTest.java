package io.github.glandais.gpx.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.hr.PersonalHRModel;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.nio.file.Path;
import org.apache.hadoop.conf.Configuration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The Spark virtualize uses the {@code --rider} profile's personal heart-rate model, as the CLI. */
class SparkRiderHeartRateTest {

    private static GPXPath ride(Path rider) throws Exception {
        JobOptions options = JobOptions.parse(
                "virtualize",
                SparkBatchTest.SAMPLE.toString(),
                "OUT",
                "--no-elevation-fix",
                "--start",
                "2025-07-14T08:00:00Z",
                "--rider",
                rider.toString());
        GPX gpx = new GPXFileReader().read(SparkBatchTest.SAMPLE);
        FileOperations.of(options, new Configuration()).process(gpx);
        return gpx.getPaths().get(0);
    }

    @Test
    void thePersonalModelOfTheProfileGivesTheHeartRate(@TempDir Path dir) throws Exception {
        PersonalHRModel m = new PersonalHRModel(55, 0.2, 30, 60, 0.0, null);
        Path rider = dir.resolve("rider.json");
        RiderProfile.defaults().withHeartRateModel(m.toJsonNode()).write(rider);
        Path plain = dir.resolve("plain.json");
        RiderProfile.defaults().write(plain);
        GPXPath personal = ride(rider);
        GPXPath population = ride(plain);
        double t = personal.get(PropertyKeys.elapsed, personal.size() - 1);
        double hr = personal.getAverage(t - 120, t, PropertyKeys.heartRate);
        assertEquals(m.steadyStateBpm(personal.getAverage(t - 600, t, PropertyKeys.power)), hr, 8);
        double tp = population.get(PropertyKeys.elapsed, population.size() - 1);
        assertTrue(population.getAverage(tp - 120, tp, PropertyKeys.heartRate) > hr + 10);
    }
}
