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

        FitReadResult r = FitFileReader.lenient().readWithReport(fit);
        assertEquals(2, r.warnings().size(), r.warnings().toString());
        assertTrue(r.warnings().get(0).contains("CRC"), r.warnings().toString());
        String decodeWarning = r.warnings().get(1);
        assertTrue(decodeWarning.contains("Endian"), decodeWarning);
        assertTrue(decodeWarning.contains("(after 804 records)"), decodeWarning);
        assertEquals(804, r.recordCount());
        assertGpsbabelPoints(r.gpx().getPaths().get(0), TestData.file("gpx/cycling/gpsbabel_lezyne_super_gps.gpx"), 804);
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
        assertEquals(List.of(), mismatches.subList(0, Math.min(20, mismatches.size())), mismatches.size() + " mismatches");
    }

    @Test
    void matchesFitparseCompressedSpeedDistanceCsv() throws Exception {
        FitRecords r = onlyFile(TestData.file("fit/other/fitparse_compressed-speed-distance.fit")).records();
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
        assertEquals(List.of(), mismatches.subList(0, Math.min(20, mismatches.size())), mismatches.size() + " mismatches");
    }

    private static void check(List<String> mismatches, int row, String field, String expected, double actual, double tol) {
        double e = expected.isEmpty() || expected.equals("null") || expected.equals("None")
                ? Double.NaN
                : Double.parseDouble(expected);
        check(mismatches, row, field, e, actual, tol);
    }

    private static void check(List<String> mismatches, int row, String field, double expected, double actual, double tol) {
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
}
