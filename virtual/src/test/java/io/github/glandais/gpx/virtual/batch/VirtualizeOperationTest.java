package io.github.glandais.gpx.virtual.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.batch.BatchFileResult;
import io.github.glandais.gpx.batch.BatchOperations;
import io.github.glandais.gpx.batch.BatchProgressListener;
import io.github.glandais.gpx.batch.BatchRunner;
import io.github.glandais.gpx.batch.BatchSummary;
import io.github.glandais.gpx.batch.OutputFormat;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.FitValidator;
import io.github.glandais.gpx.testsupport.GpxSchemas;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.ElevationStep;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.HeartRateModel;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class VirtualizeOperationTest {

    static final Instant START = Instant.parse("2025-07-14T08:00:00Z");
    static final GPXEnhancer ENHANCER = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());

    @TempDir
    Path dir;

    /** A straight 3 km route climbing at 4 %, untimed (as a route planner exports it). */
    static GPXPath route(String name, double lonOffset) {
        GPXPath p = new GPXPath(name, PathType.ROUTE);
        for (int i = 0; i <= 60; i++) {
            int k = p.addPoint(45.0 + i * 50 / 111_320.0, 6.0 + lonOffset);
            p.set(PropertyKeys.ele, k, 500 + 2.0 * i);
        }
        p.computeArrays();
        return p;
    }

    private void write(String relative, GPXPath... paths) throws IOException {
        Path f = dir.resolve("in/" + relative);
        Files.createDirectories(f.getParent());
        new GPXFileWriter().write(new GPX(null, List.of(paths), List.of()), f);
    }

    @Test
    void ridesAFolderIntoGpxAndFitActivities() throws Exception {
        write("a.gpx", route("a", 0));
        write("stages/b.gpx", route("b1", 0.01), route("b2", 0.02));
        write("empty.gpx", new GPXPath("nothing", PathType.TRACK));
        Files.copy(Path.of("../samples/col-de-l-exemple.gpx"), dir.resolve("in/sample.gpx"));
        Path out = dir.resolve("out");
        BatchSummary s = new BatchRunner(2, BatchProgressListener.NONE)
                .run(List.of(dir.resolve("in")), out, new VirtualizeOperation(ENHANCER, START));
        assertEquals(4, s.filesTotal());
        assertEquals(3, s.filesOk(), s.failures().toString());
        assertEquals(dir.resolve("in/empty.gpx"), s.failures().get(0).file());
        assertTrue(
                s.failures().get(0).message().contains("no point to ride"),
                s.failures().get(0).message());

        assertEquals(
                List.of(out.resolve("a.gpx"), out.resolve("a.fit")),
                s.results().get(0).outputs());
        assertEquals(
                List.of(out.resolve("stages/b.gpx"), out.resolve("stages/b-1.fit"), out.resolve("stages/b-2.fit")),
                s.results().get(2).outputs());
        long points = 0;
        for (BatchFileResult r : s.results()) {
            GPX ride = TrackFiles.read(r.outputs().get(0));
            assertNull(GpxSchemas.validationError(Files.readAllBytes(r.outputs().get(0))));
            assertEquals(r.points(), ride.getPointCount());
            points += r.points();
            for (int i = 1; i < r.outputs().size(); i++) {
                byte[] fit = Files.readAllBytes(r.outputs().get(i));
                assertNull(FitValidator.validationError(fit), r.outputs().get(i).toString());
                assertEquals(ride.getPaths().get(i - 1).size(), FitValidator.recordCount(fit));
            }
        }
        assertEquals(points, s.points());
        // the second stage of b starts when the first ended (PathStart.SEQUENTIAL, the default)
        GPX b = TrackFiles.read(out.resolve("stages/b.gpx"));
        assertEquals(START, b.getPaths().get(0).getStartTime().orElseThrow());
        assertEquals(
                b.getPaths().get(0).getEndTime().orElseThrow(),
                b.getPaths().get(1).getStartTime().orElseThrow());
    }

    @Test
    void theSameInputAndStartGiveTheSameOutputs() throws Exception {
        write("a.gpx", route("a", 0));
        VirtualizeOperation op = new VirtualizeOperation(
                ENHANCER, START, Course::getDefault, true, List.of(OutputFormat.GPX), BatchOperations.STRICT);
        BatchRunner runner = new BatchRunner(1, BatchProgressListener.NONE);
        runner.run(List.of(dir.resolve("in")), dir.resolve("o1"), op);
        runner.run(List.of(dir.resolve("in")), dir.resolve("o2"), op);
        assertEquals(Files.readString(dir.resolve("o1/a.gpx")), Files.readString(dir.resolve("o2/a.gpx")));
        assertEquals(List.of(OutputFormat.GPX), op.getFormats());
    }

    @Test
    void formatsAreValidated() {
        assertThrows(
                IllegalArgumentException.class,
                () -> new VirtualizeOperation(
                        ENHANCER, START, Course::getDefault, false, List.of(), BatchOperations.STRICT));
        assertThrows(
                IllegalArgumentException.class,
                () -> new VirtualizeOperation(
                        ENHANCER,
                        START,
                        Course::getDefault,
                        false,
                        List.of(OutputFormat.GPX, OutputFormat.GPX),
                        BatchOperations.STRICT));
        assertThrows(
                IllegalArgumentException.class,
                () -> new VirtualizeOperation(
                        ENHANCER,
                        START,
                        Course::getDefault,
                        false,
                        List.of(OutputFormat.FIT_COURSE, OutputFormat.FIT_ACTIVITY),
                        BatchOperations.STRICT));
    }

    @Test
    void aStartFitCannotHoldIsRefusedBeforeAnyFile() {
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class,
                () -> new VirtualizeOperation(ENHANCER, Instant.parse("2130-01-01T08:00:00Z")));
        assertTrue(e.getMessage().contains("a FIT file holds times from"), e.getMessage());
        // GPX only: FIT's range does not matter, xs:dateTime's does
        new VirtualizeOperation(
                ENHANCER,
                Instant.parse("2130-01-01T08:00:00Z"),
                Course::getDefault,
                false,
                List.of(OutputFormat.GPX),
                BatchOperations.STRICT);
        assertThrows(
                IllegalArgumentException.class,
                () -> new VirtualizeOperation(
                        ENHANCER,
                        Instant.parse("9999-12-31T23:59:59Z"),
                        Course::getDefault,
                        false,
                        List.of(OutputFormat.GPX),
                        BatchOperations.STRICT));
    }

    @Test
    void aFileWithMorePathsThanTheLimitFailsWithoutAnyOutput() throws Exception {
        write("many.gpx", route("m1", 0), route("m2", 0.01), route("m3", 0.02));
        write("ok.gpx", route("ok", 0));
        Path out = dir.resolve("out");
        GPXEnhancer two = ENHANCER.withOutputLimits(new OutputLimits(2));
        BatchSummary s = new BatchRunner(1, BatchProgressListener.NONE)
                .run(List.of(dir.resolve("in")), out, new VirtualizeOperation(two, START));
        assertEquals(1, s.filesFailed());
        assertTrue(
                s.failures().get(0).message().contains("more than the limit of 2"),
                s.failures().get(0).message());
        try (var files = Files.list(out)) {
            assertEquals(
                    List.of("ok.fit", "ok.gpx"),
                    files.map(f -> f.getFileName().toString()).sorted().toList());
        }
    }
}
