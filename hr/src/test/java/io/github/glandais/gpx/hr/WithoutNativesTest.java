package io.github.glandais.gpx.hr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * The natives are optional dependencies of {@code hr}: a JVM whose class path is this module's test
 * class path minus the OpenBLAS/JavaCPP jars simulates with the shipped model, and training there
 * fails with one message naming the dependency to add.
 */
class WithoutNativesTest {

    private static final Pattern NATIVES = Pattern.compile(".*[/\\\\](openblas|javacpp)-[^/\\\\]*\\.jar");
    private static final Pattern SMILE = Pattern.compile(".*[/\\\\]smile-[^/\\\\]*\\.jar");

    @Test
    void theShippedModelSimulatesWithNeitherNativesNorSmileOnTheClassPath() throws Exception {
        String out = run("simulate", List.of(NATIVES, SMILE));
        assertTrue(out.startsWith("simulated 3600 points, mean "), out);
        double mean = Double.parseDouble(out.replaceAll(".*mean ([0-9.]+) bpm.*", "$1"));
        assertTrue(mean > 100 && mean < 180, out);
        assertTrue(out.contains(", personal 0."), out);
    }

    @Test
    void trainingWithoutTheNativesFailsWithOneMessageNamingTheDependency() throws Exception {
        String out = run("train", List.of(NATIVES));
        assertTrue(out.startsWith("refused: training a heart-rate model needs the OpenBLAS natives"), out);
        assertTrue(out.contains("add the dependency " + HRModelTrainer.NATIVES_DEPENDENCY), out);
    }

    private static String run(String what, List<Pattern> excluded) throws IOException, InterruptedException {
        List<String> all =
                Arrays.asList(System.getProperty("java.class.path").split(Pattern.quote(File.pathSeparator)));
        List<String> kept = new ArrayList<>();
        for (String entry : all) {
            if (excluded.stream().noneMatch(p -> p.matcher(entry).matches())) {
                kept.add(entry);
            }
        }
        // the test class path has them (so training works in the other tests): they are really removed
        for (Pattern p : excluded) {
            assertTrue(all.stream().anyMatch(e -> p.matcher(e).matches()), p + " not on the test class path: " + all);
        }
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(
                        java,
                        "-Xmx256m",
                        "-cp",
                        String.join(File.pathSeparator, kept),
                        WithoutNativesMain.class.getName(),
                        what)
                .redirectErrorStream(true)
                .start();
        byte[] bytes = p.getInputStream().readAllBytes();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "child JVM did not end");
        String out = new String(bytes, StandardCharsets.UTF_8).strip();
        assertEquals(0, p.exitValue(), out);
        return out;
    }
}
