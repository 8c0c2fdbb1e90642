package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.batch.BatchOperation;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CliFilesTest {

    @TempDir
    Path dir;

    private Path file(String relative, String content) throws IOException {
        Path p = dir.resolve(relative);
        Files.createDirectories(p.getParent());
        Files.writeString(p, content);
        return p;
    }

    @Test
    void forEachWalksFoldersInOrderReportsErrorsAndGoesOn() throws IOException {
        file("in/a.gpx", "ok");
        Path bad = file("in/b/c.gpx", "bad");
        file("in/d.fit", "ok");
        file("in/readme.txt", "ignored");
        StringWriter err = new StringWriter();
        List<String> seen = new ArrayList<>();
        int code = CliFiles.forEach(List.of(dir.resolve("in")), new PrintWriter(err), "gpx2web t", f -> {
            seen.add(dir.resolve("in").relativize(f).toString());
            if (Files.readString(f).equals("bad")) {
                throw new IOException("line 1, column 1: not GPX");
            }
            return 5;
        });
        assertEquals(CliFiles.FAILED, code);
        assertEquals(List.of("a.gpx", "b/c.gpx", "d.fit"), seen);
        String e = err.toString();
        assertTrue(e.contains("gpx2web t: " + bad + ": line 1, column 1: not GPX"), e);
        assertTrue(e.contains("[3/3] ok "), e);
        assertTrue(e.contains("3 files: 2 ok, 1 failed, 10 points"), e);
    }

    @Test
    void aSingleFileShowsNoProgressOnlyItsError() throws IOException {
        Path a = file("a.gpx", "x");
        StringWriter err = new StringWriter();
        assertEquals(CliFiles.OK, CliFiles.forEach(List.of(a), new PrintWriter(err), "gpx2web t", f -> 1));
        assertEquals("", err.toString());
        int code = CliFiles.forEach(List.of(a), new PrintWriter(err), "gpx2web t", f -> {
            throw new IllegalArgumentException("untimed");
        });
        assertEquals(CliFiles.FAILED, code);
        assertEquals("gpx2web t: " + a + ": untimed", err.toString().trim());
    }

    @Test
    void convertWritesOutputsNamedAfterInputsWithProgress() throws IOException {
        file("in/a.gpx", "one");
        file("in/sub/b.gpx", "two");
        file("in/sub/bad.gpx", "bad");
        BatchOperation op = (input, outputs) -> {
            String s = Files.readString(input);
            if (s.equals("bad")) {
                throw new IOException("broken");
            }
            outputs.write(".txt", out -> out.write(s.getBytes(java.nio.charset.StandardCharsets.UTF_8)));
            return 1;
        };
        StringWriter err = new StringWriter();
        Path out = dir.resolve("out");
        int code = CliFiles.convert(List.of(dir.resolve("in")), out, op, 2, new PrintWriter(err), "gpx2web t");
        assertEquals(CliFiles.FAILED, code);
        assertEquals("one", Files.readString(out.resolve("a.txt")));
        assertEquals("two", Files.readString(out.resolve("sub/b.txt")));
        assertFalse(Files.exists(out.resolve("sub/bad.txt")));
        assertTrue(err.toString().contains("gpx2web t: " + dir.resolve("in/sub/bad.gpx") + ": broken"), err.toString());
        assertTrue(err.toString().contains("3 files: 2 ok, 1 failed"), err.toString());
    }

    @Test
    void missingInputIsReportedByName() {
        StringWriter err = new StringWriter();
        Path missing = dir.resolve("missing.gpx");
        int code = CliFiles.convert(
                List.of(missing),
                dir.resolve("out"),
                (i, o) -> {
                    Files.readString(i);
                    return 0;
                },
                1,
                new PrintWriter(err),
                "gpx2web t");
        assertEquals(CliFiles.FAILED, code);
        assertEquals("gpx2web t: " + missing + ": no such file", err.toString().trim());
    }

    // the commands that take files, with folders

    static final Path SAMPLE = Path.of("../samples/col-de-l-exemple.gpx");

    private Path sampleTree() throws IOException {
        Path in = dir.resolve("rides");
        Files.createDirectories(in.resolve("2024"));
        Files.copy(SAMPLE, in.resolve("a.gpx"));
        Files.copy(SAMPLE, in.resolve("2024/b.gpx"));
        Files.writeString(in.resolve("2024/broken.gpx"), "<gpx><trk><trkseg><trkpt lat=\"1\"");
        return in;
    }

    @Test
    void simplifyAFolderIntoAFolder() throws IOException {
        Path in = sampleTree();
        Path out = dir.resolve("out");
        CliRun run = CliRun.of("simplify", in.toString(), out.toString(), "--tolerance", "5");
        assertEquals(1, run.exitCode(), run.err());
        assertTrue(Files.size(out.resolve("a.gpx")) < Files.size(SAMPLE));
        assertTrue(Files.exists(out.resolve("2024/b.gpx")));
        assertFalse(Files.exists(out.resolve("2024/broken.gpx")));
        assertTrue(run.err().contains("gpx2web simplify: " + in.resolve("2024/broken.gpx") + ": "), run.err());
        assertTrue(run.err().contains("3 files: 2 ok, 1 failed"), run.err());
    }

    @Test
    void aSingleFileIntoAnExistingFolderIsNamedAfterIt() throws IOException {
        Path out = Files.createDirectories(dir.resolve("out"));
        CliRun run = CliRun.of("simplify", SAMPLE.toString(), out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(Files.exists(out.resolve("col-de-l-exemple.gpx")));
    }

    @Test
    void climbsOfAFolderIsOneJsonArray() throws IOException {
        Path in = sampleTree();
        CliRun run = CliRun.of("climbs", "--json", in.toString());
        assertEquals(1, run.exitCode(), run.err());
        com.fasterxml.jackson.databind.JsonNode docs =
                new com.fasterxml.jackson.databind.ObjectMapper().readTree(run.out());
        assertEquals(2, docs.size());
        assertTrue(docs.get(0).get("file").asText().endsWith("b.gpx"), run.out()); // sorted: 2024/b.gpx first
        assertTrue(docs.get(0).get("paths").get(0).get("climbs").size() >= 1, run.out());
        assertTrue(run.err().contains("broken.gpx"), run.err());
    }

    @Test
    void fixElevationOfAFolderOfflineWithoutTilesFailsEachFileNamingTheTile() throws IOException {
        Path in = sampleTree();
        Path out = dir.resolve("out");
        Path cache = Files.createDirectories(dir.resolve("cache"));
        CliRun run =
                CliRun.of("fix-elevation", in.toString(), out.toString(), "--offline", "--cache", cache.toString());
        assertEquals(1, run.exitCode(), run.err());
        assertTrue(
                run.err().contains("gpx2web fix-elevation: " + in.resolve("a.gpx") + ": Mapterhorn tile 12/"),
                run.err());
        assertTrue(run.err().contains("3 files: 0 ok, 3 failed"), run.err());
        assertTrue(!Files.exists(out.resolve("a.gpx")));
    }

    @Test
    void profileOfAFolderGivesOnePngPerFile() throws IOException {
        Path in = sampleTree();
        Path out = dir.resolve("png");
        CliRun run = CliRun.of("profile", in.toString(), out.toString());
        assertEquals(1, run.exitCode(), run.err());
        assertTrue(Files.size(out.resolve("a.png")) > 0);
        assertTrue(Files.size(out.resolve("2024/b.png")) > 0);
        assertFalse(Files.exists(out.resolve("2024/broken.png")));
        assertTrue(run.err().contains("3 files: 2 ok, 1 failed"), run.err());
    }

    @Test
    void convertAndVirtualizeShowProgressForFolders() throws IOException {
        Path in = sampleTree();
        CliRun convert = CliRun.of("convert", in.toString(), dir.resolve("fit").toString(), "--to", "fit");
        assertEquals(1, convert.exitCode(), convert.err());
        assertTrue(Files.exists(dir.resolve("fit/2024/b.fit")));
        assertTrue(
                convert.err().contains("[1/3] ok ") && convert.err().contains("3 files: 2 ok, 1 failed"),
                convert.err());
        CliRun ride = CliRun.of(
                "virtualize",
                in.toString(),
                "-o",
                dir.resolve("rides").toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                "2025-07-14T08:00:00Z");
        assertEquals(1, ride.exitCode(), ride.err());
        assertTrue(Files.exists(dir.resolve("rides/2024/b.fit")));
        assertTrue(ride.err().contains("gpx2web virtualize: " + in.resolve("2024/broken.gpx")), ride.err());
        assertTrue(ride.err().contains("3 files: 2 ok, 1 failed"), ride.err());
    }
}
