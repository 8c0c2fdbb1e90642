package io.github.glandais.gpx.elevation.fix;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TileDiskCacheTest {

    @TempDir
    Path root;

    @Test
    void layoutIsMapterhornZXY() {
        assertEquals(root.resolve("mapterhorn/12/2100/1460.webp"), new TileDiskCache(root).file(12, 2100, 1460));
    }

    @Test
    void writeReadOverwriteDelete() throws IOException {
        TileDiskCache c = new TileDiskCache(root);
        assertNull(c.read(1, 0, 1));
        c.write(1, 0, 1, new byte[] {1, 2});
        assertArrayEquals(new byte[] {1, 2}, c.read(1, 0, 1));
        c.write(1, 0, 1, new byte[] {3});
        assertArrayEquals(new byte[] {3}, c.read(1, 0, 1));
        assertEquals(List.of("mapterhorn/1/0/1.webp"), TestTiles.files(root), "no temporary file left");
        c.delete(1, 0, 1);
        c.delete(1, 0, 1);
        assertNull(c.read(1, 0, 1));
    }

    @Test
    void aFailedWriteLeavesNothing() throws IOException {
        TileDiskCache c = new TileDiskCache(root);
        Files.createDirectories(c.file(1, 0, 1)); // a folder where the file should go
        assertThrows(IOException.class, () -> c.write(1, 0, 1, new byte[] {1}));
        assertEquals(List.of(), TestTiles.files(root));
    }
}
