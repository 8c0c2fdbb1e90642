package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.testsupport.SyntheticPaths;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.SequenceInputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link ReadLimits} as the FIT reader enforces them, strict and lenient. */
class FitReadLimitsTest {

    private static Path ride(Path dir, int points) throws IOException {
        GPXPath path = SyntheticPaths.regular(points, 10, d -> 100 + d / 100);
        for (int i = 0; i < points; i++) {
            path.set(PropertyKeys.time, i, 1_700_000_000.0 + i * 2);
        }
        path.computeArrays();
        Path file = dir.resolve("ride.fit");
        new FitFileWriter().writeActivity(path, file);
        return file;
    }

    private static LimitExceededException refused(Path file, ReadLimits limits, String name) {
        LimitExceededException strict = assertThrows(
                LimitExceededException.class,
                () -> new FitFileReader().withReadLimits(limits).read(file));
        LimitExceededException lenient = assertThrows(
                LimitExceededException.class,
                () -> FitFileReader.lenient().withReadLimits(limits).read(file));
        assertEquals(strict.getMessage(), lenient.getMessage());
        assertEquals("ReadLimits." + name, strict.getLimitName());
        assertTrue(strict.getMessage().startsWith(file + ": "), strict.getMessage());
        assertTrue(strict.getMessage().contains("(ReadLimits." + name + ")"), strict.getMessage());
        return strict;
    }

    @Test
    void recordsAreCountedBeforeTheyAreKept(@TempDir Path dir) throws IOException {
        Path file = ride(dir, 50);
        assertEquals(
                50,
                new FitFileReader()
                        .withReadLimits(ReadLimits.defaults().withMaxPointsPerDocument(50))
                        .read(file)
                        .getPointCount());
        LimitExceededException e =
                refused(file, ReadLimits.defaults().withMaxPointsPerDocument(20), "maxPointsPerDocument");
        assertTrue(e.getMessage().contains("21 records in one FIT input, more than the limit of 20"), e.getMessage());
        assertTrue(e.getWhere().matches("byte \\d+, message \\d+, record 20"), e.getWhere());
        refused(file, ReadLimits.defaults().withMaxPointsPerPath(20), "maxPointsPerPath");
        refused(file, ReadLimits.defaults().withMaxMessagesPerDocument(10), "maxMessagesPerDocument");
        // TrackFiles passes them through
        assertThrows(
                LimitExceededException.class,
                () -> TrackFiles.read(file, ReadLimits.defaults().withMaxPointsPerDocument(20)));
    }

    @Test
    void bytesAreCheckedBeforeTheyAreRead(@TempDir Path dir) throws IOException {
        Path file = ride(dir, 50);
        long size = Files.size(file);
        ReadLimits small = ReadLimits.defaults().withMaxFitBytes(size - 1);
        LimitExceededException e = refused(file, small, "maxFitBytes");
        assertEquals(size, e.getRequested());
        byte[] bytes = Files.readAllBytes(file);
        // a stream: the header's declared data size is checked before the data is read
        LimitExceededException s = assertThrows(
                LimitExceededException.class,
                () -> new FitFileReader().withReadLimits(small).read(new ByteArrayInputStream(bytes), "s.fit"));
        assertEquals("byte 4", s.getWhere());
        // a header declaring 4 GB: refused after 12 bytes
        byte[] huge = bytes.clone();
        huge[4] = huge[5] = huge[6] = huge[7] = (byte) 0xFF;
        LimitExceededException h = assertThrows(LimitExceededException.class, () -> new FitFileReader()
                .read(new ByteArrayInputStream(huge, 0, 12), "h.fit"));
        assertTrue(h.getMessage().contains("4 294 967 311 bytes"), h.getMessage());
        // a stream longer than the limit whose header is within it: refused at the limit
        InputStream endless = new SequenceInputStream(new ByteArrayInputStream(bytes), new InputStream() {
            @Override
            public int read() {
                return 0;
            }
        });
        LimitExceededException t = assertThrows(LimitExceededException.class, () -> new FitFileReader()
                .withReadLimits(ReadLimits.defaults().withMaxFitBytes(size + 100))
                .read(endless, "t.fit"));
        assertEquals("byte " + (size + 100), t.getWhere());
    }
}
