package io.github.glandais.gpx.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BatchInputTest {

    @TempDir
    Path dir;

    private Path touch(String relative) throws IOException {
        Path p = dir.resolve(relative);
        Files.createDirectories(p.getParent());
        Files.writeString(p, "x");
        return p;
    }

    @Test
    void folderIsWalkedRecursivelyForGpxTcxAndFitKeepingSubFolders() throws IOException {
        Path in = dir.resolve("in");
        touch("in/b.gpx");
        touch("in/a.FIT");
        touch("in/sub/deeper/c.gpx");
        touch("in/notes.txt");
        touch("in/sub/d.tcx");
        touch("in/sub/e.kml");
        List<BatchInput> inputs = BatchInput.expand(List.of(in), null);
        assertEquals(
                List.of("a", "b", "sub/d", "sub/deeper/c"),
                inputs.stream().map(BatchInput::outputBase).toList());
        assertEquals(in.resolve("sub/d.tcx"), inputs.get(2).file());
        assertEquals(in.resolve("sub/deeper/c.gpx"), inputs.get(3).file());
    }

    @Test
    void filesAreTakenAsGivenWhateverTheirExtension() throws IOException {
        Path a = touch("x/track.txt");
        Path missing = dir.resolve("nope.gpx");
        List<BatchInput> inputs = BatchInput.expand(List.of(a, missing), null);
        assertEquals(
                List.of("track", "nope"),
                inputs.stream().map(BatchInput::outputBase).toList());
    }

    @Test
    void outputFolderInsideTheInputIsExcluded() throws IOException {
        Path in = dir.resolve("in");
        touch("in/a.gpx");
        touch("in/out/a.gpx");
        List<BatchInput> inputs = BatchInput.expand(List.of(in), in.resolve("out"));
        assertEquals(1, inputs.size());
        assertEquals("a", inputs.get(0).outputBase());
    }

    @Test
    void collidingNamesAreDisambiguatedByExtensionThenNumber() throws IOException {
        Path in = dir.resolve("in");
        touch("in/ride.gpx");
        touch("in/ride.fit");
        Path other = touch("other/ride.fit");
        Path upper = touch("other2/RIDE.GPX");
        List<BatchInput> inputs = BatchInput.expand(List.of(in, other, upper), null);
        assertEquals(
                List.of("ride", "ride-gpx", "ride-fit", "RIDE-GPX-2"),
                inputs.stream().map(BatchInput::outputBase).toList());
    }

    @Test
    void baseNameDropsOnlyTheLastExtension() {
        assertEquals("a.b", BatchInput.baseName(Path.of("x/a.b.gpx")));
        assertEquals(".hidden", BatchInput.baseName(Path.of(".hidden")));
        assertEquals("noext", BatchInput.baseName(Path.of("noext")));
    }

    @Test
    void trackFileNamesAreGpxAndFitCaseInsensitive() {
        assertTrue(BatchInput.isTrackFileName(Path.of("a.GpX")));
        assertTrue(BatchInput.isTrackFileName(Path.of("a.fit")));
        assertFalse(BatchInput.isTrackFileName(Path.of("a.fit.bak")));
        assertFalse(BatchInput.isTrackFileName(Path.of("/")));
    }

    @Test
    void outputBaseMustStayInsideTheOutputFolder() {
        Path f = Path.of("a.gpx");
        assertThrows(IllegalArgumentException.class, () -> new BatchInput(f, "../a"));
        assertThrows(IllegalArgumentException.class, () -> new BatchInput(f, "/a"));
        assertThrows(IllegalArgumentException.class, () -> new BatchInput(f, "a//b"));
        assertThrows(IllegalArgumentException.class, () -> new BatchInput(f, ""));
        assertThrows(IllegalArgumentException.class, () -> new BatchInput(f, "a\\b"));
        assertEquals("a/b", new BatchInput(f, "a/b").outputBase());
    }
}
