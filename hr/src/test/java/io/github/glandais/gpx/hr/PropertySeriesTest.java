package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.Random;
import org.junit.jupiter.api.Test;

class PropertySeriesTest {

    @Test
    void cursorsGiveTheSameAveragesAsTheModel() {
        Random r = new Random(42);
        GPXPath path = SyntheticRides.ride(500, 1.0, i -> 300 * r.nextDouble());
        double[] time = path.values(PropertyKeys.time);
        for (int i = 1; i < time.length; i++) {
            time[i] = time[i - 1] + (i % 50 == 0 ? 30 : 0.5 + 2 * r.nextDouble()); // irregular, with gaps
        }
        path.setValues(PropertyKeys.time, time);
        path.set(PropertyKeys.power, 17, Double.NaN);
        path.computeArrays();
        PropertySeries series = PropertySeries.of(path, PropertyKeys.power);
        PropertySeries.Cursor window = series.new Cursor();
        PropertySeries.Cursor instant = series.new Cursor();
        double last = path.get(PropertyKeys.elapsed, path.size() - 1);
        for (double t = -100; t < last + 100; t += 0.7) {
            assertEquals(
                    path.getAverage(t - 60, t - 10, PropertyKeys.power),
                    window.average(t - 60, t - 10),
                    1e-9,
                    "window at " + t);
            assertEquals(
                    path.getAverage(t - 5, t - 5, PropertyKeys.power),
                    instant.average(t - 5, t - 5),
                    1e-9,
                    "instant at " + t);
        }
        assertTrue(PropertySeries.of(path, PropertyKeys.cadence).isEmpty());
        assertTrue(Double.isNaN(PropertySeries.of(path, PropertyKeys.cadence).new Cursor().average(0, 1)));
    }
}
