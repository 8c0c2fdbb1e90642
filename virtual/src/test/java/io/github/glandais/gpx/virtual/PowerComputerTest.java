package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import java.time.Instant;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class PowerComputerTest {

    private final PowerComputer pc = new PowerComputer();

    private static Course course() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        path.addPoint(45, 6);
        return Course.getDefault(path, Instant.EPOCH);
    }

    private static Point flat(double speed) {
        Point p = new Point(45, 6);
        p.setGrade(0.0);
        p.setBearing(0.0);
        p.setSpeed(speed);
        p.set(PropertyKeys.elapsed, 0.0);
        return p;
    }

    @Test
    void equivalentMassAddsWheelInertiaOverRadiusSquared() {
        assertEquals(80 + (0.05 + 0.07) / (0.7 * 0.7), pc.getEquivalentMass(course()), 1e-12);
    }

    @Test
    void newPowerSumsTheFourResistancesAndTheCyclist() {
        Course c = course();
        Point p = flat(10);
        double k = 0.7 * 0.5 * 1.225 / 2;
        double resist = -80 * 9.8 * 10 * 0.004 - 10 * (91 + 87) / 1000.0 - k * 1000;
        assertEquals(resist, pc.getNewPower(c, p, false), 1e-9);
        double cyclist = c.getCyclistPowerProvider().getPowerW(c, p);
        assertEquals(resist + cyclist, pc.getNewPower(c, p, true), 1e-9);
    }

    @Test
    void nanFromAProviderIsAnError() {
        Course c = course().withPowerProviders(List.of((PowerProvider) (course, loc) -> Double.NaN));
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> pc.getNewPower(c, flat(5), false));
        assertTrue(e.getMessage().contains("NaN"), e.getMessage());
    }

    @Test
    void dxFollowsKineticEnergyAndTrapezoid() {
        double m = 80;
        double vNew = Math.sqrt(2 * 100.0 / m + 25);
        assertEquals(vNew, pc.getNewSpeed(100, m, 5, 1), 1e-12);
        assertEquals((5 + vNew) / 2, pc.getDx(100, m, 5, 1), 1e-12);
    }

    @Test
    void negativeRadicandGivesMinimalSpeedNotNaN() {
        assertEquals(Constants.MINIMAL_SPEED, pc.getNewSpeed(-10_000, 80, 3, 1));
        assertEquals((Constants.MINIMAL_SPEED + 3) / 2, pc.getDx(-10_000, 80, 3, 1), 1e-12);
        assertEquals(Constants.MINIMAL_SPEED, pc.getNewSpeed(Double.NaN, 80, 3, 1));
    }

    @Test
    void dtInvertsDxToTheSpecifiedTolerance() {
        Random random = new Random(42);
        for (int i = 0; i < 2_000; i++) {
            double p = (random.nextDouble() - 0.3) * 2_000;
            double v = Constants.MINIMAL_SPEED + random.nextDouble() * 25;
            double dt = random.nextDouble() * 1.5;
            double dx = pc.getDx(p, 80.245, v, dt);
            double back = pc.getDt(p, 80.245, v, dx);
            assertEquals(dx, pc.getDx(p, 80.245, v, back), dx / 1e7 + 1e-12, "p=" + p + " v=" + v + " dt=" + dt);
            double hinted = pc.getDt(p, 80.245, v, dx, dt * (1 + 5e-5));
            assertEquals(dx, pc.getDx(p, 80.245, v, hinted), dx / 1e7 + 1e-12);
        }
        assertEquals(0.0, pc.getDt(100, 80, 5, 0));
        assertEquals(0.0, pc.getDt(100, 80, 5, Double.NaN));
    }

    @Test
    void dtReturnsTheFirstTimeWhenHardBrakingMakesDxNonMonotonic() {
        // v = 20 m/s, P = -20 kW: the speed falls to v/3 at dtPeak, after which dx(dt) decreases
        double m = 80;
        double v = 20;
        double p = -20_000;
        double dtPeak = -4 * v * v * m / (9 * p);
        double dx = 0.9 * pc.getDx(p, m, v, dtPeak);
        double dt = pc.getDt(p, m, v, dx);
        assertTrue(dt < dtPeak, dt + " < " + dtPeak);
        assertEquals(dx, pc.getDx(p, m, v, dt), dx / 1e7);
    }

    @Test
    void totPowerIsKineticEnergyRate() {
        assertEquals(0.5 * 80 * (36 - 25) / 2, pc.getTotPower(80, 5, 6, 2), 1e-12);
    }

    @Test
    void cyclistPowerIsBackComputedAndNeverNegative() {
        Course c = course();
        double m = pc.getEquivalentMass(c);
        Point p1 = flat(10);
        Point p2 = flat(10);
        p2.set(PropertyKeys.elapsed, 1.0);
        // steady: the cyclist gives what the resistances take, at the pedals
        double steady = -pc.getNewPower(c, p1, false) / 0.976;
        assertEquals(steady, pc.computeCyclistPower(c, m, p1, p2), 1e-9);
        // accelerating: plus the kinetic power; resistances averaged over both speeds
        p2.setSpeed(10.5);
        Point p1b = flat(10.5);
        double r = 0.5 * (pc.getNewPower(c, p1, false) + pc.getNewPower(c, p1b, false));
        double expected = (0.5 * m * (10.5 * 10.5 - 100) - r) / 0.976;
        assertEquals(expected, pc.computeCyclistPower(c, m, p1, p2), 1e-9);
        assertEquals(10.0, p1.getSpeed(), "p1 left unchanged");
        // braking hard: no negative power
        p2.setSpeed(5);
        assertEquals(0.0, pc.computeCyclistPower(c, m, p1, p2));
        // same time: kinetic term 0
        p2.setSpeed(10);
        p2.set(PropertyKeys.elapsed, 0.0);
        assertEquals(steady, pc.computeCyclistPower(c, m, p1, p2), 1e-9);
    }

    @Test
    void worksWithAnyResistanceSet() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        path.addPoint(45, 6);
        Course c = new Course(
                path,
                Instant.EPOCH,
                Cyclist.getDefault(),
                Bike.getDefault(),
                (course, loc) -> 100.0,
                new WindProviderNone(),
                new AeroProviderConstant(),
                List.of(),
                1.0);
        assertEquals(100.0, pc.getNewPower(c, flat(3), true));
        assertEquals(0.0, pc.getNewPower(c, flat(3), false));
    }
}
