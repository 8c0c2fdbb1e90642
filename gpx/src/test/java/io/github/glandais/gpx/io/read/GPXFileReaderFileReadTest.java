package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystem;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@link GPXFileReader#read(Path)} reads a file in chunks straight into one array sized from the
 * file, and {@code read(InputStream)} reads a stream in chunks: the result is the same as from the
 * bytes whatever the length against the chunk (empty, one byte past a chunk, several chunks), from a
 * file of another file system (a zip), and from a stream that hands out few bytes per call.
 */
class GPXFileReaderFileReadTest {

    @TempDir
    Path dir;

    private static byte[] document(int points, int padTo) {
        StringBuilder s = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                + "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>\n");
        for (int i = 0; i < points; i++) {
            s.append("<trkpt lat=\"45.")
                    .append(1000 + i)
                    .append("\" lon=\"6.")
                    .append(2000 + i)
                    .append("\"><ele>")
                    .append(100 + i % 50)
                    .append("</ele><time>2024-05-01T10:")
                    .append(String.format("%02d:%02d", (i / 60) % 60, i % 60))
                    .append("Z</time></trkpt>\n");
        }
        s.append("</trkseg></trk></gpx>\n");
        while (s.length() < padTo) {
            s.append(' ');
        }
        return s.toString().getBytes(StandardCharsets.UTF_8);
    }

    private static void assertSame(GPX expected, GPX actual) {
        assertEquals(expected.getPaths().size(), actual.getPaths().size());
        for (int k = 0; k < expected.getPaths().size(); k++) {
            GPXPath e = expected.getPaths().get(k);
            GPXPath a = actual.getPaths().get(k);
            assertEquals(e.size(), a.size());
            for (PropertyKeys key : PropertyKeys.values()) {
                assertEquals(
                        java.util.Arrays.toString(e.values(key)), java.util.Arrays.toString(a.values(key)), "" + key);
            }
        }
    }

    @Test
    void filesOfEveryLengthAroundTheChunkReadAsTheirBytes() throws IOException {
        GPXFileReader reader = new GPXFileReader();
        int chunk = 1 << 17;
        for (int pad : new int[] {0, chunk - 1, chunk, chunk + 1, 3 * chunk + 7}) {
            byte[] bytes = document(3000, pad);
            Path file = dir.resolve("f" + pad + ".gpx");
            Files.write(file, bytes);
            GPX fromBytes = reader.read(new ByteArrayInputStream(bytes), "x");
            assertSame(fromBytes, reader.read(file));
            assertSame(fromBytes, reader.withFastPath(false).read(file));
            assertEquals(3000, fromBytes.getPaths().get(0).size());
        }
    }

    @Test
    void aFileOfAnotherFileSystemIsRead() throws IOException {
        byte[] bytes = document(500, 0);
        Path zip = dir.resolve("t.zip");
        try (FileSystem fs = FileSystems.newFileSystem(URI.create("jar:" + zip.toUri()), Map.of("create", "true"))) {
            Path inZip = fs.getPath("/ride.gpx");
            Files.write(inZip, bytes);
            GPX read = new GPXFileReader().read(inZip);
            assertSame(new GPXFileReader().read(new ByteArrayInputStream(bytes), "x"), read);
        }
    }

    @Test
    void anEmptyOrMissingFileFailsAsBefore() throws IOException {
        Path empty = Files.write(dir.resolve("empty.gpx"), new byte[0]);
        assertThrows(GPXParseException.class, () -> new GPXFileReader().read(empty));
        assertThrows(NoSuchFileException.class, () -> new GPXFileReader().read(dir.resolve("none.gpx")));
    }

    @Test
    void aStreamHandingOutFewBytesPerCallReadsTheSame() throws IOException {
        byte[] bytes = document(2000, 0);
        InputStream trickle = new ByteArrayInputStream(bytes) {
            @Override
            public synchronized int read(byte[] b, int off, int len) {
                return super.read(b, off, Math.min(len, 777));
            }

            @Override
            public synchronized int available() {
                return 0;
            }
        };
        GPXFileReader reader = new GPXFileReader();
        assertSame(reader.read(new ByteArrayInputStream(bytes), "x"), reader.read(trickle, "trickle"));
    }
}
