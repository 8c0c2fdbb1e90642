package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.testsupport.TestData;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Glitchy inputs through the commands (issue 13), generated at test time: the corpus Ventoux climb
 * with its middle point moved to (0, 0), and a ride whose timestamps jump 30 years in the middle.
 */
class SpikeOptionsTest {

    @TempDir
    Path dir;

    private Path ventoux() {
        return TestData.file("gpx/climbs/cols_mont-ventoux-depuis-bedoin.gpx");
    }

    /** The Ventoux file with its middle point at (0, 0). */
    private Path spikedVentoux() throws Exception {
        String xml = Files.readString(ventoux(), StandardCharsets.UTF_8);
        Matcher m = Pattern.compile("<trkpt lat=\"[^\"]+\" lon=\"[^\"]+\">").matcher(xml);
        int count = 0;
        while (m.find()) {
            count++;
        }
        m.reset();
        for (int i = 0; i <= count / 2; i++) {
            m.find();
        }
        Path out = dir.resolve("ventoux-spike.gpx");
        Files.writeString(out, xml.substring(0, m.start()) + "<trkpt lat=\"0\" lon=\"0\">" + xml.substring(m.end()));
        return out;
    }

    private Path thirtyYearJump() throws Exception {
        StringBuilder b = new StringBuilder("<?xml version=\"1.0\"?><gpx version=\"1.1\" creator=\"t\""
                + " xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>jump</name><trkseg>\n");
        for (int i = 0; i < 600; i++) {
            int year = i < 300 ? 2020 : 2050;
            b.append(String.format(
                    java.util.Locale.ROOT,
                    "<trkpt lat=\"%.7f\" lon=\"6\"><ele>%.1f</ele><time>%d-06-01T08:%02d:%02dZ</time></trkpt>%n",
                    45 + i * 8 / 111_319.5,
                    500 + i * 0.2,
                    year,
                    i / 60,
                    i % 60));
        }
        Path out = dir.resolve("jump.gpx");
        Files.writeString(out, b.append("</trkseg></trk></gpx>\n").toString());
        return out;
    }

    private static JsonNode json(String s) throws Exception {
        return new ObjectMapper().readTree(s);
    }

