package io.github.glandais.gpx.virtual.power.cyclist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.virtual.Course;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class PowerProviderFromDataTest {

    @Test
    void recordedPowerAtTheWheel() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        PowerProviderFromData provider = new PowerProviderFromData();
        Point p = new Point(45, 6);
        p.setPower(0);
        assertEquals(0.0, provider.getPowerW(c, p), "a recorded 0 W is kept");
        p.setPower(250);
        assertEquals(250 * 0.976, provider.getPowerW(c, p), 1e-12);
        p.set(PropertyKeys.powerRecorded, 300);
        assertEquals(300 * 0.976, provider.getPowerW(c, p), 1e-12);
        p.set(PropertyKeys.powerRecorded, -3);
        assertEquals(0.0, provider.getPowerW(c, p));
    }

    @Test
    void missingPowerIsTheFallbackRiderNever0W() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        PowerProviderFromData provider = new PowerProviderFromData(new PowerProviderConstant(200), 30);
        Point p = new Point(45, 6);
        p.setSpeed(0);
        // at standstill the constant rider gives 3 P*
        assertEquals(3 * 200 * 0.976, provider.getPowerW(c, p), 1e-9);
        assertEquals(600, provider.getMaxPowerW(c), 1e-9);
    }

    /** 1 Hz, 5 m/s, power 100 + i W, with the given indexes missing. */
    private static GPXPath ride(int n, int... missing) {
        GPXPath path = new GPXPath("r", PathType.TRACK);
        for (int i = 0; i < n; i++) {
            int k = path.addPoint(45 + i * 5 / 111_319.49, 6);
            path.set(PropertyKeys.time, k, 1_700_000_000.0 + i);
            path.set(PropertyKeys.power, k, 100 + i);
        }
        for (int m : missing) {
            path.set(PropertyKeys.power, m, Double.NaN);
        }
        path.computeArrays();
        return path;
    }

    @Test
    void shortDropoutsAreInterpolatedLongOnesLeftToTheFallback() {
        int[] missing = new int[5 + 40 + 2];
        int k = 0;
        for (int i = 10; i < 15; i++) {
            missing[k++] = i; // 6 s between the values around it: bridged
        }
        for (int i = 50; i < 90; i++) {
            missing[k++] = i; // 41 s: the fallback rider
        }
        missing[k++] = 0; // before the first value: the fallback
        missing[k] = 99; // after the last one
        GPXPath path = ride(100, missing);
        PowerProviderFromData.Dropouts d = new PowerProviderFromData().bridgeDropouts(path);
        assertEquals(1, d.bridged());
        assertEquals(5, d.bridgedPoints());
        assertEquals(42, d.fallbackPoints());
        assertEquals(0, d.firstFallbackIndex());
        for (int i = 10; i < 15; i++) {
            assertEquals(100 + i, path.get(PropertyKeys.power, i), 1e-6, "linear in distance");
        }
        assertEquals(42, path.size() - path.count(PropertyKeys.power));
    }

    @Test
    void aPathWithoutPowerIsAllFallback() {
        GPXPath path = ride(10);
        path.clear(PropertyKeys.power);
        PowerProviderFromData.Dropouts d = new PowerProviderFromData().bridgeDropouts(path);
        assertEquals(0, d.bridged());
        assertEquals(10, d.fallbackPoints());
    }

    /** 1 Hz, flat, at the given speed per second (m/s), power per second (NaN: missing). */
    private static GPXPath ride(double[] speedMs, double[] powerW) {
        GPXPath path = new GPXPath("r", PathType.TRACK);
        double x = 0;
        for (int i = 0; i < speedMs.length; i++) {
            int k = path.addPoint(45 + x / 111_319.49, 6);
            path.set(PropertyKeys.time, k, 1_700_000_000.0 + i);
            path.set(PropertyKeys.ele, k, 100);
            path.set(PropertyKeys.power, k, powerW[i]);
            x += speedMs[i];
        }
        path.computeArrays();
        return path;
    }

    @Test
    void aZeroPowerRunAtASteadySpeedIsADropoutACoastIsNot() {
        int n = 120;
        double[] v = new double[n];
        double[] p = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = 11;
            p[i] = 200;
        }
        for (int i = 20; i < 40; i++) {
            p[i] = 0; // 20 s at 0 W holding 40 km/h on the flat: the sensor dropped
        }
        for (int i = 70; i < 90; i++) {
            p[i] = 0; // 20 s at 0 W slowing from 11 to 7 m/s: a coast
            v[i] = 11 - 0.2 * (i - 70);
        }
        for (int i = 100; i < 106; i++) {
            p[i] = 0; // 6 s: too short to tell
        }
        GPXPath path = ride(v, p);
        PowerProviderFromData.ZeroDropouts z = PowerProviderFromData.markZeroDropouts(path);
        assertEquals(1, z.runs(), z.toString());
        assertEquals(20, z.firstIndex());
        assertEquals(20, z.points());
        assertEquals(20, z.seconds(), 1e-9);
        for (int i = 20; i < 40; i++) {
            assertTrue(Double.isNaN(path.get(PropertyKeys.power, i)), "point " + i);
        }
        assertEquals(0, path.get(PropertyKeys.power, 75));
        assertEquals(0, path.get(PropertyKeys.power, 102));
        // then bridged like any missing value (20 s <= 30 s)
        PowerProviderFromData.Dropouts d = new PowerProviderFromData().bridgeDropouts(path);
        assertEquals(1, d.bridged());
        assertEquals(200, path.get(PropertyKeys.power, 30), 1e-9);
    }

    @Test
    void aZeroPowerRunOnADescentIsNeverADropout() {
        int n = 60;
        GPXPath path = new GPXPath("d", PathType.TRACK);
        for (int i = 0; i < n; i++) {
            int k = path.addPoint(45 + i * 12 / 111_319.49, 6);
            path.set(PropertyKeys.time, k, 1_700_000_000.0 + i);
            path.set(PropertyKeys.ele, k, 500 - 0.05 * 12 * i); // 5 % down at 12 m/s
            path.set(PropertyKeys.power, k, i < 10 ? 200 : 0);
        }
        path.computeArrays();
        assertEquals(0, PowerProviderFromData.markZeroDropouts(path).runs());
    }

    @Test
    void missingPowerOnATimedPathHoldsTheRecordedSpeed() {
        int n = 200;
        double[] v = new double[n];
        double[] p = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = 6;
            p[i] = i >= 50 && i < 150 ? Double.NaN : 150; // a 100 s dropout
        }
        GPXPath path = ride(v, p);
        Course c = Course.getDefault(path, Instant.EPOCH);
        PowerProviderFromData provider = new PowerProviderFromData(new PowerProviderConstant(200), 30);
        assertEquals(6, PowerProviderFromData.recordedSpeedMs(path, path.get(PropertyKeys.dist, 100)), 1e-6);
        Point at = path.getPoint(100);
        at.setSpeed(6);
        double resistances = 0;
        for (var r : c.getPowerProviders()) {
            resistances += r.getPowerW(c, at);
        }
        assertTrue(resistances < 0);
        assertEquals(-resistances, provider.getPowerW(c, at), 1e-3, "at the recorded speed: the resistances");
        at.setSpeed(4);
        assertTrue(provider.getPowerW(c, at) > -resistances, "slower than the recording: more, to catch up");
        assertEquals(4, at.getSpeed(), "the location is left as it was");
        // the whole ride: the dropout (300 to 894 m, 99 s recorded) is ridden at about the recorded speed
        double from = path.get(PropertyKeys.dist, 50);
        double to = path.get(PropertyKeys.dist, 149);
        new io.github.glandais.gpx.virtual.GPXEnhancer(
                        io.github.glandais.gpx.virtual.ElevationStep.smoothFileElevations(),
                        io.github.glandais.gpx.virtual.HeartRateModel.none())
                .virtualizeWithReport(c.withCyclistPowerProvider(provider), false);
        GPXPath out = c.getPath();
        double inDropout = timeAt(out, to) - timeAt(out, from);
        assertEquals(99, inDropout, 3, "the 99 s of the dropout");
    }

    /** The virtual time at a distance, interpolated. */
    private static double timeAt(GPXPath ride, double x) {
        for (int i = 1; i < ride.size(); i++) {
            double d0 = ride.get(PropertyKeys.dist, i - 1);
            double d1 = ride.get(PropertyKeys.dist, i);
            if (d1 >= x && d1 > d0) {
                double t0 = ride.get(PropertyKeys.time, i - 1);
                return t0 + (ride.get(PropertyKeys.time, i) - t0) * (x - d0) / (d1 - d0);
            }
        }
        throw new AssertionError("no point at " + x + " m");
    }
}
