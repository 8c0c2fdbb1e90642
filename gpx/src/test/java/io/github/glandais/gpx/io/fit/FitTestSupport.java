package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Decode;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.io.ByteArrayInputStream;
import java.util.ArrayList;
import java.util.List;

/** Decoding written files with the Garmin SDK's own decoder, and synthetic paths. */
final class FitTestSupport {

    /** 2024-05-01T08:00:00Z, epoch seconds. */
    static final double START_S = 1_714_550_400.0;

    private FitTestSupport() {}

    /**
     * Decodes with the SDK after its integrity check (header, data size, CRC) passed.
     *
     * @return every message, in file order
     */
    static List<Mesg> decodeChecked(byte[] fit) {
        assertTrue(new Decode().checkFileIntegrity(new ByteArrayInputStream(fit)), "SDK integrity check failed");
        List<Mesg> all = new ArrayList<>();
        new Decode().read(new ByteArrayInputStream(fit), all::add);
        return all;
    }

    static List<RecordMesg> records(List<Mesg> mesgs) {
        List<RecordMesg> r = new ArrayList<>();
        for (Mesg m : mesgs) {
            if (m.getNum() == MesgNum.RECORD) {
                r.add(new RecordMesg(m));
            }
        }
        return r;
    }

    /** Asserts that every timestamped message's timestamp is >= the previous one. */
    static void assertTimestampsAscending(List<Mesg> mesgs) {
        long last = Long.MIN_VALUE;
        int i = 0;
        for (Mesg m : mesgs) {
            Long t = m.getFieldLongValue(253);
            if (t != null) {
                assertTrue(t >= last, "message " + i + " (" + m.getName() + ") timestamp " + t + " < " + last);
                last = t;
            }
            i++;
        }
    }

    /**
     * A ride of {@code n} points, one per second, heading north-east at about 8 m/s, elevation a sine,
     * every sensor present, 2 segments (the second starts after a 60 s pause); every 10th point lacks hr, every 7th lacks power.
     */
    static GPXPath ride(int n) {
        GPXPath p = new GPXPath("Test ride", PathType.TRACK);
        for (int i = 0; i < n; i++) {
            int k = p.addPoint(45.0 + i * 5e-5, 6.0 + i * 7e-5);
            p.set(PropertyKeys.time, k, START_S + i + (i < n / 2 ? 0 : 60));
            p.set(PropertyKeys.ele, k, 1000 + 50 * Math.sin(i / 40.0));
            p.set(PropertyKeys.heartRate, k, i % 10 == 3 ? Double.NaN : 120 + i % 40);
            p.set(PropertyKeys.cadence, k, 80 + i % 15);
            p.set(PropertyKeys.power, k, i % 7 == 2 ? Double.NaN : 150 + (i * 13) % 200);
            p.set(PropertyKeys.temperature, k, 18 + i % 5);
            p.setSegment(k, i < n / 2 ? 0 : 1);
        }
        p.computeArrays();
        return p;
    }
}
