package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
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

class InfoCommandTest {

    static final Path SAMPLE = Path.of("../samples/col-de-l-exemple.gpx");

    @Test
    void jsonDescribesTheBundledSample() throws IOException {
        CliRun run = CliRun.of("info", "--json", SAMPLE.toString());
        assertEquals(0, run.exitCode(), run.err());
        JsonNode file = new ObjectMapper().readTree(run.out());
        assertEquals("Col de l'Exemple", file.get("name").asText());
        assertEquals(2, file.get("waypoints").asInt());
        JsonNode path = file.get("paths").get(0);
        assertEquals("TRACK", path.get("type").asText());
        assertEquals(2163, path.get("points").asInt());
        assertEquals(42_000, path.get("distanceM").asDouble(), 100);
        assertEquals(310.0, path.get("minEleM").asDouble(), 0.01);
        assertEquals(939.4, path.get("maxEleM").asDouble(), 0.01);
        // the generator climbs 8 × 1050 m at 6.8 % plus the approach: ≈ 630 m, whatever the method
        assertEquals(629, path.get("ascentM").asDouble(), 5);
        assertEquals(629, path.get("ascentHysteresisM").asDouble(), 5);
        assertTrue(path.get("has").get("ele").asBoolean());
        assertTrue(path.get("start").isNull(), "an untimed route has no start time, not 1970");
    }

    @Test
    void textOutputAndFolders(@TempDir Path dir) throws IOException {
        Files.copy(SAMPLE, dir.resolve("a.gpx"));
        Files.createDirectories(dir.resolve("sub"));
        Files.copy(SAMPLE, dir.resolve("sub/b.gpx"));
        CliRun run = CliRun.of("info", dir.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("a.gpx") && run.out().contains("b.gpx"), run.out());
        assertTrue(run.out().contains("distanceM:"), run.out());
        // a folder: one progress line per file on stderr (not a terminal here), then the summary
        assertTrue(run.err().contains("[1/2] ok ") && run.err().contains("[2/2] ok "), run.err());
        assertTrue(run.err().contains("2 files: 2 ok, 0 failed"), run.err());
    }

    @Test
    void badFileIsReportedWithItsNameAndLocation(@TempDir Path dir) throws IOException {
        Path bad = dir.resolve("bad.gpx");
        Files.writeString(
                bad,
                "<gpx version=\"1.1\"><trk><trkseg><trkpt lat=\"95\" lon=\"1\"/></trkseg></trk></gpx>",
                StandardCharsets.UTF_8);
        CliRun run = CliRun.of("info", bad.toString(), SAMPLE.toString());
        assertEquals(1, run.exitCode());
        assertTrue(run.err().contains("bad.gpx"), run.err());
        assertTrue(run.err().contains("line 1"), run.err());
        assertTrue(!run.err().contains("\tat "), "no stack trace: " + run.err());
        assertTrue(run.out().contains("col-de-l-exemple.gpx"), "the good file is still described");
    }

    @Test
    void everyCorpusFileIsDescribed() throws IOException {
        Path corpus = TestData.corpus();
        CliRun run = CliRun.of(
                "info",
                "--json",
                corpus.resolve("gpx/climbs").toString(),
                corpus.resolve("fit/hr_power").toString());
        assertEquals(0, run.exitCode(), run.err());
        JsonNode files = new ObjectMapper().readTree(run.out());
        assertTrue(files.size() >= 20, "files described: " + files.size());
    }

