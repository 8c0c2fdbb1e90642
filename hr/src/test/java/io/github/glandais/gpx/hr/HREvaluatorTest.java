package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class HREvaluatorTest {

    private static HRModelTrainer.Ride ride(String name, GPXPath p) {
        return new HRModelTrainer.Ride(name, null, p);
    }

    @Test
    void anExactModelHasNoOneStepErrorAndAlmostNoFreeRunningError() {
        GPXPath p = HRSimulatorTest.exactRide(5);
        double[] before = p.values(PropertyKeys.heartRate);
        HREvaluator.RideResult r = new HREvaluator().evaluate(HRSimulatorTest.exactModel(), ride("exact", p));
        assertEquals(1440, r.samples());
        assertEquals(0.0, r.oneStep().maeBpm(), 1e-9);
        // the free-running path is only changed by the final smoothing
        assertTrue(r.freeRunning().maeBpm() < 2.0, r.toString());
        assertEquals(List.of(before).size(), 1);
        assertEquals(before[100], p.get(PropertyKeys.heartRate, 100), 0, "the ride is not modified");
    }

    @Test
    void aBiasedModelShowsItsBias() {
        double[] c = {0.5, 0.2, 0.1, 0.05, 0.03, 0.02};
        HRModel plus5 = new HRModel("plus", null, DataPoint.FEATURES, c, 10 + 5 * 0.2, null, Map.of());
        HREvaluator.Summary s = new HREvaluator()
                .evaluate(
                        plus5,
                        List.of(ride("a", HRSimulatorTest.exactRide(6)), ride("b", HRSimulatorTest.exactRide(7))));
        assertEquals(2, s.rides().size());
        // one step: exactly +1 bpm; free-running: the steady state moves by 1 / (1 - 0.8) = 5 bpm
        assertEquals(1.0, s.oneStep().biasBpm(), 1e-9);
        assertEquals(5.0, s.freeRunning().biasBpm(), 0.5);
        assertEquals(
                s.rides().get(0).samples() + s.rides().get(1).samples(),
                s.freeRunning().samples());
    }

    @Test
    void crossValidationLeavesEachRideOut() {
        List<HRModelTrainer.Ride> rides = List.of(
                ride("a", HRSimulatorTest.exactRide(8)),
                ride("b", HRSimulatorTest.exactRide(9)),
                ride("c", HRSimulatorTest.exactRide(10)));
        HREvaluator.Summary cv = new HREvaluator().crossValidate(rides, HRModelTrainer.Variant.SPEC);
        assertEquals(
                List.of("a", "b", "c"),
                cv.rides().stream().map(HREvaluator.RideResult::ride).toList());
        // the generating process is the same for all rides, so unseen rides are predicted exactly
        assertEquals(0.0, cv.oneStep().maeBpm(), 1e-6);
        assertThrows(IllegalArgumentException.class, () -> new HREvaluator()
                .crossValidate(rides.subList(0, 1), HRModelTrainer.Variant.SPEC));
    }
}
