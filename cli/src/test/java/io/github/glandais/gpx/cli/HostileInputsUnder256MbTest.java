package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.testsupport.LocalTileServer;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.InputStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 19's "done when" list, each case in a child JVM with a 256 MB heap running {@link Gpx2Web}
 * (so that the test JVM is never at risk): the hostile or huge inputs are generated at test time,
 * never committed, and each gives a result (exit 0) or exactly one clear line on stderr naming the
 * file (exit 1), never a stack trace or a JVM error. docs/limits.md lists the limits involved.
 */
class HostileInputsUnder256MbTest {

    static final String GPX_HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            + "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";

    @TempDir
    Path dir;

    /** What a child JVM did. */
    record Run(int exitCode, String out, String err) {

        List<String> errLines() {
            return err.lines().filter(l -> !l.isBlank()).toList();
        }
    }

    /**
     * @param args the command line of gpx2web
     * @return what it printed and its exit code
     * @throws Exception when the child cannot be started or does not end within 90 s
     */
    static Run gpx2web(Path work, String... args) throws Exception {
        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.add("-Xmx256m");
        command.add("-cp");
        command.add(System.getProperty("java.class.path"));
        command.add(Gpx2Web.class.getName());
        command.addAll(List.of(args));
        Path out = Files.createTempFile(work, "stdout", ".txt");
        Path err = Files.createTempFile(work, "stderr", ".txt");
        Process p = new ProcessBuilder(command)
                .redirectOutput(out.toFile())
                .redirectError(err.toFile())
                .start();
        if (!p.waitFor(90, TimeUnit.SECONDS)) {
            p.destroyForcibly().waitFor();
            throw new AssertionError("gpx2web " + String.join(" ", args) + " did not end within 90 s: "
                    + Files.readString(err, StandardCharsets.UTF_8));
        }
        Run r = new Run(
                p.exitValue(),
                Files.readString(out, StandardCharsets.UTF_8),
                Files.readString(err, StandardCharsets.UTF_8));
        Files.delete(out);
        Files.delete(err);
        return r;
    }

    /** Neither a stack trace nor a JVM error on stderr. */
    static void assertNoTrace(Run r) {
        assertFalse(r.err().contains("\tat ") || r.err().contains("Exception in thread"), r.err());
        assertFalse(r.err().contains("OutOfMemoryError") || r.err().contains("StackOverflowError"), r.err());
    }

    /** Exit 1 and exactly one line {@code gpx2web COMMAND: FILE: cause} on stderr; returns it. */
    static String assertOneLine(Run r, String command, Path file) {
        assertNoTrace(r);
        assertEquals(1, r.exitCode(), r.err());
        List<String> lines = r.errLines();
        assertEquals(1, lines.size(), r.err());
        String expected = "gpx2web " + command + ": " + file + ": ";
        String line = lines.get(0);
        assertTrue(line.startsWith(expected) && line.length() > expected.length(), line);
        return line;
    }

