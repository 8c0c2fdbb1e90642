package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Issue 19: a file's outputs all or nothing, checks before any work, outputs per input. */
class VirtualizeOutputsTest {

    private static final String START = "2025-07-14T08:00:00Z";

    @TempDir
    Path dir;

    private Path multiPath(String name, int paths) throws IOException {
        GPXPath sample = TrackFiles.read(InfoCommandTest.SAMPLE).getPaths().get(0);
        List<GPXPath> copies = new ArrayList<>();
        for (int i = 0; i < paths; i++) {
            GPXPath p = sample.copy();
            p.setName("stage " + (i + 1));
            copies.add(p);
        }
        Path f = dir.resolve("in/" + name);
        Files.createDirectories(f.getParent());
        new GPXFileWriter().write(new GPX(name, copies, List.of()), f);
        return f;
    }

    private static CliRun virtualize(Path in, Path out, String... more) {
        List<String> args = new ArrayList<>(
                List.of("virtualize", in.toString(), "-o", out.toString(), "--no-hr", "--no-elevation-fix"));
        args.addAll(List.of(more));
        return CliRun.of(args.toArray(String[]::new));
    }

    private static List<String> files(Path folder) throws IOException {
        if (!Files.exists(folder)) {
            return List.of();
        }
        try (Stream<Path> s = Files.walk(folder)) {
            return s.filter(Files::isRegularFile)
                    .map(p -> folder.relativize(p).toString())
                    .sorted()
                    .toList();
        }
    }

    @Test
    void aStartFitCannotHoldFailsInOneLineBeforeAnyWorkAndLeavesNoFile() throws IOException {
        Path out = dir.resolve("v");
        CliRun run = virtualize(InfoCommandTest.SAMPLE, out, "--start", "2130-01-01");
        assertEquals(2, run.exitCode(), run.err());
        assertEquals(1, run.err().strip().lines().count(), run.err());
        assertTrue(
                run.err().startsWith("gpx2web virtualize: --start 2130-01-01T08:00:00Z: a FIT file holds times"),
                run.err());
        assertEquals(List.of(), files(out));
    }

    @Test
    void aStartWhoseRidesWouldReachYear10000IsRefused() throws IOException {
        Path out = dir.resolve("v");
        CliRun run = virtualize(InfoCommandTest.SAMPLE, out, "--start", "9999-12-31T23:59:59Z");
        assertEquals(2, run.exitCode(), run.err());
        assertTrue(run.err().contains("--start 9999-12-31T23:59:59Z"), run.err());
        assertEquals(List.of(), files(out));
    }

    @Test
    void moreTracksThanMaxPathsFailBeforeAnyWorkWithNoOutput() throws IOException {
        Path in = multiPath("stages.gpx", 3);
        Path out = dir.resolve("v");
        CliRun run = virtualize(in, out, "--start", START, "--max-paths", "2");
        assertEquals(1, run.exitCode(), run.err());
        assertEquals(1, run.err().strip().lines().count(), run.err());
        assertTrue(
                run.err().contains("3 paths, more than the limit of 2 (OutputLimits.maxPathsPerDocument)"), run.err());
        assertEquals(List.of(), files(out));
    }

    @Test
    void pathsStartOneAfterTheOtherByDefaultAndDailyOnRequest() throws IOException {
        Path in = multiPath("stages.gpx", 2);
        Path out = dir.resolve("v");
        CliRun run = virtualize(in, out, "--start", START);
        assertEquals(0, run.exitCode(), run.err());
        assertEquals(List.of("stages_1.fit", "stages_1.gpx", "stages_2.fit", "stages_2.gpx"), files(out));
        GPXPath first = TrackFiles.read(out.resolve("stages_1.gpx")).getPaths().get(0);
        GPXPath second = TrackFiles.read(out.resolve("stages_2.gpx")).getPaths().get(0);
        assertEquals(Instant.parse(START), first.getStartTime().orElseThrow());
        assertEquals(first.getEndTime(), second.getStartTime());

        Path daily = dir.resolve("d");
        assertEquals(
                0,
                virtualize(in, daily, "--start", START, "--path-start", "daily").exitCode());
        assertEquals(
                Instant.parse(START).plusSeconds(86_400),
                TrackFiles.read(daily.resolve("stages_2.gpx"))
                        .getPaths()
                        .get(0)
                        .getStartTime()
                        .orElseThrow());
        Path same = dir.resolve("s");
        assertEquals(
                0,
                virtualize(in, same, "--start", START, "--path-start", "same").exitCode());
        assertEquals(
                Instant.parse(START),
                TrackFiles.read(same.resolve("stages_2.gpx"))
                        .getPaths()
                        .get(0)
                        .getStartTime()
                        .orElseThrow());
    }

    @Test
    void aFileWhoseLastOutputFailsLeavesNoneOfItsOutputs() throws IOException {
        Path in = multiPath("stages.gpx", 2);
        Path out = dir.resolve("v");
        // the second path's FIT cannot be moved into place: a non-empty folder has its name
        Files.createDirectories(out.resolve("stages_2.fit/blocker"));
        CliRun run = virtualize(in, out, "--start", START);
        assertEquals(1, run.exitCode(), run.err());
        assertTrue(run.err().contains("stages.gpx"), run.err());
        assertEquals(
                List.of(),
                files(out).stream().filter(f -> !f.contains("blocker")).toList());
        assertEquals("", run.out());
    }

    @Test
    void inputsOfOneNameGetDistinctOutputsInAFolderRun() throws IOException {
        Path in = dir.resolve("in");
        Files.createDirectories(in);
        Files.copy(InfoCommandTest.SAMPLE, in.resolve("a.gpx"));
        Files.copy(InfoCommandTest.SAMPLE, in.resolve("a.GPX"));
        Path out = dir.resolve("v");
        CliRun run = virtualize(in, out, "--start", START);
        assertEquals(0, run.exitCode(), run.err());
        // sorted: a.GPX comes first and keeps the name, a.gpx gets its extension
        assertEquals(List.of("a-gpx.fit", "a-gpx.gpx", "a.fit", "a.gpx"), files(out));
    }

    @Test
    void staleTemporariesOfAKilledRunAreRemovedByTheNextRun() throws IOException {
        Path out = Files.createDirectories(dir.resolve("v"));
        Path stale = out.resolve(".col-de-l-exemple.gpx." + Long.MAX_VALUE + "-0123456789abcdef.part");
        Files.writeString(stale, "<gpx>half");
        Path notOurs = Files.writeString(out.resolve(".keep.part"), "not ours");
        CliRun run = virtualize(InfoCommandTest.SAMPLE, out, "--start", START);
        assertEquals(0, run.exitCode(), run.err());
        assertFalse(Files.exists(stale));
        assertTrue(Files.exists(notOurs));
        assertEquals(List.of(".keep.part", "col-de-l-exemple.fit", "col-de-l-exemple.gpx"), files(out));
    }
}
