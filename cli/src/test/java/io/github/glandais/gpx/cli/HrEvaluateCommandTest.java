package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class HrEvaluateCommandTest {

    @Test
    void printsFreeRunningAndOneStepErrorsPerRideAndOverall(@TempDir Path dir) throws IOException {
        HrFixtures.write(dir.resolve("a.gpx"), HrFixtures.ride("a", 1800, 4, 100, true, true));
        HrFixtures.write(dir.resolve("b.gpx"), HrFixtures.ride("b", 1200, 5, 95, true, true));
        HrFixtures.write(dir.resolve("nohr.gpx"), HrFixtures.ride("c", 600, 6, 95, false, true));
        CliRun run = CliRun.of("hr", "evaluate", "--json", dir.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().contains("skipped nohr.gpx [c]: no heart rate"), run.err());
        JsonNode doc = new ObjectMapper().readTree(run.out());
        assertEquals(2, doc.get("rides").size());
        JsonNode a = doc.get("rides").get(0);
        assertEquals("a.gpx [a]", a.get("ride").asText());
        assertEquals(360, a.get("samples").asInt());
        for (String k : new String[] {"maeBpm", "rmseBpm", "biasBpm"}) {
            assertTrue(a.get("freeRunning").get(k).isNumber(), k);
            assertTrue(a.get("oneStep").get(k).isNumber(), k);
        }
        assertEquals(360 + 240, doc.get("overall").get("samples").asInt());
        assertTrue(doc.get("overall").get("freeRunning").get("maeBpm").asDouble() < 40);

        CliRun text = CliRun.of("hr", "evaluate", dir.resolve("a.gpx").toString());
        assertEquals(0, text.exitCode(), text.err());
        assertTrue(text.out().contains("free-running") && text.out().contains("all (pooled)"), text.out());
    }

    @Test
    void noUsableRideIsAnError(@TempDir Path dir) throws IOException {
        HrFixtures.write(dir.resolve("nohr.gpx"), HrFixtures.ride("c", 600, 6, 95, false, true));
        CliRun run = CliRun.of("hr", "evaluate", dir.toString());
        assertEquals(1, run.exitCode());
        assertTrue(run.err().contains("no ride with time, heart rate and power"), run.err());
    }

    @Test
    void theShippedModelOnARealRide() throws IOException {
        Path ride = TestData.file("gpx/cycling/gpx2web_strava_power_hr_cad_atemp.gpx");
        CliRun run = CliRun.of("hr", "evaluate", "--json", ride.toString());
        assertEquals(0, run.exitCode(), run.err());
        JsonNode overall = new ObjectMapper().readTree(run.out()).get("overall");
        assertTrue(overall.get("samples").asInt() > 1000);
        // a training ride of the shipped model: its in-sample free-running error is about 6 bpm
        assertTrue(overall.get("freeRunning").get("maeBpm").asDouble() < 10, overall.toString());
    }
}
