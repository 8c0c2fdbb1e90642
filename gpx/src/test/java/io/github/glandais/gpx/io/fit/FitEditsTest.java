package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.SessionMesg;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.List;
import org.junit.jupiter.api.Test;

/** {@link FitEdits} on a generated ride with one GPS spike. */
class FitEditsTest {

    /** 600 s at 8 m/s northwards, power 200 W, one point 5 km off at 300 s with 900 W. */
    private static byte[] rideWithSpike() {
        GPXPath p = new GPXPath("ride", PathType.TRACK);
        for (int i = 0; i < 600; i++) {
            double lat = 45 + i * 8 / 111_195.0;
            double lon = 6;
            if (i == 300) {
                lon += 0.07; // ~5.5 km east: a spike
            }
            int k = p.addPoint(lat, lon);
            p.set(PropertyKeys.time, k, 1_600_000_000 + i);
            p.set(PropertyKeys.ele, k, 500 + i * 0.1);
            p.set(PropertyKeys.power, k, i == 300 ? 900 : 200);
            p.set(PropertyKeys.heartRate, k, 140);
        }
        p.computeArrays();
        return new FitFileWriter().toBytes(p, FitFileType.ACTIVITY);
    }

    private static FitReadResult read(byte[] fit) throws IOException {
        return new FitFileReader().keepingDocument().readDetailed(new ByteArrayInputStream(fit), "ride.fit");
    }

    @Test
    void droppingASpikeRemovesItsRecordAndFixesTheTotalsItSkewed() throws IOException {
        byte[] fit = rideWithSpike();
        FitReadResult r = read(fit);
        FitDocument doc = r.document().orElseThrow();
        SessionMesg before = new SessionMesg(doc.message(lastOf(doc, MesgNum.SESSION)));
        assertEquals(900, before.getMaxPower());
        FitEditResult edit = FitEdits.dropSpikes(doc, r.gpx(), new GpsSpikeFilter());
        FitDocument out = edit.document();
        assertEquals(
                doc.count(MesgNum.RECORD) - 1,
                out.count(MesgNum.RECORD),
                edit.changes().toString());
        assertTrue(
                edit.changes().contains("1 record dropped from the FIT file"),
                edit.changes().toString());
        SessionMesg after = new SessionMesg(out.message(lastOf(out, MesgNum.SESSION)));
        assertEquals(200, after.getMaxPower(), "the maximum without the spike");
        assertTrue(
                after.getTotalDistance() < before.getTotalDistance() - 5000,
                "the detour is taken out: " + before.getTotalDistance() + " -> " + after.getTotalDistance());
        assertEquals(r.gpx().getPaths().get(0).size(), out.pathRecordMessages(0).length);
        // what is not a total of the dropped records keeps the device's value
        FitDiff.Result d = FitDiff.compare(fit, out.toBytes());
        assertTrue(d.except(x -> x.key().equals("record")
                        || x.key().equals("record.distance")
                        || x.key().startsWith("session.")
                        || x.key().startsWith("lap."))
                .differences()
                .isEmpty());
        assertEquals(before.getTotalCalories(), after.getTotalCalories());
        assertEquals(before.getTotalTimerTime(), after.getTotalTimerTime());
        // the source document is untouched
        assertTrue(FitDiff.compare(fit, doc.toBytes()).equal());
    }

    @Test
    void replacingAltitudesChangesRecordsAndAscentOnly() throws IOException {
        byte[] fit = rideWithSpike();
        FitReadResult r = read(fit);
        GPX view = r.gpx();
        GPXPath path = view.getPaths().get(0);
        for (int i = 0; i < path.size(); i++) {
            path.set(PropertyKeys.ele, i, 1000 + (i % 100 < 50 ? i % 100 : 100 - i % 100)); // 50 m waves
        }
        FitEditResult edit = FitEdits.replaceAltitudes(r.document().orElseThrow(), view);
        List<Mesg> sessions = List.of(edit.document().message(lastOf(edit.document(), MesgNum.SESSION)));
        SessionMesg s = new SessionMesg(sessions.get(0));
        assertEquals(6 * 50, s.getTotalAscent(), 1, "six 50 m waves");
        assertTrue(
                edit.changes().get(0).startsWith("altitude of 600 records replaced"),
                edit.changes().toString());
        FitDiff.Result d = FitDiff.compare(fit, edit.document().toBytes());
        assertTrue(d.except(x -> x.field() != null
                        && (x.field().contains("altitude")
                                || x.field().contains("ascent")
                                || x.field().contains("descent")))
                .differences()
                .isEmpty());
    }

    @Test
    void aViewThatNoLongerMatchesIsRefused() throws IOException {
        FitReadResult r = read(rideWithSpike());
        r.gpx().getPaths().get(0).addPoint(45, 6);
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class,
                () -> FitEdits.replaceAltitudes(r.document().orElseThrow(), r.gpx()));
        assertTrue(e.getMessage().contains("601 points"), e.getMessage());
    }

    private static int lastOf(FitDocument doc, int num) {
        for (int i = doc.messageCount() - 1; i >= 0; i--) {
            if (doc.messageNumber(i) == num) {
                return i;
            }
        }
        throw new AssertionError("no message " + num);
    }
}
