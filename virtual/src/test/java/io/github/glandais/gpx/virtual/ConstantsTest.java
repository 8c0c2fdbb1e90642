package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class ConstantsTest {

    @Test
    void specificationTable() {
        assertEquals(0.004, Constants.DEFAULT_CRR);
        assertEquals(0.05, Constants.DEFAULT_INERTIA_FRONT);
        assertEquals(0.07, Constants.DEFAULT_INERTIA_REAR);
        assertEquals(0.7, Constants.DEFAULT_WHEEL_RADIUS);
        assertEquals(0.976, Constants.DEFAULT_DRIVETRAIN_EFFICIENCY);
        assertEquals(1.225, Constants.DEFAULT_AIR_DENSITY);
        assertEquals(80, Constants.DEFAULT_CYCLIST_MASS_KG);
        assertEquals(280, Constants.DEFAULT_CYCLIST_POWER_W);
        assertEquals(0.6, Constants.DEFAULT_MAX_BRAKE_G);
        assertEquals(0.7, Constants.DEFAULT_DRAG_COEFFICIENT);
        assertEquals(0.5, Constants.DEFAULT_FRONTAL_AREA);
        assertEquals(35, Constants.DEFAULT_MAX_LEAN_ANGLE_DEG);
        assertEquals(100, Constants.DEFAULT_MAX_SPEED_KMH);
        assertEquals(2 / 3.6, Constants.MINIMAL_SPEED, 1e-15);
        assertEquals(1.0, Constants.DT);
        assertEquals(9.8, Constants.G);
        assertEquals(2 * Math.PI * 6_378_137, Constants.CIRC, 1e-6);
    }
}
