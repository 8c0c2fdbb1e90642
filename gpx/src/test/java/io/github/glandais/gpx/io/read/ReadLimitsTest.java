package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.io.TrackFiles;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link ReadLimits} as the GPX reader enforces them, strict and lenient. */
class ReadLimitsTest {

    private static final String HEAD = "<?xml version=\"1.0\"?>\n"
            + "<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";

    private static final ReadLimits SMALL = ReadLimits.defaults()
            .withMaxPathsPerDocument(3)
            .withMaxPointsPerPath(4)
            .withMaxPointsPerDocument(6)
            .withMaxWaypointsPerDocument(2)
            .withMaxCommentBytes(100)
            .withMaxProcessingInstructionBytes(100)
            .withMaxAttributeBytes(200)
            .withMaxTextChars(100)
            .withMaxElementDepth(10)
            .withMaxDocumentBytes(5000);

    private static String tracks(int tracks, int points) {
        StringBuilder b = new StringBuilder(HEAD);
        for (int t = 0; t < tracks; t++) {
            b.append("<trk><trkseg>\n");
            for (int i = 0; i < points; i++) {
                b.append("<trkpt lat=\"1\" lon=\"").append(i * 0.001).append("\"/>\n");
            }
            b.append("</trkseg></trk>\n");
        }
        return b.append("</gpx>\n").toString();
    }

    /** Refused by the strict and the lenient reader alike; returns the strict refusal. */
    private static LimitExceededException refused(String xml, String limit) {
        return refused(xml.getBytes(StandardCharsets.UTF_8), limit);
    }

    private static LimitExceededException refused(byte[] bytes, String limit) {
        LimitExceededException strict = assertThrows(
                LimitExceededException.class,
                () -> new GPXFileReader().withReadLimits(SMALL).read(new ByteArrayInputStream(bytes), "up.gpx"));
        LimitExceededException lenient = assertThrows(
                LimitExceededException.class,
                () -> GPXFileReader.lenient().withReadLimits(SMALL).read(new ByteArrayInputStream(bytes), "up.gpx"));
        for (LimitExceededException e : new LimitExceededException[] {strict, lenient}) {
            assertEquals("ReadLimits." + limit, e.getLimitName(), e.getMessage());
            assertTrue(e.getMessage().startsWith("up.gpx: "), e.getMessage());
            assertTrue(e.getMessage().contains("(ReadLimits." + limit + ")"), e.getMessage());
            assertTrue(e.getWhere().matches("line \\d+, column \\d+"), e.getWhere());
            assertEquals("up.gpx", e.getSource());
        }
        assertEquals(strict.getMessage(), lenient.getMessage());
        return strict;
    }

