package io.github.glandais.gpx.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * {@link GPXPath#computeArrays()} computes every point's latitude sine and cosine once and walks each
 * segment forwards; this test keeps the former two-pass implementation (a haversine and a bearing
 * with their own trigonometry per leg, as {@link Geo}'s formulas were written) and requires the same bits
 * in every derived column: on every corpus GPX path and on generated paths with repeated points,
 * segments, gaps, missing and partial times, elevations and speeds, and NaN positions.
 */
class ComputeArraysReferenceTest {

    private static final PropertyKeys[] DERIVED = {
        PropertyKeys.dist, PropertyKeys.elapsed, PropertyKeys.grade, PropertyKeys.bearing, PropertyKeys.speed
    };

    @Test
    void everyCorpusPathGetsTheFormerBits() throws IOException {
        GPXFileReader reader = GPXFileReader.lenient();
        int paths = 0;
        long points = 0;
        for (Path file : TestData.files("gpx", "gpx")) {
            List<GPXPath> read;
            try {
                read = reader.read(file).getPaths();
            } catch (IOException | RuntimeException e) {
                continue; // a hostile or broken file: nothing computed
            }
            for (GPXPath path : read) {
                assertSameAsFormer(path, file + " " + path);
                paths++;
                points += path.size();
            }
        }
        assertTrue(paths > 100, "paths compared: " + paths);
        assertTrue(points > 150_000, "points compared: " + points);
    }

    @Test
    void generatedPathsGetTheFormerBits() {
        Random random = new Random(22);
        for (int round = 0; round < 400; round++) {
            int n = random.nextInt(round < 50 ? 6 : 300);
            GPXPath path = new GPXPath("g" + round, PathType.TRACK);
            double lat = -80 + 160 * random.nextDouble();
            double lon = -179 + 358 * random.nextDouble();
            double t = 1.7e9;
            int segment = 0;
            boolean timed = random.nextInt(4) != 0;
            boolean withEle = random.nextInt(4) != 0;
            boolean someSpeed = random.nextInt(3) == 0;
            for (int i = 0; i < n; i++) {
                int kind = random.nextInt(20);
                if (kind > 3 || i == 0) {
                    lat = Math.max(-89.9, Math.min(89.9, lat + (random.nextDouble() - 0.5) * 1e-3));
                    lon += (random.nextDouble() - 0.5) * 1e-3;
                } else if (kind == 1) {
                    lon += 5; // a long leg
                } // kind 0, 2, 3: the same position again
                int k = path.addPoint(lat, lon);
                if (i > 0 && random.nextInt(40) == 0) {
                    segment++;
                }
                path.setSegment(k, segment);
                t += random.nextInt(10) == 0 ? 0 : 1 + random.nextInt(3);
                if (timed && random.nextInt(15) != 0) {
                    path.set(PropertyKeys.time, k, random.nextInt(50) == 0 ? t - 100 : t);
                }
                if (withEle && random.nextInt(10) != 0) {
                    path.set(PropertyKeys.ele, k, 100 + 50 * random.nextDouble());
                }
                if (someSpeed && random.nextInt(3) == 0) {
                    path.set(PropertyKeys.speed, k, 10 * random.nextDouble());
                }
                if (random.nextInt(300) == 0) {
                    path.set(random.nextBoolean() ? PropertyKeys.lat : PropertyKeys.lon, k, Double.NaN);
                }
            }
            assertSameAsFormer(path, "round " + round);
        }
    }

    @Test
    void extremePositionsGetTheFormerBits() {
        double[][] points = {
            {90, 0},
            {90, 45},
            {-90, 10},
            {-90, -170},
            {0, 179.9999},
            {0, -179.9999},
            {0, 0},
            {0, 0},
            {1e-300, 0},
            {45, 180},
            {45, -180},
            {45, -180}
        };
        GPXPath path = new GPXPath("poles", PathType.ROUTE);
        for (double[] p : points) {
            path.addPoint(p[0], p[1]);
        }
        assertSameAsFormer(path, "poles");
    }

    private static void assertSameAsFormer(GPXPath path, String what) {
        GPXPath former = path.copy();
        formerComputeArrays(former);
        GPXPath now = path.copy();
        now.computeArrays();
        for (PropertyKeys key : DERIVED) {
            assertEquals(former.hasColumn(key), now.hasColumn(key), what + " " + key);
            if (!former.hasColumn(key)) {
                continue;
            }
            double[] f = former.values(key);
            double[] c = now.values(key);
            for (int i = 0; i < f.length; i++) {
                if (Double.doubleToLongBits(f[i]) != Double.doubleToLongBits(c[i])) {
                    assertEquals(f[i], c[i], 0.0, what + " " + key + " at point " + i);
                    // NaN payloads may differ: both NaN is the same value
                    assertTrue(Double.isNaN(f[i]) && Double.isNaN(c[i]), what + " " + key + " at " + i);
                }
            }
            assertEquals(former.isDerived(key), now.isDerived(key), what + " derived " + key);
        }
    }

    /** The former implementation, through the public API (values in, values out). */
    private static void formerComputeArrays(GPXPath path) {
        int n = path.size();
        double[] lat = path.values(PropertyKeys.lat);
        double[] lon = path.values(PropertyKeys.lon);
        double[] ele = path.hasColumn(PropertyKeys.ele) ? path.values(PropertyKeys.ele) : null;
        double[] time = path.hasColumn(PropertyKeys.time) ? path.values(PropertyKeys.time) : null;
        int[] seg = new int[n];
        for (int i = 0; i < n; i++) {
            seg[i] = path.getSegment(i);
        }
        double[] dist = nan(n);
        double[] grade = nan(n);
        double[] bearing = nan(n);
        double d = 0;
        for (int i = 0; i < n; i++) {
            if (i > 0 && seg[i] == seg[i - 1]) {
                d += formerDistanceM(lat[i - 1], lon[i - 1], lat[i], lon[i]);
            }
            dist[i] = d;
        }
        double[] elapsed = null;
        if (time != null) {
            elapsed = nan(n);
            double t0 = Double.NaN;
            for (int i = 0; i < n; i++) {
                if (!Double.isNaN(time[i])) {
                    t0 = time[i];
                    break;
                }
            }
            for (int i = 0; i < n; i++) {
                elapsed[i] = time[i] - t0;
            }
        }
        boolean speedIsNew = time != null && (path.isDerived(PropertyKeys.speed) || !path.has(PropertyKeys.speed));
        double[] speed = time == null ? null : path.values(PropertyKeys.speed);
        for (int a = 0; a < n; ) {
            int b = a + 1;
            while (b < n && seg[b] == seg[a]) {
                b++;
            }
            formerGrades(a, b, dist, ele, grade);
            formerBearingsAndSpeeds(a, b, lat, lon, dist, time, bearing, speed);
            a = b;
        }
        List<PropertyKeys> derived =
                new ArrayList<>(List.of(PropertyKeys.dist, PropertyKeys.grade, PropertyKeys.bearing));
        path.setValues(PropertyKeys.dist, dist);
        path.setValues(PropertyKeys.grade, grade);
        path.setValues(PropertyKeys.bearing, bearing);
        if (time != null) {
            path.setValues(PropertyKeys.elapsed, elapsed);
            derived.add(PropertyKeys.elapsed);
            boolean wasDerived = path.isDerived(PropertyKeys.speed);
            path.setValues(PropertyKeys.speed, speed);
            if (speedIsNew || wasDerived) {
                derived.add(PropertyKeys.speed);
            }
        }
        for (PropertyKeys k : derived) {
            path.setDerived(k, true);
        }
    }

    private static double[] nan(int n) {
        double[] a = new double[n];
        java.util.Arrays.fill(a, Double.NaN);
        return a;
    }

    private static void formerGrades(int a, int b, double[] dist, double[] ele, double[] grade) {
        int next = -1;
        for (int i = b - 2; i >= a; i--) {
            if (dist[i + 1] > dist[i]) {
                next = i + 1;
            }
            if (next >= 0) {
                grade[i] = ele == null ? Double.NaN : (ele[next] - ele[i]) / (dist[next] - dist[i]);
            }
        }
        int lastComputed = -1;
        for (int i = a; i < b; i++) {
            if (i < b - 1 && dist[b - 1] > dist[i]) {
                lastComputed = i;
            } else if (lastComputed >= 0) {
                grade[i] = grade[lastComputed];
            } else {
                grade[i] = ele == null ? Double.NaN : 0.0;
            }
        }
    }

    private static void formerBearingsAndSpeeds(
            int a, int b, double[] lat, double[] lon, double[] dist, double[] time, double[] bearing, double[] speed) {
        int next = -1;
        for (int i = b - 2; i >= a; i--) {
            if (dist[i + 1] > dist[i]) {
                next = i + 1;
            }
            if (next < 0) {
                continue;
            }
            double run = dist[next] - dist[i];
            bearing[i] = formerBearingRad(lat[i], lon[i], lat[next], lon[next]);
            if (speed != null && Double.isNaN(speed[i])) {
                double dt = time[next] - time[i];
                if (dt > 0) {
                    speed[i] = run / dt;
                }
            }
        }
        int lastComputed = -1;
        for (int i = a; i < b; i++) {
            if (i < b - 1 && dist[b - 1] > dist[i]) {
                lastComputed = i;
            } else if (lastComputed >= 0) {
                bearing[i] = bearing[lastComputed];
                if (speed != null && Double.isNaN(speed[i]) && i > a) {
                    speed[i] = speed[i - 1];
                }
            } else {
                bearing[i] = 0.0;
            }
        }
    }

    /** {@code Geo.distanceM} as it was written. */
    private static double formerDistanceM(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg) {
        double lat1 = Math.toRadians(lat1Deg);
        double lat2 = Math.toRadians(lat2Deg);
        double dLat = lat2 - lat1;
        double dLon = Math.toRadians(lon2Deg - lon1Deg);
        double sinLat = Math.sin(dLat / 2);
        double sinLon = Math.sin(dLon / 2);
        double a = sinLat * sinLat + Math.cos(lat1) * Math.cos(lat2) * sinLon * sinLon;
        return 2 * Geo.EARTH_RADIUS_M * Math.asin(Math.min(1.0, Math.sqrt(a)));
    }

    /** {@code Geo.bearingRad} as it was written. */
    private static double formerBearingRad(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg) {
        double lat1 = Math.toRadians(lat1Deg);
        double lat2 = Math.toRadians(lat2Deg);
        double dLon = Math.toRadians(lon2Deg - lon1Deg);
        double y = Math.sin(dLon) * Math.cos(lat2);
        double x = Math.cos(lat1) * Math.sin(lat2) - Math.sin(lat1) * Math.cos(lat2) * Math.cos(dLon);
        if (x == 0 && y == 0) {
            return 0;
        }
        double b = Math.atan2(y, x);
        return b < 0 ? b + 2 * Math.PI : b;
    }

    @Test
    void geoFormulasKeepTheirBits() {
        Random random = new Random(7);
        for (int i = 0; i < 200_000; i++) {
            double lat1 = -90 + 180 * random.nextDouble();
            double lon1 = -180 + 360 * random.nextDouble();
            double scale = Math.pow(10, -random.nextInt(9));
            double lat2 = Math.max(-90, Math.min(90, lat1 + (random.nextDouble() - 0.5) * scale));
            double lon2 = lon1 + (random.nextDouble() - 0.5) * scale;
            assertEquals(
                    Double.doubleToLongBits(formerDistanceM(lat1, lon1, lat2, lon2)),
                    Double.doubleToLongBits(Geo.distanceM(lat1, lon1, lat2, lon2)));
            assertEquals(
                    Double.doubleToLongBits(formerBearingRad(lat1, lon1, lat2, lon2)),
                    Double.doubleToLongBits(Geo.bearingRad(lat1, lon1, lat2, lon2)));
        }
    }
}
