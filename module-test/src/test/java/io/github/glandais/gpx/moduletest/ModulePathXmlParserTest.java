package io.github.glandais.gpx.moduletest;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.read.GPXParseException;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

/**
 * On the module path the GPX reader finds Aalto (its module is resolved through the reader's {@code
 * uses javax.xml.stream.XMLInputFactory} and read through {@code requires static}) and reads with
 * it.
 */
class ModulePathXmlParserTest {

    private static final String HEAD = "<?xml version=\"1.0\"?>\n"
            + "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";

    @Test
    void theReaderReadsAaltoOnTheModulePath() throws IOException {
        Module gpx = GPX.class.getModule();
        Module aalto = ModuleLayer.boot()
                .findModule("com.fasterxml.aalto")
                .orElseThrow(() -> new AssertionError("com.fasterxml.aalto not resolved"));
        assertTrue(gpx.canRead(aalto), gpx + " reads " + aalto);
        GPX doc = new GPXFileReader()
                .withFastPath(false)
                .read(
                        new ByteArrayInputStream((HEAD + "<trk><name>a&amp;b</name><trkseg><trkpt lat=\"1\" lon=\"2\"/>"
                                        + "</trkseg></trk></gpx>")
                                .getBytes(StandardCharsets.UTF_8)),
                        "m.gpx");
        assertEquals("a&b", doc.getPaths().get(0).getName());
        // Aalto's own wording of a mismatched end tag: the full parser ran on Aalto
        GPXParseException e = assertThrows(GPXParseException.class, () -> new GPXFileReader()
                .withFastPath(false)
                .read(
                        new ByteArrayInputStream(
                                (HEAD + "<trk><name>a</nam></trk></gpx>").getBytes(StandardCharsets.UTF_8)),
                        "m.gpx"));
        assertTrue(e.getMessage().startsWith("m.gpx: line 3, column "), e.getMessage());
        assertTrue(e.getReason().contains("Unexpected end tag"), e.getReason());
    }
}
