package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.LapMesg;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.SessionMesg;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Normalized power, IF, TSS, zero averaging, power spikes and max speed in the sessions we compute. */
class FitPowerSummaryTest {

    private static final double START = FitTestSupport.START_S;

    /** A straight 1 Hz ride at 8 m/s with the given power per second (cadence 90 rpm). */
    private static GPXPath ride(double[] power) {
        GPXPath p = new GPXPath("p", PathType.TRACK);
        for (int i = 0; i < power.length; i++) {
            int k = p.addPoint(45.0 + i * 8 / 111_195.0, 6.0);
            p.set(PropertyKeys.time, k, START + i);
            p.set(PropertyKeys.power, k, power[i]);
            p.set(PropertyKeys.cadence, k, 90);
        }
        p.computeArrays();
        return p;
    }

    private static SessionMesg session(byte[] fit) {
        for (Mesg m : FitTestSupport.decodeChecked(fit)) {
            if (m.getNum() == MesgNum.SESSION) {
                return new SessionMesg(m);
            }
        }
        throw new AssertionError("no session");
    }

    private static LapMesg lap(byte[] fit) {
        for (Mesg m : FitTestSupport.decodeChecked(fit)) {
            if (m.getNum() == MesgNum.LAP) {
                return new LapMesg(m);
            }
        }
        throw new AssertionError("no lap");
    }

    private static int[] running(int n) {
        return new int[n];
    }

    private static long[] seconds(int n) {
        long[] t = new long[n];
        for (int i = 0; i < n; i++) {
            t[i] = 1_000_000 + i;
        }
        return t;
    }

    @Test
    void constantPowerIsItsOwnNormalizedPower() {
        double[] p = new double[600];
        Arrays.fill(p, 200);
        assertEquals(200, FitSummary.normalizedPowerW(seconds(600), p, running(600)), 1e-9);
    }

    @Test
    void normalizedPowerIsTheFourthRootOfTheMeanFourthPowerOfThe30sMean() {
        // 10 min at 300 W then 10 min at 100 W: the 30 s means are 300 (571 windows), a 29-step ramp,
        // then 100; NP is well above the 200 W average
        int n = 1200;
        double[] p = new double[n];
        for (int i = 0; i < n; i++) {
            p[i] = i < 600 ? 300 : 100;
        }
        double sum = 0;
        int windows = 0;
        for (int end = 29; end < n; end++) {
            double m = 0;
            for (int k = end - 29; k <= end; k++) {
                m += p[k];
            }
            m /= 30;
            sum += m * m * m * m;
            windows++;
        }
        double expected = Math.pow(sum / windows, 0.25);
        double np = FitSummary.normalizedPowerW(seconds(n), p, running(n));
        assertEquals(expected, np, 1e-9);
        assertTrue(np > 250 && np < 260, "" + np);
    }

    @Test
    void sparseRecordsAreHeldPausesAndMissingPowerAreLeftOut() {
        // every 5 s at 250 W: the same as 1 Hz at 250 W
        long[] t = new long[120];
        double[] p = new double[120];
        for (int i = 0; i < t.length; i++) {
            t[i] = 1_000_000 + 5L * i;
            p[i] = 250;
        }
        assertEquals(250, FitSummary.normalizedPowerW(t, p, running(t.length)), 1e-9);
        // a pause at 0 W (timer stopped) and sensor drop-outs (NaN) change nothing
        double[] q = new double[900];
        int[] iv = new int[900];
        for (int i = 0; i < q.length; i++) {
            q[i] = i % 11 == 0 ? Double.NaN : 180;
            if (i >= 300 && i < 600) {
                q[i] = 0;
                iv[i] = -1;
            } else {
                iv[i] = i < 300 ? 0 : 1;
            }
        }
        assertEquals(180, FitSummary.normalizedPowerW(seconds(900), q, iv), 1e-9);
        // fewer than 30 s of power: no NP
        assertTrue(Double.isNaN(FitSummary.normalizedPowerW(seconds(29), new double[29], running(29))));
    }

