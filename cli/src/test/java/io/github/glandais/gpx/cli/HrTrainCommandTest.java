package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.hr.HRModel;
import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class HrTrainCommandTest {

    @Test
    void trainsCrossValidatesAndWritesAModelThatEvaluateReads(@TempDir Path dir) throws IOException {
        Path rides = dir.resolve("rides");
        HrFixtures.write(rides.resolve("a.gpx"), HrFixtures.ride("a", 2400, 7, 100, true, true));
        HrFixtures.write(rides.resolve("b.gpx"), HrFixtures.ride("b", 1800, 8, 90, true, true));
        HrFixtures.write(rides.resolve("c.gpx"), HrFixtures.ride("c", 1800, 9, 110, true, true));
        Path model = dir.resolve("model.json");
        CliRun run = CliRun.of("hr", "train", rides.toString(), "-o", model.toString(), "--variant", "ols-spec");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("leave-one-ride-out") && run.out().contains("all (pooled)"), run.out());
        HRModel m = HRModel.read(model);
        assertEquals("ols-spec", m.name());
        assertEquals(3, m.training().rides().size());
        assertTrue(m.metrics().containsKey("crossValidationFreeRunning"));
        // the fixtures share one physiology: unseen rides are simulated well
        assertTrue(
                m.metrics().get("crossValidationFreeRunning").maeBpm() < 5,
                m.metrics().toString());

        CliRun eval = CliRun.of("hr", "evaluate", "--model", model.toString(), "--json", rides.toString());
        assertEquals(0, eval.exitCode(), eval.err());
        JsonNode doc = new ObjectMapper().readTree(eval.out());
        assertEquals(3, doc.get("rides").size());
    }

    @Test
    void jsonReportAndBadInput(@TempDir Path dir) throws IOException {
        Path a = HrFixtures.write(dir.resolve("a.gpx"), HrFixtures.ride("a", 1200, 10, 100, true, true));
        Path model = dir.resolve("m.json");
        CliRun run = CliRun.of("hr", "train", "--json", "--no-cv", a.toString(), "-o", model.toString());
        assertEquals(0, run.exitCode(), run.err());
        JsonNode doc = new ObjectMapper().readTree(run.out());
        assertEquals("ols-power-history", doc.get("name").asText());
        assertEquals(240, doc.get("samples").asInt());

        Path noPower = dir.resolve("nopower.gpx");
        io.github.glandais.gpx.data.GPXPath p = HrFixtures.ride("x", 600, 11, 100, true, true);
        p.clear(io.github.glandais.gpx.data.PropertyKeys.power);
        HrFixtures.write(noPower, p);
        CliRun bad = CliRun.of(
                "hr", "train", noPower.toString(), "-o", dir.resolve("n.json").toString());
        assertNotEquals(0, bad.exitCode());
        assertTrue(bad.err().contains("skipped nopower.gpx [x]: no power"), bad.err());
        assertTrue(bad.err().contains("no ride with time, heart rate and power"), bad.err());
        CliRun variant = CliRun.of("hr", "train", a.toString(), "-o", model.toString(), "--variant", "forest");
        assertNotEquals(0, variant.exitCode());
        assertTrue(variant.err().contains("unknown model variant 'forest'"), variant.err());
    }
}
