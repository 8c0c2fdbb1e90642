package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Base64;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;

/**
 * An embedder who excludes {@code com.fasterxml:aalto-xml} (and with it the Stax2 API): the reader
 * notices, uses the JDK's parser, and gives what the JDK-forced reader gives in this JVM — run in a
 * child JVM whose class path has neither jar.
 */
class XmlParserFallbackTest {

    private static final String HEAD = "<?xml version=\"1.0\"?>\n"
            + "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";

    @Test
    void withoutAaltoTheReaderUsesTheJdkParserWithTheSameResults() throws Exception {
        String[] docs = {
            HEAD
                    + "<trk><name>a&amp;b</name><trkseg><trkpt lat=\"1\" lon=\"2\"><ele>3</ele></trkpt></trkseg></trk></gpx>",
            HEAD + "<trk><trkseg><trkpt lat=\"1\" lon=\"x\"/></trkseg></trk></gpx>",
            HEAD
                    + "<trk><trkseg><trkpt lat=\"1\" lon=\"2\"><extensions><p:hr>1</p:hr></extensions></trkpt></trkseg></trk></gpx>",
            HEAD + "<trk><name>" + "n".repeat((1 << 20) + 1) + "</name></trk></gpx>",
            "<!DOCTYPE gpx [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>" + HEAD.substring(22) + "</gpx>"
        };
        String classPath = Arrays.stream(System.getProperty("java.class.path").split(File.pathSeparator))
                .filter(e -> !e.contains("aalto-xml") && !e.contains("stax2-api"))
                .collect(Collectors.joining(File.pathSeparator));
        assertFalse(classPath.equals(System.getProperty("java.class.path")), "Aalto was on the class path");
        List<String> command = new ArrayList<>(List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx256m",
                "-cp",
                classPath,
                XmlParserFallbackMain.class.getName()));
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        try (java.io.OutputStream stdin = p.getOutputStream()) {
            for (String d : docs) {
                stdin.write(Base64.getEncoder().encode(d.getBytes(StandardCharsets.UTF_8)));
                stdin.write('\n');
            }
        }
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "child JVM timed out");
        assertEquals(0, p.exitValue(), out);
        String[] lines = out.split("\n");
        assertEquals("JDK", lines[0], out);
        assertEquals(1 + 2 * docs.length, lines.length, out);
        int k = 1;
        for (String d : docs) {
            byte[] doc = d.getBytes(StandardCharsets.UTF_8);
            for (GPXFileReader r : new GPXFileReader[] {new GPXFileReader(), GPXFileReader.lenient()}) {
                String expected = XmlParsers.using(
                        XmlParsers.Kind.JDK, () -> FastPathDifferential.outcome(r.withFastPath(false), doc));
                String child = new String(Base64.getDecoder().decode(lines[k++].strip()), StandardCharsets.UTF_8);
                assertEquals(expected, child);
                String aalto = XmlParsers.using(
                        XmlParsers.Kind.AALTO, () -> FastPathDifferential.outcome(r.withFastPath(false), doc));
                assertEquals(
                        XmlParserDifferentialTest.normalised(expected), XmlParserDifferentialTest.normalised(aalto));
            }
        }
    }
}
