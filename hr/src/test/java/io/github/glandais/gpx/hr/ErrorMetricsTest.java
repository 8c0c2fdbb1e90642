package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ErrorMetricsTest {

    @Test
    void maeRmseAndBiasOfSimulatedMinusRecorded() {
        ErrorMetrics m = ErrorMetrics.of(new double[] {110, 100, 130}, new double[] {100, 104, 130});
        assertEquals(3, m.samples());
        assertEquals(14.0 / 3, m.maeBpm(), 1e-12);
        assertEquals(Math.sqrt(116.0 / 3), m.rmseBpm(), 1e-12);
        assertEquals(2.0, m.biasBpm(), 1e-12);
    }

    @Test
    void poolingWeighsEverySampleEqually() {
        ErrorMetrics.Accumulator a = new ErrorMetrics.Accumulator();
        a.add(110, 100);
        ErrorMetrics.Accumulator b = new ErrorMetrics.Accumulator();
        b.add(100, 104);
        b.add(130, 130);
        a.add(b);
        assertEquals(ErrorMetrics.of(new double[] {110, 100, 130}, new double[] {100, 104, 130}), a.result());
        assertTrue(Double.isNaN(new ErrorMetrics.Accumulator().result().maeBpm()));
    }
}