    @Test
    void aGpxRideWithPowerGetsNormalizedPowerAndWithAThresholdIfAndTss() {
        double[] p = new double[3600];
        for (int i = 0; i < p.length; i++) {
            p[i] = (i / 60) % 2 == 0 ? 350 : 150; // 1 min on, 1 min off
        }
        GPXPath path = ride(p);
        double np = FitSummary.normalizedPowerW(seconds(p.length), p, running(p.length));
        byte[] plain = new FitFileWriter().toBytes(path, FitFileType.ACTIVITY);
        FitValidator.assertValid(plain, "NP without FTP");
        SessionMesg s = session(plain);
        assertEquals(Math.round(np), (long) s.getNormalizedPower());
        assertEquals(Math.round(np), (long) lap(plain).getNormalizedPower());
        assertNull(s.getThresholdPower());
        assertNull(s.getIntensityFactor());
        assertNull(s.getTrainingStressScore());
        assertEquals(250, (int) s.getAvgPower());
        assertEquals(250L * 3600 - 350, (long) s.getTotalWork(), "Σ power × Δt: the first point adds nothing");

        byte[] withFtp = new FitFileWriter()
                .toBytes(path, FitFileType.ACTIVITY, FitWriteOptions.defaults().withThresholdPowerW(280));
        FitValidator.assertValid(withFtp, "NP with FTP");
        s = session(withFtp);
        assertEquals(280, (int) s.getThresholdPower());
        assertEquals(np / 280, s.getIntensityFactor(), 0.001);
        double tss = s.getTotalTimerTime() * np * (np / 280) / (280 * 3600) * 100;
        assertEquals(tss, s.getTrainingStressScore(), 0.1);
        assertTrue(tss > 95 && tss < 110, "about one hour at FTP (NP " + np + " W): " + tss);
    }

    @Test
    void averagePowerWithOrWithoutZeros() {
        double[] p = new double[600];
        for (int i = 0; i < p.length; i++) {
            p[i] = i % 2 == 0 ? 0 : 300;
        }
        GPXPath path = ride(p);
        assertEquals(150, (int)
                session(new FitFileWriter().toBytes(path, FitFileType.ACTIVITY)).getAvgPower());
        byte[] noZeros = new FitFileWriter()
                .toBytes(path, FitFileType.ACTIVITY, FitWriteOptions.defaults().withAveragePowerIncludingZeros(false));
        SessionMesg s = session(noZeros);
        assertEquals(300, (int) s.getAvgPower());
        assertEquals(300, (int) s.getMaxPower());
    }

    @Test
    void powerSpikesAreLeftOutOfMaxAverageNpAndWork() {
        double[] p = new double[600];
        Arrays.fill(p, 200);
        p[100] = 21_733; // at 90 rpm: above the 2 500 W limit
        p[200] = 1_500; // at 11 rpm below
        GPXPath path = ride(p);
        path.set(PropertyKeys.cadence, 200, 11);
        byte[] fit = new FitFileWriter().toBytes(path, FitFileType.ACTIVITY);
        SessionMesg s = session(fit);
        assertEquals(200, (int) s.getMaxPower());
        assertEquals(200, (int) s.getAvgPower());
        assertEquals(200, (int) s.getNormalizedPower());
        assertEquals(200L * 599 - 400, (long) s.getTotalWork(), "the two spikes' seconds add nothing");
        // the records keep what was recorded
        assertEquals(21_733, (int) FitTestSupport.records(FitTestSupport.decodeChecked(fit))
                .get(100)
                .getPower());
    }

    @Test
    void maxSpeedLeavesOutGpsJumps() {
        GPXPath path = new GPXPath("jump", PathType.TRACK);
        double lat = 45;
        for (int i = 0; i < 300; i++) {
            lat += (i == 150 ? 57 : 8) / 111_195.0; // one 57 m step in 1 s: 205 km/h
            int k = path.addPoint(lat, 6);
            path.set(PropertyKeys.time, k, START + i);
        }
        path.computeArrays();
        SessionMesg s = session(new FitFileWriter().toBytes(path, FitFileType.ACTIVITY));
        assertEquals(8, s.getEnhancedMaxSpeed(), 0.05, "the best 3 s without the jump");
    }

    @Test
    void lezyneRideMaxSpeedIsTheRecordedOnesNotAGpsJump() throws IOException {
        GPX gpx = new GPXFileReader().read(TestData.file("gpx/cycling/gpsbabel_lezyne_super_gps.gpx"));
        GPXPath path = gpx.getPaths().get(0);
        double recordedMax = Arrays.stream(path.rawColumn(PropertyKeys.speed))
                .filter(v -> !Double.isNaN(v))
                .max()
                .orElseThrow();
        byte[] fit = new FitFileWriter().toBytes(path, FitFileType.ACTIVITY);
        FitValidator.assertValid(fit, "lezyne");
        double max = session(fit).getEnhancedMaxSpeed();
        assertTrue(max * 3.6 < 50, "session max " + max * 3.6 + " km/h, records up to " + recordedMax * 3.6);
        assertEquals(recordedMax, max, 0.001);
        // without the recorded speed, the 3 s average leaves the 57 m/1 s and 98 m/2 s jumps out
        path.clear(PropertyKeys.speed);
        path.computeArrays();
        double fromPositions =
                session(new FitFileWriter().toBytes(path, FitFileType.ACTIVITY)).getEnhancedMaxSpeed();
        assertTrue(fromPositions * 3.6 < 60, fromPositions * 3.6 + " km/h");
    }

