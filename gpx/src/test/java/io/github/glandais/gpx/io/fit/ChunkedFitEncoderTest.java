package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.memory.BoundedMemoryMain;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** FIT files encoded in chunks (more records than {@link ChunkedFitEncoder#CHUNK_MESSAGES}). */
class ChunkedFitEncoderTest {

    @Test
    void aFileOfSeveralChunksIsValidAndReadsBack(@TempDir Path dir) throws IOException {
        int n = ChunkedFitEncoder.CHUNK_MESSAGES + 1234;
        GPXPath path = BoundedMemoryMain.ride(n, 5.0);
        path.set(PropertyKeys.heartRate, 10, 140);
        Path file = dir.resolve("chunks.fit");
        FitFileWriter writer = new FitFileWriter();
        writer.writeActivity(path, file);
        byte[] fit = Files.readAllBytes(file);
        FitValidator.assertValid(fit, "chunked activity");
        assertEquals(n, io.github.glandais.gpx.testsupport.FitValidator.recordCount(fit));
        // the three ways to write give the same bytes
        assertArrayEquals(fit, writer.toBytes(path, FitFileType.ACTIVITY));
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        writer.write(path, out, FitFileType.ACTIVITY);
        assertArrayEquals(fit, out.toByteArray());
        GPXPath read = new FitFileReader().read(file).getPaths().get(0);
        assertEquals(n, read.size());
        assertEquals(path.get(PropertyKeys.lat, n - 1), read.get(PropertyKeys.lat, n - 1), 1e-6);
        assertEquals(140, read.get(PropertyKeys.heartRate, 10));
    }
}
