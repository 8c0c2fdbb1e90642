package io.github.glandais.gpx.filter;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;

class GpsSpikeFilterTest {

    private static final double M_PER_DEG = Geo.EARTH_RADIUS_M * Math.PI / 180;
    private static final double T0 = 1_700_000_000.0;
    private static final double YEAR_S = 365.25 * 86_400;

    private final GpsSpikeFilter filter = new GpsSpikeFilter();

    /** n points going north from (45, 6), stepM apart, one per second when timed. */
    private static GPXPath line(int n, double stepM, boolean timed) {
        GPXPath path = new GPXPath("line", PathType.TRACK);
        for (int i = 0; i < n; i++) {
            int k = path.addPoint(45 + i * stepM / M_PER_DEG, 6);
            path.set(PropertyKeys.ele, k, 500);
            if (timed) {
                path.set(PropertyKeys.time, k, T0 + i);
            }
        }
        path.computeArrays();
        return path;
    }

    private static void moveEast(GPXPath path, int i, double metres) {
        double lat = path.get(PropertyKeys.lat, i);
        path.set(
                PropertyKeys.lon,
                i,
                path.get(PropertyKeys.lon, i) + metres / (M_PER_DEG * Math.cos(Math.toRadians(lat))));
        path.computeArrays();
    }

    @Test
    void aTimedSpikeIsReachedAndLeftAtAnImpossibleSpeed() {
        GPXPath path = line(100, 10, true); // 36 km/h
        moveEast(path, 50, 5_000);
        SpikeReport r = filter.detect(path);
        assertEquals(1, r.spikes().count());
        assertEquals(50, r.spikes().firstIndex());
        assertEquals(5_000, r.spikes().firstAmount(), 5);
        assertEquals(100, path.size(), "detect changes nothing");
        assertFalse(r.dropped());

        SpikeReport dropped = filter.drop(path);
        assertTrue(dropped.dropped());
        assertEquals(1, dropped.droppedPoints());
        assertEquals(99, path.size());
        assertEquals(990, path.getTotalDistanceM(), 0.01);
        assertTrue(filter.detect(path).isClean());
    }

    @Test
    void aSpikeOfSeveralPointsIsDroppedWhole() {
        GPXPath path = line(100, 10, true);
        for (int i = 40; i < 43; i++) {
            moveEast(path, i, 800 + i);
        }
        SpikeReport r = filter.drop(path);
        assertEquals(3, r.spikes().count());
        assertEquals(40, r.spikes().firstIndex());
        assertEquals(97, path.size());
        assertEquals(990, path.getTotalDistanceM(), 0.01);
    }

    @Test
    void aLongExcursionIsAJumpNotASpike() {
        // one point more than the absolute cap, in a path long enough for the fraction not to matter
        GPXPath path = line(1_000, 10, true);
        for (int i = 400; i < 400 + GpsSpikeFilter.DEFAULT_MAX_SPIKE_POINTS + 1; i++) {
            moveEast(path, i, 5_000);
        }
        SpikeReport r = filter.drop(path);
        assertEquals(0, r.spikes().count());
        assertEquals(2, r.jumps().count(), "there and back");
        assertEquals(400, r.jumps().firstIndex());
        assertEquals(1_000, path.size(), "jumps are kept");
        // at the cap itself it is a spike
        GPXPath atCap = line(1_000, 10, true);
        for (int i = 400; i < 400 + GpsSpikeFilter.DEFAULT_MAX_SPIKE_POINTS; i++) {
            moveEast(atCap, i, 5_000);
        }
        assertEquals(
                GpsSpikeFilter.DEFAULT_MAX_SPIKE_POINTS,
                filter.detect(atCap).spikes().count());
    }