    @Test
    void errorsNameTheFileOnce(@TempDir Path dir) throws IOException {
        Path gpx = dir.resolve("broken.gpx");
        Files.writeString(gpx, "<gpx version=\"1.1\">\n<trk><foo/></trk></gpx>", StandardCharsets.UTF_8);
        Path fit = dir.resolve("broken.fit");
        byte[] header = {14, 0x10, 0, 0, 100, 0, 0, 0, '.', 'F', 'I', 'T', 0, 0};
        Files.write(fit, header);
        CliRun run = CliRun.of("info", gpx.toString(), fit.toString());
        assertEquals(1, run.exitCode());
        for (String line : run.err().split("\n")) {
            for (Path p : new Path[] {gpx, fit}) {
                if (line.contains(p.getFileName().toString())) {
                    assertEquals(
                            line.indexOf(p.getFileName().toString()),
                            line.lastIndexOf(p.getFileName().toString()),
                            "named once: " + line);
                }
            }
        }
        assertTrue(run.err().contains("broken.gpx: line 2"), run.err());
        assertTrue(run.err().contains("broken.fit: "), run.err());
    }

    @Test
    void anIndoorRideSaysWhyItHasNoPoints() throws IOException {
        Path indoor = TestData.file("fit/hr_power/gc_Garmin830_with_Stages.fit");
        CliRun json = CliRun.of("info", "--json", indoor.toString());
        assertEquals(0, json.exitCode(), json.err());
        JsonNode file = new ObjectMapper().readTree(json.out());
        assertEquals(1798, file.get("fitRecords").asInt());
        assertEquals(1798, file.get("skippedRecords").asInt());
        assertEquals(0, file.get("paths").size());
        CliRun text = CliRun.of("info", indoor.toString());
        assertTrue(text.out().contains("skipped: 1798 of 1798 FIT records have no position"), text.out());
    }

    @Test
    void anEmptyFileSaysEmptyFileWhateverItsName(@TempDir Path dir) throws IOException {
        Path fit = Files.createFile(dir.resolve("empty.fit"));
        Path gpx = Files.createFile(dir.resolve("empty.gpx"));
        CliRun run = CliRun.of("info", fit.toString(), gpx.toString());
        assertEquals(1, run.exitCode());
        assertTrue(run.err().contains("empty.fit: empty file"), run.err());
        assertTrue(run.err().contains("empty.gpx: empty file"), run.err());
        assertTrue(!run.err().contains("XML"), "not an XML error: " + run.err());
    }

    @Test
    void contentDecidesAndAWrongExtensionIsAWarning(@TempDir Path dir) throws IOException {
        Path gpxNamedFit = dir.resolve("route.fit");
        Files.copy(SAMPLE, gpxNamedFit);
        CliRun json = CliRun.of("info", "--json", gpxNamedFit.toString());
        assertEquals(0, json.exitCode(), json.err());
        JsonNode file = new ObjectMapper().readTree(json.out());
        assertEquals("GPX", file.get("format").asText());
        assertEquals(2163, file.get("paths").get(0).get("points").asInt());
        assertTrue(file.get("warnings").toString().contains("named .fit but its content is not FIT"), json.out());
        CliRun text = CliRun.of("info", gpxNamedFit.toString());
        assertTrue(text.out().contains("  format: GPX"), text.out());
        assertTrue(text.out().contains("warning: named .fit but its content is not FIT"), text.out());
    }

    @Test
    void timesAsTheSourceGaveThemAndUnnamedPathsAsUnnamed(@TempDir Path dir) throws IOException {
        Path gpx = dir.resolve("t.gpx");
        Files.writeString(
                gpx,
                "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>"
                        + "<trkpt lat=\"45\" lon=\"5\"><time>2014-01-16T18:48:44.340Z</time></trkpt>"
                        + "<trkpt lat=\"45.0001\" lon=\"5\"><time>2014-01-16T18:48:45.001Z</time></trkpt>"
                        + "<trkpt lat=\"45.0002\" lon=\"5\"><time>2014-01-16T18:48:47Z</time></trkpt>"
                        + "</trkseg></trk></gpx>",
                StandardCharsets.UTF_8);
        CliRun json = CliRun.of("info", "--json", gpx.toString());
        assertEquals(0, json.exitCode(), json.err());
        JsonNode path = new ObjectMapper().readTree(json.out()).get("paths").get(0);
        assertEquals("2014-01-16T18:48:44.340Z", path.get("start").asText());
        assertEquals("2014-01-16T18:48:47Z", path.get("end").asText());
        assertTrue(path.get("name").isNull());
        CliRun text = CliRun.of("info", gpx.toString());
        assertTrue(text.out().contains("  track (unnamed)"), text.out());
        assertTrue(!text.out().contains("\"null\""), text.out());
        assertTrue(text.out().contains("2014-01-16T18:48:44.340Z"), text.out());
    }

