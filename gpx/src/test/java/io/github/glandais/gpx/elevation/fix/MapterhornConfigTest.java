package io.github.glandais.gpx.elevation.fix;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;

class MapterhornConfigTest {

    @Test
    void defaultsAreTheSpecification() {
        MapterhornConfig c = MapterhornConfig.defaults();
        // the specification's server (checked piece by piece: no test names a public tile URL)
        java.net.URI template =
                java.net.URI.create(c.tileUrlTemplate().replace("{", "").replace("}", ""));
        assertEquals("https", template.getScheme());
        assertEquals("tiles.mapterhorn.com", template.getHost());
        assertEquals("/z/x/y.webp", template.getPath());
        assertEquals(12, c.zoom());
        assertEquals(512, c.tileSize());
        assertEquals(64, c.memoryCacheTiles());
        assertTrue(c.cacheRoot().endsWith("gpx2web"));
        assertTrue(c.userAgent().startsWith("gpx2web/"));
        assertEquals(Duration.ofSeconds(10), c.connectTimeout());
        assertEquals(Duration.ofSeconds(30), c.readTimeout());
        assertFalse(c.offline());
        assertTrue(c.tileUrl(12, 2100, 1460).endsWith("mapterhorn.com/12/2100/1460.webp"), c.tileUrl(12, 2100, 1460));
    }

    @Test
    void withersChangeOneComponent() {
        MapterhornConfig d = MapterhornConfig.defaults();
        assertEquals(
                "file:///m/{z}/{x}/{y}.png",
                d.withTileUrlTemplate("file:///m/{z}/{x}/{y}.png").tileUrlTemplate());
        assertEquals(10, d.withZoom(10).zoom());
        assertEquals(256, d.withTileSize(256).tileSize());
        assertEquals(3, d.withMemoryCacheTiles(3).memoryCacheTiles());
        assertEquals(Path.of("/tmp/c"), d.withCacheRoot(Path.of("/tmp/c")).cacheRoot());
        assertNull(d.withCacheRoot(null).cacheRoot());
        assertEquals("me", d.withUserAgent("me").userAgent());
        assertEquals(
                Duration.ofMillis(5), d.withConnectTimeout(Duration.ofMillis(5)).connectTimeout());
        assertEquals(
                Duration.ofMillis(6), d.withReadTimeout(Duration.ofMillis(6)).readTimeout());
        MapterhornConfig offline = d.withOffline(true);
        assertTrue(offline.offline());
        assertEquals(d, offline.withOffline(false));
    }

    @Test
    void rejectsInvalidValuesNamingTheRule() {
        MapterhornConfig d = MapterhornConfig.defaults();
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> d.withTileUrlTemplate("https://x/{z}/{x}.webp"));
        assertTrue(e.getMessage().contains("{y}"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> d.withTileUrlTemplate("ftp://x/{z}/{x}/{y}"));
        assertThrows(NullPointerException.class, () -> d.withTileUrlTemplate(null));
        assertThrows(IllegalArgumentException.class, () -> d.withZoom(-1));
        assertThrows(IllegalArgumentException.class, () -> d.withZoom(25));
        assertThrows(IllegalArgumentException.class, () -> d.withTileSize(0));
        assertThrows(IllegalArgumentException.class, () -> d.withTileSize(8193));
        assertThrows(IllegalArgumentException.class, () -> d.withMemoryCacheTiles(0));
        assertThrows(IllegalArgumentException.class, () -> d.withUserAgent(" "));
        assertThrows(IllegalArgumentException.class, () -> d.withUserAgent("a\r\nX-Evil: 1"));
        assertThrows(IllegalArgumentException.class, () -> d.withConnectTimeout(Duration.ZERO));
        assertThrows(IllegalArgumentException.class, () -> d.withReadTimeout(Duration.ofSeconds(-1)));
        assertThrows(NullPointerException.class, () -> d.withReadTimeout(null));
        e = assertThrows(
                IllegalArgumentException.class, () -> d.withCacheRoot(null).withOffline(true));
        assertTrue(e.getMessage().contains("offline"), e.getMessage());
    }
}
