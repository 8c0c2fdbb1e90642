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
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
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
 * has 0.2 m steps, so rounding errs by at most 0.1 m; 0.2 m after GPX's 1-decimal output), time to
 * the second (FIT timestamps are whole seconds: at most 0.5 s of rounding, 0 for FIT input), speed
 * 0.0005 m/s, heart rate, cadence, power and temperature equal (integers in FIT; fractional GPX
 * values are rounded to the nearest).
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
        return files.stream()
                .map(f -> DynamicTest.dynamicTest(root.relativize(f).toString(), () -> {
                    GPX gpx;
                    try {
                        gpx = reader.read(f);
                    } catch (FitFormatException e) {
                        assertTrue(
                                f.toString().contains("/invalid/"), "only fit/invalid/ files may be unreadable: " + e);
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

    /**
     * GPX → FIT (course, and activity when every point is timed) → GPX on every readable corpus
     * GPX file, through {@link GPXFileReader} and {@link GPXFileWriter}. Paths FIT cannot hold are
     * refused with an {@link IllegalArgumentException} naming the point (times before 1998-07-03);
     * empty paths are skipped.
     */
    @TestFactory
    Stream<DynamicTest> gpxToFitToGpxOnEveryReadableCorpusFile() {
        Path root = TestData.corpus();
        List<Path> files = TestData.files("gpx", "gpx");
        assertTrue(files.size() > 100, "corpus GPX files: " + files.size());
        return files.stream()
                .map(f -> DynamicTest.dynamicTest(root.relativize(f).toString(), () -> {
                    GPX gpx;
                    try {
                        gpx = new GPXFileReader().read(f);
                    } catch (IOException e) {
                        return; // malformed on purpose (gpx/edge/): the GPX reader's tests cover them
                    }
                    for (GPXPath path : gpx.getPaths()) {
                        if (path.isEmpty()) {
                            continue;
                        }
                        if (!representable(path)) {
                            IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(
                                    IllegalArgumentException.class, () -> writer.toBytes(path, FitFileType.COURSE));
                            assertTrue(e.getMessage().contains("cannot be written to FIT"), e.getMessage());
                            continue;
                        }
                        GPX viaFit = assertRoundTrip(path, FitFileType.COURSE, 0.5);
                        assertGpxAfterFit(path, viaFit);
                        if (path.count(PropertyKeys.time) == path.size()) {
                            double span = path.get(PropertyKeys.time, path.size() - 1) - path.get(PropertyKeys.time, 0);
                            if (span > FitUnits.MAX_DURATION_S) {
                                IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(
                                        IllegalArgumentException.class,
                                        () -> writer.toBytes(path, FitFileType.ACTIVITY));
                                assertTrue(e.getMessage().contains("49.7 days"), e.getMessage());
                            } else {
                                assertRoundTrip(path, FitFileType.ACTIVITY, 0.5);
                            }
                        }
                    }
                }));
    }

    private static boolean representable(GPXPath path) {
        for (int i = 0; i < path.size(); i++) {
            double t = path.get(PropertyKeys.time, i);
            if (!Double.isNaN(t) && !FitUnits.isRepresentable(FitUnits.unixToFitSeconds(t))) {
                return false;
            }
        }
        return true;
    }

    /** The full chain: the FIT read back, written as GPX and read again, still matches the input. */
    private void assertGpxAfterFit(GPXPath in, GPX viaFit) throws Exception {
        ByteArrayOutputStream gpxOut = new ByteArrayOutputStream();
        new GPXFileWriter().write(viaFit, gpxOut);
        GPX again = new GPXFileReader().read(new ByteArrayInputStream(gpxOut.toByteArray()), "round trip.gpx");
        assertEquals(1, again.getPaths().size());
        GPXPath out = again.getPaths().get(0);
        assertEquals(in.size(), out.size(), "point count after GPX -> FIT -> GPX");
        List<String> errors = new ArrayList<>();
        GPXPath expectedTimes = expectedTimes(in);
        // viaFit is a course: an untimed input was timed at the constant course speed
        boolean timedAtCourseSpeed =
                in.count(PropertyKeys.time) < in.size() || PathTimes.of(in).saysUntimed();
        for (int i = 0; i < in.size() && errors.size() < 10; i++) {
            near(errors, i, PropertyKeys.lat, in, out, 1e-7);
            near(errors, i, PropertyKeys.lon, in, out, 1e-7);
            if (eleInFitRange(in, i)) {
                near(errors, i, PropertyKeys.ele, in, out, 0.2);
            }
            if (!timedAtCourseSpeed) {
                near(errors, i, PropertyKeys.time, expectedTimes, out, 0);
            }
            sensor(errors, i, PropertyKeys.heartRate, in, out);
            sensor(errors, i, PropertyKeys.cadence, in, out);
            sensor(errors, i, PropertyKeys.power, in, out);
            sensor(errors, i, PropertyKeys.temperature, in, out);
        }
        assertEquals(List.of(), errors, "GPX -> FIT -> GPX of " + in.getName());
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

    private GPX assertRoundTrip(GPXPath in, FitFileType type, double timeTolS) throws Exception {
        // a course keeps the recorded times here (by default its stops are taken out: FitWriteWarningsTest)
        byte[] fit = writer.toBytes(
                in, type, FitWriteOptions.defaults().withCourseTiming(FitWriteOptions.CourseTiming.RECORDED));
        List<Mesg> mesgs = decodeChecked(fit);
        assertTimestampsAscending(mesgs);
        FitValidator.assertValid(fit, type + " of " + in.getName());
        assertEquals(in.size(), records(mesgs).size(), "record count = point count");

        GPX back = reader.read(new ByteArrayInputStream(fit), type + " of " + in.getName());
        assertEquals(1, back.getPaths().size());
        GPXPath out = back.getPaths().get(0);
        assertEquals(in.size(), out.size(), "point count");
        List<String> errors = new ArrayList<>();
        GPXPath expectedTimes = expectedTimes(in);
        // an untimed course is timed at the constant course speed: every point gets a time
        // and so is one whose times say it is untimed (one instant, or stepping back: PathTimes)
        boolean timedAtCourseSpeed = type == FitFileType.COURSE
                && (in.count(PropertyKeys.time) < in.size() || PathTimes.of(in).saysUntimed());
        for (int i = 0; i < in.size() && errors.size() < 10; i++) {
            near(errors, i, PropertyKeys.lat, in, out, 1e-7);
            near(errors, i, PropertyKeys.lon, in, out, 1e-7);
            if (eleInFitRange(in, i)) {
                near(errors, i, PropertyKeys.ele, in, out, 0.1 + 1e-9);
            }
            if (timedAtCourseSpeed) {
                if (!timed(out, i) || (i > 0 && out.get(PropertyKeys.time, i) < out.get(PropertyKeys.time, i - 1))) {
                    errors.add("point " + i + ": course time missing or decreasing");
                }
            } else {
                near(errors, i, PropertyKeys.time, expectedTimes, out, 0);
            }
            if (!timedAtCourseSpeed
                    && expectedTimes.get(PropertyKeys.time, i) == Math.round(in.get(PropertyKeys.time, i))) {
                near(errors, i, PropertyKeys.time, in, out, timeTolS + 1e-6);
            }
            sensor(errors, i, PropertyKeys.heartRate, in, out);
            sensor(errors, i, PropertyKeys.cadence, in, out);
            sensor(errors, i, PropertyKeys.power, in, out);
            sensor(errors, i, PropertyKeys.temperature, in, out);
            if (!Double.isNaN(in.get(PropertyKeys.speed, i))) {
                near(errors, i, PropertyKeys.speed, in, out, 0.0005 + 1e-9);
            }
            // segments travel as timer stop/start events, which need a time on both sides; an
            // activity also pauses over a gap longer than the pause threshold, a new segment read back
            // unless the records' distance counted the move across it (FitFileReader: travel, not a gap)
            if (i > 0 && timed(in, i - 1) && timed(in, i) && !timedAtCourseSpeed) {
                double gap = expectedTimes.get(PropertyKeys.time, i) - expectedTimes.get(PropertyKeys.time, i - 1);
                double moveM = io.github.glandais.gpx.data.Geo.distanceM(
                        out.get(PropertyKeys.lat, i - 1),
                        out.get(PropertyKeys.lon, i - 1),
                        out.get(PropertyKeys.lat, i),
                        out.get(PropertyKeys.lon, i));
                boolean counted = moveM >= FitFileReader.MIN_COUNTED_MOVE_M;
                boolean inBreak = in.getSegment(i) != in.getSegment(i - 1)
                        || (type == FitFileType.ACTIVITY
                                && gap > FitWriteOptions.DEFAULT_PAUSE_THRESHOLD_S
                                && !counted);
                boolean outBreak = out.getSegment(i) != out.getSegment(i - 1);
                if (inBreak != outBreak) {
                    errors.add("point " + i + ": segment break " + inBreak + " -> " + outBreak);
                }
            }
        }
        assertEquals(List.of(), errors, type + " round trip of " + in.getName());
        // each step moves by at most two half-semicircle roundings (2 × 6.6 mm); the travel distance
        // of the input with the segments read back (a pause over which nothing moved is a gap)
        GPXPath expectedTravel = in.copy();
        for (int i = 0; i < in.size(); i++) {
            expectedTravel.setSegment(i, out.getSegment(i));
        }
        expectedTravel.computeArrays();
        assertEquals(expectedTravel.getTotalDistanceM(), out.getTotalDistanceM(), 0.014 * in.size());
        if (in.getActivityType() != null) {
            assertEquals(FitFileWriter.sport(in.getActivityType()), FitFileWriter.sport(out.getActivityType()));
        }
        return back;
    }

    /**
     * The times the writer must produce: the input rounded to whole seconds, with clock glitches
     * repaired by {@link FitFileWriter#makeAscending} (tested on its own in FitFileWriterTest).
     */
    private static GPXPath expectedTimes(GPXPath in) {
        long[] fit = new long[in.size()];
        for (int i = 0; i < fit.length; i++) {
            double t = in.get(PropertyKeys.time, i);
            fit[i] = Double.isNaN(t) ? FitRecords.NO_TIME : FitUnits.unixToFitSeconds(t);
        }
        FitFileWriter.makeAscending(fit);
        GPXPath e = new GPXPath("expected times", PathType.TRACK);
        for (int i = 0; i < fit.length; i++) {
            int k = e.addPoint(0, 0);
            e.set(PropertyKeys.time, k, fit[i] == FitRecords.NO_TIME ? Double.NaN : FitUnits.fitToUnixSeconds(fit[i]));
        }
        return e;
    }

    private static boolean timed(GPXPath p, int i) {
        return !Double.isNaN(p.get(PropertyKeys.time, i));
    }

    /** FIT altitude starts at -500 m: lower (GPS garbage) is clamped, as the writer documents. */
    private static boolean eleInFitRange(GPXPath p, int i) {
        double e = p.get(PropertyKeys.ele, i);
        return Double.isNaN(e) || e >= -500;
    }

    /** FIT stores these as integers: equal for integral input, else rounded to the nearest. */
    private static void sensor(List<String> errors, int i, PropertyKeys key, GPXPath in, GPXPath out) {
        double a = in.get(key, i);
        near(errors, i, key, in, out, a == Math.rint(a) ? 0 : 0.5);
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