    @Test
    void aBlockIsAtMostAFifthOfThePath() {
        GpsSpikeFilter.Options d = GpsSpikeFilter.Options.defaults();
        assertEquals(20, d.maxBlockPoints(100));
        assertEquals(50, d.maxBlockPoints(1_000_000));
        assertEquals(1, d.maxBlockPoints(3));
        GPXPath path = line(100, 10, true);
        for (int i = 40; i < 61; i++) {
            moveEast(path, i, 5_000);
        }
        SpikeReport r = filter.detect(path);
        assertEquals(0, r.spikes().count(), "21 of 100 points: which side is right cannot be told");
        assertEquals(2, r.jumps().count());
        GPXPath twenty = line(100, 10, true);
        for (int i = 40; i < 60; i++) {
            moveEast(twenty, i, 5_000);
        }
        assertEquals(20, filter.detect(twenty).spikes().count());
    }

    /** A ride of n points, stepM apart at one per second (or untimed), then ten points moved 0.5°/0.5°. */
    private static GPXPath displacedBlock(int n, double stepM, boolean timed, int from) {
        GPXPath path = line(n, stepM, timed);
        for (int i = from; i < from + 10; i++) {
            path.set(PropertyKeys.lat, i, path.get(PropertyKeys.lat, i) + 0.5);
            path.set(PropertyKeys.lon, i, path.get(PropertyKeys.lon, i) + 0.5);
        }
        path.computeArrays();
        return path;
    }

    @Test
    void aTimedDisplacedBlockOfTenPointsIsOneSpike() {
        GPXPath clean = line(2_230, 10, true); // 22.3 km at 36 km/h
        GPXPath path = displacedBlock(2_230, 10, true, 1_000);
        assertTrue(path.getTotalDistanceM() > 5 * clean.getTotalDistanceM(), "the block adds two long legs");
        SpikeReport r = filter.drop(path);
        assertEquals(10, r.spikes().count(), r.describe().toString());
        assertEquals(1_000, r.spikes().firstIndex());
        assertEquals(0, r.jumps().count());
        assertEquals(2_220, path.size());
        assertEquals(clean.getTotalDistanceM(), path.getTotalDistanceM(), 20);
        assertTrue(
                r.describe().get(0).startsWith("10 GPS spikes (first at point 1000"),
                r.describe().toString());
    }

    @Test
    void anUntimedDisplacedBlockOfTenPointsIsOneSpike() {
        GPXPath clean = line(2_230, 10, false);
        GPXPath path = displacedBlock(2_230, 10, false, 700);
        SpikeReport r = filter.drop(path);
        assertEquals(10, r.spikes().count(), r.describe().toString());
        assertEquals(700, r.spikes().firstIndex());
        assertEquals(clean.getTotalDistanceM(), path.getTotalDistanceM(), 20);
    }

    @Test
    void anUntimedLollipopIsNotABlock() {
        // dense road, a 2 km straight leg out, a 1 km loop of 20 points, the same 2 km leg back
        GPXPath path = new GPXPath("lollipop", PathType.ROUTE);
        for (int i = 0; i < 100; i++) {
            path.addPoint(45 + i * 10 / M_PER_DEG, 6);
        }
        double lat0 = 45 + 990 / M_PER_DEG;
        double east = 1 / (M_PER_DEG * Math.cos(Math.toRadians(lat0)));
        for (int k = 0; k < 20; k++) {
            double a = 2 * Math.PI * k / 20;
            path.addPoint(lat0 + 160 * Math.sin(a) / M_PER_DEG, 6 + (2_160 - 160 * Math.cos(a)) * east);
        }
        for (int i = 99; i >= 0; i--) {
            path.addPoint(45 + i * 10 / M_PER_DEG, 6.00001);
        }
        path.computeArrays();
        assertTrue(filter.detect(path).isClean(), filter.detect(path).describe().toString());
    }

    @Test
    void aFastNoisyDescentIsNotASpike() {
        // 130 km/h with +-4 m of GPS noise at 1 Hz
        Random random = new Random(3);
        GPXPath path = line(600, 130 / 3.6, true);
        for (int i = 0; i < path.size(); i++) {
            moveEast(path, i, (random.nextDouble() * 2 - 1) * 4);
        }
        assertTrue(filter.detect(path).isClean(), filter.detect(path).describe().toString());
    }

