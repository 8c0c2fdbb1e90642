package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.NormalizedPower;
import io.github.glandais.gpx.virtual.power.cyclist.PacingPlanner;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderPaced;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;

class PacingPlannerTest {

    static final Path SAMPLE = Path.of("../samples/col-de-l-exemple.gpx");
    private static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    /** The pipeline as {@code virtualize --no-elevation-fix --no-hr}, paced or not. */
    private static GPXEnhancer enhancer(PacingPlanner pacing) {
        return new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none()).withPacing(pacing);
    }

    private static GPXPath ride(GPXPath source, PacingPlanner pacing) {
        GPXPath path = source.copy();
        GPX gpx = new GPX(null, List.of(path), List.of());
        enhancer(pacing).virtualize(gpx, START, Course::getDefault, false);
        return path;
    }

    private static double durationS(GPXPath ride) {
        return ride.get(PropertyKeys.elapsed, ride.size() - 1);
    }

    private static GPXPath sample() throws IOException {
        return TrackFiles.read(SAMPLE).getPaths().get(0);
    }

    @Test
    void theSampleRouteIsAtLeastTwoPercentFasterAtTheSameNormalizedPower() throws IOException {
        GPXPath constant = ride(sample(), null);
        GPXPath paced = ride(sample(), new PacingPlanner());
        double saving = 1 - durationS(paced) / durationS(constant);
        double npConstant = NormalizedPower.ofPath(constant);
        double npPaced = NormalizedPower.ofPath(paced);
        assertTrue(saving >= 0.02, "saving " + saving);
        assertTrue(saving < 0.06, "a saving of " + saving + " would be suspicious");
        assertEquals(1, npPaced / npConstant, 0.01, "NP " + npPaced + " vs " + npConstant);
        // the planner's loop aims much closer than the 1 % of the requirement
        assertEquals(1, npPaced / npConstant, 2 * PacingPlanner.NP_TOLERANCE, "NP " + npPaced + " vs " + npConstant);
        assertEquals(npPaced, RideSummary.of(paced).normalizedPowerW(), 1e-9);
    }

    @Test
    void aSteadyClimbSavesAboutNothing() {
        GPXPath climb = TestPaths.straight(8_000, 10, 0.06, true);
        GPXPath constant = ride(climb, null);
        GPXPath paced = ride(climb, new PacingPlanner());
        double saving = 1 - durationS(paced) / durationS(constant);
        assertEquals(0, saving, 0.003, "saving " + saving);
        assertEquals(1, NormalizedPower.ofPath(paced) / NormalizedPower.ofPath(constant), 0.01);
    }

    /** The plan of the sample, as the pipeline would make it after step 3. */
    private static PacingPlanner.Plan planOfSample(PacingPlanner planner) throws IOException {
        GPXPath path = sample();
        new GPXPerDistance().computeOnePointPerDistance(path, GPXEnhancer.STEP_M);
        ElevationStep.smoothFileElevations().fixElevation(path);
        Course course = Course.getDefault(path, START);
        new MaxSpeedComputer().computeMaxSpeeds(course);
        return planner.plan(course);
    }

    @Test
    void climbsGetMorePowerThanFlatsAndDescentsLess() throws IOException {
        GPXPath path = sample();
        new GPXPerDistance().computeOnePointPerDistance(path, GPXEnhancer.STEP_M);
        ElevationStep.smoothFileElevations().fixElevation(path);
        Course course = Course.getDefault(path, START);
        new MaxSpeedComputer().computeMaxSpeeds(course);
        int before = path.size();
        PacingPlanner.Plan plan = new PacingPlanner().plan(course);
        assertEquals(before, path.size(), "the course's path is not ridden by the planner");
        double[] d = plan.provider().distancesM();
        double[] p = plan.provider().powersW();
        assertEquals(path.size() - 1, d.length);
        double climb = 0;
        int climbs = 0;
        double flat = 0;
        int flats = 0;
        double descent = 0;
        int descents = 0;
        for (int i = 0; i < d.length; i++) {
            double g = path.get(PropertyKeys.grade, i);
            if (g > 0.05) {
                climb += p[i];
                climbs++;
            } else if (Math.abs(g) < 0.005) {
                flat += p[i];
                flats++;
            } else if (g < -0.05) {
                descent += p[i];
                descents++;
            }
        }
        assertTrue(climbs > 100 && flats > 100 && descents > 100, climbs + " " + flats + " " + descents);
        climb /= climbs;
        flat /= flats;
        descent /= descents;
        assertTrue(climb > 1.1 * flat, "climb " + climb + " W, flat " + flat + " W");
        // steady state, gravity and drag: μ·P⁴ = e/(4 − e), e = d ln v/d ln P, about 0.08 at 59 km/h down
        // 6 % against 1/3 on the flat, so (0.022/0.091)^¼ ≈ 0.7 of the flat power
        assertTrue(descent < 0.85 * flat, "descent " + descent + " W, flat " + flat + " W");
        assertTrue(plan.savingRatio() >= 0.02, "saving " + plan.savingRatio());
        assertEquals(1, plan.npW() / plan.referenceNpW(), PacingPlanner.NP_TOLERANCE + 1e-9);
        assertTrue(plan.rides() >= 1 && plan.rides() <= PacingPlanner.MAX_RIDES, "rides " + plan.rides());
        assertEquals(
                PacingPlanner.DEFAULT_MAX_POWER_FACTOR * Cyclist.getDefault().powerW(), plan.maxPowerW());
    }

    @Test
    void theMaximumPowerBoundsThePlanAndTheRide() throws IOException {
        double maxW = 300;
        PacingPlanner planner = new PacingPlanner(new VirtualizeService(), maxW);
        PacingPlanner.Plan plan = planOfSample(planner);
        for (double w : plan.provider().powersW()) {
            assertTrue(w <= maxW + 1e-9, w + " W");
        }
        assertEquals(maxW, plan.maxPowerW());
        assertTrue(plan.provider().getStartPowerW(null) <= maxW + 1e-9);
        GPXPath ride = ride(sample(), planner);
        double most = 0;
        for (int i = 0; i < ride.size(); i++) {
            most = Math.max(most, ride.get(PropertyKeys.power, i));
        }
        // the back-computed power of the ride: the start included, never above the rider's maximum
        assertTrue(most <= maxW * 1.001, "ride's max power " + most);
        // a lower maximum saves less than the default one (1.5 P* = 420 W)
        assertTrue(plan.savingRatio() > 0
                && plan.savingRatio() < planOfSample(new PacingPlanner()).savingRatio());
    }

    @Test
    void aMaximumBelowTheReferenceRidesAtTheMaximum() throws IOException {
        PacingPlanner planner = new PacingPlanner(new VirtualizeService(), 200);
        PacingPlanner.Plan plan = planOfSample(planner);
        assertTrue(plan.npW() < plan.referenceNpW(), plan.toString());
        double max = 0;
        for (double w : plan.provider().powersW()) {
            max = Math.max(max, w);
        }
        assertEquals(200, max, 1e-9);
    }

    /** The sample's path after steps 1-3. */
    private static GPXPath preparedSample() throws IOException {
        GPXPath path = sample();
        new GPXPerDistance().computeOnePointPerDistance(path, GPXEnhancer.STEP_M);
        ElevationStep.smoothFileElevations().fixElevation(path);
        new MaxSpeedComputer().computeMaxSpeeds(Course.getDefault(path, START));
        return path;
    }

    @Test
    void theRideIsTheEngineRideOfThePlan() throws IOException {
        GPXPath a = preparedSample();
        GPXPath b = a.copy();
        PacingPlanner.Plan plan = new PacingPlanner().ride(Course.getDefault(a, START));
        new VirtualizeService().virtualizeTrack(Course.getDefault(b, START).withCyclistPowerProvider(plan.provider()));
        assertEquals(b.size(), a.size());
        for (PropertyKeys key : PropertyKeys.values()) {
            assertEquals(b.hasColumn(key), a.hasColumn(key), key.name());
            assertEquals(b.isDerived(key), a.isDerived(key), key.name());
            if (b.hasColumn(key)) {
                assertArrayEquals(b.values(key), a.values(key), key.name());
            }
        }
        for (int i = 0; i < a.size(); i++) {
            assertEquals(b.getSegment(i), a.getSegment(i));
        }
        assertEquals(plan.timeS(), a.get(PropertyKeys.elapsed, a.size() - 1), 1e-9);
        // the planner's NP of the engine ride is the one of the ride resampled to one point per second
        GPXPath perSecond = a.copy();
        new GPXPerSecond().computeOnePointPerSecond(perSecond);
        assertEquals(NormalizedPower.ofPath(perSecond), plan.npW(), 1e-6 * plan.npW());
    }

    @Test
    void planningIsDeterministic() throws IOException {
        PacingPlanner.Plan a = planOfSample(new PacingPlanner());
        PacingPlanner.Plan b = planOfSample(new PacingPlanner());
        assertArrayEquals(a.provider().powersW(), b.provider().powersW());
        assertEquals(a.timeS(), b.timeS());
    }

    @Test
    void degeneratePathsAndBadArguments() {
        GPXPath one = new GPXPath("one", PathType.ROUTE);
        one.addPoint(45, 6);
        one.computeArrays();
        PacingPlanner.Plan plan = new PacingPlanner().plan(Course.getDefault(one, START));
        assertEquals(1, plan.provider().size());
        assertThrows(IllegalArgumentException.class, () -> new PacingPlanner()
                .plan(Course.getDefault(new GPXPath("empty", PathType.ROUTE), START)));
        assertThrows(IllegalArgumentException.class, () -> new PacingPlanner(new VirtualizeService(), 0));
        assertThrows(IllegalArgumentException.class, () -> new PacingPlanner(new VirtualizeService(), 3000));
        assertThrows(NullPointerException.class, () -> new PacingPlanner(null, Double.NaN));
        GPXEnhancer plain = enhancer(null);
        assertNull(plain.getPacing());
        PacingPlanner planner = new PacingPlanner();
        assertSame(planner, plain.withPacing(planner).getPacing());
        assertSame(planner, plain.withPacing(planner).withStrictQuality(true).getPacing());
    }

    @Test
    void pacedProviderLooksUpItsSegment() {
        PowerProviderPaced p = new PowerProviderPaced(new double[] {0, 10, 10, 20}, new double[] {100, 200, 300, 0});
        assertEquals(100, p.getPedalPowerW(-5));
        assertEquals(100, p.getPedalPowerW(Double.NaN));
        assertEquals(100, p.getPedalPowerW(9.99));
        assertEquals(300, p.getPedalPowerW(10), "the last segment starting there");
        assertEquals(300, p.getPedalPowerW(19.99));
        assertEquals(0, p.getPedalPowerW(20));
        assertEquals(0, p.getPedalPowerW(1e9));
        assertEquals(300, p.getMaxPowerW(null));
        assertEquals(300, p.getStartPowerW(null));
        assertEquals(4, p.size());
        assertThrows(IllegalArgumentException.class, () -> new PowerProviderPaced(new double[0], new double[0]));
        assertThrows(
                IllegalArgumentException.class, () -> new PowerProviderPaced(new double[] {0, 1}, new double[] {1}));
        assertThrows(
                IllegalArgumentException.class,
                () -> new PowerProviderPaced(new double[] {0, -1}, new double[] {1, 1}));
        assertThrows(
                IllegalArgumentException.class,
                () -> new PowerProviderPaced(new double[] {0, 1}, new double[] {1, -1}));
        assertThrows(
                IllegalArgumentException.class,
                () -> new PowerProviderPaced(new double[] {0, Double.NaN}, new double[] {1, 1}));
        double[] d = {0, 5};
        PowerProviderPaced copy = new PowerProviderPaced(d, new double[] {1, 2});
        d[1] = 50;
        assertEquals(2, copy.getPedalPowerW(6), "the arrays are copied");
    }
}