    /** Writes {@code tracks} {@code <trk>}s of one point each (54 bytes apiece). */
    static void writeOnePointTracks(Path file, int tracks) throws IOException {
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write(GPX_HEAD);
            for (int i = 0; i < tracks; i++) {
                w.write("<trk><trkseg><trkpt lat=\"45.1\" lon=\"6.1\"/></trkseg></trk>\n");
            }
            w.write("</gpx>\n");
        }
    }

    /**
     * Writes a valid timed ride of {@code points} points 1.1 m apart heading north from 40° N, 1 s
     * apart, its elevation an 800 m high wave of 27.6 km (a climb of 5.8 % every 27.6 km).
     */
    static void writeRide(Path file, int points) throws IOException {
        long t0 = Instant.parse("2024-06-01T06:00:00Z").getEpochSecond();
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write(GPX_HEAD);
            w.write("<trk><name>880 km</name><trkseg>\n");
            StringBuilder b = new StringBuilder(128);
            for (int i = 0; i < points; i++) {
                b.setLength(0);
                b.append("<trkpt lat=\"")
                        .append(String.format(Locale.ROOT, "%.7f", 40 + i * 1.1 / 111_195.0))
                        .append("\" lon=\"6.0000000\"><ele>")
                        .append(Math.round(10 * (600 + 400 * Math.sin(i / 4_000.0))) / 10.0)
                        .append("</ele><time>")
                        .append(Instant.ofEpochSecond(t0 + i))
                        .append("</time></trkpt>\n");
                w.append(b);
            }
            w.write("</trkseg></trk></gpx>\n");
        }
    }

    /** A route of {@code points} route points from (lat, lon) heading east, {@code stepDeg} apart. */
    static void writeRouteEast(Path file, int points, double lat, double lon, double stepDeg) throws IOException {
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write(GPX_HEAD);
            w.write("<rte><name>east</name>\n");
            for (int i = 0; i < points; i++) {
                w.write(String.format(
                        Locale.ROOT,
                        "<rtept lat=\"%.6f\" lon=\"%.6f\"><ele>200</ele></rtept>\n",
                        lat,
                        lon + i * stepDeg));
            }
            w.write("</rte></gpx>\n");
        }
    }

    /** A local tile server answering every tile with the same committed Terrarium WebP tile. */
    static LocalTileServer tileServer() throws IOException {
        LocalTileServer server = LocalTileServer.start();
        try (InputStream in =
                HostileInputsUnder256MbTest.class.getResourceAsStream("/tiles/terrarium/plane/12/2100/1460.webp")) {
            assertTrue(in != null, "the test-jar's terrain tile");
            server.setDefaultFault(LocalTileServer.Fault.body(in.readAllBytes()));
        }
        return server;
    }

    static List<String> filesUnder(Path root) throws IOException {
        if (!Files.exists(root)) {
            return List.of();
        }
        try (Stream<Path> s = Files.walk(root)) {
            return s.filter(Files::isRegularFile)
                    .map(p -> root.relativize(p).toString())
                    .sorted()
                    .toList();
        }
    }

    @Test
    void twoHundredThousandOnePointTracksAreOneLine() throws Exception {
        Path file = dir.resolve("tracks.gpx");
        writeOnePointTracks(file, 200_000);
        assertTrue(Files.size(file) > 10_000_000L);
        for (String command : List.of("info", "climbs")) {
            String line = assertOneLine(gpx2web(dir, command, file.toString()), command, file);
            assertTrue(line.contains(": 10 001 paths"), line);
            assertTrue(line.contains("(ReadLimits.maxPathsPerDocument), at line 10003, column"), line);
        }
        // and no FIT file at all from convert
        Path out = dir.resolve("fit");
        String line = assertOneLine(
                gpx2web(dir, "convert", file.toString(), out.resolve("t.fit").toString(), "--to", "fit"),
                "convert",
                file);
        assertTrue(line.contains("ReadLimits.maxPathsPerDocument"), line);
        assertEquals(List.of(), filesUnder(out));
    }

    @Test
    void aHundredMegabyteCommentIsOneLine() throws Exception {
        Path file = dir.resolve("comment.gpx");
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write(GPX_HEAD);
            w.write("<!--");
            char[] chunk = new char[1 << 20];
            java.util.Arrays.fill(chunk, 'x');
            for (int i = 0; i < 100; i++) {
                w.write(chunk);
            }
            w.write("-->\n<trk><trkseg><trkpt lat=\"45.1\" lon=\"6.1\"/><trkpt lat=\"45.2\" lon=\"6.1\"/>"
                    + "</trkseg></trk></gpx>\n");
        }
        String line = assertOneLine(gpx2web(dir, "info", file.toString()), "info", file);
        assertTrue(line.contains("ReadLimits.maxCommentBytes"), line);
    }

    @Test
    void aTcxOf300000PointsAndAHundredMegabyteTcxCommentStayUnder256Mb() throws Exception {
        Path tcx = dir.resolve("ride-300k.tcx");
        long t0 = Instant.parse("2024-06-01T06:00:00Z").getEpochSecond();
        try (BufferedWriter w = Files.newBufferedWriter(tcx, StandardCharsets.UTF_8)) {
            w.write("<?xml version=\"1.0\"?><TrainingCenterDatabase"
                    + " xmlns=\"http://www.garmin.com/xmlschemas/TrainingCenterDatabase/v2\""
                    + " xmlns:ns3=\"http://www.garmin.com/xmlschemas/ActivityExtension/v2\"><Activities>"
                    + "<Activity Sport=\"Biking\"><Id>r</Id><Lap><Track>\n");
            for (int i = 0; i < 300_000; i++) {
                w.write("<Trackpoint><Time>" + Instant.ofEpochSecond(t0 + i) + "</Time><Position><LatitudeDegrees>"
                        + String.format(Locale.ROOT, "%.7f", 40 + i * 1.1 / 111_195.0)
                        + "</LatitudeDegrees><LongitudeDegrees>6</LongitudeDegrees></Position><AltitudeMeters>"
                        + (600 + i % 100) + "</AltitudeMeters><HeartRateBpm><Value>140</Value></HeartRateBpm>"
                        + "<Extensions><ns3:TPX><ns3:Watts>200</ns3:Watts></ns3:TPX></Extensions></Trackpoint>\n");
            }
            w.write("</Track></Lap></Activity></Activities></TrainingCenterDatabase>\n");
        }
        Run r = gpx2web(dir, "info", "--json", tcx.toString());
        assertNoTrace(r);
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(r.out().contains("\"format\" : \"TCX\""), r.out());
        assertTrue(r.out().contains("\"points\" : 300000"), r.out());
        Files.delete(tcx);

        Path comment = dir.resolve("comment.tcx");
        try (Writer w = Files.newBufferedWriter(comment, StandardCharsets.UTF_8)) {
            w.write("<TrainingCenterDatabase xmlns=\"http://www.garmin.com/xmlschemas/TrainingCenterDatabase/v2\">");
            w.write("<!--");
            char[] chunk = new char[1 << 20];
            java.util.Arrays.fill(chunk, 'x');
            for (int i = 0; i < 100; i++) {
                w.write(chunk);
            }
            w.write("--></TrainingCenterDatabase>\n");
        }
        String line = assertOneLine(gpx2web(dir, "info", comment.toString()), "info", comment);
        assertTrue(line.contains("ReadLimits.maxCommentBytes"), line);
    }

    @Test
    void climbsAndFitOfAValid800000PointRideGiveAResult() throws Exception {
        Path ride = dir.resolve("ride-800k.gpx");
        writeRide(ride, 800_000);
        assertTrue(Files.size(ride) > 70_000_000L, "size " + Files.size(ride));
        Run r = gpx2web(dir, "climbs", ride.toString(), "--json");
        assertNoTrace(r);
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(r.out().contains("\"climbs\" : [ {"), r.out());
        assertTrue(r.out().contains("\"distanceM\" : 880"), r.out());
        // and the same ride converted to a FIT activity
        Path fit = dir.resolve("ride-800k.fit");
        Run convert = gpx2web(dir, "convert", ride.toString(), fit.toString());
        assertNoTrace(convert);
        assertEquals(0, convert.exitCode(), convert.err());
        byte[] head = new byte[12];
        try (var in = Files.newInputStream(fit)) {
            assertEquals(12, in.readNBytes(head, 0, 12));
        }
        assertEquals(".FIT", new String(head, 8, 4, StandardCharsets.US_ASCII));
        assertTrue(Files.size(fit) > 20_000_000L, "FIT of " + Files.size(fit) + " bytes");
    }

    @Test
    void fixElevationOf3000ScatteredPointsIsOneLineBeforeAnyDownload() throws Exception {
        Path file = dir.resolve("scattered.gpx");
        Random random = new Random(19);
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write(GPX_HEAD);
            w.write("<rte><name>scattered</name>\n");
            for (int i = 0; i < 3000; i++) {
                w.write(String.format(
                        Locale.ROOT,
                        "<rtept lat=\"%.5f\" lon=\"%.5f\"/>\n",
                        -70 + 140 * random.nextDouble(),
                        -180 + 360 * random.nextDouble()));
            }
            w.write("</rte></gpx>\n");
        }
        Path out = dir.resolve("fixed.gpx");
        try (LocalTileServer server = tileServer()) {
            Run r = gpx2web(
                    dir,
                    "fix-elevation",
                    file.toString(),
                    out.toString(),
                    "--keep-spikes",
                    "--tiles",
                    server.url("/{z}/{x}/{y}.webp"),
                    "--cache",
                    dir.resolve("cache").toString());
            String line = assertOneLine(r, "fix-elevation", file);
            assertTrue(line.contains("tiles"), line);
            assertEquals(0, server.totalRequests(), "the budget is checked before any download");
        }
        assertFalse(Files.exists(out));
    }

    @Test
    void virtualizeOfA1000KmRouteWithTheElevationFixRides() throws Exception {
        // 10 000 route points 100 m apart along 45.5° N: 1 000 km over about 145 tiles of zoom 12
        Path file = dir.resolve("route-1000km.gpx");
        writeRouteEast(file, 10_001, 45.5, 0.0, 100 / (111_195.0 * Math.cos(Math.toRadians(45.5))));
        Path out = dir.resolve("ride");
        try (LocalTileServer server = tileServer()) {
            Run r = gpx2web(
                    dir,
                    "virtualize",
                    file.toString(),
                    "-o",
                    out.toString(),
                    "--no-hr",
                    "--start",
                    "2025-06-01T06:00:00Z",
                    "--tiles",
                    server.url("/{z}/{x}/{y}.webp"),
                    "--cache",
                    dir.resolve("cache").toString());
            assertNoTrace(r);
            assertEquals(0, r.exitCode(), r.err());
            assertTrue(server.totalRequests() > 100, "requests " + server.totalRequests());
        }
        assertEquals(List.of("route-1000km.fit", "route-1000km.gpx"), filesUnder(out));
    }

    @Test
    void aRideThatFailsOnItsStartLeavesNoFile() throws Exception {
        Path file = dir.resolve("r.gpx");
        writeRouteEast(file, 200, 45.5, 6.0, 0.001);
        Path out = dir.resolve("v");
        Run r = gpx2web(
                dir,
                "virtualize",
                file.toString(),
                "-o",
                out.toString(),
                "--no-elevation-fix",
                "--start",
                "2130-01-01");
        assertNoTrace(r);
        // refused before any work: as a bad --start (2) or as the file's failure (1)
        assertTrue(r.exitCode() == 1 || r.exitCode() == 2, "exit " + r.exitCode() + ": " + r.err());
        assertEquals(1, r.errLines().size(), r.err());
        assertTrue(r.err().contains("2130"), r.err());
        assertEquals(List.of(), filesUnder(out));
    }

    @Test
    void aKilledConversionLeavesNothingTheNextRunKeeps() throws Exception {
        // 200 000 points (19 MB of GPX to write): long enough a write to kill it in the middle
        Path ride = dir.resolve("ride-200k.gpx");
        writeRide(ride, 200_000);
        Path out = dir.resolve("k");
        Files.createDirectories(out);
        Path target = out.resolve("copy.gpx");
        List<String> command = List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx256m",
                "-cp",
                System.getProperty("java.class.path"),
                Gpx2Web.class.getName(),
                "convert",
                ride.toString(),
                target.toString(),
                "--to",
                "gpx");
        Process p = new ProcessBuilder(command)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(ProcessBuilder.Redirect.DISCARD)
                .start();
        // kill -9 as soon as the output's temporary file exists, in the middle of its writing
        boolean seen = false;
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (!seen && p.isAlive() && System.nanoTime() < deadline) {
            seen = filesUnder(out).stream().anyMatch(n -> n.startsWith("."));
            if (!seen) {
                Thread.sleep(2);
            }
        }
        p.destroyForcibly().waitFor();
        assertTrue(seen, "the conversion was killed while writing: " + filesUnder(out));
        assertFalse(Files.exists(target), "nothing complete was written before the kill");

        Run r = gpx2web(dir, "convert", ride.toString(), target.toString(), "--to", "gpx");
        assertNoTrace(r);
        assertEquals(0, r.exitCode(), r.err());
        assertEquals(List.of("copy.gpx"), filesUnder(out), "the killed run's temporary file is removed");
    }
}
