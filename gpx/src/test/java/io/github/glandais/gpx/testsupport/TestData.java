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
     * @return the file: the shared corpus's, else the bundled copy ({@link #bundled(String)}); skips
     *     the calling test when neither has it
     */
    public static Path file(String relative) {
        Optional<Path> root = root();
        if (root.isPresent() && Files.exists(root.get().resolve(relative))) {
            return root.get().resolve(relative);
        }
        Optional<Path> copy = bundled(relative);
        if (copy.isPresent()) {
            return copy.get();
        }
        assumeTrue(root.isPresent(), "corpus ../shared/testdata not found: corpus test skipped");
        assumeTrue(false, "corpus file " + relative + " not found: test skipped");
        return null; // never: the assumption aborted the test
    }

    /** Where the bundled copies live on the class path (the gpx test-jar), with a PROVENANCE.md. */
    public static final String BUNDLED_ROOT = "corpus/";

    private static Path extracted; // created on the first extraction

    /**
     * The bundled copy of a corpus file: the permissively licensed files of at most 300 KB, copied
     * into the gpx module's {@code src/test/resources/corpus/} (see its PROVENANCE.md), so that a
     * fresh clone runs real-file tests. From a jar (another module's tests) the file is extracted to
     * a temporary folder, under its own name.
     *
     * @param relative a path inside the corpus
     * @return the bundled file, if there is one
     */
    public static Optional<Path> bundled(String relative) {
        java.net.URL url = TestData.class.getClassLoader().getResource(BUNDLED_ROOT + relative);
        if (url == null) {
            return Optional.empty();
        }
        try {
            if ("file".equals(url.getProtocol())) {
                return Optional.of(Path.of(url.toURI()));
            }
            synchronized (TestData.class) {
                if (extracted == null) {
                    extracted = extractionDir();
                }
                Path target = extracted.resolve(relative);
                if (!Files.exists(target)) {
                    Files.createDirectories(target.getParent());
                    try (java.io.InputStream in = url.openStream()) {
                        Files.copy(in, target);
                    }
                    target.toFile().deleteOnExit();
                }
                return Optional.of(target);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(url.toString(), e);
        }
    }

    private static Path extractionDir() {
        try {
            Path dir = Files.createTempDirectory("gpx2web-corpus");
            dir.toFile().deleteOnExit();
            return dir;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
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
