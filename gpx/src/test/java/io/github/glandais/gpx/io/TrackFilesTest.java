package io.github.glandais.gpx.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TrackFilesTest {

    private static final String GPX_TEXT = "<gpx version=\"1.1\" creator=\"t\"><trk><trkseg>"
            + "<trkpt lat=\"45\" lon=\"5\"/><trkpt lat=\"45.001\" lon=\"5\"/></trkseg></trk></gpx>";

    @Test
    void anEmptyFileIsEmptyWhateverItsName(@TempDir Path dir) throws IOException {
        for (String name : new String[] {"a.fit", "a.gpx", "a"}) {
            Path f = Files.createFile(dir.resolve(name));
            EmptyTrackFileException e = assertThrows(EmptyTrackFileException.class, () -> TrackFiles.read(f));
            assertEquals(f + ": empty file", e.getMessage());
            assertEquals(f.toString(), e.sourceName());
            assertThrows(EmptyTrackFileException.class, () -> TrackFiles.isFit(f));
        }
    }

    @Test
    void contentDecidesNotTheName(@TempDir Path dir) throws IOException {
        Path gpxNamedFit = dir.resolve("x.fit");
        Files.writeString(gpxNamedFit, GPX_TEXT, StandardCharsets.UTF_8);
        assertEquals(TrackFiles.Format.GPX, TrackFiles.detect(gpxNamedFit));
        assertEquals(2, TrackFiles.read(gpxNamedFit).getPointCount());
        assertTrue(
                TrackFiles.extensionWarning(gpxNamedFit, TrackFiles.Format.GPX).contains("named .fit"));

        GPXPath path = new GPXPath("p", PathType.TRACK);
        for (int i = 0; i < 5; i++) {
            int k = path.addPoint(45 + i * 1e-4, 5);
            path.set(PropertyKeys.time, k, 1_600_000_000 + i);
        }
        path.computeArrays();
        Path fitNamedGpx = dir.resolve("y.gpx");
        new FitFileWriter().writeActivity(path, fitNamedGpx);
        assertEquals(TrackFiles.Format.FIT, TrackFiles.detect(fitNamedGpx));
        GPX read = TrackFiles.read(fitNamedGpx);
        assertEquals(5, read.getPointCount());
        assertTrue(
                TrackFiles.extensionWarning(fitNamedGpx, TrackFiles.Format.FIT).contains("content is FIT"));

        assertNull(TrackFiles.extensionWarning(dir.resolve("ok.gpx"), TrackFiles.Format.GPX));
        assertNull(TrackFiles.extensionWarning(dir.resolve("ok.FIT"), TrackFiles.Format.FIT));
        assertNull(TrackFiles.extensionWarning(dir.resolve("noext"), TrackFiles.Format.FIT));
    }

    @Test
    void aShortFileIsXml(@TempDir Path dir) throws IOException {
        Path tiny = dir.resolve("tiny.fit");
        Files.write(tiny, new byte[] {'<'});
        assertEquals(TrackFiles.Format.GPX, TrackFiles.detect(tiny));
    }
}
