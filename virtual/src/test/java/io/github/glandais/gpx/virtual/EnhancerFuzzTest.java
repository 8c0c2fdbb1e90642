package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.fuzz.FuzzCorpus;
import io.github.glandais.gpx.fuzz.FuzzHarness;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitFormatException;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.read.GPXParseException;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.time.Instant;
import java.util.List;
import java.util.function.Predicate;
import org.junit.jupiter.api.Test;

/**
 * Fuzzing as a test (see docs/fuzzing.md): reader then the whole virtual-ride pipeline ({@link
 * GPXEnhancer}: resampling, elevation smoothing, max speeds, the ride, per-second resampling and
 * Douglas-Peucker) on small mutated GPX and FIT files. Allowed outcomes: the readers' exceptions,
 * the documented {@link LimitExceededException} and the documented refusals (an empty path, a
 * non-terrain elevation in the climb detector); nothing else, no execution over 10 s.
 */
class EnhancerFuzzTest {

    /** Smaller than the defaults so that one execution stays short. */
    private static final Limits LIMITS = new Limits(50_000, 2 * 86_400.0);

    private static final GPXEnhancer ENHANCER = new GPXEnhancer(
            new GPXPerDistance(LIMITS),
            ElevationStep.smoothFileElevations(),
            new MaxSpeedComputer(),
            new VirtualizeService(new PowerComputer(), new MaxSpeedComputer(), LIMITS),
            HeartRateModel.none(),
            new GPXPerSecond(LIMITS));

    private static final Instant START = Instant.parse("2025-07-14T08:00:00Z");

    /** Small inputs: seeds cut to this many bytes. */
    private static final int SEED_BYTES = 12 * 1024;

    static final Predicate<Throwable> ALLOWED = t -> t instanceof GPXParseException
            || t instanceof FitFormatException
            || t instanceof LimitExceededException
            || (t instanceof IllegalArgumentException
                    && t.getMessage() != null
                    && (t.getMessage().startsWith("cannot virtualize an empty path")
                            || t.getMessage().contains(": cannot be ridden: ")
                            || t.getMessage().contains("m is not a terrain elevation")));

    static void ride(GPX gpx) {
        // documented: an empty path cannot be ridden (the CLI says so for such a file)
        gpx.getPaths().removeIf(GPXPath::isEmpty);
        ENHANCER.virtualize(gpx, START, Course::getDefault, true);
    }

    private static void fuzz(FuzzHarness.Target target, List<byte[]> seeds) throws IOException {
        FuzzHarness.Report report = FuzzHarness.run(
                target, seeds, FuzzHarness.executions(target.name()), FuzzHarness.budget(), FuzzHarness.seed());
        FuzzHarness.writeReport(List.of(report));
        assertEquals(List.of(), FuzzHarness.problems(List.of(report)), report.toString());
        assertTrue(report.executions() > 0, report.toString());
    }

    @Test
    void gpxThenEnhancer() throws IOException {
        GPXFileReader reader = GPXFileReader.lenient();
        fuzz(
                new FuzzHarness.Target(
                        "gpx-enhancer", false, b -> ride(reader.read(new ByteArrayInputStream(b), "f.gpx")), ALLOWED),
                FuzzCorpus.gpx(SEED_BYTES));
    }

    @Test
    void fitThenEnhancer() throws IOException {
        FitFileReader reader = FitFileReader.lenient();
        fuzz(
                new FuzzHarness.Target(
                        "fit-enhancer", true, b -> ride(reader.read(new ByteArrayInputStream(b), "f.fit")), ALLOWED),
                FuzzCorpus.fit(SEED_BYTES));
    }
}
