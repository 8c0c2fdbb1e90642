package io.github.glandais.gpx.virtual.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.FitValidator;
import io.github.glandais.gpx.testsupport.GpxSchemas;
import io.github.glandais.gpx.testsupport.TestData;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.ElevationStep;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.RideSummary;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The JUnit example of docs/batch.md: a folder of GPX routes virtually ridden by a test suite, one
 * test per file, the way a user's suite would drive a batch conversion. Each test reads its file,
 * runs the pipeline, writes a GPX and a FIT activity under {@code target/virtualized/}, and checks
 * them: the GPX against the GPX 1.1 + Garmin schemas, the FIT with the Garmin SDK's decoder, the ride
 * for sensible figures.
 *
 * <p>The files: the bundled sample ({@code samples/}) and, when the shared corpus is there, the 17
 * climbs of {@code gpx/climbs/}. Elevations: the files' own, smoothed over 150 m, so that the suite
 * runs offline; with network (or a filled tile cache) use {@code new
 * GPXElevationFixer(MapterhornConfig.defaults())::fixElevation} instead.
 */
class VirtualizeFolderExampleTest {

    // the services, shared by every test: they are thread-safe and keep no state between calls
    static final GPXEnhancer ENHANCER =
            new GPXEnhancer(ElevationStep.smoothFileElevations(), HRSimulator.withDefaultModel()::simulateHeartRate);
    static final GPXFileWriter GPX_WRITER = new GPXFileWriter();
    static final FitFileWriter FIT_WRITER = new FitFileWriter();
    static final Instant START = Instant.parse("2025-07-14T08:00:00Z");
    static final Path OUT = Path.of("target/virtualized");

    /** @return every GPX file of the folders, one test each */
    static Stream<Path> gpxFiles() throws IOException {
        Stream<Path> samples;
        try (Stream<Path> s = Files.list(Path.of("../samples"))) {
            samples = s.filter(p -> p.toString().endsWith(".gpx")).sorted().toList().stream();
        }
        // the bundled sample always; the corpus climbs when ../shared/testdata is there
        List<Path> climbs = TestData.root().isPresent() ? TestData.files("gpx/climbs", "gpx") : List.of();
        return Stream.concat(samples, climbs.stream());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("gpxFiles")
    void virtualize(Path file) throws IOException {
        GPX gpx = TrackFiles.read(file);
        ENHANCER.virtualize(gpx, START, Course::getDefault, false);

        String name = TrackFiles.baseName(file);
        Files.createDirectories(OUT);
        Path gpxOut = OUT.resolve(name + ".gpx");
        Path fitOut = OUT.resolve(name + ".fit");
        GPX_WRITER.write(gpx, gpxOut);
        GPXPath ride = gpx.getPaths().get(0);
        FIT_WRITER.writeActivity(ride, fitOut);

        assertNull(GpxSchemas.validationError(Files.readAllBytes(gpxOut)), gpxOut.toString());
        byte[] fit = Files.readAllBytes(fitOut);
        assertNull(FitValidator.validationError(fit), fitOut.toString());
        assertEquals(ride.size(), FitValidator.recordCount(fit));

        RideSummary summary = RideSummary.of(ride);
        double kmh = summary.avgSpeedMs() * 3.6;
        assertTrue(kmh > 8 && kmh < 45, name + ": average " + kmh + " km/h");
        assertTrue(summary.avgHrBpm() >= 60 && summary.avgHrBpm() <= 220, name + ": HR " + summary.avgHrBpm());
        assertEquals(START, ride.getStartTime().orElseThrow());
    }
}
