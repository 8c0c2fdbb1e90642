package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.FitValidator;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Issue 19: convert's outputs all or nothing, unique names in folder runs, FIT files per input. */
class ConvertOutputsTest {

    @TempDir
    Path dir;

    private Path multiPath(int paths) throws IOException {
        GPXPath sample = TrackFiles.read(InfoCommandTest.SAMPLE).getPaths().get(0);
        List<GPXPath> copies = new ArrayList<>();
        for (int i = 0; i < paths; i++) {
            copies.add(sample.copy());
        }
        Path f = dir.resolve("multi.gpx");
        new GPXFileWriter().write(new GPX("multi", copies, List.of()), f);
        return f;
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
    void everyPathToFitAndAtMostMaxPathsFiles() throws IOException {
        Path in = multiPath(3);
        Path out = dir.resolve("out");
        CliRun ok = CliRun.of("convert", in.toString(), out.resolve("m.fit").toString());
        assertEquals(0, ok.exitCode(), ok.err());
        assertEquals(List.of("m-2.fit", "m-3.fit", "m.fit"), files(out));
        for (String f : files(out)) {
            assertEquals(null, FitValidator.validationError(Files.readAllBytes(out.resolve(f))), f);
        }
        Path capped = dir.resolve("capped");
        CliRun refused =
                CliRun.of("convert", in.toString(), capped.resolve("m.fit").toString(), "--max-paths", "2");
        assertEquals(1, refused.exitCode(), refused.err());
        assertEquals(1, refused.err().strip().lines().count(), refused.err());
        assertTrue(refused.err().contains("3 paths, more than the limit of 2"), refused.err());
        assertEquals(List.of(), files(capped));
    }

    @Test
    void inputsOfOneNameGetDistinctOutputsInAFolderRun() throws IOException {
        Path in = Files.createDirectories(dir.resolve("in"));
        Files.copy(InfoCommandTest.SAMPLE, in.resolve("ride.gpx"));
        GPXPath path = TrackFiles.read(InfoCommandTest.SAMPLE).getPaths().get(0);
        new FitFileWriter().writeCourse(path, in.resolve("ride.fit"));
        Path out = dir.resolve("out");
        CliRun run = CliRun.of("convert", in.toString(), out.toString(), "--to", "gpx");
        assertEquals(0, run.exitCode(), run.err());
        // sorted: ride.fit first keeps the name, ride.gpx gets its extension
        assertEquals(List.of("ride-gpx.gpx", "ride.gpx"), files(out));
    }

    @Test
    void staleTemporariesAreRemovedByTheNextRunIntoTheFolder() throws IOException {
        Path out = Files.createDirectories(dir.resolve("out"));
        Path stale = out.resolve(".m.fit." + Long.MAX_VALUE + "-00000000000000ff.part");
        Files.writeString(stale, "half");
        CliRun run = CliRun.of(
                "convert",
                InfoCommandTest.SAMPLE.toString(),
                out.resolve("m.fit").toString());
        assertEquals(0, run.exitCode(), run.err());
        assertEquals(List.of("m.fit"), files(out));
    }
}
