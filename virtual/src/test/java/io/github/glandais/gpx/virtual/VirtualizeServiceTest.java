package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import io.github.glandais.gpx.virtual.power.grav.GravPowerProvider;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class VirtualizeServiceTest {

    private static final Instant START = Instant.parse("2024-06-01T08:00:00Z");
    private static final double K = 0.7 * 0.5 * 1.225 / 2;
    private static final double ETA = 0.976;

    private final VirtualizeService service = new VirtualizeService();

    private static Course defaultCourse(GPXPath path) {
        return Course.getDefault(path, START);
    }

    private static double averageSpeedBetween(GPXPath path, double fromM, double toM) {
        double sum = 0;
        int n = 0;
        double min = Double.MAX_VALUE;
        double max = -Double.MAX_VALUE;
        for (int i = 0; i < path.size(); i++) {
            double d = path.get(PropertyKeys.dist, i);
            if (d >= fromM && d <= toM) {
                double v = path.get(PropertyKeys.speed, i);
                sum += v;
                min = Math.min(min, v);
                max = Math.max(max, v);
                n++;
            }
        }
        assertTrue(n > 10, "points between " + fromM + " and " + toM);
        assertTrue(max - min < 1e-3 * max, "steady between " + fromM + " and " + toM + ": " + min + ".." + max);
        return sum / n;
    }

    @ParameterizedTest
    @ValueSource(doubles = {-0.04, 0.0, 0.03, 0.08})
    void steadyStateOnConstantGradeMatchesIndependentSolution(double grade) {
        GPXPath path = TestPaths.straight(20_000, 10, grade, true);
        service.virtualizeTrack(defaultCourse(path));
        double expected = TestPaths.steadySpeed(280, ETA, 80, 0.004, grade, K);
        double measured = averageSpeedBetween(path, 5_000, 18_000);
        assertEquals(expected, measured, 0.005 * expected, "grade " + grade);
        // and the back-computed pedal power is the rider's 280 W
        int i = TestPaths.indexAtDist(path, 10_000);
        assertEquals(280, path.get(PropertyKeys.power, i), 0.5);
    }

    private double flatSpeedWithWind(double windFromRad) {
        GPXPath path = TestPaths.straight(10_000, 10, 0.0, true);
        Course course = new Course(
                path,
                START,
                Cyclist.getDefault(),
                Bike.getDefault(),
                new PowerProviderConstant(),
                new WindProviderConstant(5.0, windFromRad),
                new AeroProviderConstant());
        service.virtualizeTrack(course);
        return averageSpeedBetween(path, 3_000, 9_000);
    }

    @Test
    void headwindSlowsAndTailwindSpeedsByIsvanAmounts() {
        double a = 80 * 9.8 * 0.004;
        double still = TestPaths.steadySpeed(280, ETA, 80, 0.004, 0, K);
        // riding north: wind from the north is a headwind (alpha = 0), from the south a tailwind
        double head = TestPaths.solve(v -> a * v + v * (91 + 8.7 * v) / 1000 + K * (v + 5) * (v + 5) * v, 280 * ETA);
        double tail =
                TestPaths.solve(v -> a * v + v * (91 + 8.7 * v) / 1000 + K * (v - 5) * Math.abs(v - 5) * v, 280 * ETA);
        double measuredHead = flatSpeedWithWind(0);
        double measuredTail = flatSpeedWithWind(Math.PI);
        assertEquals(head, measuredHead, 0.005 * head);
        assertEquals(tail, measuredTail, 0.005 * tail);
        assertTrue(head < still - 1.5 && tail > still + 1.5, head + " < " + still + " < " + tail);
        // crosswind from the east: lambda = l4 + 1.2 (1 - l4), l4 = v² / (v² + w²)
        double cross = TestPaths.solve(
                v -> {
                    double l3 = v * v + 25;
                    double l4 = v * v / l3;
                    double lambda = l4 + 1.2 * (1 - l4);
                    return a * v + v * (91 + 8.7 * v) / 1000 + K * lambda * Math.sqrt(l3) * v * v;
                },
                280 * ETA);
        assertEquals(cross, flatSpeedWithWind(Math.PI / 2), 0.005 * cross);
    }

    @Test
    void corneringCapsSpeedOnACircle() {
        double r = 8;
        GPXPath path = TestPaths.circle(r, 40, 24);
        service.virtualizeTrack(defaultCourse(path));
        double cap = Math.sqrt(9.8 * (r + 2) * Math.tan(Math.toRadians(35)));
        double total = path.getTotalDistanceM();
        double max = 0;
        for (int i = 0; i < path.size(); i++) {
            double v = path.get(PropertyKeys.speed, i);
            assertTrue(v <= cap * (1 + 1e-6), "speed " + v + " above cap " + cap);
            double d = path.get(PropertyKeys.dist, i);
            if (d > 300 && d < total - 100) {
                assertEquals(cap, v, 0.005 * cap, "at " + d + " m");
            }
            max = Math.max(max, v);
        }
        assertEquals(cap, max, 0.005 * cap);
    }

    @Test
    void brakingBeforeAHairpinStartsWhereKinematicsSays() {
        double step = 10;
        double gap = 2;
        GPXPath path = TestPaths.hairpin(3_000, 1_000, step, gap);
        int apexIndex = 300;
        double apexDist = path.get(PropertyKeys.dist, apexIndex);
        // circumradius of the apex triangle: sides step, hypot(step, gap), gap... computed independently
        double s1 = step;
        double s2 = Math.hypot(step, gap);
        double s3 = gap;
        double area = step * gap / 2;
        double apexRadius = s1 * s2 * s3 / (4 * area);
        double vHairpin = Math.sqrt(9.8 * (apexRadius + 2) * Math.tan(Math.toRadians(35)));
        double a = 0.6 * 9.8;
        double steady = TestPaths.steadySpeed(280, ETA, 80, 0.004, 0, K);
        double onsetBefore = (steady * steady - vHairpin * vHairpin) / (2 * a);

        service.virtualizeTrack(defaultCourse(path));
        // find the apex in the ride (an input point, so an output point) and the braking onset
        int apex = -1;
        for (int i = 0; i < path.size(); i++) {
            if (Math.abs(path.get(PropertyKeys.dist, i) - apexDist) < 0.05) {
                apex = i;
                break;
            }
        }
        assertTrue(apex > 0, "apex in output");
        assertEquals(vHairpin, path.get(PropertyKeys.speed, apex), 0.01 * vHairpin);
        double onset = Double.NaN;
        for (int i = apex; i > 0; i--) {
            if (path.get(PropertyKeys.speed, i) >= steady * 0.999) {
                onset = apexDist - path.get(PropertyKeys.dist, i);
                break;
            }
        }
        // within one simulation step (about 10 m at this speed)
        assertEquals(onsetBefore, onset, 12.0, "braking onset before the apex");
        // between onset and apex the speed follows v² = v_h² + 2·a·d
        for (int i = apex - 1; i > 0; i--) {
            double d = apexDist - path.get(PropertyKeys.dist, i);
            if (d > onsetBefore - 15) {
                break;
            }
            double expected = Math.sqrt(vHairpin * vHairpin + 2 * a * d);
            assertEquals(expected, path.get(PropertyKeys.speed, i), 0.01 * expected, "at " + d + " m before apex");
        }
    }

    @Test
    void gravityOnlyDescentConservesEnergyUntilTheCap() {
        double grade = -0.05;
        GPXPath path = TestPaths.straight(3_000, 10, grade, true);
        PowerProvider noPower = (c, p) -> 0.0;
        Course course = new Course(
                        path,
                        START,
                        Cyclist.getDefault(),
                        Bike.getDefault(),
                        noPower,
                        new WindProviderNone(),
                        new AeroProviderConstant())
                .withPowerProviders(List.of(new GravPowerProvider()));
        PowerComputer pc = new PowerComputer();
        double mEq = pc.getEquivalentMass(course);
        double ele0 = path.get(PropertyKeys.ele, 0);
        service.virtualizeTrack(course);
        double v0 = Constants.MINIMAL_SPEED;
        int checked = 0;
        for (int i = 1; i < path.size(); i++) {
            double v = path.get(PropertyKeys.speed, i);
            double vMax = path.get(PropertyKeys.speedMax, i);
            if (v >= 0.999 * vMax) {
                break;
            }
            double dh = ele0 - path.get(PropertyKeys.ele, i);
            if (dh < 1) {
                continue;
            }
            double kinetic = 0.5 * mEq * (v * v - v0 * v0);
            double potential = 80 * 9.8 * dh;
            assertEquals(potential, kinetic, 0.005 * potential, "at " + path.get(PropertyKeys.dist, i) + " m");
            checked++;
        }
        assertTrue(checked > 50, "checked " + checked);
    }

    private static double maxPowerW(GPXPath path) {
        double max = 0;
        for (int i = 0; i < path.size(); i++) {
            max = Math.max(max, path.get(PropertyKeys.power, i));
        }
        return max;
    }

    private static double durationS(GPXPath path) {
        return path.get(PropertyKeys.time, path.size() - 1) - path.get(PropertyKeys.time, 0);
    }

    /** The same ride with the power rule but no start cap (the behaviour before the cap). */
    private void rideWithoutStartCap(GPXPath path) {
        PowerProviderConstant rule = new PowerProviderConstant();
        PowerProvider noCap = rule::getPowerW; // default start power: the unknown maximum, no cap
        service.virtualizeTrack(new Course(
                path,
                START,
                Cyclist.getDefault(),
                Bike.getDefault(),
                noCap,
                new WindProviderNone(),
                new AeroProviderConstant()));
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.0, 0.06})
    void theStartIsRiddenAtMostAtTheStartCap(double grade) {
        double capW = PowerProviderConstant.START_FACTOR * 280;
        GPXPath capped = TestPaths.straight(10_000, 10, grade, true);
        service.virtualizeTrack(defaultCourse(capped));
        assertEquals(capW, new PowerProviderConstant().getStartPowerW(defaultCourse(capped)), 1e-9);
        double max = maxPowerW(capped);
        // within 1 %: the pedal power is back-computed over 1 s steps whose speed changes a lot
        assertTrue(max <= capW * 1.01, "max power " + max + " W, cap " + capW + " W");
        // the first second is at the cap, not at the rule's standstill 3·P* (2.5·P* back-computed)
        assertEquals(capW, capped.get(PropertyKeys.power, 0), capW * 0.01);

        GPXPath uncapped = TestPaths.straight(10_000, 10, grade, true);
        rideWithoutStartCap(uncapped);
        assertTrue(maxPowerW(uncapped) > 2 * 280, "without the cap the start spikes: " + maxPowerW(uncapped));
        // the ride's time changes little: a second or two over 10 km
        double lostS = durationS(capped) - durationS(uncapped);
        System.out.printf(
                java.util.Locale.ROOT,
                "grade %.2f: max %.1f W (was %.1f W), %.2f s (was %.2f s)%n",
                grade,
                max,
                maxPowerW(uncapped),
                durationS(capped),
                durationS(uncapped));
        assertTrue(lostS >= 0 && lostS < 3, "start cap costs " + lostS + " s at grade " + grade);
    }

    @Test
    void theBundledSampleRideHasNoStartSpike() throws java.io.IOException {
        GPXPath capped = io.github.glandais.gpx.io.TrackFiles.read(
                        java.nio.file.Path.of("../samples/col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
        GPXPath uncapped = io.github.glandais.gpx.io.TrackFiles.read(
                        java.nio.file.Path.of("../samples/col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
        service.virtualizeTrack(defaultCourse(capped));
        rideWithoutStartCap(uncapped);
        double firstMinuteMax = 0;
        double firstMinuteMaxBefore = 0;
        for (int i = 0;
                i < capped.size() && capped.get(PropertyKeys.time, i) - capped.get(PropertyKeys.time, 0) < 60;
                i++) {
            firstMinuteMax = Math.max(firstMinuteMax, capped.get(PropertyKeys.power, i));
        }
        for (int i = 0;
                i < uncapped.size() && uncapped.get(PropertyKeys.time, i) - uncapped.get(PropertyKeys.time, 0) < 60;
                i++) {
            firstMinuteMaxBefore = Math.max(firstMinuteMaxBefore, uncapped.get(PropertyKeys.power, i));
        }
        assertTrue(firstMinuteMax <= 1.5 * 280 * 1.01, "first minute max power " + firstMinuteMax + " W");
        assertTrue(firstMinuteMaxBefore > 2 * 280, "the spike the cap removes: " + firstMinuteMaxBefore + " W");
        // elsewhere the rule may still exceed the start cap (out of a hairpin, onto a ramp), never 2.5·P*
        assertTrue(maxPowerW(capped) < maxPowerW(uncapped), maxPowerW(capped) + " W vs " + maxPowerW(uncapped));
        double lostS = durationS(capped) - durationS(uncapped);
        System.out.printf(
                java.util.Locale.ROOT,
                "sample ride: first minute max %.1f W (was %.1f W), ride max %.1f W (was %.1f W), %.1f s (was %.1f s)%n",
                firstMinuteMax,
                firstMinuteMaxBefore,
                maxPowerW(capped),
                maxPowerW(uncapped),
                durationS(capped),
                durationS(uncapped));
        assertTrue(Math.abs(lostS) < 5, "start cap changes the ride by " + lostS + " s");
    }

    @Test
    void outputHasEveryInputPointAndAboutOnePointPerSecond() {
        GPXPath path = TestPaths.straight(2_000, 25, 0.02, true);
        int inputPoints = path.size();
        double[] inputDist = path.values(PropertyKeys.dist);
        service.virtualizeTrack(defaultCourse(path));
        int j = 0;
        for (int i = 0; i < path.size() && j < inputPoints; i++) {
            if (Math.abs(path.get(PropertyKeys.dist, i) - inputDist[j]) < 1e-3) {
                j++;
            }
        }
        assertEquals(inputPoints, j, "every input point is in the ride");
        for (int i = 1; i < path.size(); i++) {
            double dt = path.get(PropertyKeys.time, i) - path.get(PropertyKeys.time, i - 1);
            // a step lasts 1 s, less when it stops at an input point, more only when the speed cap
            // slowed it (the specification keeps the distance and stretches the time)
            boolean capped = path.get(PropertyKeys.speed, i) >= path.get(PropertyKeys.speedMax, i) - 1e-9;
            assertTrue(dt > 0 && (dt <= 1.0 + 1e-6 || capped && dt < 2), "step " + dt + " s at " + i);
        }
        assertEquals(START, path.getStartTime().orElseThrow());
        assertTrue(path.count(PropertyKeys.power) == path.size());
    }

    @Test
    void recordedPowerIsKeptAndCanDriveTheRide() {
        GPXPath path = TestPaths.straight(5_000, 10, 0.0, true);
        for (int i = 0; i < path.size(); i++) {
            path.set(PropertyKeys.power, i, 200.0);
        }
        Course course = new Course(
                path,
                START,
                Cyclist.getDefault(),
                Bike.getDefault(),
                new PowerProviderFromData(),
                new WindProviderNone(),
                new AeroProviderConstant());
        service.virtualizeTrack(course);
        for (int i = 0; i < path.size(); i++) {
            assertEquals(200.0, path.get(PropertyKeys.powerRecorded, i), 1e-9);
        }
        double expected = TestPaths.steadySpeed(200, ETA, 80, 0.004, 0, K);
        assertEquals(expected, averageSpeedBetween(path, 2_000, 4_500), 0.005 * expected);
        assertEquals(200.0, path.get(PropertyKeys.power, TestPaths.indexAtDist(path, 3_000)), 0.5);
    }

    @Test
    void zeroRecordedPowerOnASteepClimbCrawlsAtMinimalSpeed() {
        GPXPath path = TestPaths.straight(200, 10, 0.15, true);
        for (int i = 0; i < path.size(); i++) {
            path.set(PropertyKeys.power, i, 0.0);
        }
        Course course = new Course(
                path,
                START,
                Cyclist.getDefault(),
                Bike.getDefault(),
                new PowerProviderFromData(),
                new WindProviderNone(),
                new AeroProviderConstant());
        service.virtualizeTrack(course);
        assertNoNaN(path);
        for (int i = 0; i < path.size(); i++) {
            assertEquals(Constants.MINIMAL_SPEED, path.get(PropertyKeys.speed, i), 1e-6);
        }
        double duration = path.get(PropertyKeys.elapsed, path.size() - 1);
        assertEquals(200 / Constants.MINIMAL_SPEED, duration, 1e-3);
        // the reported power is what holding 2 km/h up 15 % takes
        int i = path.size() / 2;
        double theta = Math.atan(0.15);
        double v = Constants.MINIMAL_SPEED;
        double hold =
                (v * 80 * 9.8 * (Math.sin(theta) + 0.004 * Math.cos(theta)) + v * (91 + 8.7 * v) / 1000 + K * v * v * v)
                        / ETA;
        assertEquals(hold, path.get(PropertyKeys.power, i), 1e-6);
    }

    @Test
    void fortyPercentRampIsRiddenWithoutNaN() {
        GPXPath path = TestPaths.straight(500, 10, 0.40, true);
        service.virtualizeTrack(defaultCourse(path));
        assertNoNaN(path);
        double expected = TestPaths.steadySpeed(280, ETA, 80, 0.004, 0.40, K);
        // 280 W up 40 %: about 0.93 m/s (3.4 km/h), above the 2 km/h floor
        assertEquals(expected, averageSpeedBetween(path, 100, 450), 0.005 * expected);
    }

    @Test
    void singlePointPathBecomesOnePointAtTheStart() {
        GPXPath path = new GPXPath("one", PathType.TRACK);
        path.addPoint(45, 6);
        path.computeArrays();
        service.virtualizeTrack(defaultCourse(path));
        assertEquals(1, path.size());
        assertEquals(START, path.getStartTime().orElseThrow());
        assertEquals(0.0, path.get(PropertyKeys.power, 0));
        assertEquals(Constants.MINIMAL_SPEED, path.get(PropertyKeys.speed, 0));
    }

    @Test
    void duplicatePointsAreOutputAtTheSameTime() {
        GPXPath path = new GPXPath("dup", PathType.TRACK);
        double[] lats = {45.0, 45.0, 45.0005, 45.0005, 45.0005, 45.001};
        for (double lat : lats) {
            int k = path.addPoint(lat, 6);
            path.set(PropertyKeys.ele, k, 100);
        }
        path.computeArrays();
        service.virtualizeTrack(defaultCourse(path));
        assertNoNaN(path);
        assertEquals(path.getTotalDistanceM(), Math.toRadians(0.001) * TestPaths.R, 1e-6);
        double[] time = path.values(PropertyKeys.time);
        for (int i = 1; i < time.length; i++) {
            assertTrue(time[i] >= time[i - 1]);
        }
        // all-identical points
        GPXPath same = new GPXPath("same", PathType.TRACK);
        for (int i = 0; i < 3; i++) {
            same.addPoint(45, 6);
        }
        same.computeArrays();
        service.virtualizeTrack(defaultCourse(same));
        assertEquals(3, same.size());
        assertEquals(0.0, same.get(PropertyKeys.elapsed, 2));
    }

    @Test
    void emptyPathIsRefused() {
        GPXPath path = new GPXPath("empty", PathType.TRACK);
        assertThrows(IllegalArgumentException.class, () -> service.virtualizeTrack(defaultCourse(path)));
    }

    @Test
    void sameInputAndStartGiveIdenticalOutput() {
        GPXPath a = TestPaths.hairpin(1_000, 500, 10, 3);
        GPXPath b = a.copy();
        service.virtualizeTrack(defaultCourse(a));
        service.virtualizeTrack(defaultCourse(b));
        assertEquals(a.size(), b.size());
        for (PropertyKeys key : PropertyKeys.values()) {
            assertArrayEquals(a.values(key), b.values(key), key.name());
        }
    }

    private static void assertNoNaN(GPXPath path) {
        for (PropertyKeys key : new PropertyKeys[] {
            PropertyKeys.lat,
            PropertyKeys.lon,
            PropertyKeys.time,
            PropertyKeys.speed,
            PropertyKeys.power,
            PropertyKeys.dist
        }) {
            for (int i = 0; i < path.size(); i++) {
                assertFalse(Double.isNaN(path.get(key, i)), key + " NaN at " + i);
            }
        }
    }
}