    @Test
    void thresholdPowerIsChecked() {
        FitWriteOptions o = FitWriteOptions.defaults();
        assertThrows(IllegalArgumentException.class, () -> o.withThresholdPowerW(0));
        assertThrows(IllegalArgumentException.class, () -> o.withThresholdPowerW(-5));
        assertThrows(IllegalArgumentException.class, () -> o.withThresholdPowerW(Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> o.withThresholdPowerW(70_000));
        assertTrue(Double.isNaN(
                o.withThresholdPowerW(250).withThresholdPowerW(Double.NaN).thresholdPowerW()));
        assertEquals(250, o.withThresholdPowerW(250).thresholdPowerW());
    }

    @Test
    void everyGpxPowerFormIsRead() throws IOException {
        String head = "<?xml version=\"1.0\"?><gpx version=\"1.1\" creator=\"t\""
                + " xmlns=\"http://www.topografix.com/GPX/1/1\""
                + " xmlns:gpxpx=\"http://www.garmin.com/xmlschemas/PowerExtension/v1\"><trk><trkseg>";
        String[] forms = {
            "<gpxpx:PowerInWatts>201</gpxpx:PowerInWatts>", // the schema's global element
            "<gpxpx:PowerExtension><gpxpx:PowerInWatts>201</gpxpx:PowerInWatts></gpxpx:PowerExtension>", // old
            "<power>201</power>", // Strava
        };
        for (String f : forms) {
            String xml =
                    head + "<trkpt lat=\"1\" lon=\"1\"><extensions>" + f + "</extensions></trkpt></trkseg></trk></gpx>";
            GPX gpx = new GPXFileReader()
                    .read(new java.io.ByteArrayInputStream(xml.getBytes(java.nio.charset.StandardCharsets.UTF_8)), f);
            assertEquals(201, gpx.getPaths().get(0).get(PropertyKeys.power, 0), f);
        }
    }

    @Test
    void fitToGpxKeepsTheDeviceAsCreatorWithTimeAndName() throws IOException {
        GPX gpx = new FitFileReader().read(TestData.file("fit/hr_power/bwr_San_Diego_Waffle_Ride.fit"));
        assertEquals("Garmin Edge 530", gpx.getCreator());
        assertEquals("Road 2022-04-30", gpx.getName());
        assertEquals(java.time.Instant.parse("2022-04-30T14:23:46Z"), gpx.getTime());
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        new io.github.glandais.gpx.io.write.GPXFileWriter().write(gpx, out);
        String head = out.toString(java.nio.charset.StandardCharsets.UTF_8).substring(0, 1500);
        assertTrue(head.contains("creator=\"Garmin Edge 530\""), head);
        assertTrue(
                head.contains("<metadata><name>Road 2022-04-30</name><time>2022-04-30T14:23:46Z</time></metadata>"),
                head);
        assertNull(io.github.glandais.gpx.testsupport.GpxSchemas.validationError(out.toByteArray()));
        GPX osynce = new FitFileReader().read(TestData.file("fit/hr_power/gc_osynce_20130717_143733.fit"));
        assertTrue(osynce.getTime() != null && osynce.getName() != null, osynce.getName() + " " + osynce.getTime());
    }

    @Test
    void deviceNamesForTheGpxCreator() {
        assertEquals("Garmin Edge 1000", FitDevices.creatorName(1, 1836, null));
        assertEquals("Garmin Edge 530", FitDevices.creatorName(1, 3121, "Edge 530"));
        assertEquals("Wahoo Fitness ELEMNT", FitDevices.creatorName(32, 3, "ELEMNT"));
        assertEquals("Wahoo Fitness", FitDevices.creatorName(32, 3, null));
        assertNull(FitDevices.creatorName(255, 1, null));
        assertEquals("gpx2web", FitDevices.creatorName(255, 1, "gpx2web"));
        assertNull(FitDevices.creatorName(null, null, null));
        assertEquals(
                List.of("Edge 1000", "Wahoo Fitness"),
                List.of(FitDevices.words("EDGE1000"), FitDevices.words("WAHOO_FITNESS")));
    }
}
