package io.github.glandais.gpx.fuzz;

import static org.junit.jupiter.api.Assertions.assertThrows;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Coverage-guided fuzzing with Jazzer (see docs/fuzzing.md), on the targets and allowed outcomes
 * of {@link ReadersFuzzTest}: the GPX, TCX and FIT readers, strict then lenient, then the analyses
 * (resampling every 10 m, smoothing, climbs, Douglas-Peucker, one point per second). A crash is what
 * {@link FuzzHarness#runOne} says it is.
 *
 * <p>When fuzzing, the seeds of {@link FuzzCorpus} (the shared corpus cut to 4 kB, Jazzer's default
 * largest input, and our writers' files) are copied at test time into Jazzer's generated corpus
 * {@code .cifuzz-corpus/} of the module (ignored by git), never into the sources.
 *
 * <p>Without {@code JAZZER_FUZZ=1} (the normal build) each method replays its stored inputs, under
 * {@code src/test/resources/io/github/glandais/gpx/fuzz/JazzerFuzzTestInputs/<method>/}; with it,
 * Jazzer fuzzes the first {@code @FuzzTest} it meets (one per JVM) for {@code maxDuration}.
 */
class JazzerFuzzTest {

    static final FuzzHarness.Target GPX =
            new FuzzHarness.Target("jazzer-gpx", false, ReadersFuzzTest::gpxPipeline, ReadersFuzzTest.ALLOWED);

    static final FuzzHarness.Target FIT =
            new FuzzHarness.Target("jazzer-fit", true, ReadersFuzzTest::fitPipeline, ReadersFuzzTest.ALLOWED);

    static final FuzzHarness.Target TCX =
            new FuzzHarness.Target("jazzer-tcx", false, ReadersFuzzTest::tcxPipeline, ReadersFuzzTest.ALLOWED);

    private static final int SEED_BYTES = 4096;

    @BeforeAll
    static void seedTheGeneratedCorpus() throws IOException {
        FuzzCorpus.seedJazzer(JazzerFuzzTest.class, "gpxReadersThenAnalytics", () -> FuzzCorpus.gpx(SEED_BYTES));
        FuzzCorpus.seedJazzer(JazzerFuzzTest.class, "fitReadersThenAnalytics", () -> FuzzCorpus.fit(SEED_BYTES));
        FuzzCorpus.seedJazzer(JazzerFuzzTest.class, "tcxReadersThenAnalytics", () -> FuzzCorpus.tcx(SEED_BYTES));
    }

    @FuzzTest(maxDuration = "20s")
    void gpxReadersThenAnalytics(byte[] input) {
        FuzzHarness.runOne(GPX, input);
    }

    @FuzzTest(maxDuration = "20s")
    void fitReadersThenAnalytics(byte[] input) {
        FuzzHarness.runOne(FIT, input);
    }

    @FuzzTest(maxDuration = "20s")
    void tcxReadersThenAnalytics(byte[] input) {
        FuzzHarness.runOne(TCX, input);
    }

    @Test
    void aCrashFailsTheFuzzTest() {
        // the verdict the @FuzzTests rely on: an allowed failure passes, anything else throws
        FuzzHarness.runOne(GPX, "<gpx><trk".getBytes(java.nio.charset.StandardCharsets.UTF_8));
        FuzzHarness.Target npe = new FuzzHarness.Target(
                "npe",
                false,
                b -> {
                    throw new NullPointerException("x");
                },
                ReadersFuzzTest.ALLOWED);
        assertThrows(AssertionError.class, () -> FuzzHarness.runOne(npe, new byte[0]));
        FuzzHarness.Target prints =
                new FuzzHarness.Target("prints", false, b -> System.err.println("oops"), ReadersFuzzTest.ALLOWED);
        assertThrows(AssertionError.class, () -> FuzzHarness.runOne(prints, new byte[0]));
    }
}