    @Test
    void theFirstAndLastTimedPointsCanBeSpikes() {
        GPXPath path = line(50, 10, true);
        moveEast(path, 0, 3_000);
        moveEast(path, 49, 3_000);
        SpikeReport r = filter.drop(path);
        assertEquals(2, r.spikes().count());
        assertEquals(0, r.spikes().firstIndex());
        assertEquals(48, path.size());
        assertEquals(470, path.getTotalDistanceM(), 0.01);
    }

    private static GPXPath sample() throws Exception {
        return new GPXFileReader()
                .read(Path.of("../samples/col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
    }

    private static void moveBy(GPXPath path, int i, double dLat, double dLon) {
        path.set(PropertyKeys.lat, i, path.get(PropertyKeys.lat, i) + dLat);
        path.set(PropertyKeys.lon, i, path.get(PropertyKeys.lon, i) + dLon);
        path.computeArrays();
    }

    @Test
    void theUntimedSampleWithItsFirstOrLastPointMovedTenDegreesLosesThatPoint() throws Exception {
        GPXPath clean = sample();
        assertEquals(0, clean.count(PropertyKeys.time), "the sample is untimed");
        assertTrue(
                filter.detect(clean).isClean(), filter.detect(clean).describe().toString());
        int n = clean.size();
        for (int end : new int[] {0, n - 1}) {
            GPXPath path = clean.copy();
            moveBy(path, end, 10, 0);
            assertTrue(path.getTotalDistanceM() > 1_000_000, "the end adds 1 100 km");
            SpikeReport found = filter.detect(path);
            assertEquals(1, found.spikes().count(), found.describe().toString());
            assertEquals(end, found.spikes().firstIndex());
            assertEquals(1_112_000, found.spikes().firstAmount(), 5_000);
            SpikeReport r = filter.drop(path);
            assertEquals(1, r.droppedPoints());
            assertEquals(n - 1, path.size());
            // the clean sample without that end point
            assertEquals(clean.getTotalDistanceM(), path.getTotalDistanceM(), 200);
        }
    }

    @Test
    void timedEndsFarOffTheRestAreSpikes() {
        for (int end : new int[] {0, 99}) {
            GPXPath path = line(100, 10, true);
            moveBy(path, end, 10, 0);
            SpikeReport r = filter.drop(path);
            assertEquals(1, r.spikes().count(), r.describe().toString());
            assertEquals(end, r.spikes().firstIndex());
            assertEquals(0, r.jumps().count());
            assertEquals(980, path.getTotalDistanceM(), 0.01);
        }
    }

    @Test
    void anEndBesideAnotherJumpIsKept() {
        // the five points next to the end do not agree: which one is wrong cannot be told
        GPXPath path = line(100, 10, true);
        moveBy(path, 0, 10, 0);
        moveBy(path, 3, 0, 1);
        SpikeReport r = filter.detect(path);
        assertFalse(
                r.spikes().found() && r.spikes().firstIndex() == 0, r.describe().toString());
    }

    @Test
    void pathsOfTwoToFivePointsKeepTheirEnds() {
        for (int n = 2; n <= GpsSpikeFilter.END_AGREEING_POINTS; n++) {
            for (boolean timed : new boolean[] {true, false}) {
                for (int end : new int[] {0, n - 1}) {
                    GPXPath path = line(n, 10, timed);
                    moveBy(path, end, 10, 0);
                    SpikeReport r = filter.drop(path);
                    String what = n + " points, timed " + timed + ", end " + end + ": " + r.describe();
                    assertEquals(0, r.spikes().count(), what);
                    assertEquals(n, path.size(), what);
                    // a timed one cannot be ridden and says so
                    assertEquals(timed ? 1 : 0, r.jumps().count(), what);
                    assertEquals(timed, r.describe().stream().anyMatch(l -> l.contains("impossible speed")), what);
                }
            }
        }
        // six points: the five others agree, the end goes
        GPXPath six = line(6, 10, true);
        moveBy(six, 5, 10, 0);
        assertEquals(1, filter.drop(six).spikes().count());
        assertEquals(5, six.size());
    }

    @Test
    void anUntimedRouteThatComesBackToAFarStartKeepsIt() {
        // a 5 km straight first leg, a dense part, and the same 5 km leg back to the start
        GPXPath path = new GPXPath("back home", PathType.ROUTE);
        path.addPoint(45, 6);
        for (int i = 0; i < 50; i++) {
            path.addPoint(45 + (5_000 + i * 10) / M_PER_DEG, 6);
        }
        path.addPoint(45, 6.0001);
        path.computeArrays();
        assertTrue(filter.detect(path).isClean(), filter.detect(path).describe().toString());
    }

    /** Runs detect then drop on a path; fails when it takes longer than a linear pass can. */
    private void assertFast(GPXPath path, String what) {
        long t0 = System.nanoTime();
        SpikeReport found = filter.detect(path);
        filter.drop(path);
        double s = (System.nanoTime() - t0) / 1e9;
        // 0.4-1.7 s for both passes on a 2-core machine at load 15; a quadratic walk would need hours
        assertTrue(s < 30, what + ": " + s + " s, " + found.describe());
    }

    @Test
    void aMillionHostilePointsStayLinear() {
        int n = 1_000_000;
        Random random = new Random(5);
        // every leg impossible, timed and untimed: each point is the entry of a failed block
        for (boolean timed : new boolean[] {true, false}) {
            GPXPath zigzag = new GPXPath("zigzag", PathType.TRACK);
            for (int i = 0; i < n; i++) {
                int k = zigzag.addPoint(45 + random.nextDouble(), 6 + random.nextDouble());
                if (timed) {
                    zigzag.set(PropertyKeys.time, k, T0 + i);
                }
            }
            zigzag.computeArrays();
            assertFast(zigzag, "random jumps, timed " + timed);
        }
        // a jump every 40 points: each look-ahead reads its whole window without finding an exit
        GPXPath stairs = line(n, 10, true);
        double[] lon = stairs.rawColumn(PropertyKeys.lon);
        for (int i = 0; i < n; i++) {
            lon[i] += (i / 40) * 0.1;
        }
        stairs.replaceValues(PropertyKeys.lon, lon);
        stairs.computeArrays();
        assertFast(stairs, "stairs");
        // blocks that come back, one in 100 points (all dropped)
        GPXPath blocks = line(n, 10, false);
        double[] lat = blocks.rawColumn(PropertyKeys.lat);
        for (int i = 0; i < n; i++) {
            if (i % 100 >= 50 && i % 100 < 60) {
                lat[i] += 0.5;
            }
        }
        blocks.replaceValues(PropertyKeys.lat, lat);
        blocks.computeArrays();
        long t0 = System.nanoTime();
        SpikeReport r = filter.drop(blocks);
        assertEquals(n / 10, r.spikes().count());
        assertTrue((System.nanoTime() - t0) / 1e9 < 30);
    }

    @Test
    void aTeleportWithoutReturnIsReportedAndKept() {
        GPXPath path = line(100, 10, true);
        for (int i = 50; i < 100; i++) {
            moveEast(path, i, 20_000);
        }
        SpikeReport r = filter.drop(path);
        assertEquals(0, r.spikes().count());
        assertEquals(1, r.jumps().count());
        assertEquals(50, r.jumps().firstIndex());
        assertEquals(100, path.size());
    }

    @Test
    void anUntimedOutAndBackFarOffCloseNeighboursIsASpike() {
        GPXPath path = line(200, 10, false);
        moveEast(path, 120, 2_000);
        SpikeReport r = filter.drop(path);
        assertEquals(1, r.spikes().count());
        assertEquals(120, r.spikes().firstIndex());
        assertEquals(1990, path.getTotalDistanceM(), 0.01);
    }

    @Test
    void aSmallUntimedDetourIsKept() {
        GPXPath path = line(200, 10, false);
        moveEast(path, 120, 300); // below the 500 m excursion
        assertTrue(filter.detect(path).isClean());
    }

    @Test
    void aSparseRouteThatTurnsBackIsNotCut() {
        // route points 2 km apart, out to a summit and back along the same road
        GPXPath path = new GPXPath("route", PathType.ROUTE);
        for (int i = 0; i <= 5; i++) {
            path.addPoint(45 + i * 2_000 / M_PER_DEG, 6);
        }
        for (int i = 4; i >= 0; i--) {
            path.addPoint(45 + i * 2_000 / M_PER_DEG, 6.00001);
        }
        path.computeArrays();
        assertTrue(filter.detect(path).isClean());
        assertEquals(11, path.size());
    }

    @Test
    void nullIslandInsideATrackIsAMissingPosition() {
        GPXPath path = line(100, 10, false);
        path.set(PropertyKeys.lat, 50, 0);
        path.set(PropertyKeys.lon, 50, 0);
        path.set(PropertyKeys.lat, 51, 0);
        path.set(PropertyKeys.lon, 51, 0);
        path.computeArrays();
        SpikeReport r = filter.drop(path);
        assertEquals(2, r.missingPositions().count());
        assertEquals(50, r.missingPositions().firstIndex());
        assertEquals(
                Geo.distanceM(0, 0, 45 + 490 / M_PER_DEG, 6),
                r.missingPositions().firstAmount(),
                1);
        assertEquals(0, r.spikes().count());
        assertEquals(2, r.droppedPoints());
        assertEquals(990, path.getTotalDistanceM(), 0.01);
    }

    @Test
    void aTrackReallyAtNullIslandKeepsIt() {
        GPXPath path = new GPXPath("gulf of guinea", PathType.TRACK);
        for (int i = -5; i <= 5; i++) {
            path.addPoint(i * 0.001, i * 0.001);
        }
        path.computeArrays();
        assertTrue(filter.detect(path).isClean());
        GPXPath zeros = new GPXPath("zeros", PathType.TRACK);
        zeros.addPoint(0, 0);
        zeros.addPoint(0, 0);
        zeros.computeArrays();
        assertTrue(filter.drop(zeros).isClean());
        assertEquals(2, zeros.size());
    }

    @Test
    void timestampsJumpingThirtyYearsInTheMiddleAreGlitches() {
        GPXPath path = line(101, 10, true);
        for (int i = 60; i < 101; i++) {
            path.set(PropertyKeys.time, i, T0 + i + 30 * YEAR_S);
        }
        path.computeArrays();
        SpikeReport r = filter.detect(path);
        assertEquals(41, r.timeGlitches().count());
        assertEquals(60, r.timeGlitches().firstIndex());
        assertEquals(30 * YEAR_S + 1, r.timeGlitches().firstAmount(), 1e-3);
        assertEquals(0, r.spikes().count());
        assertTrue(
                r.describe().get(0).contains("30.0 years forwards"),
                r.describe().toString());

        filter.drop(path);
        assertEquals(101, path.size(), "positions are kept");
        assertEquals(60, path.count(PropertyKeys.time));
        assertEquals(59, path.getEndTime().orElseThrow().getEpochSecond() - (long) T0);
    }

    @Test
    void oneTimestampJumpingBackwardsIsAGlitchAndNotASpike() {
        GPXPath path = line(100, 10, true);
        path.set(PropertyKeys.time, 10, T0 - 20 * YEAR_S);
        path.computeArrays();
        SpikeReport r = filter.drop(path);
        assertEquals(1, r.timeGlitches().count());
        assertEquals(10, r.timeGlitches().firstIndex());
        assertTrue(r.timeGlitches().firstAmount() < 0);
        assertEquals(0, r.spikes().count());
        assertEquals(100, path.size());
        assertTrue(Double.isNaN(path.get(PropertyKeys.time, 10)));
    }

    @Test
    void pauseOfWeeksIsNoGlitch() {
        GPXPath path = line(100, 10, true);
        for (int i = 50; i < 100; i++) {
            path.set(PropertyKeys.time, i, T0 + i + 40 * 86_400);
        }
        path.computeArrays();
        assertTrue(filter.detect(path).isClean());
    }

    @Test
    void poleToPoleNeverGetsLonger() {
        GPXPath path = new GPXPath("poles", PathType.TRACK);
        for (int i = 0; i < 100; i++) {
            path.addPoint(i % 2 == 0 ? 80 : -80, ((i * 37) % 360) - 180);
        }
        path.computeArrays();
        double before = path.getTotalDistanceM();
        filter.drop(path);
        assertTrue(path.getTotalDistanceM() <= before);
        assertTrue(path.size() >= 2);
    }

    @Test
    void randomWalksAreNeverEmptiedAndNeverLengthened() {
        Random random = new Random(11);
        for (int trial = 0; trial < 200; trial++) {
            int n = 2 + random.nextInt(60);
            GPXPath path = new GPXPath("random", PathType.TRACK);
            boolean timed = random.nextBoolean();
            for (int i = 0; i < n; i++) {
                double lat = random.nextInt(5) == 0 ? random.nextDouble() * 180 - 90 : 45 + random.nextDouble() * 0.01;
                double lon = random.nextInt(8) == 0 ? 0 : 6 + random.nextDouble() * 0.01;
                int k = path.addPoint(random.nextInt(10) == 0 ? 0 : lat, lon);
                if (timed && random.nextInt(10) > 0) {
                    path.set(PropertyKeys.time, k, T0 + i * (random.nextInt(20) == 0 ? 1e9 : 1));
                }
            }
            path.computeArrays();
            SpikeReport found = filter.detect(path);
            double before = path.getTotalDistanceM();
            SpikeReport r = filter.drop(path);
            assertEquals(found.spikeCount(), r.droppedPoints());
            assertEquals(n - r.droppedPoints(), path.size());
            assertTrue(path.size() >= 1);
            assertTrue(path.getTotalDistanceM() <= before + 1e-6, "trial " + trial);
        }
    }

    @Test
    void implausibleElevationsBecomeMissing() {
        GPXPath path = line(6, 10, false);
        double[] ele = {-9999, 1e300, -430, 8848, Double.POSITIVE_INFINITY, -500};
        for (int i = 0; i < ele.length; i++) {
            path.set(PropertyKeys.ele, i, ele[i]);
        }
        SpikeReport.Finding f = GpsSpikeFilter.clearImplausibleElevations(path);
        assertEquals(4, f.count());
        assertEquals(0, f.firstIndex());
        assertEquals(-9999, f.firstAmount());
        assertEquals(2, path.count(PropertyKeys.ele));
        assertEquals(-430, path.get(PropertyKeys.ele, 2));
        assertEquals(8848, path.get(PropertyKeys.ele, 3));
    }

    @Test
    void optionsAreValidated() {
        GpsSpikeFilter.Options d = GpsSpikeFilter.Options.defaults();
        assertThrows(IllegalArgumentException.class, () -> d.withMaxSpeedKmh(0));
        assertThrows(IllegalArgumentException.class, () -> d.withMaxSpeedKmh(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new GpsSpikeFilter.Options(100, -1, 0.1, 5, 0.2, 1));
        assertThrows(IllegalArgumentException.class, () -> new GpsSpikeFilter.Options(100, 1, 0, 5, 0.2, 1));
        assertThrows(IllegalArgumentException.class, () -> new GpsSpikeFilter.Options(100, 1, 0.1, 0, 0.2, 1));
        assertThrows(IllegalArgumentException.class, () -> new GpsSpikeFilter.Options(100, 1, 0.1, 5, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new GpsSpikeFilter.Options(100, 1, 0.1, 5, 1.5, 1));
        assertThrows(IllegalArgumentException.class, () -> new GpsSpikeFilter.Options(100, 1, 0.1, 5, 0.2, 0));
        assertThrows(IllegalArgumentException.class, () -> d.withMaxSpikePoints(0));
        // 432 km/h is a series of jumps, unless the limit is raised
        GPXPath path = line(10, 120, true);
        assertEquals(9, filter.detect(path).jumps().count());
        assertTrue(new GpsSpikeFilter(d.withMaxSpeedKmh(500)).detect(path).isClean());
    }

    @Test
    void ventouxWithItsMiddlePointAtNullIsland() throws Exception {
        Path file = TestData.file("gpx/climbs/cols_mont-ventoux-depuis-bedoin.gpx");
        GPXPath clean = new GPXFileReader().read(file).getPaths().get(0);
        assertTrue(
                filter.detect(clean).isClean(), filter.detect(clean).describe().toString());
        GPXPath spiked = clean.copy();
        int mid = spiked.size() / 2;
        spiked.set(PropertyKeys.lat, mid, 0);
        spiked.set(PropertyKeys.lon, mid, 0);
        spiked.computeArrays();
        SpikeReport r = filter.drop(spiked);
        assertEquals(1, r.droppedPoints());
        assertEquals(mid, r.missingPositions().firstIndex());
        assertEquals(clean.getTotalDistanceM(), spiked.getTotalDistanceM(), clean.getTotalDistanceM() * 0.01);
    }

    /**
     * No false positives on the corpus: the spikes found in every readable GPX and FIT file are the
     * three deliberate glitches of test files (a Kalman-filter edge case, invalid coordinates, a
     * 128 km jump in a five-point track), as before displaced blocks and path ends were looked for.
     */
    @Test
    void theCorpusSpikesAreOnlyItsKnownGlitches() throws Exception {
        java.util.List<Path> files = new java.util.ArrayList<>(TestData.files("gpx", "gpx"));
        files.addAll(TestData.files("fit", "fit"));
        java.util.Map<String, Integer> spikes = new java.util.TreeMap<>();
        int paths = 0;
        int readable = 0;
        int spiky = 0;
        for (Path file : files) {
            io.github.glandais.gpx.data.GPX gpx;
            try {
                gpx = file.toString().endsWith(".fit")
                        ? new io.github.glandais.gpx.io.fit.FitFileReader().read(file)
                        : GPXFileReader.lenient().read(file);
            } catch (java.io.IOException e) {
                continue; // the corpus has deliberately broken files
            }
            readable++;
            boolean clean = true;
            for (GPXPath p : gpx.getPaths()) {
                paths++;
                GPXPath copy = p.copy();
                SpikeReport r = filter.drop(copy);
                // whatever is found, dropping removes at most 1 % of a real ride's points
                assertTrue(r.droppedPoints() <= Math.max(2, p.size() / 100), file + ": " + r.describe());
                clean &= r.isClean();
                if (r.spikes().found()) {
                    spikes.merge(file.getFileName().toString(), r.spikes().count(), Integer::sum);
                }
            }
            spiky += clean ? 0 : 1;
        }
        assertTrue(readable > 100 && paths > 100, readable + " files, " + paths + " paths");
        assertTrue(spiky < readable / 10, spiky + " of " + readable + " files have findings");
        assertEquals(
                java.util.Map.of(
                        "gpsbabel_kalman_prefilter_edge_in.gpx", 1,
                        "jpx_invalid-latlon.gpx", 1,
                        "togeojson_north_core.gpx", 1),
                spikes);
    }
}
