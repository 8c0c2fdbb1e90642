package io.github.glandais.gpx.io.fit;

import static io.github.glandais.gpx.io.fit.FitTestSupport.assertTimestampsAscending;
import static io.github.glandais.gpx.io.fit.FitTestSupport.decodeChecked;
import static io.github.glandais.gpx.io.fit.FitTestSupport.records;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Mesg;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

/**
 * Write → read round trips through FIT. Tolerances: lat/lon 1e-7° (a semicircle is 180/2^31 ≈
 * 8.4e-8°, so rounding to the nearest one errs by at most 4.2e-8°), elevation 0.1 m (FIT altitude
 * has 0.2 m steps; the reader's input is already on them), time to the second (FIT timestamps are
 * whole seconds: at most 0.5 s of rounding, 0 for FIT input), speed 0.0005 m/s, heart rate,
 * cadence, power and temperature equal (integers in FIT).
 */
class FitRoundTripTest {

    private final FitFileReader reader = new FitFileReader();
    private final FitFileWriter writer = new FitFileWriter();

    /** FIT → model → FIT (course and activity) → model, on every strictly readable corpus file. */
    @TestFactory
    Stream<DynamicTest> fitToFitOnEveryReadableCorpusFile() {
        Path root = TestData.corpus();
        List<Path> files = TestData.files("fit", "fit");
        assertTrue(files.size() > 30, "corpus FIT files: " + files.size());
        return files.stream().map(f -> DynamicTest.dynamicTest(root.relativize(f).toString(), () -> {
            GPX gpx;
            try {
                gpx = reader.read(f);
            } catch (FitFormatException e) {
                assertTrue(f.toString().contains("/invalid/"), "only fit/invalid/ files may be unreadable: " + e);
                return;
            }
            for (GPXPath path : gpx.getPaths()) {
                assertRoundTrip(path, FitFileType.COURSE, 0);
                if (path.count(PropertyKeys.time) == path.size()) {
                    assertRoundTrip(path, FitFileType.ACTIVITY, 0);
                }
            }
        }));
    }

    /** Model (as a GPX reader builds it: millisecond times, 7+ decimals) → FIT → model. */
    @Test
    void gpxLikePathSurvivesFitWithinTolerances() throws Exception {
        Random random = new Random(7);
        GPXPath path = new GPXPath("GPX ride", PathType.TRACK);
        double t = FitTestSupport.START_S + 0.123;
        for (int i = 0; i < 2000; i++) {
            int k = path.addPoint(44.1 + i * 3.3e-5 + random.nextDouble() * 1e-6, 5.2 + i * 4.1e-5);
            t += 0.8 + random.nextDouble() * 1.5;
            path.set(PropertyKeys.time, k, t);
            path.set(PropertyKeys.ele, k, 350 + 80 * Math.sin(i / 100.0) + random.nextDouble() * 0.01);
            if (i % 13 != 0) {
                path.set(PropertyKeys.heartRate, k, 100 + random.nextInt(80));
            }
            if (i % 17 != 0) {
                path.set(PropertyKeys.power, k, random.nextInt(600));
            }
            path.set(PropertyKeys.cadence, k, 60 + random.nextInt(50));
            if (i % 5 == 0) {
                path.set(PropertyKeys.temperature, k, -5 + random.nextInt(40));
            }
            path.setSegment(k, i / 700);
        }
        path.computeArrays();
        assertRoundTrip(path, FitFileType.ACTIVITY, 0.5);
        assertRoundTrip(path, FitFileType.COURSE, 0.5);
    }

