package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.DateTime;
import com.garmin.fit.Event;
import com.garmin.fit.EventMesg;
import com.garmin.fit.EventType;
import com.garmin.fit.File;
import com.garmin.fit.FileEncoder;
import com.garmin.fit.FileIdMesg;
import com.garmin.fit.Fit;
import com.garmin.fit.Manufacturer;
import com.garmin.fit.RecordMesg;
import io.github.glandais.gpx.analysis.PathGaps;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A FIT recording gap (timer stop, then start) is a segment break when read: the travel distance
 * leaves the jump out and the gap is reported (DESIGN §3 "Reading GPX").
 */
class FitTimerGapTest {

    private static final long T0 = 1_000_000_000L; // FIT seconds
    private static final double M_PER_DEG = Geo.EARTH_RADIUS_M * Math.PI / 180;

    private static void record(FileEncoder e, long t, double northM) {
        RecordMesg r = new RecordMesg();
        r.setTimestamp(new DateTime(t));
        r.setPositionLat((int) Math.round((45 + northM / M_PER_DEG) * (1L << 31) / 180.0));
        r.setPositionLong((int) Math.round(6.0 * (1L << 31) / 180.0));
        e.write(r);
    }

    private static void timer(FileEncoder e, long t, EventType type) {
        EventMesg m = new EventMesg();
        m.setTimestamp(new DateTime(t));
        m.setEvent(Event.TIMER);
        m.setEventType(type);
        e.write(m);
    }

    @Test
    void aTimerStopAndStartIsASegmentBreakAndItsJumpIsAGapNotDistance(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("paused.fit");
        FileEncoder e = new FileEncoder(file.toFile(), Fit.ProtocolVersion.V2_0);
        FileIdMesg id = new FileIdMesg();
        id.setType(File.ACTIVITY);
        id.setManufacturer(Manufacturer.DEVELOPMENT);
        id.setProduct(1);
        id.setSerialNumber(7L);
        id.setTimeCreated(new DateTime(T0));
        e.write(id);
        timer(e, T0, EventType.START);
        for (int k = 0; k <= 100; k++) {
            record(e, T0 + k, 5.0 * k); // 500 m in 100 s
        }
        timer(e, T0 + 100, EventType.STOP_ALL);
        // carried 20 km by car, 30 minutes later the ride goes on
        timer(e, T0 + 1900, EventType.START);
        for (int k = 0; k <= 100; k++) {
            record(e, T0 + 1900 + k, 20_500 + 5.0 * k);
        }
        timer(e, T0 + 2000, EventType.STOP_ALL);
        e.close();

        GPX gpx = new FitFileReader().read(file);
        GPXPath path = gpx.getPaths().get(0);
        assertEquals(202, path.size());
        assertEquals(2, path.getSegmentCount());
        assertTrue(path.isSegmentStart(101));
        assertEquals(1000, path.getTotalDistanceM(), 1.0, "travel distance: 2 x 500 m");
        PathGaps gaps = PathGaps.of(path);
        assertEquals(1, gaps.count());
        assertEquals(20_000, gaps.longestM(), 5.0);
        assertEquals(101, gaps.longestIndex());
        assertEquals(1800, gaps.totalS(), 1e-6);
    }
}
