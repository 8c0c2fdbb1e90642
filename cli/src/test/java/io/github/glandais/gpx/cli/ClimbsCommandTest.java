package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ClimbsCommandTest {

    @Test
    void ventouxJsonHasTheClimbOfTheOriginal() throws IOException {
        // EXPECTED.md §1: one climb 498.5 m -> 21 066.7 m, +1 576.8 m, 7.67 %, four parts (SRTM elevations;
        // this file's own elevations differ slightly, see ClimbDetectorTest for the tolerances)
        Path file = TestData.file("gpx/climbs/gpx2web_ventoux.gpx");
        CliRun run = CliRun.of("climbs", "--json", file.toString());
        assertEquals(0, run.exitCode(), run.err());
        JsonNode doc = new ObjectMapper().readTree(run.out());
        assertEquals(file.toString(), doc.get("file").asText());
        JsonNode first = doc.get("paths").get(0);
        assertTrue(first.get("hasElevation").asBoolean());
        JsonNode climbs = first.get("climbs");
        assertEquals(1, climbs.size(), run.out());
        JsonNode c = climbs.get(0);
        assertEquals(498.5, c.get("startDistM").asDouble(), 100);
        assertEquals(21066.7, c.get("endDistM").asDouble(), 100);
        assertEquals(1576.8, c.get("netGainM").asDouble(), 25);
        assertEquals(7.67, c.get("gradePct").asDouble(), 0.15);
        assertEquals("HC", c.get("category").asText());
        assertEquals(13.0, c.get("fietsIndex").asDouble(), 0.3);
        assertEquals(4, c.get("parts").size());
    }

    @Test
    void textOutputOfTheBundledSample() {
        CliRun run = CliRun.of("climbs", InfoCommandTest.SAMPLE.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("col-de-l-exemple.gpx"), run.out());
        assertTrue(run.out().matches("(?s).*track \"Col de l'Exemple\": [1-9]\\d* climbs?.*"), run.out());
        assertTrue(run.out().contains("category "), run.out());
        assertTrue(run.out().contains("FIETS "), run.out());
        assertTrue(run.out().contains(" part km "), run.out());
        assertFalse(run.out().contains("," + "0 km"), "numbers use Locale.ROOT: " + run.out());
    }

    @Test
    void pathsWithoutElevationAreReported(@TempDir Path dir) throws IOException {
        Path flat = dir.resolve("noele.gpx");
        Files.writeString(
                flat,
                "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk>"
                        + "<name>n</name><trkseg><trkpt lat=\"45\" lon=\"6\"/><trkpt lat=\"45.01\" lon=\"6\"/></trkseg></trk></gpx>",
                StandardCharsets.UTF_8);
        CliRun run = CliRun.of("climbs", flat.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("no elevation"), run.out());
        CliRun json = CliRun.of("climbs", "--json", flat.toString());
        JsonNode p = new ObjectMapper().readTree(json.out()).get("paths").get(0);
        assertFalse(p.get("hasElevation").asBoolean());
        assertEquals(0, p.get("climbs").size());
    }

    @Test
    void unreadableFileIsReportedWithoutAStackTrace(@TempDir Path dir) {
        CliRun run = CliRun.of("climbs", dir.resolve("missing.gpx").toString());
        assertEquals(1, run.exitCode());
        assertTrue(run.err().contains("missing.gpx"), run.err());
        assertFalse(run.err().contains("\tat "), run.err());
    }
}
