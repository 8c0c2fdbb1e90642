package io.github.glandais.gpx.io.write;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PathCsvWriterTest {

    private static String csv(PathCsvWriter w, GPXPath p) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        w.write(p, out);
        return out.toString(StandardCharsets.UTF_8);
    }

    private static GPXPath path() {
        GPXPath p = new GPXPath("ride", PathType.TRACK);
        double t0 = Instant.parse("2024-05-18T07:50:00Z").getEpochSecond();
        int a = p.addPoint(45.1234567, 6.5);
        p.set(PropertyKeys.ele, a, 1000.25);
        p.set(PropertyKeys.time, a, t0);
        p.set(PropertyKeys.heartRate, a, 120);
        int b = p.addPoint(45.1244567, 6.5);
        p.set(PropertyKeys.time, b, t0 + 10.5);
        p.computeArrays();
        return p;
    }

    @Test
    void headerRowAndOneColumnPerPresentProperty() throws IOException {
        String s = csv(new PathCsvWriter(), path());
        String[] lines = s.split("\r\n", -1);
        // grade is missing everywhere (the second point has no elevation), so it has no column
        assertEquals("lat,lon,ele,time,dist,elapsed,bearing,speed,heartRate", lines[0]);
        assertEquals("45.1234567,6.5,1000.25,2024-05-18T07:50:00Z,0,0,0,10.602,120", lines[1]);
        assertEquals("45.1244567,6.5,,2024-05-18T07:50:10.500Z,111.32,10.5,0,10.602,", lines[2]);
        assertEquals("", lines[3], "CRLF after the last row");
        assertEquals(4, lines.length);
    }

    @Test
    void semicolonSeparatorKeepsDecimalPoints() throws IOException {
        String s = csv(new PathCsvWriter(';'), path());
        assertTrue(s.startsWith("lat;lon;ele;time;"), s);
        assertTrue(s.contains("45.1234567;6.5;1000.25;"), s);
        assertEquals(';', new PathCsvWriter(';').getSeparator());
        assertTrue(csv(new PathCsvWriter('\t'), path()).startsWith("lat\tlon\t"));
        assertThrows(IllegalArgumentException.class, () -> new PathCsvWriter('.'));
    }

    @Test
    void quotingFollowsRfc4180() {
        assertEquals("plain", PathCsvWriter.quote("plain", ','));
        assertEquals("\"a,b\"", PathCsvWriter.quote("a,b", ','));
        assertEquals("a,b", PathCsvWriter.quote("a,b", ';'));
        assertEquals("\"a;b\"", PathCsvWriter.quote("a;b", ';'));
        assertEquals("\"say \"\"hi\"\"\"", PathCsvWriter.quote("say \"hi\"", ','));
        assertEquals("\"two\nlines\"", PathCsvWriter.quote("two\nlines", ','));
        assertEquals("\"cr\r\"", PathCsvWriter.quote("cr\r", ','));
    }

    @Test
    void documentsGetPathColumnsAndSegments(@TempDir Path dir) throws IOException {
        GPXPath a = path();
        a.setName("Tour, \"étape\" 1");
        a.setSegment(1, 1);
        GPXPath b = new GPXPath(null, PathType.ROUTE);
        int i = b.addPoint(1, 2);
        b.set(PropertyKeys.power, i, 250);
        b.computeArrays();
        Path f = dir.resolve("doc.csv");
        new PathCsvWriter().write(new GPX("doc", List.of(a, b), List.of()), f);
        List<String> lines = Files.readAllLines(f, StandardCharsets.UTF_8);
        assertEquals("path,pathName,lat,lon,ele,time,dist,elapsed,bearing,speed,heartRate,power,segment", lines.get(0));
        assertTrue(lines.get(1).startsWith("0,\"Tour, \"\"étape\"\" 1\",45.1234567,"), lines.get(1));
        assertTrue(lines.get(1).endsWith(",120,,0"), lines.get(1));
        assertTrue(lines.get(2).endsWith(",,,1"), lines.get(2));
        assertEquals("1,,1,2,,,0,,0,,,250,0", lines.get(3));
        assertEquals(4, lines.size());
    }

    @Test
    void corpusRideExportsEveryPointWithoutLocaleCommas() throws IOException {
        GPXPath p = new GPXFileReader()
                .read(TestData.file("gpx/cycling/gpx2web_strava_power_hr_cad_atemp.gpx"))
                .getPaths()
                .get(0);
        String s = csv(new PathCsvWriter(';'), p);
        String[] lines = s.split("\r\n");
        assertEquals(p.size() + 1, lines.length);
        assertEquals("lat;lon;ele;time;dist;elapsed;grade;bearing;speed;heartRate;power;cadence;temperature", lines[0]);
        for (String line : lines) {
            assertEquals(12, line.chars().filter(c -> c == ';').count(), line);
            assertTrue(line.indexOf(',') < 0, line);
        }
    }
}
