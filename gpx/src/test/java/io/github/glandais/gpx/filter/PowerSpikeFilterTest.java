package io.github.glandais.gpx.filter;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.util.List;
import org.junit.jupiter.api.Test;

class PowerSpikeFilterTest {

    private static GPXPath path(double[] power, double[] cadence) {
        GPXPath p = new GPXPath("ride", PathType.TRACK);
        for (int i = 0; i < power.length; i++) {
            int k = p.addPoint(45 + i * 1e-4, 6);
            p.set(PropertyKeys.time, k, 1_700_000_000.0 + i);
            p.set(PropertyKeys.power, k, power[i]);
            if (cadence != null) {
                p.set(PropertyKeys.cadence, k, cadence[i]);
            }
        }
        p.computeArrays();
        return p;
    }

    @Test
    void flagsPowerAboveTheLimitAndHighPowerAtALowCadence() {
        PowerSpikeFilter f = new PowerSpikeFilter();
        double[] power = {2_400, 2_501, 1_200, 1_200, 1_200, 900, Double.NaN, 0};
        double[] cad = {120, 120, 11, 0, Double.NaN, 11, 11, 5};
        assertArrayEquals(new boolean[] {false, true, true, false, false, false, false, false}, f.flags(power, cad));
        // without cadence, only the absolute limit
        assertArrayEquals(new boolean[] {false, true, false, false, false, false, false, false}, f.flags(power, null));
        assertNull(f.flags(new double[] {100, 300, 1_900}, new double[] {90, 90, 110}));
    }

    @Test
    void detectReportsAndDropClearsOnlyThePower() {
        GPXPath p = path(new double[] {200, 21_733, 210, 21_733, 190}, new double[] {90, 11, 90, 11, 90});
        PowerSpikeFilter f = new PowerSpikeFilter();
        PowerSpikeFilter.Report r = f.detect(p);
        assertEquals(2, r.spikes().count());
        assertEquals(1, r.spikes().firstIndex());
        assertEquals(21_733, r.spikes().firstAmount());
        assertEquals(
                List.of("2 power spikes (first at point 1: 21733 W at 11 rpm), kept (left out of computed totals)"),
                r.describe());
        assertEquals(21_733, p.get(PropertyKeys.power, 1), "detect changes nothing");
        PowerSpikeFilter.Report d = f.drop(p);
        assertTrue(d.dropped());
        assertTrue(d.describe().get(0).endsWith("power dropped"), d.describe().get(0));
        assertEquals(5, p.size(), "every point stays");
        assertTrue(Double.isNaN(p.get(PropertyKeys.power, 1)));
        assertTrue(Double.isNaN(p.get(PropertyKeys.power, 3)));
        assertEquals(210, p.get(PropertyKeys.power, 2));
        assertEquals(11, p.get(PropertyKeys.cadence, 1), "the cadence is kept");
        assertTrue(f.detect(p).isClean());
        assertTrue(f.detect(path(new double[] {Double.NaN}, null)).describe().isEmpty());
        GPXPath noPower = new GPXPath("x", PathType.TRACK);
        noPower.addPoint(1, 1);
        assertTrue(f.drop(noPower).isClean());
    }

    @Test
    void optionsAreChecked() {
        assertThrows(IllegalArgumentException.class, () -> new PowerSpikeFilter.Options(0, 20, 1000));
        assertThrows(IllegalArgumentException.class, () -> new PowerSpikeFilter.Options(2500, -1, 1000));
        assertThrows(IllegalArgumentException.class, () -> new PowerSpikeFilter.Options(2500, 20, Double.NaN));
        PowerSpikeFilter strict = new PowerSpikeFilter(new PowerSpikeFilter.Options(1_000, 0, 1_000));
        assertFalse(strict.isSpike(new double[] {999}, null, 0));
        assertTrue(strict.isSpike(new double[] {1_001}, null, 0));
    }

    @Test
    void theReaderReportsTheOsynceSpikes() throws IOException {
        FitReadResult r = new FitFileReader().readDetailed(TestData.file("fit/hr_power/gc_osynce_20130717_143733.fit"));
        String w = r.warnings().stream()
                .filter(s -> s.contains("power spike"))
                .findFirst()
                .orElseThrow(() -> new AssertionError(r.warnings().toString()));
        assertTrue(w.startsWith("path 1: 4 power spikes (first at point "), w);
        assertTrue(w.contains("21733 W at 11 rpm"), w);
        GPX gpx = r.gpx();
        assertEquals(
                4, new PowerSpikeFilter().drop(gpx.getPaths().get(0)).spikes().count());
    }
}
