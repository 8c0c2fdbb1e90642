package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import org.junit.jupiter.api.Test;

class FieldTest {

    @Test
    void anInstantFieldIsTheInterpolatedValueThatLongBefore() {
        GPXPath ride = SyntheticRides.ride(100, 1.0, i -> 10.0 * i);
        Field p5 = new Field("pLag5", PropertyKeys.power, 5.0);
        assertTrue(p5.isInstant());
        assertEquals(450.0, p5.getValue(ride, 50), 1e-9);
        assertEquals(452.5, p5.getValue(ride, 50.25), 1e-9);
        assertEquals(0.0, p5.getValue(ride, 2), 1e-9, "clamped to the first sample");
    }

    @Test
    void aWindowFieldIsTheMeanOverTheWindow() {
        GPXPath ride = SyntheticRides.ride(100, 1.0, i -> 10.0 * i);
        Field p10 = new Field("p10", PropertyKeys.power, 0.0, 10.0);
        // mean of a linear ramp over [40, 50] s
        assertEquals(450.0, p10.getValue(ride, 50), 1e-9);
        Field old = new Field("p10_20", PropertyKeys.power, 10.0, 20.0);
        assertEquals(350.0, old.getValue(ride, 50), 1e-9);
    }

    @Test
    void heartRateIsClampedToThePhysiologicalRange() {
        GPXPath ride = SyntheticRides.ride(100, 1.0, i -> 0);
        double[] hr = new double[100];
        for (int i = 0; i < 100; i++) {
            hr[i] = i < 50 ? 40 : 250;
        }
        ride.setValues(PropertyKeys.heartRate, hr);
        assertEquals(60.0, DataPoint.TARGET.getValue(ride, 10));
        assertEquals(220.0, DataPoint.TARGET.getValue(ride, 90));
        assertEquals(60.0, Field.clampHr(12));
        assertTrue(Double.isNaN(Field.clampHr(Double.NaN)));
    }

    @Test
    void invalidWindowsAreRejected() {
        assertThrows(IllegalArgumentException.class, () -> new Field("x", PropertyKeys.power, -1.0));
        assertThrows(IllegalArgumentException.class, () -> new Field("x", PropertyKeys.power, 10.0, 5.0));
        assertThrows(IllegalArgumentException.class, () -> new Field("x y", PropertyKeys.power, 0.0));
        assertThrows(IllegalArgumentException.class, () -> new Field("x", PropertyKeys.power, Double.NaN));
    }
}