    private static GPX read(String xml) throws IOException {
        return new GPXFileReader()
                .withReadLimits(SMALL)
                .read(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)), "ok.gpx");
    }

    @Test
    void defaultsAreDocumented() {
        ReadLimits d = ReadLimits.defaults();
        assertEquals(1_000_000, d.maxPointsPerPath());
        assertEquals(1_000_000, d.maxPointsPerDocument());
        assertEquals(10_000, d.maxPathsPerDocument());
        assertEquals(100_000, d.maxWaypointsPerDocument());
        assertEquals(512L << 20, d.maxDocumentBytes());
        assertEquals(64L << 20, d.maxFitBytes());
        assertEquals(1 << 16, d.maxCommentBytes());
        assertEquals(1 << 20, d.maxTextChars());
        assertEquals(1000, d.maxElementDepth());
        assertEquals(d, new GPXFileReader().getReadLimits());
        assertEquals(7, d.withMaxPathsPerDocument(7).maxPathsPerDocument());
        assertThrows(IllegalArgumentException.class, () -> d.withMaxPathsPerDocument(0));
        assertThrows(IllegalArgumentException.class, () -> d.withMaxFitBytes(13));
    }

    @Test
    void exactlyAtTheLimitsIsRead() throws IOException {
        GPX gpx = read(tracks(1, 4));
        assertEquals(4, gpx.getPointCount());
        assertEquals(6, read(tracks(3, 2)).getPointCount());
    }

    @Test
    void pathsPerDocument() {
        LimitExceededException e = refused(tracks(4, 1), "maxPathsPerDocument");
        assertTrue(
                e.getMessage().contains("4 paths (tracks and routes) in one document, more than the limit of 3"),
                e.getMessage());
        assertTrue(e.getWhere().startsWith("line 12,"), e.getWhere());
        assertEquals(4, e.getRequested());
        assertEquals(3, e.getLimit());
    }

    @Test
    void pointsPerPathAndPerDocument() {
        LimitExceededException e = refused(tracks(1, 5), "maxPointsPerPath");
        assertTrue(e.getMessage().contains("5 points in one path"), e.getMessage());
        refused(tracks(2, 4), "maxPointsPerDocument");
    }

    @Test
    void waypoints() {
        String xml = HEAD + "<wpt lat=\"1\" lon=\"1\"/><wpt lat=\"1\" lon=\"2\"/><wpt lat=\"1\" lon=\"3\"/></gpx>";
        refused(xml, "maxWaypointsPerDocument");
    }

    @Test
    void commentsProcessingInstructionsTagsAndCdataAreBoundedBeforeTheParser() {
        String big = "x".repeat(150);
        LimitExceededException c = refused(HEAD + "<!--" + big + "-->" + "</gpx>", "maxCommentBytes");
        assertEquals("line 3, column 1", c.getWhere());
        assertTrue(c.getMessage().contains("at least 101 bytes in one comment"), c.getMessage());
        // before the root too
        refused("<?xml version=\"1.0\"?>\n<!--" + big + "-->" + HEAD.substring(22) + "</gpx>", "maxCommentBytes");
        refused(HEAD + "<?pi " + big + "?></gpx>", "maxProcessingInstructionBytes");
        LimitExceededException t =
                refused(HEAD + "<trk><name a=\"" + big + "\" b='" + big + "'/></trk></gpx>", "maxAttributeBytes");
        assertEquals("line 3, column 6", t.getWhere());
        refused(HEAD + "<trk><name><![CDATA[" + big + "]]></name></trk></gpx>", "maxTextChars");
        // a '>' inside a quoted value does not end the tag
        refused(HEAD + "<trk><name a=\">" + big + big + "\"/></trk></gpx>", "maxAttributeBytes");
    }

    @Test
    void columnsCountCharactersNotUtf8Bytes() {
        String big = "é".repeat(60); // 120 bytes, 60 characters
        LimitExceededException e =
                refused(HEAD + "<trk><name>ééé</name></trk><!--" + big + "--></gpx>", "maxCommentBytes");
        assertEquals("line 3, column 28", e.getWhere());
    }

    @Test
    void otherEncodingsAreBoundedInCharacters() {
        String xml = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + HEAD.substring(22) + "<!--" + "é".repeat(150)
                + "--></gpx>";
        LimitExceededException e = refused(xml.getBytes(Charset.forName("ISO-8859-1")), "maxCommentBytes");
        assertTrue(e.getMessage().contains("characters in one comment"), e.getMessage());
    }

    @Test
    void smallConstructsUnderTheLimitsPass() throws IOException {
        String ok = HEAD + "<!-- short --><?pi short?><trk><name><![CDATA[a ]] > b]]></name><trkseg>"
                + "<trkpt lat=\"1\" lon=\"2\"><ele>3</ele></trkpt></trkseg></trk></gpx>";
        GPX gpx = read(ok);
        assertEquals("a ]] > b", gpx.getPaths().get(0).getName());
        assertEquals(3, gpx.getPaths().get(0).get(PropertyKeys.ele, 0));
    }

    @Test
    void textAndDepth() {
        refused(HEAD + "<trk><name>" + "n".repeat(150) + "</name></trk></gpx>", "maxTextChars");
        StringBuilder deep = new StringBuilder(HEAD + "<extensions>");
        for (int i = 0; i < 20; i++) {
            deep.append("<a>");
        }
        LimitExceededException e = refused(deep.toString(), "maxElementDepth");
        assertTrue(e.getMessage().contains("11 levels of element nesting"), e.getMessage());
    }

    @Test
    void documentBytes() {
        StringBuilder b = new StringBuilder(HEAD);
        while (b.length() < 6000) {
            b.append("<!-- padding -->\n");
        }
        refused(b.append("</gpx>").toString(), "maxDocumentBytes");
    }

    @Test
    void aDoctypeIsStillRefusedAsBefore() {
        GPXParseException e = assertThrows(
                GPXParseException.class,
                () -> read(
                        "<?xml version=\"1.0\"?>\n<!DOCTYPE gpx [<!ENTITY a \"b\">]>" + HEAD.substring(22) + "</gpx>"));
        assertTrue(e.getReason().contains("DOCTYPE"), e.getReason());
    }

    @Test
    void lenientFileReadsStreamAndReReadAgainForUnboundPrefixes(@TempDir Path dir) throws IOException {
        String xml = HEAD + "<trk><trkseg><trkpt lat=\"1\" lon=\"1\"><extensions><gpxpx:PowerExtension>"
                + "<gpxpx:PowerInWatts>200</gpxpx:PowerInWatts></gpxpx:PowerExtension></extensions></trkpt>"
                + "</trkseg></trk></gpx>";
        Path file = dir.resolve("unbound.gpx");
        Files.writeString(file, xml);
        GPXReadResult r = GPXFileReader.lenient().readDetailed(file);
        assertFalse(r.truncated());
        assertEquals(200, r.gpx().getPaths().get(0).get(PropertyKeys.power, 0));
        GPXReadResult s = GPXFileReader.lenient()
                .readDetailed(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)), "unbound.gpx");
        assertFalse(s.truncated());
        assertEquals(200, s.gpx().getPaths().get(0).get(PropertyKeys.power, 0));
    }

    @Test
    void trackFilesPassesTheLimits(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("many.gpx");
        Files.writeString(file, tracks(4, 1));
        LimitExceededException e = assertThrows(LimitExceededException.class, () -> TrackFiles.read(file, SMALL));
        assertTrue(e.getMessage().startsWith(file + ": 4 paths"), e.getMessage());
        assertThrows(
                LimitExceededException.class,
                () -> TrackFiles.read(file, GPXFileReader.lenient().withReadLimits(SMALL)));
        assertEquals(4, TrackFiles.read(file).getPaths().size());
    }
}
