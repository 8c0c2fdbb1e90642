package io.github.glandais.gpx.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BatchRunnerTest {

    @TempDir
    Path dir;

    /** Upper-cases the input into {@code <name>.out}; its "points" are its line count. */
    private static final BatchOperation UPPER = (input, outputs) -> {
        String text = Files.readString(input, StandardCharsets.UTF_8);
        outputs.write(
                ".out", out -> out.write(text.toUpperCase(java.util.Locale.ROOT).getBytes(StandardCharsets.UTF_8)));
        return text.lines().count();
    };

    private Path file(String relative, String content) throws IOException {
        Path p = dir.resolve(relative);
        Files.createDirectories(p.getParent());
        Files.writeString(p, content);
        return p;
    }

    private static List<Path> allFiles(Path root) throws IOException {
        try (Stream<Path> s = Files.walk(root)) {
            return s.filter(Files::isRegularFile).sorted().toList();
        }
    }

    @Test
    void convertsEveryFileOfAFolderIntoNamedOutputs() throws Exception {
        file("in/a.gpx", "a\nb\n");
        file("in/sub/b.fit", "c\n");
        Path out = dir.resolve("out");
        BatchSummary s = new BatchRunner(2, BatchProgressListener.NONE).run(List.of(dir.resolve("in")), out, UPPER);
        assertEquals(2, s.filesTotal());
        assertEquals(2, s.filesOk());
        assertEquals(0, s.filesFailed());
        assertEquals(3, s.points());
        assertTrue(s.allOk());
        assertFalse(s.cancelled());
        assertEquals("A\nB\n", Files.readString(out.resolve("a.out")));
        assertEquals("C\n", Files.readString(out.resolve("sub/b.out")));
        assertEquals(List.of(out.resolve("a.out"), out.resolve("sub/b.out")), allFiles(out));
        assertEquals(List.of(out.resolve("a.out")), s.results().get(0).outputs());
        assertEquals(2, s.results().get(0).points());
    }

    @Test
    void failuresAreCollectedAndTheBatchGoesOn() throws Exception {
        Path good = file("in/1-good.gpx", "x\n");
        Path io = file("in/2-io.gpx", "x\n");
        Path npe = file("in/3-npe.gpx", "x\n");
        Path deep = file("in/4-deep.gpx", "x\n");
        Path half = file("in/5-half.gpx", "x\n");
        Path missing = dir.resolve("in/missing.gpx");
        BatchOperation op = (input, outputs) -> {
            String name = input.getFileName().toString();
            if (name.startsWith("2")) {
                throw new IOException("line 3, column 7: broken");
            }
            if (name.startsWith("3")) {
                throw new NullPointerException();
            }
            if (name.startsWith("4")) {
                return recurse(0);
            }
            if (name.startsWith("5")) {
                outputs.write(".out", out -> out.write('x'));
                outputs.write(".second", out -> {
                    out.write('y');
                    throw new IOException("disk full");
                });
            }
            return UPPER.process(input, outputs);
        };
        Path out = dir.resolve("out");
        List<Path> inputs = new ArrayList<>(List.of(dir.resolve("in")));
        inputs.add(missing);
        BatchSummary s = new BatchRunner(3, BatchProgressListener.NONE).run(inputs, out, op);
        assertEquals(6, s.filesTotal());
        assertEquals(1, s.filesOk());
        assertEquals(5, s.filesFailed());
        assertEquals(good, s.results().get(0).file());
        List<BatchFailure> f = s.failures();
        assertEquals(
                List.of(io, npe, deep, half, missing),
                f.stream().map(BatchFailure::file).toList());
        assertEquals("line 3, column 7: broken", f.get(0).message());
        assertEquals("IOException", f.get(0).errorType());
        assertEquals("NullPointerException", f.get(1).message());
        assertEquals("StackOverflowError", f.get(2).errorType());
        assertEquals("disk full", f.get(3).message());
        assertEquals("NoSuchFileException", f.get(4).errorType());
        assertEquals("no such file", f.get(4).message());
        // the half-written file left nothing behind: neither its first output nor a temporary file
        assertEquals(List.of(out.resolve("1-good.out")), allFiles(out));
    }

    private static long recurse(long depth) {
        return recurse(depth + 1) + 1;
    }

    @Test
    void progressIsReportedSeriallyForEveryFile() throws Exception {
        for (int i = 0; i < 12; i++) {
            file("in/f" + i + ".gpx", i % 4 == 0 ? "bad" : "ok\n");
        }
        BatchOperation op = (input, outputs) -> {
            if (Files.readString(input).equals("bad")) {
                throw new IOException("bad file");
            }
            return UPPER.process(input, outputs);
        };
        List<BatchProgress> events = new ArrayList<>();
        AtomicInteger inside = new AtomicInteger();
        AtomicInteger overlaps = new AtomicInteger();
        BatchProgressListener listener = p -> {
            if (inside.incrementAndGet() > 1) {
                overlaps.incrementAndGet();
            }
            events.add(p);
            inside.decrementAndGet();
            if (p.filesDone() == 5) {
                throw new IllegalStateException("a faulty listener is ignored");
            }
        };
        BatchSummary s = new BatchRunner(4, listener).run(List.of(dir.resolve("in")), dir.resolve("out"), op);
        assertEquals(0, overlaps.get());
        assertEquals(9, s.filesOk());
        assertEquals(3, s.filesFailed());
        assertEquals(24, events.size());
        assertEquals(
                12,
                events.stream()
                        .filter(e -> e.stage() == BatchProgress.Stage.STARTED)
                        .count());
        assertEquals(
                3,
                events.stream()
                        .filter(e -> e.stage() == BatchProgress.Stage.FAILED)
                        .count());
        int previous = 0;
        for (BatchProgress e : events) {
            assertEquals(12, e.filesTotal());
            assertTrue(e.filesDone() >= previous);
            previous = e.filesDone();
            if (e.stage() == BatchProgress.Stage.FAILED) {
                assertEquals("bad file", e.failure().message());
            }
        }
        BatchProgress last = events.get(events.size() - 1);
        assertEquals(12, last.filesDone());
        assertEquals(3, last.filesFailed());
        assertTrue(last.estimatedRemaining().isPresent());
        assertEquals(0, last.estimatedRemaining().get().toNanos());
    }

    @Test
    void atMostTheGivenNumberOfFilesRunAtOnce() throws Exception {
        for (int i = 0; i < 10; i++) {
            file("in/f" + i + ".gpx", "x\n");
        }
        AtomicInteger running = new AtomicInteger();
        AtomicInteger max = new AtomicInteger();
        BatchOperation op = (input, outputs) -> {
            max.accumulateAndGet(running.incrementAndGet(), Math::max);
            try {
                Thread.sleep(20);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            running.decrementAndGet();
            return UPPER.process(input, outputs);
        };
        BatchSummary s =
                new BatchRunner(2, BatchProgressListener.NONE).run(List.of(dir.resolve("in")), dir.resolve("out"), op);
        assertEquals(10, s.filesOk());
        assertTrue(max.get() <= 2, "max concurrency " + max.get());
    }

    @Test
    void defaultsToOneThreadPerProcessor() {
        assertEquals(Runtime.getRuntime().availableProcessors(), new BatchRunner().getThreads());
        assertThrows(IllegalArgumentException.class, () -> new BatchRunner(0, BatchProgressListener.NONE));
    }

    @Test
    void emptyBatchEndsAtOnce() throws Exception {
        Files.createDirectories(dir.resolve("empty"));
        BatchSummary s = new BatchRunner().run(List.of(dir.resolve("empty")), dir.resolve("out"), UPPER);
        assertEquals(0, s.filesTotal());
        assertTrue(s.allOk());
        assertTrue(Files.isDirectory(dir.resolve("out")));
    }

    @Test
    void existingOutputsAreReplaced() throws Exception {
        file("in/a.gpx", "new\n");
        file("out/a.out", "OLD CONTENT THAT IS LONGER\n");
        new BatchRunner().run(List.of(dir.resolve("in")), dir.resolve("out"), UPPER);
        assertEquals("NEW\n", Files.readString(dir.resolve("out/a.out")));
    }

    @Test
    void misuseOfOutputsIsAFailureOfThatFile() throws Exception {
        file("in/a.gpx", "x\n");
        file("in/b.gpx", "x\n");
        BatchOperation op = (input, outputs) -> {
            if (input.getFileName().toString().equals("a.gpx")) {
                outputs.write("/../escape", out -> out.write(1));
            } else {
                outputs.write(".x", out -> out.write(1));
                outputs.write(".x", out -> out.write(2));
            }
            return 0;
        };
        BatchSummary s = new BatchRunner().run(List.of(dir.resolve("in")), dir.resolve("out"), op);
        assertEquals(2, s.filesFailed());
        assertEquals("IllegalArgumentException", s.failures().get(0).errorType());
        assertEquals("IllegalArgumentException", s.failures().get(1).errorType());
        assertEquals(List.of(), allFiles(dir.resolve("out")));
        assertFalse(Files.exists(dir.resolve("escape")));
    }

    @Test
    void negativePointCountIsAFailure() throws Exception {
        file("in/a.gpx", "x\n");
        BatchSummary s = new BatchRunner().run(List.of(dir.resolve("in")), dir.resolve("out"), (i, o) -> -1);
        assertEquals(1, s.filesFailed());
        assertTrue(s.failures().get(0).message().contains("negative"));
    }

    @Test
    void outputsTellTheirBaseName() throws Exception {
        file("in/sub/ride.gpx", "x\n");
        List<String> names = new ArrayList<>();
        new BatchRunner().run(List.of(dir.resolve("in")), dir.resolve("out"), (input, outputs) -> {
            synchronized (names) {
                names.add(outputs.baseName());
            }
            return 0;
        });
        assertEquals(List.of("ride"), names);
    }
}
