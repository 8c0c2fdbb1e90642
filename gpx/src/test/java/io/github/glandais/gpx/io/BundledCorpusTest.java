package io.github.glandais.gpx.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Reads every real file bundled in {@code src/test/resources/corpus/} (the permissively licensed
 * part of the shared corpus, see its PROVENANCE.md): a fresh clone runs these without {@code
 * ../shared/testdata}. A file known to be broken fails with an {@link IOException} naming what is
 * wrong; every other one reads.
 */
class BundledCorpusTest {

    /** The broken files of the bundle (bad CRC, truncated, bad header, malformed XML, a wpt without lat). */
    static final Set<String> BROKEN = Set.of(
            "fit/invalid/fitparse_activity-filecrc.fit",
            "fit/invalid/fitparse_activity-activity-filecrc.fit",
            "fit/invalid/fitparse_activity-unexpected-eof.fit",
            "fit/invalid/fitparse_activity-settings-corruptheader.fit",
            "fit/invalid/fitparse_activity-settings-nodata.fit",
            "gpx/edge/jpx_GPX_invalid_extensions.gpx",
            "gpx/extensions/gpxstudio_with_power_2.gpx",
            "gpx/edge/jpx_invalid-latlon.gpx",
            "gpx/edge/jpx_ISSUE-49_invalid.gpx",
            "gpx/edge/jpx_empty-waypoint.gpx");

    static Path root() throws URISyntaxException {
        return Path.of(BundledCorpusTest.class
                        .getClassLoader()
                        .getResource(TestData.BUNDLED_ROOT + "PROVENANCE.md")
                        .toURI())
                .getParent();
    }

    static Stream<String> files() throws IOException, URISyntaxException {
        Path root = root();
        try (Stream<Path> s = Files.walk(root)) {
            return s
                    .filter(Files::isRegularFile)
                    .filter(p -> !p.getFileName().toString().equals("PROVENANCE.md"))
                    .map(p -> root.relativize(p).toString().replace('\\', '/'))
                    .sorted()
                    .toList()
                    .stream();
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("files")
    void everyBundledFileReads(String relative) throws IOException {
        Path file = TestData.bundled(relative).orElseThrow();
        if (BROKEN.contains(relative)) {
            try {
                TrackFiles.read(file);
            } catch (IOException e) {
                assertNotNull(e.getMessage(), relative);
                return;
            }
            throw new AssertionError(relative + " is broken but read without an error");
        }
        GPX gpx = TrackFiles.read(file);
        assertNotNull(gpx, relative);
        if (relative.startsWith("fit/hr") || relative.startsWith("gpx/tracks") || relative.startsWith("gpx/cycling")) {
            assertTrue(
                    gpx.getPointCount() > 0 || relative.contains("indoor"), relative + ": a recorded ride has points");
        }
    }

    @org.junit.jupiter.api.Test
    void everyBundledFileHasItsProvenanceLine() throws IOException, URISyntaxException {
        String provenance = Files.readString(root().resolve("PROVENANCE.md"));
        List<String> files = files().toList();
        assertFalse(files.isEmpty());
        for (String f : files) {
            assertTrue(provenance.contains("| `" + f + "` |"), f + " has no line in corpus/PROVENANCE.md");
            assertTrue(Files.size(root().resolve(f)) <= 300_000, f + ": bundled files stay small");
            String lower = f.toLowerCase(Locale.ROOT);
            assertTrue(lower.endsWith(".gpx") || lower.endsWith(".fit"), f);
        }
        assertEquals(
                files.size(),
                provenance.lines().filter(l -> l.startsWith("| `")).count(),
                "one line per file");
    }
}
