package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import io.github.glandais.gpx.virtual.QualityReport.Check;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;

/** The pipeline's spike dropping, quality checks and power dropouts (issue 13). */
class QualityReportTest {

    private static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    private final GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());

    private static Map<Check, QualityReport.Finding> byCheck(QualityReport r) {
        return r.findings().stream().collect(Collectors.toMap(QualityReport.Finding::check, f -> f));
    }

    private static GPXPath ventoux() throws Exception {
        Path file = TestData.file("gpx/climbs/cols_mont-ventoux-depuis-bedoin.gpx");
        return new GPXFileReader().read(file).getPaths().get(0);
    }

    @Test
    void ventouxWithOnePointAtNullIslandRidesTheSameDistanceAndSaysOneSpikeWasDropped() throws Exception {
        GPXPath clean = ventoux();
        GPXPath spiked = clean.copy();
        int mid = spiked.size() / 2;
        spiked.set(PropertyKeys.lat, mid, 0);
        spiked.set(PropertyKeys.lon, mid, 0);
        spiked.computeArrays();
        assertTrue(spiked.getTotalDistanceM() > 9_000_000, "the spike adds 9 900 km");

        QualityReport cleanReport = enhancer.virtualizeWithReport(Course.getDefault(clean, START), false);
        QualityReport r = enhancer.virtualizeWithReport(Course.getDefault(spiked, START), false);

        assertTrue(cleanReport.isClean(), cleanReport.toString());
        assertEquals(1, r.spikesDropped());
        QualityReport.Finding f = byCheck(r).get(Check.SPIKES);
        assertEquals(1, f.count());
        assertEquals(mid, f.firstIndex());
        assertTrue(f.message().contains("(0, 0)"), f.message());
        assertTrue(r.failures().isEmpty(), r.toString());
        RideSummary a = RideSummary.of(clean);
        RideSummary b = RideSummary.of(spiked);
        assertEquals(a.distanceM(), b.distanceM(), a.distanceM() * 0.01);
        assertEquals(a.totalTimeS(), b.totalTimeS(), a.totalTimeS() * 0.01);
    }

    @Test
    void theSampleWithAnEndMovedTenDegreesRidesTheSampleAndSaysSo() throws Exception {
        GPXPath clean = new GPXFileReader()
                .read(Path.of("../samples/col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
        GPXPath cleanRide = clean.copy();
        enhancer.virtualizeWithReport(Course.getDefault(cleanRide, START), false);
        RideSummary a = RideSummary.of(cleanRide);
        for (int end : new int[] {0, clean.size() - 1}) {
            GPXPath spiked = clean.copy();
            spiked.set(PropertyKeys.lat, end, spiked.get(PropertyKeys.lat, end) + 10);
            spiked.computeArrays();
            assertTrue(spiked.getTotalDistanceM() > 1_000_000, "the end adds 1 100 km");
            QualityReport r = enhancer.virtualizeWithReport(Course.getDefault(spiked, START), false);
            assertEquals(1, r.spikesDropped(), r.toString());
            QualityReport.Finding f = byCheck(r).get(Check.SPIKES);
            assertEquals(end, f.firstIndex());
            assertTrue(f.message().contains("1 GPS spike"), f.message());
            RideSummary b = RideSummary.of(spiked);
            // one end point fewer: within 1 % of the clean ride, not 1 372 km
            assertEquals(a.distanceM(), b.distanceM(), a.distanceM() * 0.01);
            assertEquals(a.totalTimeS(), b.totalTimeS(), a.totalTimeS() * 0.02);
        }
    }

    @Test
    void aPathLeftWithOnePointCannotBeRiddenAndSaysSo() {
        GPXPath path = new GPXPath("lost fix", PathType.TRACK);
        path.addPoint(45, 6);
        path.addPoint(0, 0);
        path.addPoint(0, 0);
        path.computeArrays();
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class,
                () -> enhancer.virtualizeWithReport(Course.getDefault(path, START), false));
        assertTrue(
                e.getMessage().startsWith("path 1 'lost fix': cannot be ridden: 1 of its 3 points left"),
                e.getMessage());
        assertTrue(e.getMessage().contains("(0, 0)"), e.getMessage());
    }

    @Test
    void keptSpikesAreRiddenAsGiven() {
        GPXPath path = TestPaths.straight(2_000, 10, 0.0, false);
        path.set(PropertyKeys.lat, 100, 0);
        path.set(PropertyKeys.lon, 100, 0);
        path.computeArrays();
        GPXPath kept = path.copy();
        QualityReport dropped = enhancer.virtualizeWithReport(Course.getDefault(path, START), false);
        assertEquals(1, dropped.spikesDropped());
        assertTrue(enhancer.withKeepSpikes(true).isKeepSpikes());
        // kept, the (0, 0) point stays: a 5 000 km detour would be ridden, so only check the report
        GPXPath shortKept = TestPaths.straight(2_000, 10, 0.0, false);
        shortKept.set(PropertyKeys.lon, 100, shortKept.get(PropertyKeys.lon, 100) + 0.02); // 1.5 km off
        shortKept.computeArrays();
        double before = shortKept.getTotalDistanceM();
        QualityReport r =
                enhancer.withKeepSpikes(true).virtualizeWithReport(Course.getDefault(shortKept, START), false);
        assertEquals(0, r.spikesDropped());
        assertFalse(byCheck(r).containsKey(Check.SPIKES));
        assertEquals(before, RideSummary.of(shortKept).distanceM(), 15);
        assertNotNull(kept);
    }

    @Test
    void recordedPowerSpikesAreClearedAndReported() {
        GPXPath path = TestPaths.straight(2_000, 10, 0.0, true);
        for (int i = 0; i < path.size(); i++) {
            path.set(PropertyKeys.power, i, i == 40 || i == 41 ? 21_733 : 200);
            path.set(PropertyKeys.cadence, i, i == 40 || i == 41 ? 11 : 90);
        }
        QualityReport r = enhancer.virtualizeWithReport(Course.getDefault(path, START), false);
        QualityReport.Finding f = byCheck(r).get(Check.POWER_SPIKES);
        assertEquals(2, f.count());
        assertEquals(40, f.firstIndex());
        assertEquals(21_733, f.firstValue());
        assertTrue(
                f.message().contains("2 power spikes (first at point 40: 21733 W at 11 rpm), power dropped"),
                f.message());
        assertTrue(r.failures().isEmpty(), r.toString());
    }

    @Test
    void anElevationOf1e300IsMissingNotAMountain() {
        GPXPath path = TestPaths.straight(2_000, 10, 0.03, false);
        path.set(PropertyKeys.ele, 50, 1e300);
        path.computeArrays();
        QualityReport r = enhancer.virtualizeWithReport(Course.getDefault(path, START), false);
        QualityReport.Finding f = byCheck(r).get(Check.IMPLAUSIBLE_ELEVATIONS);
        assertEquals(1, f.count());
        assertEquals(50, f.firstIndex());
        assertEquals(1e300, f.firstValue());
        assertTrue(r.failures().isEmpty(), r.toString());
        double maxEle = 0;
        for (int i = 0; i < path.size(); i++) {
            double e = path.get(PropertyKeys.ele, i);
            maxEle = Double.isNaN(e) ? maxEle : Math.max(maxEle, e);
        }
        double top = path.get(PropertyKeys.ele, path.size() - 1);
        assertTrue(maxEle <= top + 1, "max elevation " + maxEle + ", top " + top);
    }

    @Test
    void timestampsJumpingThirtyYearsAreClearedAndTheRideIsNormal() {
        GPXPath path = TestPaths.straight(2_000, 10, 0.0, true);
        int n = path.size();
        for (int i = 0; i < n; i++) {
            path.set(PropertyKeys.time, i, 1.7e9 + 2 * i + (i >= n - 50 ? 30 * 365.25 * 86_400 : 0));
        }
        path.computeArrays();
        QualityReport r = enhancer.virtualizeWithReport(Course.getDefault(path, START), false);
        QualityReport.Finding f = byCheck(r).get(Check.TIME_GLITCHES);
        assertEquals(50, f.count());
        assertEquals(n - 50, f.firstIndex());
        RideSummary s = RideSummary.of(path);
        assertEquals(2_000, s.distanceM(), 1);
        assertTrue(s.totalTimeS() < 600, "seconds " + s.totalTimeS());
    }

    @Test
    void aHealthyRidePassesEveryCheckAndStrictModeChangesNothing() {
        GPXPath a = TestPaths.straight(5_000, 10, 0.04, false);
        GPXPath b = a.copy();
        QualityReport r = enhancer.virtualizeWithReport(Course.getDefault(a, START), false);
        assertTrue(r.isClean(), r.toString());
        QualityReport strict =
                enhancer.withStrictQuality(true).virtualizeWithReport(Course.getDefault(b, START), false);
        assertTrue(strict.isClean());
        assertEquals(a.size(), b.size());
    }

    @Test
    void anElevationStepGivingImpossibleValuesFailsTheCheckAndStrictModeThrows() {
        GPXPath path = TestPaths.straight(1_000, 10, 0.0, false);
        GPXPath copy = path.copy();
        ElevationStep broken = p -> {
            for (int k = 0; k < p.size(); k++) {
                p.set(PropertyKeys.ele, k, k == 0 ? 500 : -32_768);
            }
            p.computeArrays();
        };
        GPXEnhancer withBrokenTiles = new GPXEnhancer(broken, HeartRateModel.none());
        QualityReport r = withBrokenTiles.virtualizeWithReport(Course.getDefault(path, START), false);
        QualityReport.Finding f = byCheck(r).get(Check.ELEVATION_BOUNDS);
        assertNotNull(f, r.toString());
        assertEquals(1, f.firstIndex());
        assertEquals(-32_768, f.firstValue());
        assertEquals(Check.ELEVATION_BOUNDS, r.failures().get(0).check());
        QualityCheckException e = assertThrows(QualityCheckException.class, () -> withBrokenTiles
                .withStrictQuality(true)
                .virtualizeWithReport(Course.getDefault(copy, START), false));
        assertTrue(e.getMessage().contains("elevation-bounds"), e.getMessage());
        assertEquals(1, e.getReport().failures().size(), "strict mode stops at the failed step");
    }

    @Test
    void theDocumentVariantGivesOneReportPerRiddenPath() {
        GPX gpx = new GPX();
        gpx.getPaths().add(new GPXPath("empty", PathType.ROUTE));
        gpx.getPaths().add(TestPaths.straight(1_000, 10, 0.0, false));
        List<QualityReport> reports = enhancer.virtualizeWithReport(gpx, START, Course::getDefault, false);
        assertEquals(1, reports.size());
        assertEquals(1, reports.get(0).pathIndex());
    }

    /**
     * Moving time of a recorded ride: the seconds between consecutive records whose own speed
     * (distance over time) is at least 1 m/s.
     */
    private static double movingTimeS(GPXPath path) {
        double s = 0;
        for (int i = 1; i < path.size(); i++) {
            double dt = path.get(PropertyKeys.time, i) - path.get(PropertyKeys.time, i - 1);
            double dx = path.get(PropertyKeys.dist, i) - path.get(PropertyKeys.dist, i - 1);
            if (dt > 0 && dx / dt >= 1.0) {
                s += dt;
            }
        }
        return s;
    }

    private static QualityReport rideWithItsPower(GPXPath path) {
        Course course = new Course(
                path,
                START,
                Cyclist.getDefault(),
                Bike.getDefault(),
                new PowerProviderFromData(),
                new WindProviderNone(),
                new AeroProviderConstant());
        return new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none())
                .virtualizeWithReport(course, false);
    }

    @Test
    void osynceWithPowerDropoutsTakesItsRealMovingTime() throws Exception {
        GPX gpx = TrackFiles.read(TestData.file("fit/hr_power/gc_osynce_20130717_143733.fit"));
        GPXPath path = gpx.getPaths().get(0);
        double moving = movingTimeS(path);
        QualityReport r = rideWithItsPower(path);
        Map<Check, QualityReport.Finding> f = byCheck(r);
        assertTrue(f.get(Check.POWER_BRIDGED).count() > 0, r.toString());
        assertTrue(f.get(Check.POWER_FALLBACK).count() > 0, r.toString());
        double virtual = RideSummary.of(path).movingTimeS();
        assertEquals(moving, virtual, 0.15 * moving, "virtual " + virtual + " s, real moving " + moving + " s");
    }

    @Test
    void everyCorpusRideWithPowerTakesItsMovingTimeWithin15Percent() throws Exception {
        List<String> off = new ArrayList<>();
        int rides = 0;
        for (Path file : TestData.files("fit/hr_power", "fit")) {
            GPX gpx = TrackFiles.read(file);
            if (gpx.getPaths().isEmpty()) {
                continue;
            }
            GPXPath path = gpx.getPaths().get(0);
            if (path.count(PropertyKeys.power) < path.size() / 2 || movingTimeS(path) < 600) {
                continue;
            }
            rides++;
            double moving = movingTimeS(path);
            rideWithItsPower(path);
            double virtual = RideSummary.of(path).movingTimeS();
            if (Math.abs(virtual - moving) > 0.15 * moving) {
                off.add(file.getFileName() + ": virtual " + Math.round(virtual) + " s, moving " + Math.round(moving));
            }
        }
        assertTrue(rides >= 3, rides + " rides");
        assertTrue(off.isEmpty(), off.toString());
    }
}
