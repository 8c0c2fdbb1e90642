package io.github.glandais.gpx.virtual.memory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * The elevation fix's tile budget in a child JVM with a 256 MB heap (so the test JVM is not at risk):
 * a 1 000 km route rides, scattered points give one clear line before any download, four concurrent
 * fixes on one fixer finish.
 */
class ElevationFixMemoryTest {

    private record Run(int exit, List<String> lines) {}

    private static Run run(String scenario) throws IOException, InterruptedException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = List.of(
                java,
                "-Xmx256m",
                "-XX:+ExitOnOutOfMemoryError",
                "-cp",
                System.getProperty("java.class.path"),
                ElevationFixChild.class.getName(),
                scenario);
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        byte[] out = p.getInputStream().readAllBytes();
        assertTrue(p.waitFor(5, TimeUnit.MINUTES), "child finished");
        List<String> lines = new ArrayList<>();
        for (String l : new String(out, StandardCharsets.UTF_8).split("\n")) {
            // the child's SLF4J binding may log; keep our lines
            if (l.startsWith("OK ")
                    || l.startsWith("LIMIT ")
                    || l.startsWith("requests ")
                    || l.startsWith("no limit")
                    || l.contains("Exception")
                    || l.contains("OutOfMemory")) {
                lines.add(l);
            }
        }
        return new Run(p.exitValue(), lines);
    }

    @Test
    void aThousandKilometreRouteRidesWithTheElevationFixIn256Mb() throws Exception {
        Run r = run("route");
        assertEquals(0, r.exit(), String.join("\n", r.lines()));
        assertTrue(r.lines().get(0).startsWith("OK "), r.lines().toString());
        int requests = Integer.parseInt(r.lines().get(1).substring("requests ".length()));
        // ~200 distinct tiles crossed; a tile evicted before it was sampled may be fetched twice
        assertTrue(requests >= 150 && requests <= 600, "requests " + requests);
    }

    @Test
    void scatteredPointsPastTheTileBudgetGiveOneLineAndNoDownload() throws Exception {
        Run r = run("scattered");
        assertEquals(3, r.exit(), String.join("\n", r.lines()));
        assertEquals(
                List.of(
                        "LIMIT elevation fix of document 'scattered': the points need more than 1 200 distinct"
                                + " terrain tiles at zoom 12, the limit per document"
                                + " (ElevationFixOptions.maxTilesPerDocument, --max-tiles); nothing was fetched",
                        "requests 0"),
                r.lines());
    }

    @Test
    void fourConcurrentFixesOnOneFixerFinishIn256Mb() throws Exception {
        Run r = run("concurrent");
        assertEquals(0, r.exit(), String.join("\n", r.lines()));
        assertEquals(
                "OK 2800 points fixed, max heap " + r.lines().get(0).replaceAll(".* heap ", ""),
                r.lines().get(0));
        int requests = Integer.parseInt(r.lines().get(1).substring("requests ".length()));
        assertTrue(requests >= 4 * 60, "requests " + requests);
    }
}
