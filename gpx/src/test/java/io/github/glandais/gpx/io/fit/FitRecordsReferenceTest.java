package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Decode;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The reader's record columns against a reference decode of every corpus FIT: the SDK's decoder
 * with its defaults (component expansion on) and its typed accessors by field number ({@code
 * getFieldDoubleValue}, …), {@code enhanced_*} preferred. The reader decodes without the SDK's
 * expansion and reads the raw values itself: every column must be equal, bit for bit, record for
 * record (heart rate only where the file has no {@code hr} messages, which the merge replaces).
 */
class FitRecordsReferenceTest {

    @Test
    void everyCorpusRecordMatchesTheSdkAccessors() throws IOException {
        List<String> failures = new ArrayList<>();
        int files = 0;
        long records = 0;
        for (Path file : TestData.files("fit", "fit")) {
            byte[] data = Files.readAllBytes(file);
            List<FitDecodedFile> decoded;
            try {
                decoded = new FitFileReader().decode(data, file.toString(), new ArrayList<>());
            } catch (FitFormatException e) {
                continue; // the invalid files: the reader's tests cover them
            }
            List<FitContainer.Part> parts = FitContainer.split(data, file.toString(), false, new ArrayList<>());
            assertEquals(parts.size(), decoded.size(), file.toString());
            for (int p = 0; p < parts.size(); p++) {
                FitRecords ours = decoded.get(p).records();
                FitRecords ref = reference(data, parts.get(p));
                boolean hr = decoded.get(p).hrMessageCount() == 0;
                String where = TestData.corpus().relativize(file) + " part " + p;
                compare(where, ours, ref, hr, failures);
                records += ours.size();
            }
            files++;
        }
        assertTrue(files > 30, "files compared: " + files);
        assertTrue(records > 100_000, "records compared: " + records);
        assertEquals(List.of(), failures.subList(0, Math.min(20, failures.size())), failures.size() + " differences");
    }

    private static void compare(String where, FitRecords a, FitRecords b, boolean hr, List<String> failures) {
        if (a.size() != b.size()) {
            failures.add(where + ": " + a.size() + " records, reference " + b.size());
            return;
        }
        for (int i = 0; i < a.size(); i++) {
            same(where, i, "time", a.fitTime[i], b.fitTime[i], failures);
            same(where, i, "lat", a.latSc[i], b.latSc[i], failures);
            same(where, i, "lon", a.lonSc[i], b.lonSc[i], failures);
            same(where, i, "ele", a.eleM[i], b.eleM[i], failures);
            same(where, i, "speed", a.speedMs[i], b.speedMs[i], failures);
            same(where, i, "dist", a.distM[i], b.distM[i], failures);
            if (hr) {
                same(where, i, "hr", a.hrBpm[i], b.hrBpm[i], failures);
            }
            same(where, i, "cadence", a.cadenceRpm[i], b.cadenceRpm[i], failures);
            same(where, i, "power", a.powerW[i], b.powerW[i], failures);
            same(where, i, "temperature", a.temperatureC[i], b.temperatureC[i], failures);
        }
    }

    private static void same(String where, int i, String what, double a, double b, List<String> failures) {
        if (Double.doubleToLongBits(a) != Double.doubleToLongBits(b)) {
            failures.add(where + " record " + i + " " + what + ": " + a + ", reference " + b);
        }
    }

    /** The reference: the SDK's default decode and typed accessors, as the reader did before. */
    private static FitRecords reference(byte[] data, FitContainer.Part part) {
        FitRecords r = new FitRecords(256, Integer.MAX_VALUE - 16);
        try {
            new Decode().read(new ByteArrayInputStream(data, part.offset(), part.end() - part.offset()), m -> {
                if (m.getNum() == MesgNum.RECORD) {
                    add(r, m);
                }
            });
        } catch (RuntimeException e) {
            // strict reads of the corpus that get here have no decoding error; keep what was read
        }
        return r;
    }

    private static void add(FitRecords r, Mesg m) {
        int i = r.add();
        Long ts = m.getFieldLongValue(RecordMesg.TimestampFieldNum);
        if (ts != null) {
            r.fitTime[i] = ts;
        }
        Integer lat = m.getFieldIntegerValue(RecordMesg.PositionLatFieldNum);
        Integer lon = m.getFieldIntegerValue(RecordMesg.PositionLongFieldNum);
        if (lat != null && lon != null) {
            r.latSc[i] = lat;
            r.lonSc[i] = lon;
        }
        r.eleM[i] = first(
                m.getFieldDoubleValue(RecordMesg.EnhancedAltitudeFieldNum),
                m.getFieldDoubleValue(RecordMesg.AltitudeFieldNum));
        r.speedMs[i] = first(
                m.getFieldDoubleValue(RecordMesg.EnhancedSpeedFieldNum),
                m.getFieldDoubleValue(RecordMesg.SpeedFieldNum));
        r.distM[i] = first(m.getFieldDoubleValue(RecordMesg.DistanceFieldNum), null);
        r.hrBpm[i] = first(m.getFieldDoubleValue(RecordMesg.HeartRateFieldNum), null);
        r.cadenceRpm[i] = first(m.getFieldDoubleValue(RecordMesg.CadenceFieldNum), null);
        r.powerW[i] = first(m.getFieldDoubleValue(RecordMesg.PowerFieldNum), null);
        r.temperatureC[i] = first(m.getFieldDoubleValue(RecordMesg.TemperatureFieldNum), null);
    }

    private static double first(Double a, Double b) {
        if (a != null && !a.isNaN()) {
            return a;
        }
        return b == null ? Double.NaN : b;
    }
}
