package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedWriter;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The command line under {@code -Xmx256m} (a child JVM) on generated inputs: a document past the
 * read limits is one line naming the file and the limit; a valid ride near the point limit is
 * analysed and converted.
 */
class BoundedInputsCliTest {

    private record Run(int exit, String stdout, String stderr) {}

    private static Run run(Path dir, String... args) throws IOException, InterruptedException {
        List<String> command = new ArrayList<>(List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx256m",
                "-cp",
                System.getProperty("java.class.path"),
                Gpx2Web.class.getName()));
        command.addAll(List.of(args));
        File out = dir.resolve("stdout.txt").toFile();
        File err = dir.resolve("stderr.txt").toFile();
        Process p = new ProcessBuilder(command)
                .directory(dir.toFile())
                .redirectOutput(out)
                .redirectError(err)
                .start();
        assertTrue(p.waitFor(300, TimeUnit.SECONDS), "child JVM did not end");
        return new Run(
                p.exitValue(),
                Files.readString(out.toPath(), StandardCharsets.UTF_8),
                Files.readString(err.toPath(), StandardCharsets.UTF_8));
    }

    private static final String HEAD = "<?xml version=\"1.0\"?>\n"
            + "<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";

    @Test
    void twoHundredThousandOnePointTracksAreOneLine(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("tracks.gpx");
        try (BufferedWriter w = Files.newBufferedWriter(file)) {
            w.write(HEAD);
            for (int i = 0; i < 200_000; i++) {
                w.write("<trk><trkseg><trkpt lat=\"45.0\" lon=\"5.0\"/></trkseg></trk>\n");
            }
            w.write("</gpx>\n");
        }
        assertTrue(Files.size(file) > 10_000_000);
        for (String command : new String[] {"info", "climbs"}) {
            Run r = run(dir, command, file.toString());
            assertNotEquals(0, r.exit(), command + ": " + r.stderr());
            String[] lines = r.stderr().strip().split("\n");
            assertEquals(1, lines.length, command + ": " + r.stderr());
            assertTrue(lines[0].startsWith("gpx2web " + command + ": " + file + ": 10 001 paths"), lines[0]);
            assertTrue(lines[0].contains("(ReadLimits.maxPathsPerDocument), at line 10003, column"), lines[0]);
        }
    }

    @Test
    void aValid800kPointRideIsAnalysedAndConverted(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("long.gpx");
        int n = 800_000;
        double stepM = 1.1; // 880 km
        double mPerDegLon = 111_319.49 * Math.cos(Math.toRadians(45));
        long t0 = Instant.parse("2024-06-01T00:00:00Z").getEpochSecond();
        try (BufferedWriter w = Files.newBufferedWriter(file)) {
            w.write(HEAD + "<trk><name>long</name><trkseg>\n");
            for (int i = 0; i < n; i++) {
                double d = i * stepM;
                double ele = 500 + 400 * Math.sin(d / 7000.0) + 50 * Math.sin(d / 900.0);
                w.write(String.format(
                        Locale.ROOT,
                        "<trkpt lat=\"45.0\" lon=\"%.7f\"><ele>%.1f</ele><time>%s</time></trkpt>\n",
                        5.0 + d / mPerDegLon,
                        ele,
                        Instant.ofEpochSecond(t0 + i)));
            }
            w.write("</trkseg></trk>\n</gpx>\n");
        }
        Run climbs = run(dir, "climbs", file.toString());
        assertEquals(0, climbs.exit(), climbs.stderr());
        assertTrue(climbs.stdout().contains("km"), climbs.stdout());
        assertFalse(climbs.stderr().contains("OutOfMemoryError"), climbs.stderr());
        Path fit = dir.resolve("x.fit");
        Run convert = run(dir, "convert", file.toString(), fit.toString());
        assertEquals(0, convert.exit(), convert.stderr());
        byte[] head = new byte[12];
        try (var in = Files.newInputStream(fit)) {
            assertEquals(12, in.readNBytes(head, 0, 12));
        }
        assertEquals(".FIT", new String(head, 8, 4, StandardCharsets.US_ASCII));
        assertTrue(Files.size(fit) > 20_000_000, "FIT of " + Files.size(fit) + " bytes");
    }
}
