package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.List;
import org.junit.jupiter.api.Test;

class DataPointTest {

    @Test
    void featuresAreTheSpecificationsLagsAndPowerAverages() {
        assertEquals(
                List.of("hr", "hr5", "hr10", "hr30", "p5", "p10", "p60"),
                DataPoint.FIELDS.stream().map(Field::name).toList());
        GPXPath ride = SyntheticRides.ride(200, 1.0, i -> 2.0 * i);
        double[] hr = new double[200];
        for (int i = 0; i < 200; i++) {
            hr[i] = 100 + 0.5 * i;
        }
        ride.setValues(PropertyKeys.heartRate, hr);
        DataPoint dp = DataPoint.of(ride, 100);
        assertArrayEquals(new double[] {150, 147.5, 145, 135, 195, 190, 140}, dp.toArray(), 1e-9);
        assertArrayEquals(new double[] {147.5, 145, 135, 195, 190, 140}, dp.features(), 1e-9);
    }

    @Test
    void samplesEveryFiveSecondsWhereHeartRateAndPowerWereRecorded() {
        GPXPath ride = SyntheticRides.ride(101, 1.0, i -> 200);
        double[] hr = new double[101];
        java.util.Arrays.fill(hr, 120);
        hr[10] = Double.NaN; // no heart rate at 10 s
        hr[20] = 0; // a dropout at 20 s
        ride.setValues(PropertyKeys.heartRate, hr);
        ride.set(PropertyKeys.power, 30, Double.NaN); // no power at 30 s
        List<DataPoint> samples = DataPoint.getDataPoints(ride);
        // 0, 5, ..., 100 = 21 times, minus 10, 20 and 30
        assertEquals(18, samples.size());
        assertArrayEquals(new double[] {0, 5, 15, 25, 35}, java.util.Arrays.copyOf(Samples.sampleTimesS(ride), 5));
    }

    @Test
    void recordingGapsAreNotSampled() {
        // points at 0..60 s, then a pause, then 600..660 s
        GPXPath ride = SyntheticRides.ride(122, 1.0, i -> 150);
        double[] time = ride.values(PropertyKeys.time);
        for (int i = 61; i < 122; i++) {
            time[i] += 539;
        }
        ride.setValues(PropertyKeys.time, time);
        double[] hr = new double[122];
        java.util.Arrays.fill(hr, 130);
        ride.setValues(PropertyKeys.heartRate, hr);
        ride.computeArrays();
        double[] t = Samples.sampleTimesS(ride);
        assertEquals(13 + 13, t.length, "0..60 and 600..660 s");
        assertEquals(60.0, t[12]);
        assertEquals(600.0, t[13]);
    }
}
