package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PersonalHRModelTest {

    /** A 1 Hz ride of {@code n} s whose heart rate is the model's own simulation from 95 bpm, plus noise. */
    static GPXPath rideOf(PersonalHRModel truth, int n, long seed, double noiseBpm) {
        GPXPath ride = SyntheticRides.randomPowerRide(n, seed);
        double[] power = ride.values(PropertyKeys.power);
        double[] grid = new double[n];
        for (int k = 1; k < n; k++) {
            grid[k] = power[k - 1] / 2 + power[k] / 2;
        }
        double[] hr = truth.simulateGrid(grid, 95, 0, n);
        Random r = new Random(seed + 1);
        for (int i = 0; i < n; i++) {
            hr[i] = Math.round(hr[i] + noiseBpm * r.nextGaussian());
        }
        hr[0] = 95;
        ride.setValues(PropertyKeys.heartRate, hr);
        return ride;
    }

    @Test
    void calibrationRecoversTheParametersOfASyntheticRide() {
        PersonalHRModel truth = new PersonalHRModel(72, 0.33, 28, 55, 0.35, null);
        GPXPath ride = rideOf(truth, 3600, 7, 0);
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(ride, "synthetic", Double.POSITIVE_INFINITY);
        assertEquals(72, fit.restBpm(), 1.5);
        assertEquals(0.33, fit.bpmPerW(), 0.01);
        assertEquals(28, fit.tauUpS(), 3);
        assertEquals(55, fit.tauDownS(), 6);
        assertEquals(0.35, fit.slowWeight(), 0.04);
        assertFalse(fit.calibration().slopeFixed());
        assertTrue(fit.calibration().error().maeBpm() < 1, fit.calibration().toString());
        assertTrue(
                fit.calibration().warnings().isEmpty(),
                fit.calibration().warnings().toString());
    }

    @Test
    void twentyMinutesWithNoiseAndSpikesStillPredictTheRest() {
        PersonalHRModel truth = new PersonalHRModel(88, 0.22, 40, 90, 0.5, null);
        GPXPath ride = rideOf(truth, 5400, 11, 2);
        double[] power = ride.values(PropertyKeys.power);
        power[100] = 60_000; // a power spike is missing data, not effort
        power[400] = 3000;
        ride.setValues(PropertyKeys.power, power);
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(ride, "synthetic", 1200);
        assertEquals(0.22, fit.bpmPerW(), 0.03);
        assertEquals(1200, fit.calibration().windowS(), 1e-9);
        assertEquals(239, fit.calibration().samples()); // 241 minus the two spikes
        // free-running on the hour after the window, from the first heart rate
        GPXPath sim = ride.copy();
        fit.simulateHeartRate(sim);
        GPXPath exact = ride.copy();
        truth.simulateHeartRate(exact, 95);
        double s = 0;
        int n = 0;
        for (int t = 1205; t < 5400; t += 5) {
            s += Math.abs(
                    sim.getAverage(t, t, PropertyKeys.heartRate) - exact.getAverage(t, t, PropertyKeys.heartRate));
            n++;
        }
        assertTrue(s / n < 2.0, "mean error " + s / n);
    }

    @Test
    void aFlatPowerLeavesTheSlopeUndeterminedSoItIsFixed() {
        GPXPath ride = SyntheticRides.ride(1800, 1, i -> 180);
        double[] hr = new double[1800];
        Random r = new Random(3);
        for (int i = 0; i < hr.length; i++) {
            hr[i] = 130 + 3 * r.nextGaussian();
        }
        ride.setValues(PropertyKeys.heartRate, hr);
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(ride, "flat", 1200);
        assertTrue(fit.calibration().slopeFixed());
        assertEquals(PersonalHRCalibrator.POPULATION_BPM_PER_W, fit.bpmPerW(), 1e-9);
        assertTrue(fit.calibration().warnings().stream().anyMatch(w -> w.startsWith("slope poorly determined")));
        // the level is still fitted: about 130 bpm at 180 W
        assertEquals(130, fit.steadyStateBpm(180), 4);
    }

    @Test
    void aWindowWhoseHeartRateDoesNotFollowThePowerFallsBackToThePopulation() throws Exception {
        PersonalHRModel truth = new PersonalHRModel(80, 0.3, 30, 50, 0.1, null);
        GPXPath ride = rideOf(truth, 3600, 5, 1);
        double[] hr = ride.values(PropertyKeys.heartRate);
        Random r = new Random(9);
        for (int i = 150; i < 1200; i++) {
            // a strap with poor contact: a low level wandering on its own, whatever the power
            hr[i] = Math.round(100 + 10 * Math.sin(i / 97.0) + 3 * r.nextGaussian());
        }
        ride.setValues(PropertyKeys.heartRate, hr);
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(ride, "strap.fit", 1200);
        assertTrue(fit.calibration().populationFallback(), fit.calibration().toString());
        PersonalHRModel pop = PersonalHRCalibrator.populationFallback(HRModel.defaultModel());
        assertEquals(pop.restBpm(), fit.restBpm(), 1e-9);
        assertEquals(pop.bpmPerW(), fit.bpmPerW(), 1e-9);
        assertEquals(PersonalHRCalibrator.POPULATION_TAU_UP_S, fit.tauUpS(), 1e-9);
        assertTrue(
                fit.calibration().warnings().stream()
                        .anyMatch(w -> w.startsWith("the heart rate of the calibration window does not follow its"
                                + " power (the best fit misses it by")),
                fit.calibration().warnings().toString());
        // the shipped model's steady state: intercept and the sum of its power coefficients
        assertEquals(HRModel.defaultModel().intercept(), pop.restBpm(), 1e-9);
        assertEquals(0.148, pop.bpmPerW(), 0.001);
        // the flag is in the JSON and reads back; a file without it is a fitted model
        String json = fit.toJson();
        assertTrue(json.contains("\"populationFallback\" : true"), json);
        PersonalHRModel back =
                PersonalHRModel.read(new ByteArrayInputStream(json.getBytes(StandardCharsets.UTF_8)), "m");
        assertEquals(fit, back);
        String old = json.replaceFirst(",\\s*\"populationFallback\" : true", "");
        assertFalse(old.contains("populationFallback"), old);
        assertFalse(PersonalHRModel.read(new ByteArrayInputStream(old.getBytes(StandardCharsets.UTF_8)), "old")
                .calibration()
                .populationFallback());
        // a good strap on the same power is fitted as usual
        PersonalHRModel good = new PersonalHRCalibrator().calibrate(rideOf(truth, 3600, 5, 1), "good.fit", 1200);
        assertFalse(good.calibration().populationFallback());
        assertFalse(good.toJson().contains("populationFallback"));
    }

    @Test
    void aStrapThatReadsLowForTheFirstMinutesIsCalibratedOnTheRestOfTheWindow() {
        PersonalHRModel truth = new PersonalHRModel(80, 0.3, 30, 50, 0.1, null);
        GPXPath ride = rideOf(truth, 3600, 5, 1);
        double[] hr = ride.values(PropertyKeys.heartRate);
        Random r = new Random(9);
        for (int i = 30; i < 480; i++) {
            hr[i] = Math.round(hr[i] * 0.6 + 3 * r.nextGaussian()); // poor contact for 8 minutes
        }
        ride.setValues(PropertyKeys.heartRate, hr);
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(ride, "step.fit", 1200);
        PersonalHRModel.Calibration c = fit.calibration();
        assertFalse(c.populationFallback(), c.toString());
        assertTrue(
                c.warnings()
                        .get(0)
                        .startsWith("the heart rate of the first 10 min of the calibration window does"
                                + " not follow its power (a fit of the whole window misses it by"),
                c.warnings().toString());
        assertEquals(121, c.samples());
        assertTrue(c.error().maeBpm() < 1.5, c.toString());
        assertEquals(80, fit.restBpm(), 3);
        assertEquals(0.3, fit.bpmPerW(), 0.03);
        assertEquals(30, fit.tauUpS(), 5);
        // four minutes of poor contact: calibrated from minute 5
        GPXPath shorter = rideOf(truth, 3600, 5, 1);
        double[] h2 = shorter.values(PropertyKeys.heartRate);
        for (int i = 30; i < 240; i++) {
            h2[i] = Math.round(h2[i] * 0.6);
        }
        shorter.setValues(PropertyKeys.heartRate, h2);
        PersonalHRModel.Calibration c2 =
                new PersonalHRCalibrator().calibrate(shorter, "s.fit", 1200).calibration();
        assertTrue(
                c2.warnings().get(0).startsWith("the heart rate of the first 5 min"),
                c2.warnings().toString());
        assertEquals(181, c2.samples());
    }

    @Test
    void shortWindowsAndThinDataAreRefusedWithOneLine() {
        PersonalHRModel truth = new PersonalHRModel(72, 0.33, 28, 55, 0.35, null);
        PersonalHRCalibrator c = new PersonalHRCalibrator();
        GPXPath shortRide = rideOf(truth, 1000, 1, 0);
        IllegalArgumentException e1 =
                assertThrows(IllegalArgumentException.class, () -> c.calibrate(shortRide, "short.fit", 1200));
        assertEquals(
                "short.fit: 16.7 min of recording from the first heart rate, a heart-rate calibration needs at least 20 min",
                e1.getMessage());
        GPXPath ride = rideOf(truth, 3000, 1, 0);
        IllegalArgumentException e2 =
                assertThrows(IllegalArgumentException.class, () -> c.calibrate(ride, "r.fit", 600));
        assertTrue(e2.getMessage().contains("window of 10.0 min is too short"), e2.getMessage());
        double[] hr = ride.values(PropertyKeys.heartRate);
        for (int i = 0; i < hr.length; i++) {
            if (i % 20 >= 8) {
                hr[i] = 0; // a strap losing contact 12 s in every 20
            }
        }
        ride.setValues(PropertyKeys.heartRate, hr);
        IllegalArgumentException e3 =
                assertThrows(IllegalArgumentException.class, () -> c.calibrate(ride, "r.fit", 1200));
        assertTrue(
                e3.getMessage()
                        .matches("r\\.fit: only [0-9.]+ min with both heart rate and power in the 20 min"
                                + " calibration window \\(at least 15 min\\)"),
                e3.getMessage());
    }

    @Test
    void warnsOnLongRidesAndOnBounds() {
        PersonalHRModel truth = new PersonalHRModel(45, 0.33, 8, 55, 0, null);
        GPXPath ride = rideOf(truth, 4 * 3600 + 600, 5, 0);
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(ride, "long", 1200);
        assertTrue(
                fit.calibration().warnings().stream().anyMatch(w -> w.startsWith("the ride lasts 4.2 h")),
                fit.calibration().warnings().toString());
        assertTrue(
                fit.calibration().warnings().stream().anyMatch(w -> w.startsWith("tauUpS ended on its bound")),
                fit.calibration().warnings().toString());
    }

    @Test
    void jsonRoundTripAndValidation(@TempDir Path dir) throws Exception {
        PersonalHRModel truth = new PersonalHRModel(72, 0.33, 28, 55, 0.35, null);
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(rideOf(truth, 1500, 2, 1), "a.fit", 1200);
        Path f = dir.resolve("m.json");
        fit.write(f);
        String json = Files.readString(f);
        assertTrue(json.startsWith("{\n  \"format\" : \"gpx2web-personal-hr-model\",\n  \"version\" : 1,"), json);
        PersonalHRModel back = PersonalHRModel.read(f);
        assertEquals(fit, back);
        assertNotNull(back.calibration().error());
        String bad = json.replace("\"tauUpS\" : " + fit.tauUpS(), "\"tauUpS\" : 400");
        HRModelFormatException e = assertThrows(
                HRModelFormatException.class,
                () -> PersonalHRModel.read(new ByteArrayInputStream(bad.getBytes(StandardCharsets.UTF_8)), "bad.json"));
        assertTrue(
                e.getMessage().startsWith("bad.json: not a valid personal heart-rate model at line"), e.getMessage());
        assertTrue(e.getMessage().contains("tauUpS"), e.getMessage());
        String other = json.replace("gpx2web-personal-hr-model", "gpx2web-hr-model");
        HRModelFormatException e2 = assertThrows(
                HRModelFormatException.class,
                () -> PersonalHRModel.read(new ByteArrayInputStream(other.getBytes(StandardCharsets.UTF_8)), "o.json"));
        assertTrue(e2.getMessage().contains("\"format\" must be"), e2.getMessage());
        String missing = json.replaceFirst("\"slowWeight\" : [0-9.eE-]+,", "");
        HRModelFormatException e3 = assertThrows(
                HRModelFormatException.class,
                () -> PersonalHRModel.read(
                        new ByteArrayInputStream(missing.getBytes(StandardCharsets.UTF_8)), "m.json"));
        assertTrue(e3.getMessage().contains("slowWeight"), e3.getMessage());
        // a hand-made model without calibration
        PersonalHRModel hand = new PersonalHRModel(60, 0.3, 20, 40, 0.1, null);
        assertEquals(hand, PersonalHRModel.fromJsonNode(hand.toJsonNode(), "node"));
    }

    @Test
    void simulationStartsAtRestWithoutRecordedHeartRateAndRisesWithPower() {
        PersonalHRModel m = new PersonalHRModel(70, 0.3, 30, 60, 0.3, null);
        GPXPath ride = SyntheticRides.ride(3600, 1, i -> i < 600 ? 0 : 250);
        m.simulateHeartRate(ride);
        assertEquals(70, ride.get(PropertyKeys.heartRate, 0), 1e-6);
        assertEquals(70, ride.get(PropertyKeys.heartRate, 500), 1e-6);
        // after 50 min at 250 W: fast part settled, slow part 1 - e^-5 of the way
        double expected = 70 + 0.3 * 250 * (0.7 + 0.3 * (1 - Math.exp(-3000.0 / 600)));
        assertEquals(expected, ride.get(PropertyKeys.heartRate, 3590), 0.2);
        assertEquals(145, m.steadyStateBpm(250), 1e-9);
    }

    @Test
    void aPauseDoesNotCountInTheWindowAndIsRestAtZeroWatts() {
        // 10 min riding, a 15 min pause (no record), then 40 min riding
        PersonalHRModel truth = new PersonalHRModel(70, 0.3, 25, 50, 0.2, null);
        GPXPath full = rideOf(truth, 3900, 9, 0);
        boolean[] keep = new boolean[full.size()];
        for (int i = 0; i < keep.length; i++) {
            keep[i] = i < 600 || i >= 1500;
        }
        GPXPath ride = full.copy();
        double[] power = ride.values(PropertyKeys.power);
        for (int i = 600; i < 1500; i++) {
            power[i] = 0; // what the model assumes inside a gap
        }
        ride.setValues(PropertyKeys.power, power);
        double[] grid = new double[3900];
        for (int k = 1; k < 3900; k++) {
            grid[k] = power[k - 1] / 2 + power[k] / 2;
        }
        double[] hr = truth.simulateGrid(grid, 95, 0, 3900);
        ride.setValues(PropertyKeys.heartRate, hr);
        ride.retain(keep);
        ride.computeArrays();
        PersonalHRModel fit = new PersonalHRCalibrator().calibrate(ride, "paused", 1200);
        // 600 s before the pause, 600 s after it: the window ends at elapsed 2100
        assertEquals(2100, fit.calibration().windowEndS(), 1.5);
        assertEquals(0.3, fit.bpmPerW(), 0.02);
        assertEquals(70, fit.restBpm(), 3);
        // the heart rate fell during the pause as the model says
        GPXPath sim = ride.copy();
        fit.simulateHeartRate(sim);
        int after = 600; // first point after the pause
        assertEquals(hr[1500], sim.get(PropertyKeys.heartRate, after), 3);
    }

    @Test
    void thePopulationOffsetShiftsTheShippedModelAfterItsStart() {
        GPXPath ride = SyntheticRides.randomPowerRide(1800, 4);
        double[] hr = new double[1800];
        java.util.Arrays.fill(hr, 120);
        ride.setValues(PropertyKeys.heartRate, hr);
        GPXPath plain = ride.copy();
        HRSimulator.withDefaultModel().simulateHeartRate(plain);
        GPXPath shifted = ride.copy();
        HRSimulator.withOffset(HRModel.defaultModel(), -7.5).simulateHeartRate(shifted);
        // the same start, then 7.5 bpm lower once the 60 s start transient has gone
        assertEquals(plain.get(PropertyKeys.heartRate, 0), shifted.get(PropertyKeys.heartRate, 0), 0.5);
        for (int i = 600; i < 1800; i += 100) {
            assertEquals(plain.get(PropertyKeys.heartRate, i) - 7.5, shifted.get(PropertyKeys.heartRate, i), 1e-3);
        }
        double offset = PersonalHRCalibrator.populationOffsetBpm(HRModel.defaultModel(), plain);
        assertEquals(0, offset, 0.01); // its own simulation (from its smoothed first value): no offset
        assertTrue(Double.isNaN(PersonalHRCalibrator.populationOffsetBpm(
                HRModel.defaultModel(), SyntheticRides.randomPowerRide(200, 1))));
    }

    @Test
    void aTimeJumpingYearsIsALimitNotAnOutOfMemory() {
        GPXPath ride = SyntheticRides.ride(10, 1, i -> 200);
        double[] time = ride.values(PropertyKeys.time);
        time[9] += 3 * 365 * 86_400.0;
        ride.setValues(PropertyKeys.time, time);
        ride.computeArrays();
        PersonalHRModel m = new PersonalHRModel(70, 0.3, 30, 60, 0.3, null);
        io.github.glandais.gpx.data.LimitExceededException e = assertThrows(
                io.github.glandais.gpx.data.LimitExceededException.class, () -> m.simulateHeartRate(ride.copy()));
        assertTrue(e.getMessage().contains("heart-rate simulation would cover"), e.getMessage());
        assertThrows(io.github.glandais.gpx.data.LimitExceededException.class, () -> HRSimulator.withDefaultModel()
                .simulateHeartRate(ride.copy()));
    }
}
