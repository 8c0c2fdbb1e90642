package io.github.glandais.gpx.testsupport;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * Locates the shared corpus {@code ../shared/testdata} (beside the repository). Corpus tests call
 * {@link #corpus()} which skips the test, with a message, when the folder is absent.
 *
 * <p>The folder is found by walking up from the working directory; the system property {@code
 * gpx2web.testdata} overrides it.
 */
public final class TestData {

    private TestData() {}

    /** @return the corpus root, if present */
    public static Optional<Path> root() {
        String prop = System.getProperty("gpx2web.testdata");
        if (prop != null && !prop.isBlank()) {
            Path p = Path.of(prop);
            return Files.isDirectory(p) ? Optional.of(p) : Optional.empty();
        }
        Path dir = Path.of("").toAbsolutePath();
        while (dir != null) {
            Path candidate = dir.resolve("../shared/testdata").normalize();
            if (Files.isDirectory(candidate) && Files.exists(dir.resolve("pom.xml"))) {
                return Optional.of(candidate);
            }
            dir = dir.getParent();
        }
        return Optional.empty();
    }

    /** @return the corpus root; skips the calling test when it is absent */
    public static Path corpus() {
        Optional<Path> root = root();
        assumeTrue(root.isPresent(), "corpus ../shared/testdata not found: corpus test skipped");
        return root.get();
    }

    /**
     * @param relative a path inside the corpus, e.g. {@code "gpx/climbs/gpx2web_ventoux.gpx"}
     * @return the file; skips the calling test when the corpus or the file is absent
     */
    public static Path file(String relative) {
        Path p = corpus().resolve(relative);
        assumeTrue(Files.exists(p), "corpus file " + relative + " not found: test skipped");
        return p;
    }

    /**
     * @param relativeDir a folder inside the corpus
     * @param extension a file extension without the dot, matched case-insensitively
     * @return the files under it (recursively), sorted; skips the calling test (or the whole
     *     parameterized test, from a {@code @MethodSource}) when the corpus or the folder is absent
     */
    public static List<Path> files(String relativeDir, String extension) {
        Optional<Path> root = root();
        assumeTrue(root.isPresent(), "corpus ../shared/testdata not found: corpus test skipped");
        assumeTrue(
                Files.isDirectory(root.get().resolve(relativeDir)),
                "corpus folder " + relativeDir + " not found: test skipped");
        String suffix = "." + extension.toLowerCase(java.util.Locale.ROOT);
        try (Stream<Path> s = Files.walk(root.get().resolve(relativeDir))) {
            return s.filter(Files::isRegularFile)
                    .filter(p -> p.getFileName()
                            .toString()
                            .toLowerCase(java.util.Locale.ROOT)
                            .endsWith(suffix))
                    .sorted()
                    .collect(Collectors.toList());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
