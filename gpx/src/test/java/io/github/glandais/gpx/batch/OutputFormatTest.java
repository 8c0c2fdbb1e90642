package io.github.glandais.gpx.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.FitValidator;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class OutputFormatTest {

    @TempDir
    Path dir;

    static GPXPath ride(String name, int n) {
        GPXPath p = new GPXPath(name, PathType.TRACK);
        for (int i = 0; i < n; i++) {
            int k = p.addPoint(45.0 + i * 1e-4, 6.0 + i * 1e-4);
            p.set(PropertyKeys.ele, k, 500 + i);
            p.set(PropertyKeys.time, k, 1_714_550_400.0 + i);
            p.set(PropertyKeys.heartRate, k, 120 + i % 10);
        }
        p.computeArrays();
        return p;
    }

    private Path gpxFile(String name, GPXPath... paths) throws IOException {
        Path f = dir.resolve("in/" + name);
        Files.createDirectories(f.getParent());
        new GPXFileWriter().write(new GPX("doc", List.of(paths), List.of()), f);
        return f;
    }

    private BatchSummary run(OutputFormat format, Path... inputs) throws Exception {
        return new BatchRunner(2, BatchProgressListener.NONE)
                .run(List.of(inputs), dir.resolve("out"), BatchOperations.convert(format));
    }

    @Test
    void namesAreParsedCaseInsensitively() {
        assertEquals(OutputFormat.FIT_COURSE, OutputFormat.byName("FIT"));
        assertEquals(OutputFormat.FIT_ACTIVITY, OutputFormat.byName("fit_activity"));
        assertEquals(OutputFormat.CSV, OutputFormat.byName("csv"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> OutputFormat.byName("kml"));
        assertTrue(e.getMessage().contains("kml"));
        assertEquals(".json", OutputFormat.JSON.extension());
    }

    @Test
    void aSinglePathGivesOneFitFileSeveralPathsAreNumbered() throws Exception {
        Path one = gpxFile("one.gpx", ride("a", 50));
        Path two = gpxFile("two.gpx", ride("a", 30), new GPXPath("empty", PathType.TRACK), ride("b", 40));
        BatchSummary s = run(OutputFormat.FIT_ACTIVITY, one, two);
        assertTrue(s.allOk(), s.failures().toString());
        Path out = dir.resolve("out");
        assertEquals(List.of(out.resolve("one.fit")), s.results().get(0).outputs());
        assertEquals(
                List.of(out.resolve("two-1.fit"), out.resolve("two-2.fit")),
                s.results().get(1).outputs());
        for (Path f : List.of(out.resolve("one.fit"), out.resolve("two-1.fit"), out.resolve("two-2.fit"))) {
            byte[] bytes = Files.readAllBytes(f);
            assertNull(FitValidator.validationError(bytes), f.toString());
        }
        assertEquals(40, FitValidator.recordCount(Files.readAllBytes(out.resolve("two-2.fit"))));
        assertEquals(120, s.points());
    }

    @Test
    void aDocumentWithoutPointsOrWaypointsIsNeverWritten() throws Exception {
        Path empty = gpxFile("empty.gpx", new GPXPath("nothing", PathType.TRACK));
        BatchSummary fit = run(OutputFormat.FIT_COURSE, empty);
        assertEquals(1, fit.filesFailed());
        assertTrue(
                fit.failures().get(0).message().contains("no point"),
                fit.failures().get(0).message());
        BatchSummary gpx = run(OutputFormat.GPX, empty);
        assertEquals(1, gpx.filesFailed(), "no empty output");
        assertTrue(
                gpx.failures().get(0).message().contains("nothing to write"),
                gpx.failures().get(0).message());
    }

    @Test
    void whatTheFitWriterMovesIsInTheFileResultsWarnings() throws Exception {
        // a 21-point log whose clock steps back 12 minutes at point 6
        GPXPath log = ride("clock", 21);
        for (int i = 6; i < 21; i++) {
            log.set(PropertyKeys.time, i, 1_714_550_400.0 + i - 720);
        }
        log.computeArrays();
        Path f = gpxFile("clock.gpx", log);
        BatchSummary s = run(OutputFormat.FIT_ACTIVITY, f);
        assertTrue(s.allOk(), s.failures().toString());
        List<String> warnings = s.results().get(0).warnings();
        assertTrue(
                warnings.stream().anyMatch(w -> w.contains("moved forward") && w.contains("15 of 21")),
                warnings.toString());
        // a clean file has none
        BatchSummary clean = run(OutputFormat.FIT_ACTIVITY, gpxFile("clean.gpx", ride("clean", 21)));
        assertEquals(List.of(), clean.results().get(0).warnings());
    }

    @Test
    void untimedPathsAreAFailureForAnActivityOnly() throws Exception {
        GPXPath route = new GPXPath("route", PathType.ROUTE);
        route.addPoint(45, 6);
        route.addPoint(45.001, 6.001);
        route.computeArrays();
        Path f = gpxFile("route.gpx", route);
        assertEquals(1, run(OutputFormat.FIT_ACTIVITY, f).filesFailed());
        BatchSummary course = run(OutputFormat.FIT_COURSE, f);
        assertTrue(course.allOk(), course.failures().toString());
        assertEquals(2, FitValidator.recordCount(Files.readAllBytes(dir.resolve("out/route.fit"))));
    }

    @Test
    void gpxJsonAndCsvHoldTheWholeDocument() throws Exception {
        Path f = gpxFile("ride.gpx", ride("a", 20), ride("b", 10));
        for (OutputFormat format : List.of(OutputFormat.GPX, OutputFormat.JSON, OutputFormat.CSV)) {
            BatchSummary s = run(format, f);
            assertTrue(s.allOk(), format + " " + s.failures());
            Path out = dir.resolve("out/ride" + format.extension());
            assertTrue(Files.size(out) > 0);
        }
        GPX back = TrackFiles.read(dir.resolve("out/ride.gpx"));
        assertEquals(2, back.getPaths().size());
        assertEquals(30, back.getPointCount());
        String csv = Files.readString(dir.resolve("out/ride.csv"));
        assertTrue(csv.lines().count() >= 31, csv);
    }

    @Test
    void aDocumentWithMorePathsThanTheLimitGivesNoFitAtAll() throws Exception {
        List<GPXPath> paths = new java.util.ArrayList<>();
        for (int i = 0; i < 5; i++) {
            paths.add(ride("p" + i, 3));
        }
        Path many = gpxFile("many.gpx", paths.toArray(GPXPath[]::new));
        BatchOperation capped = BatchOperations.of(
                BatchOperations.STRICT,
                gpx -> {},
                (gpx, outputs) -> OutputFormat.FIT_ACTIVITY.write(gpx, outputs, new OutputLimits(4)));
        BatchSummary s = new BatchRunner(1, BatchProgressListener.NONE).run(List.of(many), dir.resolve("out"), capped);
        assertEquals(1, s.filesFailed());
        String message = s.failures().get(0).message();
        assertTrue(message.contains("5 paths, more than the limit of 4 (OutputLimits.maxPathsPerDocument)"), message);
        try (var files = Files.list(dir.resolve("out"))) {
            assertEquals(0, files.count());
        }
        // the default limit, 100, lets them through: one file per path
        BatchSummary ok = run(OutputFormat.FIT_ACTIVITY, many);
        assertEquals(5, ok.results().get(0).outputs().size());
    }

    @Test
    void staleTemporariesOfAKilledRunAreRemovedByTheNextRunIntoTheFolder() throws Exception {
        Path in = gpxFile("a.gpx", ride("a", 3));
        Path out = Files.createDirectories(dir.resolve("out"));
        Path stale = out.resolve(".a.fit." + Long.MAX_VALUE + "-0123456789abcdef.part");
        Files.writeString(stale, "half a file");
        Path foreign = Files.writeString(out.resolve(".notes.part"), "not ours");
        run(OutputFormat.FIT_ACTIVITY, in);
        assertTrue(Files.exists(out.resolve("a.fit")));
        assertTrue(Files.notExists(stale));
        assertTrue(Files.exists(foreign));
    }
}
