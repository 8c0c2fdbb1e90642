package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Every FIT of the corpus through FIT → FIT as an edit of its messages: a no-op copy has no field
 * difference at all, an elevation fix changes only the altitudes and the altitude totals, a spike
 * drop only the records it drops and the totals it declares; every output passes the SDK validator
 * as well as its source did.
 */
class FitEditCorpusTest {

    private static LocalTileServer server;

    @TempDir
    static Path cache;

    /** Every corpus FIT but the deliberately broken ones. */
    static Stream<Path> fits() {
        return TestData.files("fit", "fit").stream().filter(p -> !p.toString().contains("/invalid/"));
    }

    /** The rides of the issue's "Done when". */
    static Stream<Path> rides() {
        List<Path> out = new ArrayList<>();
        for (String dir : List.of("fit/hr_power", "fit/hr", "fit/multisport")) {
            out.addAll(TestData.files(dir, "fit"));
        }
        return out.stream();
    }

    @BeforeAll
    static void tiles() throws IOException {
        server = LocalTileServer.start();
        byte[] ridge;
        try (InputStream in = FitEditCorpusTest.class.getResourceAsStream("/tiles/terrarium/ridge/12/2100/1460.webp")) {
            ridge = in.readAllBytes();
        }
        // the same ridge tile for every tile of the world: elevations that vary along any ride
        server.setDefaultFault((ex, body) -> {
            ex.sendResponseHeaders(200, ridge.length);
            try (OutputStream out = ex.getResponseBody()) {
                out.write(ridge);
            }
        });
    }

    @AfterAll
    static void stop() {
        server.close();
    }

    private static FitReadResult read(Path file) throws IOException {
        return new FitFileReader().keepingDocument().readDetailed(file);
    }

    private static final java.util.Map<String, Set<String>> SOURCE_FAILURES =
            new java.util.concurrent.ConcurrentHashMap<>();

