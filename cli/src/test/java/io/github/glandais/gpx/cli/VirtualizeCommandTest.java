package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.hr.DataPoint;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.GpxSchemas;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class VirtualizeCommandTest {

    private static final String START = "2025-07-14T08:00:00Z";
    private static final Instant START_INSTANT = Instant.parse(START);

    /** Re-reads the written GPX and FIT and checks they are the same sensible ride. */
    private static GPXPath checkOutputs(Path gpxFile, Path fitFile, double minS, double maxS) throws IOException {
        assertNull(GpxSchemas.validationError(Files.readAllBytes(gpxFile)), "valid GPX 1.1 " + gpxFile);
        GPX gpx = new GPXFileReader().read(gpxFile);
        assertEquals(1, gpx.getPaths().size());
        GPXPath ride = gpx.getPaths().get(0);
        assertEquals(PathType.TRACK, ride.getType());
        assertEquals(START_INSTANT, ride.getStartTime().orElseThrow());
        // the ride is ours: its creator, its time, and its own speed written in the file
        assertEquals("gpx2web", gpx.getCreator());
        assertEquals(START_INSTANT, gpx.getTime());
        assertFalse(ride.isDerived(PropertyKeys.speed), "the simulated speed is written");
        assertTrue(Files.readString(gpxFile).contains("<gpxtpx:speed>"));
        double duration = ride.get(PropertyKeys.elapsed, ride.size() - 1);
        assertTrue(
                duration >= minS && duration <= maxS, "ride time " + duration + " s in [" + minS + ", " + maxS + "]");
        for (int i = 1; i < ride.size(); i++) {
            double dt = ride.get(PropertyKeys.time, i) - ride.get(PropertyKeys.time, i - 1);
            assertTrue(dt > 0 && dt <= 1.0 + 1e-3, "one point per second, got " + dt + " s at " + i);
            assertFalse(Double.isNaN(ride.get(PropertyKeys.power, i)), "power at " + i);
            assertFalse(Double.isNaN(ride.get(PropertyKeys.speed, i)), "speed at " + i);
        }
        GPX fit = new FitFileReader().read(fitFile);
        GPXPath fitRide = fit.getPaths().get(0);
        assertEquals(ride.size(), fitRide.size(), "FIT records");
        assertEquals(START_INSTANT, fitRide.getStartTime().orElseThrow());
        // FIT timestamps are whole seconds: the arrival (the last point) is rounded
        assertEquals(
                GPXPath.toEpochSeconds(ride.getEndTime().orElseThrow()),
                GPXPath.toEpochSeconds(fitRide.getEndTime().orElseThrow()),
                1.0);
        assertEquals(ride.getTotalDistanceM(), fitRide.getTotalDistanceM(), 0.001 * ride.getTotalDistanceM());
        assertTrue(fitRide.has(PropertyKeys.power));
        return ride;
    }

    @Test
    void bundledSampleOffline(@TempDir Path dir) throws IOException {
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START);
        assertEquals(0, run.exitCode(), run.err());
        Path gpx = dir.resolve("col-de-l-exemple.gpx");
        Path fit = dir.resolve("col-de-l-exemple.fit");
        // 42 km with a 9 km climb at 6.5 %: an hour and a bit at 280 W
        GPXPath ride = checkOutputs(gpx, fit, 3600, 6000);
        assertEquals(2, new GPXFileReader().read(gpx).getWaypoints().size());
        assertFalse(ride.has(PropertyKeys.heartRate));
        assertTrue(run.out().contains("col-de-l-exemple.gpx: "), run.out());
    }

    @Test
    void stravaPowerWritesTheBarePowerElement(@TempDir Path dir) throws IOException {
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START,
                "--strava-power");
        assertEquals(0, run.exitCode(), run.err());
        String text = Files.readString(dir.resolve("col-de-l-exemple.gpx"));
        assertTrue(text.contains("<extensions><power>"), "bare <power> first in <extensions>");
        assertFalse(text.contains("PowerInWatts"));
        GPXPath ride = new GPXFileReader()
                .read(dir.resolve("col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
        assertEquals(ride.size(), ride.count(PropertyKeys.power), "power on every point");
        // the FIT file is the same either way
        assertTrue(new FitFileReader()
                .read(dir.resolve("col-de-l-exemple.fit"))
                .getPaths()
                .get(0)
                .has(PropertyKeys.power));
    }

    @Test
    void jsonSummaryPerPath(@TempDir Path dir) throws IOException {
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START,
                "--json",
                "--power",
                "200",
                "--mass",
                "70");
        assertEquals(0, run.exitCode(), run.err());
        JsonNode doc = new ObjectMapper().readTree(run.out());
        assertEquals(1, doc.size());
        JsonNode r = doc.get(0);
        for (String field : List.of("totalTimeS", "distanceM", "avgSpeedMs", "maxSpeedMs", "avgPowerW", "avgHrBpm")) {
            assertTrue(r.has(field), field);
        }
        assertTrue(r.get("avgHrBpm").isNull());
        GPXPath ride = new GPXFileReader()
                .read(dir.resolve("col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
        assertEquals(
                ride.get(PropertyKeys.elapsed, ride.size() - 1),
                r.get("totalTimeS").asDouble(),
                0.1);
        assertEquals(
                r.get("distanceM").asDouble() / r.get("totalTimeS").asDouble(),
                r.get("avgSpeedMs").asDouble(),
                1e-3);
        assertEquals(200, r.get("avgPowerW").asDouble(), 25);
    }

    @Test
    void realClimbWithFileElevations(@TempDir Path dir) throws IOException {
        Path climb = TestData.file("gpx/climbs/cols_mont-ventoux-depuis-bedoin.gpx");
        CliRun run = CliRun.of(
                "virtualize",
                climb.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START,
                "--json");
        assertEquals(0, run.exitCode(), run.err());
        // 20.9 km and 1 600 m at 280 W for 80 kg: about 1 h 25 (the virtual module checks the exact
        // steady-state time); a real 3.5 W/kg rider takes 1 h 20 - 1 h 30
        checkOutputs(
                dir.resolve("cols_mont-ventoux-depuis-bedoin.gpx"),
                dir.resolve("cols_mont-ventoux-depuis-bedoin.fit"),
                4800,
                5400);
        JsonNode r = new ObjectMapper().readTree(run.out()).get(0);
        assertEquals(14.7, r.get("avgSpeedMs").asDouble() * 3.6, 0.5);
    }

    @Test
    void elevationFromALocalTileServer(@TempDir Path dir) throws IOException {
        double n = 1 << TerrariumFixtures.ZOOM;
        Path in = ReadmeExampleTest.planeRoute(dir, "plane.gpx");
        Path out = dir.resolve("out");
        try (LocalTileServer server = LocalTileServer.start()) {
            server.serveResources("/plane", TerrariumFixtures.RESOURCE_ROOT + "/plane");
            CliRun run = CliRun.of(
                    "virtualize",
                    in.toString(),
                    "-o",
                    out.toString(),
                    "--no-hr",
                    "--start",
                    START,
                    "--tiles",
                    server.url(TerrariumFixtures.Surface.PLANE.pathTemplate()),
                    "--cache",
                    dir.resolve("cache").toString());
            assertEquals(0, run.exitCode(), run.err());
            assertTrue(server.totalRequests() >= 2, "tiles fetched");
        }
        GPXPath ride = checkOutputs(out.resolve("plane.gpx"), out.resolve("plane.fit"), 600, 3600);
        // the plane rises 0.25 m per pixel eastwards: 128 m per tile
        int a = ride.size() / 4;
        int b = 3 * ride.size() / 4;
        double dxTiles = (ride.get(PropertyKeys.lon, b) - ride.get(PropertyKeys.lon, a)) / 360 * n;
        double expected = dxTiles * TerrariumFixtures.TILE_SIZE * 0.25;
        assertEquals(expected, ride.get(PropertyKeys.ele, b) - ride.get(PropertyKeys.ele, a), 0.5);
        assertTrue(ride.get(PropertyKeys.ele, 0) > 900, "terrain elevation, not the file's 0 m");
    }

    @Test
    void headwindOptionSlowsTheRide(@TempDir Path dir) throws IOException {
        Path noWind = dir.resolve("calm");
        Path wind = dir.resolve("windy");
        assertEquals(
                0,
                CliRun.of(
                                "virtualize",
                                InfoCommandTest.SAMPLE.toString(),
                                "-o",
                                noWind.toString(),
                                "--no-elevation-fix",
                                "--no-hr",
                                "--start",
                                START)
                        .exitCode());
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                wind.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START,
                "--wind-speed",
                "6",
                "--wind-direction",
                "90");
        assertEquals(0, run.exitCode(), run.err());
        double calm = duration(noWind.resolve("col-de-l-exemple.gpx"));
        double windy = duration(wind.resolve("col-de-l-exemple.gpx"));
        assertTrue(windy > calm * 1.02, windy + " > " + calm);
    }

    private static double duration(Path gpx) throws IOException {
        GPXPath p = new GPXFileReader().read(gpx).getPaths().get(0);
        return p.get(PropertyKeys.elapsed, p.size() - 1);
    }

    @Test
    void shippedHeartRateModelByDefault(@TempDir Path dir) throws IOException {
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--start",
                START,
                "--json");
        assertEquals(0, run.exitCode(), run.err());
        JsonNode r = new ObjectMapper().readTree(run.out()).get(0);
        double hr = r.get("avgHrBpm").asDouble();
        assertTrue(hr >= 60 && hr <= 220, "average HR " + hr);
        GPXPath ride =
                checkOutputs(dir.resolve("col-de-l-exemple.gpx"), dir.resolve("col-de-l-exemple.fit"), 3600, 6000);
        assertEquals(ride.size(), ride.count(PropertyKeys.heartRate));
        GPXPath fitRide = new FitFileReader()
                .read(dir.resolve("col-de-l-exemple.fit"))
                .getPaths()
                .get(0);
        assertTrue(fitRide.has(PropertyKeys.heartRate));
    }

    @Test
    void heartRateFromAModelFile(@TempDir Path dir) throws IOException {
        // hr = 0.8·hr5 + 0.05·p60 + 13: a steady 280 W settles at (0.05·280 + 13) / 0.2 = 135 bpm
        double[] coefficients = new double[DataPoint.FEATURES.size()];
        for (int k = 0; k < coefficients.length; k++) {
            String name = DataPoint.FEATURES.get(k).name();
            coefficients[k] = name.equals("hr5") ? 0.8 : name.equals("p60") ? 0.05 : 0;
        }
        HRModel model = new HRModel("test", null, DataPoint.FEATURES, coefficients, 13, null, Map.of());
        Path modelFile = dir.resolve("model.json");
        model.write(modelFile);
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--hr-model",
                modelFile.toString(),
                "--start",
                START,
                "--json");
        assertEquals(0, run.exitCode(), run.err());
        JsonNode r = new ObjectMapper().readTree(run.out()).get(0);
        double hr = r.get("avgHrBpm").asDouble();
        assertTrue(hr > 110 && hr < 150, "average HR " + hr);
        GPXPath ride = new GPXFileReader()
                .read(dir.resolve("col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
        assertTrue(ride.count(PropertyKeys.heartRate) > ride.size() - 10);
    }

    @Test
    void folderInputKeepsSubFoldersAndReportsProgress(@TempDir Path dir) throws IOException {
        Path in = dir.resolve("in");
        Files.createDirectories(in.resolve("sub"));
        Files.copy(InfoCommandTest.SAMPLE, in.resolve("a.gpx"));
        Files.copy(InfoCommandTest.SAMPLE, in.resolve("sub/b.gpx"));
        Path out = dir.resolve("out");
        CliRun run = CliRun.of(
                "virtualize",
                in.toString(),
                "-o",
                out.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START,
                "--simplify");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(Files.exists(out.resolve("a.gpx")) && Files.exists(out.resolve("a.fit")));
        assertTrue(Files.exists(out.resolve("sub/b.gpx")) && Files.exists(out.resolve("sub/b.fit")));
        assertTrue(run.err().contains("[1/2]") && run.err().contains("[2/2]"), run.err());
        GPXPath simplified =
                new GPXFileReader().read(out.resolve("a.gpx")).getPaths().get(0);
        assertTrue(simplified.size() < 1000, "simplified: " + simplified.size());
    }

    @Test
    void errorsNameTheFileOrTheOption(@TempDir Path dir) {
        CliRun missing = CliRun.of(
                "virtualize",
                dir.resolve("nope.gpx").toString(),
                "-o",
                dir.toString(),
                "--no-hr",
                "--no-elevation-fix");
        assertEquals(1, missing.exitCode());
        assertTrue(missing.err().contains("nope.gpx") && !missing.err().contains("\tat "), missing.err());
        CliRun badMass =
                CliRun.of("virtualize", InfoCommandTest.SAMPLE.toString(), "-o", dir.toString(), "--mass", "-3");
        assertEquals(2, badMass.exitCode());
        assertEquals(
                "gpx2web virtualize: --mass -3: out of range, must be in [20, 400] kg (see gpx2web virtualize --help)",
                badMass.err().strip());
        CliRun badStart = CliRun.of(
                "virtualize", InfoCommandTest.SAMPLE.toString(), "-o", dir.toString(), "--start", "soon", "--no-hr");
        assertEquals(2, badStart.exitCode());
        assertTrue(badStart.err().contains("--start"), badStart.err());
    }

    @Test
    void startForms() {
        assertEquals(START_INSTANT, VirtualizeCommand.parseStart("2025-07-14T10:00:00+02:00"));
        assertEquals(START_INSTANT, VirtualizeCommand.parseStart("2025-07-14T08:00:00"));
        assertEquals(START_INSTANT, VirtualizeCommand.parseStart("2025-07-14"));
        assertEquals(START_INSTANT, VirtualizeCommand.parseStart(START));
    }
}
