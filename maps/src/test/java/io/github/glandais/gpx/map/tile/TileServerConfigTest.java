package io.github.glandais.gpx.map.tile;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;

class TileServerConfigTest {

    @Test
    void openStreetMapDefaults() {
        TileServerConfig osm = TileServerConfig.openStreetMap();
        // OpenStreetMap's standard tile server (no test names a public tile URL in full)
        java.net.URI url = java.net.URI.create(osm.url(11, 1054, 743));
        assertEquals("https", url.getScheme());
        assertEquals("tile.openstreetmap.org", url.getHost());
        assertEquals("/11/1054/743.png", url.getPath());
        assertEquals("© OpenStreetMap contributors", osm.attribution());
        assertEquals(19, osm.maxZoom());
        assertEquals(2, osm.parallelism());
    }

    @Test
    void subdomainsAreChosenFromTheTileSoATileAlwaysComesFromTheSameHost() {
        TileServerConfig c = TileServerConfig.openStreetMap()
                .withUrlTemplate("https://{s}.tile.example.org/{z}/{x}/{y}.png", List.of("a", "b", "c"));
        assertEquals("https://b.tile.example.org/3/1/0.png", c.url(3, 1, 0));
        assertEquals("https://c.tile.example.org/3/1/1.png", c.url(3, 1, 1));
        assertEquals("https://a.tile.example.org/3/2/1.png", c.url(3, 2, 1));
        assertEquals(c.url(3, 2, 1), c.url(3, 2, 1));
    }

    @Test
    void invalidSettingsAreRefused() {
        TileServerConfig osm = TileServerConfig.openStreetMap();
        assertThrows(IllegalArgumentException.class, () -> osm.withUrlTemplate("https://x/{z}/{x}.png", List.of()));
        assertThrows(IllegalArgumentException.class, () -> osm.withUrlTemplate("https://{s}/{z}/{x}/{y}", List.of()));
        assertThrows(IllegalArgumentException.class, () -> osm.withUserAgent(" "));
        assertThrows(IllegalArgumentException.class, () -> osm.withZoomRange(5, 4));
        assertThrows(IllegalArgumentException.class, () -> osm.withZoomRange(0, 25));
        assertThrows(IllegalArgumentException.class, () -> osm.withParallelism(0));
        assertThrows(IllegalArgumentException.class, () -> osm.withTimeouts(Duration.ZERO, Duration.ofSeconds(1)));
        assertThrows(IllegalArgumentException.class, () -> osm.withOffline(true));
        assertEquals(true, osm.withCacheDir(Path.of("cache")).withOffline(true).offline());
    }
}
