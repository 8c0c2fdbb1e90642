package io.github.glandais.gpx.moduletest;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The README's library snippets are these classes, word for word (imports included): this module
 * compiles them, so the README cannot show code that does not compile; the offline one is run.
 */
class ReadmeSnippetTest {

    private static final Path README = Path.of("../README.md");
    private static final Path SOURCES = Path.of("src/main/java/io/github/glandais/gpx/moduletest");

    /**
     * @return the java block that follows the line {@code <!-- snippet: NAME.java -->} in the README
     */
    static String readmeBlock(String file) throws IOException {
        String readme = Files.readString(README).replace("\r\n", "\n");
        String marker = "<!-- snippet: module-test/" + SOURCES + "/" + file + " -->\n```java\n";
        int start = readme.indexOf(marker);
        assertTrue(start >= 0, "README.md has no block marked " + marker.strip());
        int from = start + marker.length();
        int end = readme.indexOf("```\n", from);
        return readme.substring(from, end);
    }

    /** @return the source without its package line and the blank line after it */
    static String source(String file) throws IOException {
        String text = Files.readString(SOURCES.resolve(file)).replace("\r\n", "\n");
        String first = text.substring(0, text.indexOf('\n') + 1);
        assertTrue(first.startsWith("package "), file);
        return text.substring(first.length()).stripLeading();
    }

    @Test
    void theReadmeSnippetsAreTheCompiledClasses() throws IOException {
        for (String file : new String[] {"FirstRide.java", "FirstRideOffline.java"}) {
            assertEquals(
                    source(file),
                    readmeBlock(file),
                    "README.md's snippet must be " + SOURCES.resolve(file) + " without its package line (copy it)");
        }
    }

    @Test
    void theOfflineSnippetRidesTheSample(@TempDir Path dir) throws IOException {
        FirstRideOffline.main(new String[] {"../samples/col-de-l-exemple.gpx", dir.toString()});
        GPXPath ride = TrackFiles.read(dir.resolve("ride.fit")).getPaths().get(0);
        assertEquals(Instant.parse("2026-07-14T08:00:00Z"), ride.getStartTime().orElseThrow());
        assertTrue(ride.has(PropertyKeys.heartRate) && ride.has(PropertyKeys.power), "HR and power simulated");
        assertTrue(TrackFiles.read(dir.resolve("ride.gpx")).getPointCount() > 1000, "1 s points of a 42 km ride");
    }
}
