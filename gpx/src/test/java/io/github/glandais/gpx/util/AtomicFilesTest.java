package io.github.glandais.gpx.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFilesTest {

    @TempDir
    Path dir;

    private List<String> names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    private static AtomicFiles.Body text(String s) {
        return out -> out.write(s.getBytes(StandardCharsets.UTF_8));
    }

    @Test
    void temporaryFilesAreNamedAsTheDocsSay() {
        Path tmp = AtomicFiles.temporaryFor(dir.resolve("ride.gpx"));
        String name = tmp.getFileName().toString();
        long pid = ProcessHandle.current().pid();
        assertTrue(name.matches("\\.ride\\.gpx\\." + pid + "-[0-9a-f]{16}\\.part"), name);
        assertTrue(AtomicFiles.isTemporaryName(name));
        assertFalse(AtomicFiles.isTemporaryName("ride.gpx"));
        assertFalse(AtomicFiles.isTemporaryName(".ride.gpx.part"));
        assertFalse(AtomicFiles.isTemporaryName(".ride.gpx.0f3a9c2e11d07b5a.tmp"));
    }

    @Test
    void aGroupAppearsWholeOnCommit() throws IOException {
        try (AtomicFiles.Group g = AtomicFiles.group()) {
            g.add(dir.resolve("a.gpx"), text("a"));
            g.add(dir.resolve("a.fit"), text("b"));
            // nothing visible before the commit, only hidden temporary files
            assertEquals(2, names().size());
            assertTrue(names().stream().allMatch(AtomicFiles::isTemporaryName), names().toString());
            assertEquals(
                    List.of(
                            dir.resolve("a.gpx").toAbsolutePath(),
                            dir.resolve("a.fit").toAbsolutePath()),
                    g.commit());
        }
        assertEquals(List.of("a.fit", "a.gpx"), names());
        assertEquals("a", Files.readString(dir.resolve("a.gpx")));
    }

    @Test
    void aFailedOutputLeavesNothingOfItsGroup() throws IOException {
        Files.writeString(dir.resolve("old.gpx"), "old");
        IOException e = assertThrows(IOException.class, () -> {
            try (AtomicFiles.Group g = AtomicFiles.group()) {
                g.add(dir.resolve("old.gpx"), text("new"));
                g.add(dir.resolve("b.fit"), out -> {
                    out.write(1);
                    throw new IOException("No space left on device");
                });
                g.commit();
            }
        });
        assertEquals("No space left on device", e.getMessage());
        // the earlier output of the group is discarded, the old file is untouched
        assertEquals(List.of("old.gpx"), names());
        assertEquals("old", Files.readString(dir.resolve("old.gpx")));
    }

    @Test
    void aFailedMoveRemovesTheOutputsAlreadyMoved() throws IOException {
        // the second target is a non-empty folder: the move over it fails
        Files.createDirectories(dir.resolve("b.fit/inside"));
        assertThrows(IOException.class, () -> {
            try (AtomicFiles.Group g = AtomicFiles.group()) {
                g.add(dir.resolve("a.gpx"), text("a"));
                g.add(dir.resolve("b.fit"), text("b"));
                g.commit();
            }
        });
        assertEquals(List.of("b.fit"), names());
    }

    @Test
    void aTargetTwiceInAGroupIsMisuse() throws IOException {
        try (AtomicFiles.Group g = AtomicFiles.group()) {
            g.add(dir.resolve("a.gpx"), text("a"));
            assertThrows(IllegalArgumentException.class, () -> g.add(dir.resolve("a.gpx"), text("b")));
        }
        assertEquals(List.of(), names());
    }

    @Test
    void staleTemporariesOfDeadProcessesAreRemovedOthersKept() throws Exception {
        // a process that has ended: its pid names a stale file
        Process p = new ProcessBuilder(
                        Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-version")
                .redirectErrorStream(true)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .start();
        long dead = p.pid();
        p.waitFor();
        String stale = ".ride.gpx." + dead + "-0123456789abcdef.part";
        String ours =
                AtomicFiles.temporaryFor(dir.resolve("live.gpx")).getFileName().toString();
        String notOurs = ".notes.txt.part";
        String other = ".ride.gpx.0123456789abcdef.tmp";
        for (String n : List.of(stale, ours, notOurs, other, "ride.gpx")) {
            Files.writeString(dir.resolve(n), "x");
        }
        assertEquals(1, AtomicFiles.removeStaleTemporaries(dir));
        assertEquals(List.of(ours, notOurs, other, "ride.gpx").stream().sorted().toList(), names());
        assertEquals(0, AtomicFiles.removeStaleTemporaries(dir.resolve("missing")));
    }

    @Test
    void writeReplacesAtomically() throws IOException {
        AtomicFiles.write(dir.resolve("sub/x.json"), "1".getBytes(StandardCharsets.UTF_8));
        AtomicFiles.write(dir.resolve("sub/x.json"), "2".getBytes(StandardCharsets.UTF_8));
        assertEquals("2", Files.readString(dir.resolve("sub/x.json")));
        try (Stream<Path> s = Files.list(dir.resolve("sub"))) {
            assertEquals(1, s.count());
        }
    }

    /** The child of {@link #aKilledWriterLeavesOnlyWhatTheNextRunRemoves}: writes slowly, forever. */
    public static void main(String[] args) throws IOException {
        Path target = Path.of(args[0]);
        while (true) {
            AtomicFiles.write(target, out -> {
                for (int i = 0; i < 1_000; i++) {
                    out.write(new byte[1024]);
                    out.flush();
                    try {
                        Thread.sleep(5);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                        throw new IOException(e);
                    }
                }
            });
        }
    }

    @Test
    void aKilledWriterLeavesOnlyWhatTheNextRunRemoves() throws Exception {
        Process child = new ProcessBuilder(
                        Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                        "-Xmx64m",
                        "-cp",
                        System.getProperty("java.class.path"),
                        AtomicFilesTest.class.getName(),
                        dir.resolve("ride.gpx").toString())
                .redirectErrorStream(true)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .start();
        try {
            long deadline = System.nanoTime() + 30_000_000_000L;
            while (names().stream().noneMatch(AtomicFiles::isTemporaryName)) {
                assertTrue(child.isAlive() && System.nanoTime() < deadline, "the child never started writing");
                Thread.sleep(20);
            }
        } finally {
            child.destroyForcibly(); // SIGKILL: no cleanup runs
            child.waitFor();
        }
        assertTrue(names().stream().anyMatch(AtomicFiles::isTemporaryName), names().toString());
        AtomicFiles.removeStaleTemporaries(dir);
        assertTrue(names().stream().noneMatch(n -> n.endsWith(".part")), names().toString());
    }
}
