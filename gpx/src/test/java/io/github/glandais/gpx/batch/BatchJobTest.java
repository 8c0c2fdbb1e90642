package io.github.glandais.gpx.batch;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BatchJobTest {

    private static final int CHUNKS = 40;
    private static final int CHUNK = 4096;

    @TempDir
    Path dir;

    /** The expected content of a file's output: CHUNKS chunks of one byte derived from the name. */
    private static byte[] expected(Path input) {
        byte[] b = new byte[CHUNKS * CHUNK];
        java.util.Arrays.fill(
                b, (byte) ('a' + Math.floorMod(input.getFileName().toString().hashCode(), 26)));
        return b;
    }

    /** Writes its output slowly, chunk by chunk, so that a cancellation lands in the middle. */
    private static final BatchOperation SLOW = (input, outputs) -> {
        byte[] all = expected(input);
        outputs.write(".out", out -> {
            for (int c = 0; c < CHUNKS; c++) {
                out.write(all, c * CHUNK, CHUNK);
                out.flush();
                try {
                    Thread.sleep(1);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new java.io.InterruptedIOException("interrupted");
                }
            }
        });
        outputs.write(".done", out -> out.write('1'));
        return CHUNKS;
    };

    private void inputs(int n) throws IOException {
        Files.createDirectories(dir.resolve("in"));
        for (int i = 0; i < n; i++) {
            Files.writeString(dir.resolve("in/f" + i + ".gpx"), "x");
        }
    }

    private static List<Path> allFiles(Path root) throws IOException {
        try (Stream<Path> s = Files.walk(root)) {
            return s.filter(Files::isRegularFile).sorted().toList();
        }
    }

    /** Every file in out is a complete output of a succeeded input, and nothing else is there. */
    private void assertOnlyCompleteOutputs(BatchSummary s, Path out) throws IOException {
        List<Path> files = allFiles(out);
        assertEquals(2 * s.filesOk(), files.size(), "files: " + files);
        for (BatchFileResult r : s.results()) {
            assertEquals(2, r.outputs().size());
            assertArrayEquals(expected(r.file()), Files.readAllBytes(r.outputs().get(0)));
            assertEquals("1", Files.readString(r.outputs().get(1)));
        }
        for (Path f : files) {
            assertFalse(f.getFileName().toString().endsWith(".part"), "temporary file left: " + f);
        }
    }

    @Test
    void cancellingMidRunLeavesOnlyCompleteOutputs() throws Exception {
        inputs(30);
        Path out = dir.resolve("out");
        AtomicReference<BatchJob> job = new AtomicReference<>();
        CountDownLatch threeDone = new CountDownLatch(3);
        BatchProgressListener listener = p -> {
            if (p.stage() == BatchProgress.Stage.SUCCEEDED) {
                threeDone.countDown();
            }
        };
        job.set(new BatchRunner(3, listener).submit(List.of(dir.resolve("in")), out, SLOW));
        assertTrue(threeDone.await(60, TimeUnit.SECONDS));
        job.get().cancel();
        job.get().cancel(); // idempotent
        BatchSummary s = job.get().await();
        assertTrue(job.get().isDone());
        assertTrue(job.get().isCancelled());
        assertTrue(s.cancelled());
        assertTrue(s.filesOk() >= 3);
        assertTrue(s.filesNotRun() > 0, s.toString());
        assertEquals(0, s.filesFailed(), "a cancelled file is not a failure: " + s.failures());
        assertEquals(30, s.filesTotal());
        assertOnlyCompleteOutputs(s, out);
    }

    @Test
    void interruptingTheCallerCancelsTheBatchAndCleansUp() throws Exception {
        inputs(30);
        Path out = dir.resolve("out");
        CountDownLatch started = new CountDownLatch(2);
        BatchProgressListener listener = p -> {
            if (p.stage() == BatchProgress.Stage.STARTED) {
                started.countDown();
            }
        };
        AtomicReference<Throwable> thrown = new AtomicReference<>();
        Thread caller = new Thread(() -> {
            try {
                new BatchRunner(2, listener).run(List.of(dir.resolve("in")), out, SLOW);
            } catch (Throwable t) {
                thrown.set(t);
            }
        });
        caller.start();
        assertTrue(started.await(60, TimeUnit.SECONDS));
        caller.interrupt();
        caller.join(60_000);
        assertFalse(caller.isAlive());
        assertTrue(thrown.get() instanceof InterruptedException, String.valueOf(thrown.get()));
        List<Path> files = allFiles(out);
        for (Path f : files) {
            assertFalse(f.getFileName().toString().endsWith(".part"), "temporary file left: " + f);
            if (f.getFileName().toString().endsWith(".out")) {
                Path input =
                        dir.resolve("in").resolve(f.getFileName().toString().replace(".out", ".gpx"));
                assertArrayEquals(expected(input), Files.readAllBytes(f));
            }
        }
        assertTrue(files.size() < 60);
    }

    @Test
    void writesAfterCancellationAreRefused() throws Exception {
        inputs(1);
        CountDownLatch inside = new CountDownLatch(1);
        CountDownLatch cancelled = new CountDownLatch(1);
        AtomicReference<Throwable> seen = new AtomicReference<>();
        BatchOperation op = (input, outputs) -> {
            inside.countDown();
            try {
                cancelled.await();
            } catch (InterruptedException e) {
                // expected: the cancellation interrupts the worker
            }
            try {
                outputs.write(".out", o -> o.write(1));
            } catch (RuntimeException e) {
                seen.set(e);
                throw e;
            }
            return 1;
        };
        BatchJob job = new BatchRunner().submit(List.of(dir.resolve("in")), dir.resolve("out"), op);
        assertTrue(inside.await(60, TimeUnit.SECONDS));
        job.cancel();
        cancelled.countDown();
        BatchSummary s = job.await();
        assertEquals(1, s.filesNotRun());
        assertTrue(seen.get() instanceof java.util.concurrent.CancellationException);
        assertEquals(List.of(), allFiles(dir.resolve("out")));
    }

    @Test
    void aVirtualMachineErrorStopsTheBatchAndReachesTheCaller() throws Exception {
        inputs(5);
        BatchOperation op = (input, outputs) -> {
            throw new OutOfMemoryError("simulated");
        };
        BatchJob job = new BatchRunner(1, BatchProgressListener.NONE)
                .submit(List.of(dir.resolve("in")), dir.resolve("out"), op);
        OutOfMemoryError e = assertThrows(OutOfMemoryError.class, job::await);
        assertEquals("simulated", e.getMessage());
        assertTrue(job.isCancelled());
    }
}
