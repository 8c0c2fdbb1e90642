package io.github.glandais.gpx.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.FitValidator;
import io.github.glandais.gpx.testsupport.GpxSchemas;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BatchOperationsTest {

    @TempDir
    Path dir;

    private static final BatchRunner RUNNER = new BatchRunner(2, BatchProgressListener.NONE);

    /**
     * Batch over the whole GPX corpus: every file that reads on its own is converted, every file that
     * does not is reported with the very error reading it gives; no file stops the batch; every
     * output passes the validators (GPX: the XSDs with the Garmin extensions; FIT: the Garmin SDK
     * decoder, with one record per point).
     */
    @Test
    void corpusGpxFolderToGpxAndFit() throws Exception {
        Path corpus = TestData.corpus().resolve("gpx");
        List<BatchInput> inputs = BatchInput.expand(List.of(corpus), null);
        assertTrue(inputs.size() > 100, "corpus files: " + inputs.size());
        Map<Path, String> expectedErrors = new HashMap<>();
        Map<Path, Long> expectedPoints = new HashMap<>();
        for (BatchInput in : inputs) {
            try {
                io.github.glandais.gpx.data.GPX read = TrackFiles.read(in.file());
                if (read.getPointCount() == 0 && read.getWaypoints().isEmpty()) {
                    // never an empty output: a document with nothing to write is a failure
                    expectedErrors.put(
                            in.file(),
                            BatchFailure.of(
                                            in.file(),
                                            new IllegalArgumentException(
                                                    "nothing to write: no point with a position and no waypoint"))
                                    .message());
                } else {
                    expectedPoints.put(in.file(), read.getPointCount());
                }
            } catch (IOException | RuntimeException e) {
                expectedErrors.put(in.file(), BatchFailure.of(in.file(), e).message());
            }
        }
        assertFalse(expectedErrors.isEmpty(), "the corpus has malformed files");

        Path gpxOut = dir.resolve("gpx");
        BatchSummary s = RUNNER.run(List.of(corpus), gpxOut, BatchOperations.convert(OutputFormat.GPX));
        assertEquals(inputs.size(), s.filesTotal());
        assertEquals(expectedPoints.size(), s.filesOk(), "failures: " + s.failures());
        assertEquals(expectedErrors.size(), s.filesFailed());
        for (BatchFailure f : s.failures()) {
            assertEquals(expectedErrors.get(f.file()), f.message(), f.file().toString());
        }
        for (BatchFileResult r : s.results()) {
            assertEquals(1, r.outputs().size());
            Path out = r.outputs().get(0);
            assertNull(GpxSchemas.validationError(Files.readAllBytes(out)), out.toString());
            assertEquals(expectedPoints.get(r.file()), TrackFiles.read(out).getPointCount(), out.toString());
            assertEquals(expectedPoints.get(r.file()), r.points());
        }
        assertNoTemporaryFiles(gpxOut);

        Path fitOut = dir.resolve("fit");
        BatchSummary f = RUNNER.run(List.of(corpus), fitOut, BatchOperations.convert(OutputFormat.FIT_COURSE));
        assertEquals(inputs.size(), f.filesTotal());
        for (BatchFailure failure : f.failures()) {
            if (expectedErrors.containsKey(failure.file())) {
                assertEquals(expectedErrors.get(failure.file()), failure.message());
            } else {
                // readable, but FIT cannot hold it (no point, times going backwards): the writer says why
                assertEquals("IllegalArgumentException", failure.errorType(), failure.toString());
                assertTrue(
                        failure.message().contains("FIT") || failure.message().contains("no point"),
                        failure.toString());
            }
        }
        assertTrue(f.filesOk() > expectedPoints.size() / 2, f.toString());
        for (BatchFileResult r : f.results()) {
            long records = 0;
            for (Path out : r.outputs()) {
                byte[] bytes = Files.readAllBytes(out);
                assertNull(FitValidator.validationError(bytes), out.toString());
                records += FitValidator.recordCount(bytes);
            }
            assertEquals(expectedPoints.get(r.file()), records, r.file().toString());
        }
        assertNoTemporaryFiles(fitOut);
    }

    /** FIT corpus to GPX: every readable FIT file becomes a valid GPX with its points. */
    @Test
    void corpusFitFolderToGpx() throws Exception {
        Path corpus = TestData.corpus().resolve("fit");
        Path out = dir.resolve("out");
        BatchSummary s = RUNNER.run(List.of(corpus), out, BatchOperations.convert(OutputFormat.GPX));
        assertTrue(s.filesOk() > 20, s.toString());
        for (BatchFailure f : s.failures()) {
            if (f.message().contains("nothing to write")) {
                // readable but without a position (indoor rides, settings, monitoring): never an empty GPX
                assertEquals(0, TrackFiles.read(f.file()).getPointCount(), f.toString());
                continue;
            }
            IOException e = assertThrows(IOException.class, () -> TrackFiles.read(f.file()));
            assertEquals(BatchFailure.of(f.file(), e).message(), f.message());
        }
        for (BatchFileResult r : s.results()) {
            Path o = r.outputs().get(0);
            assertNull(GpxSchemas.validationError(Files.readAllBytes(o)), o.toString());
            assertEquals(r.points(), TrackFiles.read(o).getPointCount(), o.toString());
        }
    }

    @Test
    void simplifyKeepsFewerPointsAndTheEnds() throws Exception {
        GPXPath p = OutputFormatTest.ride("line", 200); // a straight line: only the ends stay
        Path in = dir.resolve("in/line.gpx");
        Files.createDirectories(in.getParent());
        new GPXFileWriter().write(new GPX(null, List.of(p), List.of()), in);
        BatchSummary s = RUNNER.run(List.of(in), dir.resolve("out"), BatchOperations.simplify(3.0));
        assertTrue(s.allOk(), s.failures().toString());
        GPXPath back = TrackFiles.read(dir.resolve("out/line.gpx")).getPaths().get(0);
        assertTrue(back.size() < 200 && back.size() >= 2, "points " + back.size());
        assertEquals(p.get(PropertyKeys.lat, 0), back.get(PropertyKeys.lat, 0), 1e-7);
        assertEquals(p.get(PropertyKeys.lat, 199), back.get(PropertyKeys.lat, back.size() - 1), 1e-7);
        assertEquals(back.size(), s.points());
        assertThrows(IllegalArgumentException.class, () -> BatchOperations.simplify(-1));
        assertThrows(IllegalArgumentException.class, () -> BatchOperations.simplify(Double.NaN));
    }

    @Test
    void fixElevationUsesTheSharedFixerAndReportsMissingTiles() throws Exception {
        // tiles from a fetcher that knows none: every file fails, naming the tile, nothing is written
        MapterhornConfig config = new MapterhornConfig(
                "http://tiles.invalid/{z}/{x}/{y}.webp",
                12,
                512,
                4,
                null,
                "test",
                Duration.ofSeconds(1),
                Duration.ofSeconds(1),
                false);
        MapterhornTileSource source = new MapterhornTileSource(config, url -> {
            throw new IOException("HTTP 404 for " + url);
        });
        GPXElevationFixer fixer = new GPXElevationFixer(source, ElevationFixOptions.defaults());
        Path in = dir.resolve("in/ride.gpx");
        Files.createDirectories(in.getParent());
        new GPXFileWriter().write(new GPX(null, List.of(OutputFormatTest.ride("r", 10)), List.of()), in);
        BatchSummary s = RUNNER.run(List.of(in), dir.resolve("out"), BatchOperations.fixElevation(fixer));
        assertEquals(1, s.filesFailed());
        assertTrue(
                s.failures().get(0).message().contains("12/"),
                s.failures().get(0).message());
        assertFalse(Files.exists(dir.resolve("out/ride.gpx")));
    }

    @Test
    void lenientReaderSkipsBadPointsWhereStrictFails() throws Exception {
        Path bad = dir.resolve("in/bad.gpx");
        Files.createDirectories(bad.getParent());
        Files.writeString(
                bad,
                "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>"
                        + "<trkpt lat=\"45\" lon=\"6\"/><trkpt lat=\"95\" lon=\"6\"/><trkpt lat=\"45.1\" lon=\"6\"/>"
                        + "</trkseg></trk></gpx>");
        BatchSummary strict = RUNNER.run(List.of(bad), dir.resolve("s"), BatchOperations.convert(OutputFormat.GPX));
        assertEquals(1, strict.filesFailed());
        BatchSummary lenient = RUNNER.run(
                List.of(bad), dir.resolve("l"), BatchOperations.convert(BatchOperations.LENIENT, OutputFormat.GPX));
        assertTrue(lenient.allOk(), lenient.failures().toString());
        assertEquals(2, lenient.points());
    }

    @Test
    void customOperationsComposeReadTransformWrite() throws Exception {
        Path in = dir.resolve("in/ride.gpx");
        Files.createDirectories(in.getParent());
        new GPXFileWriter().write(new GPX(null, List.of(OutputFormatTest.ride("r", 10)), List.of()), in);
        BatchOperation renamed = BatchOperations.of(
                BatchOperations.STRICT, gpx -> gpx.getPaths().get(0).setName("renamed"), OutputFormat.GPX);
        BatchSummary s = RUNNER.run(List.of(in), dir.resolve("out"), renamed);
        assertTrue(s.allOk());
        GPX back = TrackFiles.read(dir.resolve("out/ride.gpx"));
        assertEquals("renamed", back.getPaths().get(0).getName());
        assertNotNull(back.getPaths().get(0));
        assertThrows(
                NullPointerException.class,
                () -> BatchOperations.of(null, BatchOperations.Transform.NONE, OutputFormat.GPX));
        assertEquals(PathType.TRACK, back.getPaths().get(0).getType());
    }

    private static void assertNoTemporaryFiles(Path root) throws IOException {
        try (var s = Files.walk(root)) {
            List<Path> temps =
                    s.filter(p -> p.getFileName().toString().endsWith(".part")).toList();
            assertEquals(List.of(), temps);
        }
    }
}