    @Test
    void virtualizeDropsTheSpikeSaysSoAndRidesTheSameDistance() throws Exception {
        Path spiked = spikedVentoux();
        CliRun clean = CliRun.of(
                "virtualize",
                ventoux().toString(),
                "-o",
                dir.resolve("a").toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--json");
        CliRun r = CliRun.of(
                "virtualize",
                spiked.toString(),
                "-o",
                dir.resolve("b").toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--json");
        assertEquals(0, r.exitCode(), r.err());
        JsonNode a = json(clean.out()).get(0);
        JsonNode b = json(r.out()).get(0);
        assertEquals(1, b.get("spikesDropped").asInt());
        assertEquals(1, b.get("warnings").size());
        assertTrue(b.get("warnings").get(0).asText().contains("(0, 0)"));
        assertEquals(0, a.get("spikesDropped").asInt());
        double da = a.get("distanceM").asDouble();
        assertEquals(da, b.get("distanceM").asDouble(), da * 0.01);
        assertTrue(
                r.err()
                        .contains("gpx2web virtualize: " + spiked + ": path 1 'Mont Ventoux (depuis Bédoin)': 1"
                                + " position at exactly (0, 0) treated as missing"),
                r.err());
        assertTrue(r.err().contains("dropped"));
    }

    @Test
    void analysesDropSpikesByDefaultAndKeepThemOnRequest() throws Exception {
        Path spiked = spikedVentoux();
        CliRun climbs = CliRun.of("climbs", spiked.toString(), "--json");
        assertEquals(0, climbs.exitCode(), climbs.err());
        assertTrue(climbs.err().contains("gpx2web climbs: " + spiked + ": path 1"), climbs.err());
        assertTrue(climbs.err().contains("), dropped"), climbs.err());
        CliRun kept = CliRun.of("climbs", spiked.toString(), "--json", "--keep-spikes");
        assertFalse(kept.err().contains("dropped"), kept.err());

        CliRun profile =
                CliRun.of("profile", spiked.toString(), dir.resolve("p.png").toString());
        assertEquals(0, profile.exitCode(), profile.err());
        assertTrue(profile.err().contains("gpx2web profile: " + spiked + ": path 1"), profile.err());

        CliRun simplify =
                CliRun.of("simplify", spiked.toString(), dir.resolve("s.gpx").toString());
        assertEquals(0, simplify.exitCode(), simplify.err());
        assertTrue(simplify.err().contains("dropped"), simplify.err());
        CliRun info = CliRun.of("info", dir.resolve("s.gpx").toString(), "--json");
        assertTrue(json(info.out()).get("warnings").isEmpty(), info.out());
    }

    @Test
    void convertKeepsTheDataUnlessAskedAndSaysWhatItFound() throws Exception {
        Path spiked = spikedVentoux();
        Path kept = dir.resolve("kept.gpx");
        CliRun r = CliRun.of("convert", spiked.toString(), kept.toString());
        assertEquals(0, r.exitCode(), r.err());
        assertTrue(r.err().contains("), kept"), r.err());
        JsonNode keptInfo = json(CliRun.of("info", kept.toString(), "--json").out());
        assertEquals(545, keptInfo.get("paths").get(0).get("points").asInt());
        assertEquals(
                1,
                keptInfo.get("paths")
                        .get(0)
                        .get("glitches")
                        .get("missingPositions")
                        .get("count")
                        .asInt());

        Path dropped = dir.resolve("dropped.gpx");
        CliRun d = CliRun.of("convert", spiked.toString(), dropped.toString(), "--drop-spikes");
        assertEquals(0, d.exitCode(), d.err());
        assertTrue(d.err().contains("), dropped"), d.err());
        JsonNode droppedInfo =
                json(CliRun.of("info", dropped.toString(), "--json").out());
        assertEquals(544, droppedInfo.get("paths").get(0).get("points").asInt());
        assertTrue(droppedInfo.get("paths").get(0).get("glitches").isEmpty());
    }

    /** The untimed sample route with its first point moved 10° north (issue 19). */
    private Path sampleWithFarStart() throws Exception {
        String xml = Files.readString(Path.of("../samples/col-de-l-exemple.gpx"), StandardCharsets.UTF_8);
        Matcher m = Pattern.compile("<trkpt lat=\"([^\"]+)\"").matcher(xml);
        assertTrue(m.find());
        double lat = Double.parseDouble(m.group(1)) + 10;
        Path out = dir.resolve("far-start.gpx");
        Files.writeString(out, xml.substring(0, m.start()) + "<trkpt lat=\"" + lat + "\"" + xml.substring(m.end()));
        return out;
    }

    @Test
    void aFarFirstPointIsDroppedByVirtualizeAndKeptByConvertUnlessAsked() throws Exception {
        Path far = sampleWithFarStart();
        CliRun r = CliRun.of(
                "virtualize", far.toString(), "-o", dir.resolve("v").toString(), "--no-elevation-fix", "--json");
        assertEquals(0, r.exitCode(), r.err());
        JsonNode ride = json(r.out()).get(0);
        assertEquals(1, ride.get("spikesDropped").asInt());
        double km = ride.get("distanceM").asDouble() / 1000;
        assertTrue(km > 41 && km < 43, km + " km, not 1 100 km more");
        assertTrue(
                r.err()
                        .contains("path 1 'Col de l'Exemple': 1 GPS spike (first at point 0, 1113.2 km off the"
                                + " track), dropped"),
                r.err());

        Path kept = dir.resolve("kept.gpx");
        CliRun c = CliRun.of("convert", far.toString(), kept.toString());
        assertEquals(0, c.exitCode(), c.err());
        assertTrue(c.err().contains("1 GPS spike (first at point 0, 1113.2 km off the track), kept"), c.err());
        assertEquals(
                2163,
                json(CliRun.of("info", kept.toString(), "--json").out())
                        .get("paths")
                        .get(0)
                        .get("points")
                        .asInt());
        Path dropped = dir.resolve("dropped.gpx");
        CliRun d = CliRun.of("convert", far.toString(), dropped.toString(), "--drop-spikes");
        assertEquals(0, d.exitCode(), d.err());
        assertEquals(
                2162,
                json(CliRun.of("info", dropped.toString(), "--json").out())
                        .get("paths")
                        .get(0)
                        .get("points")
                        .asInt());
    }

    @Test
    void infoReportsTimeGlitchesInTextAndJson() throws Exception {
        Path jump = thirtyYearJump();
        CliRun text = CliRun.of("info", jump.toString());
        assertEquals(0, text.exitCode(), text.err());
        assertTrue(
                text.out()
                        .contains("warning: path 1 'jump': 300 time glitches: the time jumps 30.0 years forwards"
                                + " (first at point 300), kept"),
                text.out());
        JsonNode j = json(CliRun.of("info", jump.toString(), "--json").out());
        JsonNode g = j.get("paths").get(0).get("glitches").get("timeGlitches");
        assertEquals(300, g.get("count").asInt());
        assertEquals(300, g.get("firstIndex").asInt());
        CliRun v = CliRun.of(
                "virtualize",
                jump.toString(),
                "-o",
                dir.resolve("v").toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--json");
        assertEquals(0, v.exitCode(), v.err());
        JsonNode ride = json(v.out()).get(0);
        assertTrue(ride.get("totalTimeS").asDouble() < 3_600);
        assertTrue(ride.get("warnings").get(0).asText().contains("time glitches"));
    }
}
