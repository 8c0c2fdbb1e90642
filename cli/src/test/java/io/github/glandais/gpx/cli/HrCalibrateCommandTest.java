package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.hr.PersonalHRModel;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.virtual.rider.RiderHeartRate;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code hr calibrate}, {@code hr simulate --rider} and {@code virtualize --rider} with a personal model. */
class HrCalibrateCommandTest {

    @Test
    void calibratesOnTwentyMinutesAndTheProfileSimulatesTheRest(@TempDir Path dir) throws IOException {
        // the fixture's rider: HR' = (90 + 0.25·P − HR) / 40 s
        Path ride = HrFixtures.write(dir.resolve("ride.gpx"), HrFixtures.ride("r", 3600, 5, 100, true, true));
        Path rider = dir.resolve("rider.json");
        CliRun run = CliRun.of("hr", "calibrate", ride.toString(), "-o", rider.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("20 min window, 241 samples") && run.out().contains("wrote " + rider), run.out());
        RiderProfile profile = RiderProfile.read(rider);
        PersonalHRModel m = RiderHeartRate.personalModel(profile, "rider.json").orElseThrow();
        assertEquals(90, m.restBpm(), 4);
        assertEquals(0.25, m.bpmPerW(), 0.02);
        assertEquals(40, m.tauUpS(), 8);
        assertEquals(1200, m.calibration().windowS(), 1e-9);
        assertTrue(
                profile.sources().getOrDefault("hrOffsetBpm", "").startsWith("hr calibrate on ride.gpx"),
                profile.sources().toString());

        // hr simulate --rider: free-running over the whole hour, close to the recorded heart rate
        Path out = dir.resolve("sim.gpx");
        CliRun sim = CliRun.of("hr", "simulate", "--rider", rider.toString(), ride.toString(), out.toString());
        assertEquals(0, sim.exitCode(), sim.err());
        GPXPath recorded = new GPXFileReader().read(ride).getPaths().get(0);
        GPXPath simulated = new GPXFileReader().read(out).getPaths().get(0);
        double s = 0;
        int n = 0;
        for (int i = 1200; i < recorded.size(); i += 5) {
            s += Math.abs(simulated.get(PropertyKeys.heartRate, i) - recorded.get(PropertyKeys.heartRate, i));
            n++;
        }
        assertTrue(s / n < 2.5, "MAE after minute 20: " + s / n);
    }

    @Test
    void addsToAnExistingProfileAndCalibratesOnTheWholeRide(@TempDir Path dir) throws IOException {
        Path ride = HrFixtures.write(dir.resolve("ride.gpx"), HrFixtures.ride("r", 2400, 6, 100, true, true));
        Path rider = dir.resolve("rider.json");
        RiderProfile.defaults().withMassKg(66, "test").write(rider);
        CliRun run = CliRun.of(
                "hr",
                "calibrate",
                ride.toString(),
                "--whole",
                "--rider",
                rider.toString(),
                "-o",
                rider.toString(),
                "--json");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("\"format\" : \"gpx2web-personal-hr-model\""), run.out());
        RiderProfile profile = RiderProfile.read(rider);
        assertEquals(66, profile.massKg(), 1e-9);
        PersonalHRModel m = RiderHeartRate.personalModel(profile, "rider.json").orElseThrow();
        assertEquals(2400, m.calibration().windowS(), 1.5);
    }

    @Test
    void aStrapThatDoesNotFollowThePowerFallsBackToThePopulationAndSaysSo(@TempDir Path dir) throws IOException {
        GPXPath path = HrFixtures.ride("r", 3600, 5, 100, true, true);
        double[] hr = path.values(PropertyKeys.heartRate);
        java.util.Random random = new java.util.Random(4);
        for (int i = 150; i < 1200; i++) {
            hr[i] = Math.round(100 + 10 * Math.sin(i / 97.0) + 3 * random.nextGaussian());
        }
        path.setValues(PropertyKeys.heartRate, hr);
        Path ride = HrFixtures.write(dir.resolve("strap.gpx"), path);
        Path rider = dir.resolve("rider.json");
        CliRun run = CliRun.of("hr", "calibrate", ride.toString(), "-o", rider.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("(population fallback)"), run.out());
        assertTrue(
                run.err()
                                .contains(
                                        "strap.gpx: warning: the heart rate of the calibration window does not follow its power")
                        && run.err().contains("the heart-rate offset is not measured on an untrusted window"),
                run.err());
        RiderProfile profile = RiderProfile.read(rider);
        PersonalHRModel m = RiderHeartRate.personalModel(profile, "rider.json").orElseThrow();
        assertTrue(m.calibration().populationFallback());
        assertEquals(0, profile.hrOffsetBpm(), 1e-9);
        assertFalse(
                profile.sources().containsKey("hrOffsetBpm"), profile.sources().toString());
    }

    @Test
    void aShortRideIsOneLineNamingTheFile(@TempDir Path dir) throws IOException {
        Path ride = HrFixtures.write(dir.resolve("short.gpx"), HrFixtures.ride("r", 900, 6, 100, true, true));
        CliRun run = CliRun.of(
                "hr", "calibrate", ride.toString(), "-o", dir.resolve("r.json").toString());
        assertNotEquals(0, run.exitCode());
        assertTrue(run.err().contains("short.gpx") && run.err().contains("at least 20 min"), run.err());
        assertEquals(1, run.err().strip().lines().count(), run.err());
        CliRun range = CliRun.of(
                "hr",
                "calibrate",
                ride.toString(),
                "--minutes",
                "10",
                "-o",
                dir.resolve("r.json").toString());
        assertEquals(2, range.exitCode(), range.err());
    }

    @Test
    void virtualizeUsesThePersonalModelOfTheProfile(@TempDir Path dir) throws IOException {
        Path rider = dir.resolve("rider.json");
        PersonalHRModel m = new PersonalHRModel(55, 0.2, 30, 60, 0.0, null);
        RiderProfile.defaults().withHeartRateModel(m.toJsonNode()).write(rider);
        Path plain = dir.resolve("plain.json");
        RiderProfile.defaults().write(plain);
        GPXPath personal = virtualize(dir, "p", rider);
        GPXPath population = virtualize(dir, "q", plain);
        assertNotNull(personal.rawColumn(PropertyKeys.heartRate));
        int last = personal.size() - 1;
        double t = personal.get(PropertyKeys.elapsed, last);
        double power = personal.getAverage(t - 600, t, PropertyKeys.power);
        // the personal model at steady state: 55 + 0.2·P, well below the population's
        assertEquals(m.steadyStateBpm(power), personal.getAverage(t - 120, t, PropertyKeys.heartRate), 8);
        double tp = population.get(PropertyKeys.elapsed, population.size() - 1);
        assertTrue(population.getAverage(tp - 120, tp, PropertyKeys.heartRate)
                > personal.getAverage(t - 120, t, PropertyKeys.heartRate) + 10);
    }

    private static GPXPath virtualize(Path dir, String name, Path rider) throws IOException {
        Path out = dir.resolve(name);
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                out.toString(),
                "--no-elevation-fix",
                "--rider",
                rider.toString(),
                "--start",
                "2025-07-14T08:00:00Z");
        assertEquals(0, run.exitCode(), run.err());
        return new GPXFileReader()
                .read(out.resolve("col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
    }
}
