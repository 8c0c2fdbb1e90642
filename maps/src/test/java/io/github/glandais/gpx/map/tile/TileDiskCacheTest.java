package io.github.glandais.gpx.map.tile;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TileDiskCacheTest {

    static final String OSM = "https://tiles.example.org/osm/{z}/{x}/{y}.png";

    @TempDir
    Path root;

    @Test
    void oneFolderPerTemplateNamedByItsHash() throws IOException {
        TileDiskCache osm = new TileDiskCache(root, OSM);
        TileDiskCache other = new TileDiskCache(root, "https://tiles.example.org/{z}/{x}/{y}.webp");
        assertNotEquals(osm.directory(), other.directory());
        assertEquals(root.resolve("tiles").resolve(TileDiskCache.hash(OSM)), osm.directory());
        assertEquals(16, TileDiskCache.hash(OSM).length());
        assertEquals(OSM + "\n", Files.readString(osm.directory().resolve("template.txt")));
        assertEquals(osm.directory().resolve("11/1054/743.png"), osm.file(11, 1054, 743));
        assertEquals(other.directory().resolve("11/1054/743.webp"), other.file(11, 1054, 743));
    }

    @Test
    void writeReadDelete() throws IOException {
        TileDiskCache cache = new TileDiskCache(root, OSM);
        assertTrue(cache.read(3, 1, 2).isEmpty());
        byte[] bytes = "tile".getBytes(StandardCharsets.UTF_8);
        cache.write(3, 1, 2, bytes);
        assertArrayEquals(bytes, cache.read(3, 1, 2).orElseThrow());
        cache.write(3, 1, 2, new byte[] {1, 2});
        assertArrayEquals(new byte[] {1, 2}, cache.read(3, 1, 2).orElseThrow());
        try (Stream<Path> files = Files.list(cache.file(3, 1, 2).getParent())) {
            assertEquals(1, files.count(), "no temporary file left behind");
        }
        cache.delete(3, 1, 2);
        assertFalse(Files.exists(cache.file(3, 1, 2)));
        assertTrue(cache.read(3, 1, 2).isEmpty());
    }
}
