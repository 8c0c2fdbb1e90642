package io.github.glandais.gpx.memory;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * 100 MB comments, processing instructions, attributes, CDATA sections and texts (generated as they
 * are read) are refused with one {@code LimitExceededException} in a 256 MB heap, by the strict and
 * the lenient reader: the JDK parser never gets to buffer them.
 */
class ReadLimitsMemoryTest {

    private static final String HUNDRED_MB = Long.toString(100L << 20);

    @ParameterizedTest
    @CsvSource({
        "comment, strict, ReadLimits.maxCommentBytes",
        "comment, lenient, ReadLimits.maxCommentBytes",
        "pi, strict, ReadLimits.maxProcessingInstructionBytes",
        "pi, lenient, ReadLimits.maxProcessingInstructionBytes",
        "attribute, strict, ReadLimits.maxAttributeBytes",
        "attribute, lenient, ReadLimits.maxAttributeBytes",
        "cdata, strict, ReadLimits.maxTextChars",
        "text, lenient, ReadLimits.maxTextChars"
    })
    void hugeConstructsAreRefusedIn256Mb(String kind, String mode, String limit) throws Exception {
        String out = BoundedMemoryTest.runChild(HostileReadMain.class.getName(), kind, HUNDRED_MB, mode);
        assertTrue(out.startsWith("refused: hostile.gpx: "), out);
        assertTrue(out.contains("(" + limit + ")"), out);
        assertTrue(out.contains(", at line "), out);
    }
}