    private static byte[] sha256(byte[] bytes) {
        try {
            return java.security.MessageDigest.getInstance("SHA-256").digest(bytes);
        } catch (java.security.NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    private static void assertValidAsSource(byte[] source, byte[] written, FitDocument doc, Path file) {
        if (doc.partCount() != 1) {
            return; // the validator checks one file
        }
        // the source's own failures once per source (the validator is the slow part of this class)
        Set<String> before = SOURCE_FAILURES.computeIfAbsent(
                java.util.Base64.getEncoder().encodeToString(sha256(source)),
                k -> new HashSet<>(FitValidator.failures(source)));
        for (String f : FitValidator.failures(written)) {
            assertTrue(before.contains(f), file + ": new SDK validator failure " + f);
        }
    }

    @ParameterizedTest
    @MethodSource("fits")
    void aNoOpCopyHasTheSourcesMessagesFieldForField(Path file) throws IOException {
        byte[] source = Files.readAllBytes(file);
        FitDocument doc = read(file).document().orElseThrow();
        byte[] written = doc.toBytes();
        FitDiff.Result diff = FitDiff.compare(source, written);
        assertTrue(diff.equal(), file + ":\n" + String.join("\n", diff.lines(20)));
        assertValidAsSource(source, written, doc, file);
    }

    @ParameterizedTest
    @MethodSource("fits")
    void anElevationFixChangesOnlyAltitudesAndTheirTotals(Path file) throws IOException {
        FitReadResult r = read(file);
        FitDocument doc = r.document().orElseThrow();
        GPX view = r.gpx();
        if (view.getPointCount() == 0) {
            return; // nothing positioned: nothing to fix (and nothing changes)
        }
        MapterhornConfig config = MapterhornConfig.defaults()
                .withTileUrlTemplate(server.url("/t/{z}/{x}/{y}.webp"))
                .withCacheRoot(cache)
                .withConnectTimeout(Duration.ofSeconds(2))
                .withReadTimeout(Duration.ofSeconds(5));
        new GPXElevationFixer(config, ElevationFixOptions.defaults()).fixElevation(view);
        FitEditResult edit = FitEdits.replaceAltitudes(doc, view);
        assertFalse(edit.changes().isEmpty(), file + ": the fix changed nothing");
        byte[] source = Files.readAllBytes(file);
        byte[] written = edit.document().toBytes();
        Set<String> declared = Set.of(
                "record.altitude",
                "record.enhanced_altitude",
                "lap.total_ascent",
                "lap.total_descent",
                "lap.min_altitude",
                "lap.max_altitude",
                "lap.avg_altitude",
                "lap.enhanced_min_altitude",
                "lap.enhanced_max_altitude",
                "lap.enhanced_avg_altitude",
                "session.total_ascent",
                "session.total_descent",
                "session.min_altitude",
                "session.max_altitude",
                "session.avg_altitude",
                "session.enhanced_min_altitude",
                "session.enhanced_max_altitude",
                "session.enhanced_avg_altitude");
        FitDiff.Result diff = FitDiff.compare(source, written);
        assertEquals(diff.countsA(), diff.countsB(), file + ": message counts changed");
        FitDiff.Result undeclared = diff.except(d -> declared.contains(d.key()));
        assertTrue(undeclared.differences().isEmpty(), file + ":\n" + String.join("\n", undeclared.lines(20)));
        assertTrue(
                diff.differences().stream().anyMatch(d -> d.key().startsWith("record.")),
                file + ": no record altitude changed");
        assertValidAsSource(source, written, doc, file);
        // the source document is unchanged
        assertTrue(FitDiff.compare(source, doc.toBytes()).equal());
    }

    @ParameterizedTest
    @MethodSource("fits")
    void droppingSpikesRemovesOnlyFlaggedRecords(Path file) throws IOException {
        FitReadResult r = read(file);
        FitDocument doc = r.document().orElseThrow();
        int before = doc.count(MesgNum.RECORD);
        FitEditResult edit = FitEdits.dropSpikes(doc, r.gpx(), new GpsSpikeFilter());
        FitDocument out = edit.document();
        int dropped = before - out.count(MesgNum.RECORD);
        byte[] source = Files.readAllBytes(file);
        byte[] written = out.toBytes();
        FitDiff.Result diff = FitDiff.compare(source, written);
        if (dropped == 0) {
            assertTrue(diff.equal(), file + ":\n" + String.join("\n", diff.lines(20)));
        } else {
            assertTrue(
                    edit.changes().stream().anyMatch(c -> c.startsWith(dropped + " record")),
                    file + ": " + edit.changes());
            Set<String> declaredTotals = Set.of(
                    "total_distance",
                    "avg_speed",
                    "enhanced_avg_speed",
                    "max_speed",
                    "enhanced_max_speed",
                    "max_power",
                    "avg_power",
                    "max_heart_rate",
                    "avg_heart_rate",
                    "max_cadence",
                    "avg_cadence");
            FitDiff.Result undeclared = diff.except(d -> d.key().equals("record")
                    || d.key().equals("record.distance")
                    || (d.field() != null
                            && (d.message().equals("lap") || d.message().equals("session"))
                            && declaredTotals.contains(d.field())));
            assertTrue(undeclared.differences().isEmpty(), file + ":\n" + String.join("\n", undeclared.lines(20)));
        }
        for (int k = 0; k < out.pathCount(); k++) {
            assertEquals(r.gpx().getPaths().get(k).size(), out.pathRecordMessages(k).length);
        }
        assertValidAsSource(source, written, doc, file);
    }

    @ParameterizedTest
    @MethodSource("rides")
    void aConvertedRideKeepsTheDevicesIdentityMessagesAndTotals(Path file) throws IOException {
        List<Mesg> a = FitDiff.decode(file);
        List<Mesg> b;
        Path out = cache.resolve(file.getFileName() + ".out.fit");
        read(file).document().orElseThrow().write(out);
        b = FitDiff.decode(out);
        for (int num : new int[] {
            MesgNum.LAP,
            MesgNum.SESSION,
            MesgNum.HRV,
            MesgNum.DEVELOPER_DATA_ID,
            MesgNum.FIELD_DESCRIPTION,
            MesgNum.DEVICE_INFO,
            MesgNum.EVENT,
            MesgNum.FILE_ID
        }) {
            assertEquals(FitDiff.count(a, num), FitDiff.count(b, num), file + ": count of message " + num);
        }
        assertEquals(devFieldCount(a), devFieldCount(b), file + ": developer field values");
        assertSameFields(a, b, MesgNum.FILE_ID, file, "manufacturer", "product", "serial_number", "type");
        assertSameFields(
                a,
                b,
                MesgNum.SESSION,
                file,
                "sport",
                "sub_sport",
                "avg_power",
                "max_power",
                "total_calories",
                "normalized_power",
                "training_stress_score",
                "threshold_power",
                "avg_heart_rate",
                "max_heart_rate",
                "total_timer_time",
                "total_distance");
    }

    private static int devFieldCount(List<Mesg> ms) {
        int n = 0;
        for (Mesg m : ms) {
            for (Object ignored : m.getDeveloperFields()) {
                n++;
            }
        }
        return n;
    }

    private static void assertSameFields(List<Mesg> a, List<Mesg> b, int num, Path file, String... names) {
        List<Mesg> ma = a.stream().filter(m -> m.getNum() == num).toList();
        List<Mesg> mb = b.stream().filter(m -> m.getNum() == num).toList();
        assertEquals(ma.size(), mb.size());
        for (int i = 0; i < ma.size(); i++) {
            for (String name : names) {
                assertEquals(
                        String.valueOf(ma.get(i).getFieldValue(name)),
                        String.valueOf(mb.get(i).getFieldValue(name)),
                        file + ": message " + num + " #" + i + " " + name);
            }
        }
    }

    @Test
    void theDocumentKeepsEachDecodedMessageAndHandsOutCopies() throws IOException {
        Path file = TestData.file("fit/hr_power/gc_Garmin830_with_Stages.fit");
        FitReadResult r = read(file);
        FitDocument doc = r.document().orElseThrow();
        assertEquals(0, r.gpx().getPointCount(), "an indoor ride: no point in the GPX view");
        assertTrue(doc.count(MesgNum.RECORD) > 1000);
        assertEquals(0, doc.recordsWithPosition());
        Mesg first = doc.message(0);
        assertNotSame(first, doc.message(0));
        first.setFieldValue(0, 99);
        assertTrue(FitDiff.compare(Files.readAllBytes(file), doc.toBytes()).equal());
        // the plain reader keeps no document
        assertTrue(new FitFileReader().readDetailed(file).document().isEmpty());
    }

    /**
     * The reader encodes the messages while it decodes them (and keeps none): the unchanged
     * document's bytes are exactly the SDK's encoding of the messages it decodes again on demand.
     */
    @ParameterizedTest
    @MethodSource("fits")
    void theBytesMadeWhileReadingAreTheEncodingOfTheDecodedMessages(Path file) throws IOException {
        FitDocument doc = read(file).document().orElseThrow();
        byte[] made = doc.toBytes();
        made[made.length - 1]++;
        byte[] again = doc.toBytes();
        assertFalse(java.util.Arrays.equals(made, again), "toBytes() hands out a copy");
        FitDocument decoded = new FitDocument(new ArrayList<>(doc.messages()), doc.partStarts(), doc.pathRecords());
        assertEquals(doc.messageCount(), decoded.messageCount(), file.toString());
        org.junit.jupiter.api.Assertions.assertArrayEquals(decoded.toBytes(), again, file.toString());
        // once decoded (e.g. for a count), the document encodes its messages: the same bytes
        assertTrue(doc.count(MesgNum.FILE_ID) >= 1 || doc.messageCount() == 0);
        org.junit.jupiter.api.Assertions.assertArrayEquals(again, doc.toBytes(), file.toString());
    }

    @Test
    void theViewsPointsMapToTheirRecords() throws IOException {
        Path file = TestData.file("fit/hr_power/bwr_San_Diego_Waffle_Ride.fit");
        FitReadResult r = read(file);
        FitDocument doc = r.document().orElseThrow();
        GPXPath path = r.gpx().getPaths().get(0);
        int[] records = doc.pathRecordMessages(0);
        assertEquals(path.size(), records.length);
        for (int j = 0; j < records.length; j += 997) {
            Mesg m = doc.message(records[j]);
            assertEquals(MesgNum.RECORD, m.getNum());
            double lat = FitUnits.semicirclesToDeg(m.getFieldIntegerValue(0));
            assertEquals(lat, path.get(PropertyKeys.lat, j), 1e-9);
        }
    }
}
