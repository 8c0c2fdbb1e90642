package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class FitFileReaderTest {

    private final FitFileReader reader = new FitFileReader();

    // ---- EXPECTED.md 3a: GPSBabel FIT -> GPX ----

    @ParameterizedTest(name = "{0}")
    @CsvSource({
        "fit/gps_only/gpsbabel_garmin-edge-800.fit, gpx/cycling/gpsbabel_garmin-edge-800-output.gpx, 1286",
        "fit/hr/gpsbabel_wahoo-element-bolt.fit, gpx/cycling/gpsbabel_wahoo-element-bolt.gpx, 1101",
        "fit/gps_only/gpsbabel_fit-sample.fit, expected/gpsbabel-fit2gpx/fit-sample.gpx, 533",
        "fit/gps_only/gpsbabel_garmin-edge-200-output.fit, expected/gpsbabel-fit2gpx/garmin-edge-200-output.gpx, 22",
        "fit/gps_only/gpsbabel_garmin-oregon-700.fit, expected/gpsbabel-fit2gpx/garmin-oregon-700-output.gpx, 997",
        "fit/gps_only/gpsbabel_garmin-forerunner-10.fit, expected/gpsbabel-fit2gpx/garmin-forerunner-10-output.gpx, 514",
    })
    void matchesGpsbabelFitToGpx(String fit, String gpx, int points) throws Exception {
        GPX read = reader.read(TestData.file(fit));
        assertEquals(1, read.getPaths().size());
        assertGpsbabelPoints(read.getPaths().get(0), TestData.file(gpx), points);
    }

    /** Same points, lat/lon within 1e-6° (GPSBabel prints 9 decimals), times exact, same segments. */
    private static void assertGpsbabelPoints(GPXPath path, Path expectedGpx, int points) throws Exception {
        List<ExpectedGpx.Pt> expected = ExpectedGpx.trackPoints(expectedGpx);
        assertEquals(points, expected.size(), "EXPECTED.md count of " + expectedGpx);
        assertEquals(points, path.size());
        for (int i = 0; i < points; i++) {
            ExpectedGpx.Pt e = expected.get(i);
            assertEquals(e.lat(), path.get(PropertyKeys.lat, i), 1e-6, "lat of point " + i);
            assertEquals(e.lon(), path.get(PropertyKeys.lon, i), 1e-6, "lon of point " + i);
            Instant t = GPXPath.toInstant(path.get(PropertyKeys.time, i));
            assertEquals(e.time(), t, "time of point " + i);
            if (!Double.isNaN(e.ele())) {
                assertEquals(e.ele(), path.get(PropertyKeys.ele, i), 0.0011, "ele of point " + i);
            }
            assertEquals(e.segment(), path.getSegment(i), "segment of point " + i);
        }
    }

    @Test
    void badEndianLezyneFailsStrictlyAndReadsLikeGpsbabelRecoveryModeLeniently() throws Exception {
        Path fit = TestData.file("fit/invalid/gpsbabel_lezyne_super_gps-bad-endian.fit");
        // its file CRC does not match either: the strict reader stops there, before decoding
        FitFormatException e = assertThrows(FitFormatException.class, () -> reader.read(fit));
        assertTrue(e.getMessage().startsWith(fit.toString() + ": file CRC mismatch"), e.getMessage());
        assertEquals(Files.size(fit) - 2, e.getByteOffset());

        FitReadResult r = FitFileReader.lenient().readDetailed(fit);
        assertEquals(2, r.warnings().size(), r.warnings().toString());
        assertTrue(r.warnings().get(0).contains("CRC"), r.warnings().toString());
        String decodeWarning = r.warnings().get(1);
        assertTrue(decodeWarning.contains("Endian"), decodeWarning);
        assertTrue(decodeWarning.contains("(after 804 records)"), decodeWarning);
        assertEquals(804, r.recordCount());
        assertGpsbabelPoints(
                r.gpx().getPaths().get(0), TestData.file("gpx/cycling/gpsbabel_lezyne_super_gps.gpx"), 804);
    }

    /**
     * EXPECTED.md 3a, FIT writing: GPSBabel's course of fitwrite-track.gpx and ours both read back
     * as its 64 points, 12 with elevation (GPSBabel fills in the 12 missing times, we leave them out).
     */
    @Test
    void gpsbabelFitwriteCourseAndOursReadAsTheSame64Points() throws Exception {
        List<ExpectedGpx.Pt> pts =
                ExpectedGpx.trackPoints(TestData.file("expected/gpsbabel-fitwrite/fitwrite-track.gpx"));
        assertEquals(64, pts.size());
        GPX theirs = reader.read(TestData.file("expected/gpsbabel-fitwrite/fitwrite-track.fit"));
        assertEquals("meridian", theirs.getName());
        assertEquals(12, theirs.getWaypoints().size(), "course points as waypoints");
        GPXPath t = theirs.getPaths().get(0);
        assertEquals(64, t.size());
        assertEquals(12, t.count(PropertyKeys.ele));
        assertEquals(64, t.count(PropertyKeys.time));

        GPXPath input = new GPXPath("meridian", PathType.TRACK);
        for (ExpectedGpx.Pt p : pts) {
            int k = input.addPoint(p.lat(), p.lon());
            input.set(PropertyKeys.ele, k, p.ele());
            input.set(PropertyKeys.time, k, p.time() == null ? Double.NaN : GPXPath.toEpochSeconds(p.time()));
        }
        byte[] ours = new FitFileWriter().toBytes(input, FitFileType.COURSE);
        GPXPath o = reader.read(new ByteArrayInputStream(ours), "ours.fit")
                .getPaths()
                .get(0);
        assertEquals(64, o.size());
        assertEquals(12, o.count(PropertyKeys.ele));
        assertEquals(64, o.count(PropertyKeys.time), "the 12 untimed points get interpolated times");
        for (int i = 0; i < 64; i++) {
            assertEquals(t.get(PropertyKeys.lat, i), o.get(PropertyKeys.lat, i), 1e-7, "lat " + i);
            assertEquals(t.get(PropertyKeys.lon, i), o.get(PropertyKeys.lon, i), 1e-7, "lon " + i);
            double e = t.get(PropertyKeys.ele, i);
            if (!Double.isNaN(e)) {
                assertEquals(e, o.get(PropertyKeys.ele, i), 0.2, "ele " + i);
            }
            double time = o.get(PropertyKeys.time, i);
            if (pts.get(i).time() != null) {
                assertEquals(t.get(PropertyKeys.time, i), time, 1.0, "time " + i + " (sub-second input)");
            } else if (i > 0) {
                // interpolated by distance between the timed neighbours (GPSBabel fills them its own way)
                assertTrue(time >= o.get(PropertyKeys.time, i - 1), "interpolated time " + i);
            }
        }
    }

    // ---- EXPECTED.md 3b: fitparse record CSVs ----

    private static final DateTimeFormatter JAVA_DATE =
            DateTimeFormatter.ofPattern("EEE MMM dd HH:mm:ss zzz yyyy", Locale.ENGLISH);

    @ParameterizedTest(name = "{0}")
    @CsvSource({
        "fit/hr/fitparse_garmin-edge-500-activity.fit, expected/fitparse-records/garmin-edge-500-activity-records.csv, 10686",
        "fit/hr/fitparse_garmin-edge-820-bike.fit, expected/fitparse-records/garmin-edge-820-bike-records.csv, 15",
        "fit/hr/fitparse_garmin-fenix-5-bike.fit, expected/fitparse-records/garmin-fenix-5-bike-records.csv, 19",
    })
    void matchesFitparseRecordCsv(String fit, String csv, int rows) throws Exception {
        FitRecords r = onlyFile(TestData.file(fit)).records();
        List<String> lines = Files.readAllLines(TestData.file(csv));
        assertEquals(
                "timestamp,heart_rate,cadence,speed,distance,position_lat,position_long,altitude,temperature",
                lines.get(0));
        assertEquals(rows, lines.size() - 1);
        assertEquals(rows, r.size());
        // Where the record has no value the CSVs show an empty cell or a filler: 0 for cadence,
        // the previous row's position. Such cells must be exactly that filler.
        List<String> mismatches = new ArrayList<>();
        String[] previous = null;
        for (int i = 0; i < rows; i++) {
            String[] c = lines.get(i + 1).split(",", -1);
            long unix = ZonedDateTime.parse(c[0], JAVA_DATE).toEpochSecond();
            check(mismatches, i, "timestamp", unix, r.fitTime[i] + FitUnits.FIT_EPOCH_UNIX_S, 0);
            check(mismatches, i, "heart_rate", c[1], r.hrBpm[i], 0);
            if (Double.isNaN(r.cadenceRpm[i]) && !c[2].isEmpty()) {
                check(mismatches, i, "cadence filler", c[2], 0, 0);
            } else {
                check(mismatches, i, "cadence", c[2], r.cadenceRpm[i], 0);
            }
            check(mismatches, i, "speed", c[3], r.speedMs[i], 1e-9);
            check(mismatches, i, "distance", c[4], r.distM[i], 1e-9);
            if (r.latSc[i] == FitRecords.NO_POSITION) {
                assertNotNull(previous, "row " + i);
                check(mismatches, i, "position_lat filler", c[5], Double.parseDouble(previous[5]), 0);
                check(mismatches, i, "position_long filler", c[6], Double.parseDouble(previous[6]), 0);
            } else {
                check(mismatches, i, "position_lat", c[5], r.latSc[i], 0);
                check(mismatches, i, "position_long", c[6], r.lonSc[i], 0);
            }
            check(mismatches, i, "altitude", c[7], r.eleM[i], 1e-9);
            check(mismatches, i, "temperature", c[8], r.temperatureC[i], 0);
            previous = c;
        }
        assertEquals(
                List.of(), mismatches.subList(0, Math.min(20, mismatches.size())), mismatches.size() + " mismatches");
    }

    @Test
    void matchesFitparseCompressedSpeedDistanceCsv() throws Exception {
        FitRecords r = onlyFile(TestData.file("fit/other/fitparse_compressed-speed-distance.fit"))
                .records();
        List<String> lines =
                Files.readAllLines(TestData.file("expected/fitparse-records/compressed-speed-distance-records.csv"));
        assertEquals(754, lines.size() - 1);
        assertEquals(755, r.size());
        // the first record has only a timestamp, 17217864: device time (< 0x10000000), kept raw
        assertEquals(17217864L, r.fitTime[0]);
        assertTrue(Double.isNaN(r.hrBpm[0]) && Double.isNaN(r.speedMs[0]));
        List<String> mismatches = new ArrayList<>();
        for (int i = 0; i < 754; i++) {
            String[] c = lines.get(i + 1).split(",", -1);
            int k = i + 1;
            check(mismatches, i, "timestamp", Long.parseLong(c[0]), r.fitTime[k], 0);
            check(mismatches, i, "heart_rate", c[1], r.hrBpm[k], 0);
            check(mismatches, i, "speed", c[2], r.speedMs[k], 1e-9);
            // 1/16 m in the compressed field, stored by the SDK in the 0.01 m distance field
            check(mismatches, i, "distance", c[3], r.distM[k], 0.005 + 1e-9);
            check(mismatches, i, "cadence", c[4], r.cadenceRpm[k], 0);
        }
        assertEquals(
                List.of(), mismatches.subList(0, Math.min(20, mismatches.size())), mismatches.size() + " mismatches");
    }

    private static void check(
            List<String> mismatches, int row, String field, String expected, double actual, double tol) {
        double e = expected.isEmpty() || expected.equals("null") || expected.equals("None")
                ? Double.NaN
                : Double.parseDouble(expected);
        check(mismatches, row, field, e, actual, tol);
    }

    private static void check(
            List<String> mismatches, int row, String field, double expected, double actual, double tol) {
        boolean ok = Double.isNaN(expected) ? Double.isNaN(actual) : Math.abs(expected - actual) <= tol;
        if (!ok) {
            mismatches.add("row " + row + " " + field + ": expected " + expected + ", got " + actual);
        }
    }

    private FitDecodedFile onlyFile(Path fit) throws IOException {
        List<String> warnings = new ArrayList<>();
        List<FitDecodedFile> files = reader.decode(Files.readAllBytes(fit), fit.toString(), warnings);
        assertEquals(1, files.size());
        assertEquals(List.of(), warnings);
        return files.get(0);
    }

    // ---- EXPECTED.md 3b error expectations (fitparse test.py) ----

    @ParameterizedTest(name = "{0}")
    @CsvSource({
        // file, expected text, expected byte offset
        "fit/invalid/fitparse_activity-filecrc.fit, file CRC mismatch, 769",
        "fit/invalid/fitparse_activity-activity-filecrc.fit, file CRC mismatch, 1540",
        "fit/invalid/fitparse_activity-unexpected-eof.fit, truncated FIT file, 768",
        "fit/invalid/fitparse_activity-settings-corruptheader.fit, chained FIT file: not a FIT file, 771",
        "fit/invalid/fitparse_activity-settings-nodata.fit, truncated FIT file, 786",
    })
    void corruptFilesRaiseFitFormatExceptionWithTheirPosition(String fit, String text, long offset) throws Exception {
        Path file = TestData.file(fit);
        FitFormatException e = assertThrows(FitFormatException.class, () -> reader.read(file));
        assertEquals(file.toString(), e.getSourceName());
        assertTrue(e.getMessage().startsWith(file + ": " + text), e.getMessage());
        assertEquals(offset, e.getByteOffset(), e.getMessage());
        assertTrue(e.getMessage().contains("at byte " + offset), e.getMessage());
        // leniently, the 14 records before the problem are kept and the problem is reported
        FitReadResult r = FitFileReader.lenient().readDetailed(file);
        assertFalse(r.warnings().isEmpty());
        assertTrue(r.recordCount() >= 14, "records " + r.recordCount());
        assertTrue(r.pointCount() >= 14);
    }

    @Test
    void chainedFilesAreReadOneAfterTheOther() throws Exception {
        Path file = TestData.file("fit/other/fitparse_activity-settings_chained.fit");
        List<String> warnings = new ArrayList<>();
        List<FitDecodedFile> files = reader.decode(Files.readAllBytes(file), file.toString(), warnings);
        assertEquals(2, files.size());
        assertEquals(com.garmin.fit.File.ACTIVITY, files.get(0).fileType());
        assertEquals(com.garmin.fit.File.SETTINGS, files.get(1).fileType());
        assertEquals(14, files.get(0).records().size());
        assertEquals(0, files.get(1).records().size());
        GPX gpx = reader.read(file);
        assertEquals(1, gpx.getPaths().size(), "the settings file has no record: no path");
        assertEquals(14, gpx.getPaths().get(0).size());
        assertEquals(List.of(), warnings);
    }

    @Test
    void elemntBoltWithoutApplicationIdDecodes() throws Exception {
        FitReadResult r = reader.readDetailed(TestData.file("fit/invalid/fitparse_elemnt-bolt-no-application-id.fit"));
        assertEquals(132, r.recordCount());
        assertEquals(131, r.pointCount());
        GPXPath p = r.gpx().getPaths().get(0);
        assertEquals(114, p.count(PropertyKeys.power), "115 records have power, one of them no position");
        assertEquals(0, p.count(PropertyKeys.heartRate));
    }

    // ---- EXPECTED.md 3c: HR merge ----

    @Test
    void hrMessagesAreMergedIntoEveryRecord() throws Exception {
        Path file = TestData.file("fit/other/garminsdk_HrmPluginTestActivity.fit");
        FitDecodedFile f = onlyFile(file);
        FitRecords r = f.records();
        assertEquals(310, r.size());
        assertEquals(114, f.hrMessageCount());
        for (int i = 0; i < r.size(); i++) {
            assertFalse(Double.isNaN(r.hrBpm[i]), "record " + i + " has a merged heart rate");
            assertTrue(r.hrBpm[i] >= 40 && r.hrBpm[i] <= 200, "record " + i + ": " + r.hrBpm[i]);
        }
        // without the merge only 84 records carry a heart rate (EXPECTED.md 3c)
        int native_ = 0;
        for (com.garmin.fit.RecordMesg m :
                FitTestSupport.records(FitTestSupport.decodeChecked(Files.readAllBytes(file)))) {
            if (m.getHeartRate() != null) {
                native_++;
            }
        }
        assertEquals(84, native_);
        // the walk has no GPS position: no point, every record counted as skipped
        FitReadResult result = reader.readDetailed(file);
        assertEquals(310, result.recordsWithoutPosition());
        assertEquals(310, result.skippedRecords());
        assertEquals(0, result.pointCount());
        assertEquals(114, result.hrMessageCount());
    }

    // ---- EXPECTED.md 3d: BWR record counts ----

    @Test
    void bwrHas32412RecordsOf32408WithPosition() throws Exception {
        FitReadResult r = reader.readDetailed(TestData.file("fit/hr_power/bwr_San_Diego_Waffle_Ride.fit"));
        assertEquals(32412, r.recordCount());
        assertEquals(4, r.recordsWithoutPosition());
        assertEquals(4, r.skippedRecords());
        assertEquals(1, r.gpx().getPaths().size());
        GPXPath p = r.gpx().getPaths().get(0);
        assertEquals(32408, p.size());
        assertEquals("cycling", p.getActivityType());
        assertEquals(PathType.TRACK, p.getType());
        assertTrue(p.count(PropertyKeys.power) > 32000);
        assertTrue(p.count(PropertyKeys.heartRate) > 32000);
        assertEquals(32408, p.count(PropertyKeys.time));
        assertEquals(10.17, (p.get(PropertyKeys.time, p.size() - 1) - p.get(PropertyKeys.time, 0)) / 3600, 0.01);
        assertEquals(List.of(), r.warnings());

        FitReadResult held = reader.withPositionlessRecords(PositionlessRecords.HOLD_LAST_POSITION)
                .readDetailed(TestData.file("fit/hr_power/bwr_San_Diego_Waffle_Ride.fit"));
        assertEquals(32412, held.pointCount());
        assertEquals(4, held.recordsWithoutPosition());
        assertEquals(0, held.skippedRecords());
    }

    @Test
    void holdLastPositionKeepsPositionlessRecordsAtTheLastFix() throws Exception {
        Path file = TestData.file("fit/gps_only/gpsbabel_fit-sample.fit");
        GPX skip = reader.read(file);
        GPX held = reader.withPositionlessRecords(PositionlessRecords.HOLD_LAST_POSITION)
                .read(file);
        assertEquals(533, skip.getPointCount());
        assertEquals(540, held.getPointCount());
        GPXPath h = held.getPaths().get(0);
        assertEquals(
                skip.getPaths().get(0).getTotalDistanceM(), h.getTotalDistanceM(), 1e-6, "held points add no distance");
    }

    // ---- multisport, non-activity ----

    @Test
    void multisportGivesOnePathPerSession() throws Exception {
        FitReadResult r =
                reader.readDetailed(TestData.file("fit/multisport/fitparse_activity-large-fenix2-multisport.fit"));
        assertEquals(24239, r.recordCount());
        List<GPXPath> paths = r.gpx().getPaths();
        assertTrue(paths.size() > 1 && paths.size() <= 7, "paths: " + paths.size());
        List<String> sports = new ArrayList<>();
        long points = 0;
        double lastEnd = Double.NEGATIVE_INFINITY;
        for (GPXPath p : paths) {
            sports.add(p.getActivityType());
            assertTrue(
                    p.getName().startsWith(p.getActivityType() + " (session "),
                    "named by sport and session: " + p.getName());
            points += p.size();
            assertTrue(p.get(PropertyKeys.time, 0) >= lastEnd, "sessions in time order");
            lastEnd = p.get(PropertyKeys.time, p.size() - 1);
        }
        assertEquals(24235, points);
        assertTrue(sports.contains("cycling") && sports.contains("running"), sports.toString());
    }

    @Test
    void nonActivityFilesGiveNoPath() throws Exception {
        for (String f : List.of(
                "fit/non_activity/fitparse_MonitoringFile.fit",
                "fit/non_activity/fitparse_Settings.fit",
                "fit/non_activity/fitparse_WorkoutIndividualSteps.fit")) {
            FitReadResult r = reader.readDetailed(TestData.file(f));
            assertEquals(0, r.gpx().getPaths().size(), f);
            assertEquals(0, r.recordCount(), f);
        }
    }

    @Test
    void deviceRelativeTimesWithoutCorrelationStayMissing() throws Exception {
        FitDecodedFile f = onlyFile(TestData.file("fit/other/fitparse_compressed-speed-distance.fit"));
        assertTrue(f.records().fitTime[1] < FitUnits.MIN_UTC_FIT_S);
        assertTrue(Double.isNaN(f.unixSeconds(f.records().fitTime[1])), "never a 1990 date");
        assertEquals(FitUnits.FIT_EPOCH_UNIX_S + FitUnits.MIN_UTC_FIT_S, f.unixSeconds(FitUnits.MIN_UTC_FIT_S), 0);
    }

    // ---- hostile input ----

    @Test
    void fitCutInHalfRaisesWithItsPosition() throws Exception {
        byte[] full = Files.readAllBytes(TestData.file("fit/hr_power/bwr_San_Diego_Waffle_Ride.fit"));
        byte[] half = Arrays.copyOf(full, full.length / 2);
        FitFormatException e =
                assertThrows(FitFormatException.class, () -> reader.read(new ByteArrayInputStream(half), "half.fit"));
        assertEquals("half.fit", e.getSourceName());
        assertEquals(half.length, e.getByteOffset());
        assertTrue(e.getMessage().startsWith("half.fit: truncated FIT file"), e.getMessage());
        assertTrue(e.getMessage().contains("at byte " + half.length), e.getMessage());

        FitReadResult r = FitFileReader.lenient().readDetailed(new ByteArrayInputStream(half), "half.fit");
        assertTrue(r.recordCount() > 10000 && r.recordCount() < 32412, "records " + r.recordCount());
        assertTrue(r.warnings().get(0).contains("truncated"), r.warnings().toString());
    }

    @Test
    void emptyGarbageAndHeaderOnlyInputsAreFitFormatExceptions() throws IOException {
        assertFormatError(new byte[0], "empty input", 0, true);
        assertFormatError(
                "<?xml version=\"1.0\"?><gpx/>".getBytes(java.nio.charset.StandardCharsets.UTF_8),
                "not a FIT file",
                0,
                true);
        assertFormatError(new byte[] {14, 16, 0, 0}, "not a FIT file", 0, true);
        byte[] header = {14, 0x10, 0x43, 0x08, 100, 0, 0, 0, '.', 'F', 'I', 'T', 0, 0};
        // a lenient reader reads what there is of a truncated file: here nothing
        assertFormatError(header, "truncated FIT file", 14, false);
        byte[] noData = header.clone();
        noData[4] = 0;
        assertFormatError(noData, "declares no data", 0, true);
        byte[] badHeaderCrc = header.clone();
        badHeaderCrc[12] = 1;
        assertFormatError(badHeaderCrc, "header CRC mismatch", 0, true);
    }

    @Test
    void aHugeNonFitStreamIsRefusedWithoutBeingLoaded() {
        // 8 GiB of 'x' that are never materialised: the header check fails after 12 bytes
        java.io.InputStream endless = new java.io.InputStream() {
            long left = 8L << 30;

            @Override
            public int read() {
                return left-- > 0 ? 'x' : -1;
            }
        };
        FitFormatException e = assertThrows(FitFormatException.class, () -> reader.read(endless, "video.mp4"));
        assertTrue(e.getMessage().contains("not a FIT file"), e.getMessage());
        assertEquals(0, e.getByteOffset());
    }

    private void assertFormatError(byte[] data, String text, long offset, boolean lenientFails) throws IOException {
        FitFormatException e =
                assertThrows(FitFormatException.class, () -> reader.read(new ByteArrayInputStream(data), "x.fit"));
        assertTrue(e.getMessage().startsWith("x.fit: ") && e.getMessage().contains(text), e.getMessage());
        assertEquals(offset, e.getByteOffset(), e.getMessage());
        if (lenientFails) {
            FitFormatException l = assertThrows(
                    FitFormatException.class,
                    () -> FitFileReader.lenient().read(new ByteArrayInputStream(data), "x.fit"),
                    "a first header that is not FIT fails even leniently");
            assertEquals(offset, l.getByteOffset());
        } else {
            FitReadResult r = FitFileReader.lenient().readDetailed(new ByteArrayInputStream(data), "x.fit");
            assertEquals(0, r.recordCount());
            assertFalse(r.warnings().isEmpty());
        }
    }

    /**
     * Random corruptions of a real file, with the CRC recomputed so that the SDK decodes the damaged
     * data: every outcome is a result or a FitFormatException, never another exception.
     */
    @Test
    void corruptedDataNeverLeaksAnotherException() throws Exception {
        byte[] original = Files.readAllBytes(TestData.file("fit/hr/fitparse_garmin-edge-820-bike.fit"));
        int headerSize = original[0];
        Random random = new Random(42);
        int failures = 0;
        for (int round = 0; round < 300; round++) {
            byte[] data = original.clone();
            int flips = 1 + random.nextInt(8);
            for (int k = 0; k < flips; k++) {
                int at = headerSize + random.nextInt(data.length - headerSize - 2);
                data[at] = (byte) random.nextInt(256);
            }
            int crc = FitContainer.crc(data, 0, data.length - 2);
            data[data.length - 2] = (byte) crc;
            data[data.length - 1] = (byte) (crc >> 8);
            try {
                FitFileReader.lenient().readDetailed(new ByteArrayInputStream(data), "fuzz.fit");
                reader.read(new ByteArrayInputStream(data), "fuzz.fit");
            } catch (FitFormatException e) {
                failures++;
                assertTrue(e.getByteOffset() >= 0 && e.getByteOffset() <= data.length, e.getMessage());
            }
        }
        assertTrue(failures > 0, "some corruptions must be detected");
    }

    // ---- reading back what the writer wrote ----

    @Test
    void readsWrittenCourseWithItsNameAndSport() throws Exception {
        GPXPath ride = FitTestSupport.ride(40);
        ride.setName("Col du Test");
        byte[] fit = new FitFileWriter().toBytes(ride, FitFileType.COURSE);
        GPX gpx = reader.read(new ByteArrayInputStream(fit), "course.fit");
        assertEquals("Col du Test", gpx.getName());
        GPXPath p = gpx.getPaths().get(0);
        assertEquals("Col du Test", p.getName());
        assertEquals("cycling", p.getActivityType());
        assertEquals(40, p.size());
        assertEquals(2, p.getSegmentCount(), "the timer stop/start pair restores the segments");
    }

    @Test
    void writtenFileCutInHalfRaisesWithItsPosition() throws Exception {
        byte[] full = new FitFileWriter().toBytes(FitTestSupport.ride(500), FitFileType.ACTIVITY);
        for (int cut : new int[] {full.length / 2, full.length - 1, 13}) {
            byte[] part = Arrays.copyOf(full, cut);
            FitFormatException e = assertThrows(
                    FitFormatException.class, () -> reader.read(new ByteArrayInputStream(part), "cut.fit"));
            long at = cut < 14 ? 0 : cut; // an incomplete header is reported at its start
            assertEquals(at, e.getByteOffset(), e.getMessage());
            assertTrue(e.getMessage().contains("at byte " + at), e.getMessage());
        }
        byte[] half = Arrays.copyOf(full, full.length / 2);
        FitReadResult r = FitFileReader.lenient().readDetailed(new ByteArrayInputStream(half), "cut.fit");
        assertTrue(r.pointCount() > 200 && r.pointCount() < 260, "points " + r.pointCount());
        GPXPath p = r.gpx().getPaths().get(0);
        GPXPath expected = FitTestSupport.ride(500);
        for (int i = 0; i < p.size(); i++) {
            assertEquals(expected.get(PropertyKeys.lat, i), p.get(PropertyKeys.lat, i), 1e-7);
        }
    }

    @Test
    void twoWrittenFilesChainedGiveTwoPaths() throws Exception {
        FitFileWriter w = new FitFileWriter();
        byte[] a = w.toBytes(FitTestSupport.ride(30), FitFileType.ACTIVITY);
        GPXPath second = FitTestSupport.ride(20);
        second.setActivityType("running");
        byte[] b = w.toBytes(second, FitFileType.ACTIVITY);
        byte[] chained = Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, chained, a.length, b.length);
        GPX gpx = reader.read(new ByteArrayInputStream(chained), "chained.fit");
        assertEquals(2, gpx.getPaths().size());
        assertEquals(30, gpx.getPaths().get(0).size());
        assertEquals(20, gpx.getPaths().get(1).size());
        assertEquals("running", gpx.getPaths().get(1).getActivityType());
        // a bad CRC in the second file is located there
        chained[chained.length - 1] ^= 0x55;
        FitFormatException e = assertThrows(
                FitFormatException.class, () -> reader.read(new ByteArrayInputStream(chained), "chained.fit"));
        assertEquals(chained.length - 2, e.getByteOffset(), e.getMessage());
    }
}
