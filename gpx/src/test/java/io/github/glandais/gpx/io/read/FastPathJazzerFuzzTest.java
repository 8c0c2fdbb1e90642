package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertNull;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.glandais.gpx.data.ReadLimits;

/**
 * Differential fuzzing of the reader's fast path with Jazzer (see docs/fuzzing.md): for any input,
 * the strict and the lenient reader give the same outcome (document, warnings, error with its line
 * and column, refusal) with the fast path on and off ({@link FastPathDifferential}); the second
 * target does it under small limits, where the fast path must hand over every document the full
 * parser refuses.
 *
 * <p>Without {@code JAZZER_FUZZ=1} (the normal build) each method replays its stored inputs, under
 * {@code src/test/resources/io/github/glandais/gpx/io/read/FastPathJazzerFuzzTestInputs/<method>/}.
 */
class FastPathJazzerFuzzTest {

    private static final ReadLimits SMALL = ReadLimits.defaults()
            .withMaxTextChars(64)
            .withMaxAttributeBytes(256)
            .withMaxElementDepth(8)
            .withMaxPointsPerPath(3)
            .withMaxWaypointsPerDocument(1);

    @FuzzTest(maxDuration = "30s")
    void fastPathMatchesTheFullParser(byte[] input) {
        assertNull(FastPathDifferential.difference(input, ReadLimits.defaults()));
    }

    @FuzzTest(maxDuration = "30s")
    void fastPathMatchesTheFullParserUnderSmallLimits(byte[] input) {
        assertNull(FastPathDifferential.difference(input, SMALL));
    }
}
