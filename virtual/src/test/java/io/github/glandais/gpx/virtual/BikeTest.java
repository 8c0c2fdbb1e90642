package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class BikeTest {

    @Test
    void defaultsAreTheSpecificationTable() {
        Bike b = Bike.getDefault();
        assertEquals(0.004, b.getCrr());
        assertEquals(0.05, b.getInertiaFront());
        assertEquals(0.07, b.getInertiaRear());
        assertEquals(0.7, b.getWheelRadius());
        assertEquals(0.976, b.getEfficiency());
    }

    @Test
    void rejectsImpossibleValuesNamingThem() {
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> new Bike(0.004, 0.05, 0.07, 0.7, 0));
        assertTrue(e.getMessage().contains("efficiency"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Bike(0.004, 0.05, 0.07, 0.7, 1.01));
        assertThrows(IllegalArgumentException.class, () -> new Bike(-0.001, 0.05, 0.07, 0.7, 0.97));
        assertThrows(IllegalArgumentException.class, () -> new Bike(0.004, Double.NaN, 0.07, 0.7, 0.97));
        assertThrows(IllegalArgumentException.class, () -> new Bike(0.004, 0.05, 0.07, 0, 0.97));
        assertEquals(1.0, new Bike(0, 0, 0, 0.335, 1).efficiency());
    }

    @Test
    void absurdValuesOfIssue19AreRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Bike(10, 0.05, 0.07, 0.7, 0.97));
        assertThrows(IllegalArgumentException.class, () -> new Bike(0.004, 0.05, 0.07, 1e9, 0.97));
        assertThrows(IllegalArgumentException.class, () -> new Bike(0.004, 1e9, 0.07, 0.7, 0.97));
        assertThrows(IllegalArgumentException.class, () -> new Bike(0.004, 0.05, 0.07, 0.7, 0.1));
        new Bike(Bike.MAX_CRR, Bike.MAX_INERTIA_KG_M2, 0, Bike.MAX_WHEEL_RADIUS_M, Bike.MIN_EFFICIENCY);
        new Bike(0, 0, 0, Bike.MIN_WHEEL_RADIUS_M, 1);
    }
}