    /** GPSBabel GPX files (no sensor data) through FIT. */
    @Test
    void gpsbabelGpxFilesSurviveFit() throws Exception {
        for (String name : List.of(
                "gpx/cycling/gpsbabel_garmin-edge-800-output.gpx",
                "gpx/cycling/gpsbabel_wahoo-element-bolt.gpx",
                "expected/gpsbabel-fit2gpx/garmin-forerunner-10-output.gpx")) {
            List<ExpectedGpx.Pt> pts = ExpectedGpx.trackPoints(TestData.file(name));
            GPXPath path = new GPXPath(name, PathType.TRACK);
            for (ExpectedGpx.Pt p : pts) {
                int k = path.addPoint(p.lat(), p.lon());
                path.set(PropertyKeys.ele, k, p.ele());
                path.set(PropertyKeys.time, k, p.time() == null ? Double.NaN : GPXPath.toEpochSeconds(p.time()));
                path.setSegment(k, p.segment());
            }
            path.computeArrays();
            assertRoundTrip(path, FitFileType.ACTIVITY, 0);
            assertRoundTrip(path, FitFileType.COURSE, 0);
        }
    }

    private void assertRoundTrip(GPXPath in, FitFileType type, double timeTolS) throws Exception {
        byte[] fit = writer.toBytes(in, type);
        List<Mesg> mesgs = decodeChecked(fit);
        assertTimestampsAscending(mesgs);
        assertEquals(in.size(), records(mesgs).size(), "record count = point count");

        GPX back = reader.read(new ByteArrayInputStream(fit), type + " of " + in.getName());
        assertEquals(1, back.getPaths().size());
        GPXPath out = back.getPaths().get(0);
        assertEquals(in.size(), out.size(), "point count");
        List<String> errors = new ArrayList<>();
        int glitches = 0;
        for (int i = 0; i < in.size() && errors.size() < 10; i++) {
            near(errors, i, PropertyKeys.lat, in, out, 1e-7);
            near(errors, i, PropertyKeys.lon, in, out, 1e-7);
            near(errors, i, PropertyKeys.ele, in, out, 0.1 + 1e-9);
            if (inOrder(in, i)) {
                near(errors, i, PropertyKeys.time, in, out, timeTolS + 1e-6);
            } else {
                glitches++; // repaired by FitFileWriter.makeAscending, checked in its own test
            }
            near(errors, i, PropertyKeys.heartRate, in, out, 0);
            near(errors, i, PropertyKeys.cadence, in, out, 0);
            near(errors, i, PropertyKeys.power, in, out, 0);
            near(errors, i, PropertyKeys.temperature, in, out, 0);
            near(errors, i, PropertyKeys.speed, in, out, 0.0005 + 1e-9);
            if (in.getSegment(i) != out.getSegment(i)) {
                errors.add("point " + i + " segment " + in.getSegment(i) + " -> " + out.getSegment(i));
            }
        }
        assertEquals(List.of(), errors, type + " round trip of " + in.getName());
        assertTrue(glitches <= 6, glitches + " points next to clock glitches");
        assertEquals(in.getTotalDistanceM(), out.getTotalDistanceM(), in.getTotalDistanceM() * 1e-6 + 0.01);
        if (in.getActivityType() != null) {
            assertEquals(FitFileWriter.sport(in.getActivityType()), FitFileWriter.sport(out.getActivityType()));
        }
    }

    /** Whether point i's time is ordered with its neighbours (else the writer repairs it). */
    private static boolean inOrder(GPXPath p, int i) {
        double t = p.get(PropertyKeys.time, i);
        boolean afterPrevious = i == 0 || !(t < p.get(PropertyKeys.time, i - 1));
        boolean beforeNext = i == p.size() - 1 || !(t > p.get(PropertyKeys.time, i + 1));
        return afterPrevious && beforeNext;
    }

    private static void near(List<String> errors, int i, PropertyKeys key, GPXPath in, GPXPath out, double tol) {
        double a = in.get(key, i);
        double b = out.get(key, i);
        boolean ok = Double.isNaN(a) ? Double.isNaN(b) : Math.abs(a - b) <= tol;
        if (!ok) {
            errors.add("point " + i + " " + key + ": " + a + " -> " + b);
        }
    }
}
