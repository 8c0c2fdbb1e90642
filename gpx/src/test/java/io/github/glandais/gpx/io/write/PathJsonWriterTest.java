package io.github.glandais.gpx.io.write;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PathJsonWriterTest {

    private static final ObjectMapper MAPPER = new ObjectMapper();

    @Test
    void pathAsJsonWithPresentPropertiesOnly() throws IOException {
        GPXPath p = new GPXPath("Col \"du\" Galibier", PathType.TRACK);
        p.setActivityType("cycling");
        int a = p.addPoint(45.0641234, 6.4078);
        p.set(PropertyKeys.ele, a, 2642.04);
        p.set(PropertyKeys.time, a, Instant.parse("2024-07-01T10:00:00.250Z").toEpochMilli() / 1000.0);
        p.set(PropertyKeys.power, a, 251.26);
        int b = p.addPoint(45.0651234, 6.4078);
        p.set(PropertyKeys.ele, b, 2650);
        p.computeArrays();
        String json = new PathJsonWriter().toJson(p);
        assertFalse(json.contains("NaN"));
        assertFalse(json.matches("(?s).*\\d[eE][-+]?\\d.*"), json);
        JsonNode n = MAPPER.readTree(json);
        assertEquals("Col \"du\" Galibier", n.get("name").asText());
        assertEquals("TRACK", n.get("type").asText());
        assertEquals("cycling", n.get("activityType").asText());
        JsonNode p0 = n.get("points").get(0);
        assertEquals(45.0641234, p0.get("lat").asDouble());
        assertEquals(2642.04, p0.get("ele").asDouble());
        assertEquals("2024-07-01T10:00:00.250Z", p0.get("time").asText());
        assertEquals(251.3, p0.get("power").asDouble());
        assertEquals(0, p0.get("segment").asInt());
        JsonNode p1 = n.get("points").get(1);
        assertFalse(p1.has("time"), "missing values are left out");
        assertFalse(p1.has("power"));
        assertEquals(111.32, p1.get("dist").asDouble(), 0.01);
        assertEquals(2, n.get("points").size());
    }

    @Test
    void documentWithWaypointsAndPaths(@TempDir Path dir) throws IOException {
        GPXPath r = new GPXPath(null, PathType.ROUTE);
        r.addPoint(1, 2);
        r.computeArrays();
        GPX gpx = new GPX(
                "doc",
                List.of(r),
                List.of(new GPXWaypoint("W", 1.5, 2.5, 10, Instant.parse("2020-01-01T00:00:00Z"), null, "Flag")));
        Path f = dir.resolve("doc.json");
        PathJsonWriter.pretty().write(gpx, f);
        JsonNode n = MAPPER.readTree(f.toFile());
        assertEquals("doc", n.get("name").asText());
        assertFalse(n.has("creator"));
        JsonNode w = n.get("waypoints").get(0);
        assertEquals("W", w.get("name").asText());
        assertEquals(1.5, w.get("lat").asDouble());
        assertEquals(10, w.get("ele").asDouble());
        assertEquals("2020-01-01T00:00:00Z", w.get("time").asText());
        assertEquals("Flag", w.get("symbol").asText());
        assertFalse(w.has("description"));
        assertEquals("ROUTE", n.get("paths").get(0).get("type").asText());
        assertFalse(n.get("paths").get(0).has("name"));
    }

    @Test
    void corpusRideRoundTripsThroughJson() throws IOException {
        GPXPath p = new GPXFileReader()
                .read(TestData.file("gpx/cycling/gc_UrbanBiker2019-04-18.gpx"))
                .getPaths()
                .get(0);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        new PathJsonWriter().write(p, out);
        JsonNode points = MAPPER.readTree(out.toByteArray()).get("points");
        assertEquals(p.size(), points.size());
        for (int i = 0; i < p.size(); i++) {
            JsonNode q = points.get(i);
            assertEquals(p.get(PropertyKeys.lat, i), q.get("lat").asDouble(), 5.01e-8);
            assertEquals(p.get(PropertyKeys.lon, i), q.get("lon").asDouble(), 5.01e-8);
            double hr = p.get(PropertyKeys.heartRate, i);
            assertEquals(!Double.isNaN(hr), q.has("heartRate"));
            if (!Double.isNaN(hr)) {
                assertEquals(hr, q.get("heartRate").asDouble());
            }
            assertEquals(p.getSegment(i), q.get("segment").asInt());
            assertTrue(q.get("time").asText().endsWith("Z"));
        }
    }
}
