package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitValidator;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Segment gaps and degenerate paths on the command line (issue 20, items 1 and 4). */
class SegmentGapsCliTest {

    private static final double M_PER_DEG = 6_378_137 * Math.PI / 180;

    /**
     * A six-segment "marine log": segments of 11 points 100 m apart along a meridian, one point a
     * minute; between segments 2 and 3 a jump of 226 km, the others 5 km, each two hours.
     */
    static String marineLog() {
        StringBuilder b = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                + "<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\">"
                + "<trk><name>marine</name>");
        double north = 0;
        long t = 1_600_000_000L;
        for (int seg = 0; seg < 6; seg++) {
            if (seg > 0) {
                north += seg == 3 ? 226_000 : 5_000;
                t += 7200;
            }
            b.append("<trkseg>");
            for (int k = 0; k <= 10; k++) {
                if (k > 0) {
                    north += 100;
                    t += 60;
                }
                b.append(String.format(
                        Locale.ROOT,
                        "<trkpt lat=\"%.7f\" lon=\"-3.0\"><ele>%d</ele><time>%s</time></trkpt>",
                        50 + north / M_PER_DEG,
                        10 + k,
                        java.time.Instant.ofEpochSecond(t)));
            }
            b.append("</trkseg>");
        }
        return b.append("</trk></gpx>\n").toString();
    }

    private static Path write(Path dir, String name, String content) throws Exception {
        Path p = dir.resolve(name);
        Files.writeString(p, content, StandardCharsets.UTF_8);
        return p;
    }

    @Test
    void infoReportsTheTravelDistanceAndTheGaps(@TempDir Path dir) throws Exception {
        Path log = write(dir, "marine.gpx", marineLog());
        CliRun r = CliRun.of("info", log.toString(), "--json");
        assertEquals(0, r.exitCode(), r.err());
        JsonNode path = new ObjectMapper().readTree(r.out()).get("paths").get(0);
        assertEquals(6, path.get("segments").asInt());
        assertEquals(6000, path.get("distanceM").asDouble(), 1.0, "six segments of 1 km");
        JsonNode gaps = path.get("gaps");
        assertEquals(5, gaps.get("count").asInt());
        assertEquals(226_000, gaps.get("longestM").asDouble(), 30);
        assertEquals(33, gaps.get("longestAtPoint").asInt());
        assertEquals(246_000, gaps.get("totalM").asDouble(), 50);
        assertEquals(5 * 7200, gaps.get("totalS").asDouble(), 1e-6);
        // each segment climbs 10 m (a little less once smoothed 150 m); the 10 m drops at the gaps are no descent
        assertEquals(6 * 10, path.get("ascentM").asDouble(), 4.0);
        assertEquals(0, path.get("descentM").asDouble(), 1e-6, "the steps at the gaps are not descended");

        CliRun text = CliRun.of("info", log.toString());
        assertTrue(text.out().contains("gaps:                5 (longest 2260"), text.out());
    }

    @Test
    void virtualizePausesAtTheLongGapsAndWritesOneRideWithTheSegments(@TempDir Path dir) throws Exception {
        Path log = write(dir, "marine.gpx", marineLog());
        Path out = dir.resolve("out");
        CliRun r = CliRun.of("virtualize", log.toString(), "-o", out.toString(), "--no-elevation-fix", "--json");
        assertEquals(0, r.exitCode(), r.err());
        JsonNode ride = new ObjectMapper().readTree(r.out()).get(0);
        assertEquals(6000, ride.get("distanceM").asDouble(), 2.0, "the gaps are not ridden");
        assertEquals(5, ride.get("pauses").asInt());
        double paused =
                ride.get("totalTimeS").asDouble() - ride.get("movingTimeS").asDouble();
        assertEquals(5 * 7200, paused, 2.0, "each pause lasts the recorded gap");
        assertTrue(ride.get("movingTimeS").asDouble() < 1500, "6 km: " + ride.get("movingTimeS"));
        byte[] fit = Files.readAllBytes(out.resolve("marine.fit"));
        FitValidator.assertValid(fit, "a ride with pauses");
        GPX back = new FitFileReader().read(out.resolve("marine.fit"));
        assertEquals(6, back.getPaths().get(0).getSegmentCount(), "the FIT timer stops at every pause");
        assertEquals(6000, back.getPaths().get(0).getTotalDistanceM(), 2.0);
    }

    @Test
    void aTrackAndAnEmptyRouteConvertToOneFitAndOneRideNamedAfterTheFile(@TempDir Path dir) throws Exception {
        String track = marineLog().replace("</trk></gpx>", "</trk><rte></rte></gpx>");
        Path in = write(dir, "log.gpx", track);
        Path fit = dir.resolve("log.fit");
        CliRun c = CliRun.of("convert", in.toString(), fit.toString());
        assertEquals(0, c.exitCode(), c.err());
        assertTrue(c.err().contains("path 2: no point, skipped (not written as FIT)"), c.err());
        FitValidator.assertValid(Files.readAllBytes(fit), "track of a file with an empty route");
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(
                    0,
                    files.filter(p -> p.getFileName().toString().startsWith("log-"))
                            .count());
        }

        Path out = dir.resolve("rides");
        CliRun v = CliRun.of("virtualize", in.toString(), "-o", out.toString(), "--no-elevation-fix");
        assertEquals(0, v.exitCode(), v.err());
        assertTrue(Files.exists(out.resolve("log.gpx")), v.out());
        assertTrue(Files.exists(out.resolve("log.fit")), v.out());
        assertFalse(Files.exists(out.resolve("log_1.gpx")));
        assertTrue(v.err().contains("path 2: no point, skipped"), v.err());
    }

    @Test
    void aTwoPointTrackKeepsBothEndsAndAStillRideCannotBeRidden(@TempDir Path dir) throws Exception {
        // 2 658 km in 10 s
        Path two = write(
                dir,
                "two.gpx",
                "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>"
                        + "<trkpt lat=\"45.0\" lon=\"5.0\"><time>2020-01-01T10:00:00Z</time></trkpt>"
                        + "<trkpt lat=\"21.1\" lon=\"5.0\"><time>2020-01-01T10:00:10Z</time></trkpt>"
                        + "</trkseg></trk></gpx>");
        Path simplified = dir.resolve("s.gpx");
        CliRun s = CliRun.of("simplify", two.toString(), simplified.toString());
        assertEquals(0, s.exitCode(), s.err());
        assertTrue(s.out().contains("2 -> 2 points"), s.out());
        assertEquals(2, new GPXFileReader().read(simplified).getPaths().get(0).size());
        CliRun climbs = CliRun.of("climbs", two.toString(), "--json");
        assertEquals(0, climbs.exitCode(), climbs.err());
        double d = new ObjectMapper()
                .readTree(climbs.out())
                .get("paths")
                .get(0)
                .get("distanceM")
                .asDouble();
        assertEquals(2_660_535.8, d, 1.0);

        StringBuilder still = new StringBuilder(
                "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>still</name><trkseg>");
        for (int k = 0; k < 500; k++) {
            still.append("<trkpt lat=\"45.0\" lon=\"5.0\"><time>")
                    .append(java.time.Instant.ofEpochSecond(1_600_000_000L + k))
                    .append("</time></trkpt>");
        }
        Path stillFile =
                write(dir, "still.gpx", still.append("</trkseg></trk></gpx>").toString());
        Path out = dir.resolve("still-out");
        CliRun v = CliRun.of("virtualize", stillFile.toString(), "-o", out.toString(), "--no-elevation-fix");
        assertNotEquals(0, v.exitCode());
        assertEquals(1, v.err().strip().lines().count(), v.err());
        assertTrue(v.err().contains("cannot be ridden: its 500 points cover 0.0 m (all at one position)"), v.err());
        assertFalse(Files.exists(out.resolve("still.fit")));

        // beside a good track, the still one is left out with its reason and the good one is ridden
        String both = marineLog()
                .replace(
                        "</trk></gpx>",
                        "</trk>" + still.substring(still.indexOf("<trk>"), still.indexOf("</gpx>")) + "</gpx>");
        Path mixed = write(dir, "mixed.gpx", both);
        Path mixedOut = dir.resolve("mixed-out");
        CliRun m = CliRun.of("virtualize", mixed.toString(), "-o", mixedOut.toString(), "--no-elevation-fix");
        assertEquals(0, m.exitCode(), m.err());
        assertTrue(
                m.err().contains("cannot be ridden: its 500 points cover 0.0 m (all at one position), not ridden"),
                m.err());
        assertFalse(m.err().contains("no point, skipped"), m.err());
        assertTrue(Files.exists(mixedOut.resolve("mixed.fit")), m.out());
        assertFalse(Files.exists(mixedOut.resolve("mixed_1.fit")));
        assertFalse(Files.exists(mixedOut.resolve("mixed_2.fit")));
        FitValidator.assertValid(Files.readAllBytes(mixedOut.resolve("mixed.fit")), "the good ride of a mixed file");
    }
}