    static final Path TCX = Path.of("../gpx/src/test/resources/tcx/multi-activity-course.tcx");

    @Test
    void aTcxFileSaysTcxWithItsReaderWarnings(@TempDir Path dir) throws IOException {
        CliRun json = CliRun.of("info", "--json", TCX.toString());
        assertEquals(0, json.exitCode(), json.err());
        JsonNode file = new ObjectMapper().readTree(json.out());
        assertEquals("TCX", file.get("format").asText());
        assertEquals(3, file.get("paths").size());
        assertEquals(4, file.get("paths").get(0).get("points").asInt());
        assertEquals(2, file.get("paths").get(0).get("segments").asInt());
        assertEquals("My course", file.get("paths").get(2).get("name").asText());
        assertEquals(1, file.get("waypoints").asInt());
        assertTrue(file.get("warnings").get(0).asText().contains("1 trackpoint without a position"), json.out());
        assertEquals("", json.err());

        // a wrong extension: read by content, said in the result and once on stderr
        Path named = Files.copy(TCX, dir.resolve("ride.gpx"));
        CliRun text = CliRun.of("info", named.toString());
        assertEquals(0, text.exitCode(), text.err());
        assertTrue(text.out().contains("  format: TCX"), text.out());
        assertTrue(text.out().contains("warning: named .gpx but its content is TCX"), text.out());
        assertEquals(1, text.err().lines().filter(l -> l.contains("named .gpx")).count(), text.err());
    }

    @Test
    void lenientInfoCountsWhatItSkipped(@TempDir Path dir) throws IOException {
        Path bad = Files.writeString(
                dir.resolve("bad.gpx"),
                "<gpx version=\"1.1\"><trk><trkseg><trkpt lat=\"95\" lon=\"1\"/><trkpt lat=\"45\" lon=\"1\"/>"
                        + "</trkseg></trk></gpx>",
                StandardCharsets.UTF_8);
        assertEquals(1, CliRun.of("info", bad.toString()).exitCode());
        CliRun run = CliRun.of("info", "--lenient", "--json", bad.toString());
        assertEquals(0, run.exitCode(), run.err());
        JsonNode file = new ObjectMapper().readTree(run.out());
        assertEquals(1, file.get("skippedPoints").asInt());
        assertTrue(file.get("warnings").get(0).asText().contains("line 1"), run.out());
        CliRun text = CliRun.of("info", "--lenient", bad.toString());
        assertTrue(text.out().contains("skipped: 1 unreadable points"), text.out());
    }

    @Test
    void aFitFileSaysItsFileIdType() throws IOException {
        Path fit = TestData.file("expected/gpsbabel-fitwrite/fitwrite-track.fit");
        CliRun json = CliRun.of("info", "--json", fit.toString());
        assertEquals(0, json.exitCode(), json.err());
        JsonNode file = new ObjectMapper().readTree(json.out());
        assertEquals("FIT", file.get("format").asText());
        assertEquals("course", file.get("fitFileType").asText());
        CliRun text = CliRun.of("info", fit.toString());
        assertTrue(text.out().contains("  format: FIT (course file)"), text.out());
    }

    @Test
    void formatTimeRoundsBinaryNoiseToTheMillisecond() {
        assertEquals(
                "2014-01-16T18:48:44.340Z",
                InfoCommand.formatTime(java.time.Instant.parse("2014-01-16T18:48:44.339999914Z")));
        assertEquals("1969-12-31T23:59:59.500Z", InfoCommand.formatTime(java.time.Instant.ofEpochMilli(-500)));
        assertEquals(null, InfoCommand.formatTime(null));
    }
}
