package io.github.glandais.gpx.batch;

import io.github.glandais.gpx.util.AtomicFiles;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A running batch, started by {@link BatchRunner#submit}: wait for it with {@link #await()}, stop it
 * with {@link #cancel()}.
 *
 * <p>Cancelling stops the files not yet started, interrupts the running ones and discards their
 * outputs; files already committed stay, complete. Once {@link #await()} returns, no temporary file of
 * the batch is left in the output folder.
 */
public final class BatchJob {

    private static final AtomicInteger POOL_NUMBER = new AtomicInteger();

    private final List<BatchInput> inputs;
    private final Path outputDir;
    private final BatchOperation operation;
    private final BatchProgressListener listener;
    private final ThreadPoolExecutor executor;
    private final AtomicBoolean cancelled = new AtomicBoolean();
    private final long startNanos;
    private volatile long endNanos;
    private final BatchFileResult[] results;
    private final BatchFailure[] failures;
    private final Object progressLock = new Object();
    private int filesDone;
    private int filesFailed;
    private volatile Error fatal;
    private final Set<Path> swept = ConcurrentHashMap.newKeySet();

    private BatchJob(
            List<BatchInput> inputs,
            Path outputDir,
            BatchOperation operation,
            int threads,
            BatchProgressListener listener) {
        this.inputs = inputs;
        this.outputDir = outputDir;
        this.operation = operation;
        this.listener = listener;
        this.results = new BatchFileResult[inputs.size()];
        this.failures = new BatchFailure[inputs.size()];
        int poolSize = Math.max(1, Math.min(threads, inputs.size()));
        String prefix = "gpx2web-batch-" + POOL_NUMBER.incrementAndGet() + "-";
        AtomicInteger threadNumber = new AtomicInteger();
        ThreadFactory factory = r -> {
            Thread t = new Thread(r, prefix + threadNumber.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
        this.startNanos = System.nanoTime();
        this.executor =
                new ThreadPoolExecutor(
                        poolSize, poolSize, 0, TimeUnit.MILLISECONDS, new LinkedBlockingQueue<>(), factory) {
                    @Override
                    protected void terminated() {
                        endNanos = System.nanoTime();
                    }
                };
    }

    static BatchJob start(
            List<BatchInput> inputs,
            Path outputDir,
            BatchOperation operation,
            int threads,
            BatchProgressListener listener)
            throws IOException {
        Files.createDirectories(outputDir);
        BatchJob job = new BatchJob(inputs, outputDir, operation, threads, listener);
        for (int i = 0; i < inputs.size(); i++) {
            int index = i;
            try {
                job.executor.execute(() -> job.process(index));
            } catch (RejectedExecutionException e) {
                // cancelled while submitting (by a listener or a fatal error): the rest is not run
                break;
            }
        }
        job.executor.shutdown();
        return job;
    }

    /**
     * Cancels the batch: files not started are skipped, running files are interrupted and their
     * outputs discarded. Returns at once; {@link #await()} waits for the running files to wind down.
     * Calling it again, or after the batch ended, does nothing.
     */
    public void cancel() {
        if (cancelled.compareAndSet(false, true)) {
            executor.shutdownNow();
        }
    }

    /** @return whether {@link #cancel()} was called */
    public boolean isCancelled() {
        return cancelled.get();
    }

    /** @return whether every file has been processed, failed or skipped */
    public boolean isDone() {
        return executor.isTerminated();
    }

    /**
     * Waits for the end of the batch.
     *
     * @return the summary
     * @throws InterruptedException when the waiting thread is interrupted (the batch goes on; {@link
     *     BatchRunner#run} cancels it in that case)
     * @throws Error a virtual machine error (such as {@link OutOfMemoryError}) raised by a file, which
     *     cancelled the batch; a {@link StackOverflowError} is only that file's failure
     */
    public BatchSummary await() throws InterruptedException {
        while (!executor.awaitTermination(1, TimeUnit.DAYS)) {
            // keep waiting
        }
        return summary();
    }

    /**
     * Waits for the end of the batch, ignoring interruption (the interrupt flag is restored).
     *
     * @return the summary
     */
    public BatchSummary awaitUninterruptibly() {
        boolean interrupted = false;
        try {
            while (true) {
                try {
                    return await();
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
        } finally {
            if (interrupted) {
                Thread.currentThread().interrupt();
            }
        }
    }

    private BatchSummary summary() {
        Error error = fatal;
        if (error != null) {
            throw error;
        }
        List<BatchFileResult> ok = new ArrayList<>();
        List<BatchFailure> failed = new ArrayList<>();
        long points = 0;
        for (int i = 0; i < results.length; i++) {
            if (results[i] != null) {
                ok.add(results[i]);
                points += results[i].points();
            } else if (failures[i] != null) {
                failed.add(failures[i]);
            }
        }
        int total = inputs.size();
        return new BatchSummary(
                total,
                ok.size(),
                failed.size(),
                total - ok.size() - failed.size(),
                points,
                Duration.ofNanos(endNanos - startNanos),
                cancelled.get(),
                ok,
                failed);
    }

    private void process(int index) {
        BatchInput input = inputs.get(index);
        if (cancelled.get()) {
            return;
        }
        long t0 = System.nanoTime();
        progress(BatchProgress.Stage.STARTED, input.file(), null);
        Outputs outputs = new Outputs(input);
        try {
            long points = operation.process(input.file(), outputs);
            if (points < 0) {
                throw new IllegalStateException("the operation returned a negative point count: " + points);
            }
            if (cancelled.get()) {
                return;
            }
            List<Path> written = outputs.commit();
            results[index] = new BatchFileResult(
                    input.file(), written, points, Duration.ofNanos(System.nanoTime() - t0), outputs.warnings());
            progress(BatchProgress.Stage.SUCCEEDED, input.file(), null);
        } catch (VirtualMachineError e) {
            if (e instanceof StackOverflowError) {
                fail(index, input, e);
            } else {
                fatal = e;
                cancel();
            }
        } catch (Exception | LinkageError | AssertionError e) {
            fail(index, input, e);
        } finally {
            outputs.discard();
        }
    }

    private void fail(int index, BatchInput input, Throwable error) {
        if (cancelled.get()) {
            // interrupted by the cancellation: the file was not run, it did not fail
            return;
        }
        BatchFailure failure = BatchFailure.of(input.file(), error);
        failures[index] = failure;
        progress(BatchProgress.Stage.FAILED, input.file(), failure);
    }

    private void progress(BatchProgress.Stage stage, Path file, BatchFailure failure) {
        synchronized (progressLock) {
            if (stage != BatchProgress.Stage.STARTED) {
                filesDone++;
            }
            if (stage == BatchProgress.Stage.FAILED) {
                filesFailed++;
            }
            BatchProgress p = new BatchProgress(
                    stage,
                    file,
                    filesDone,
                    filesFailed,
                    inputs.size(),
                    Duration.ofNanos(System.nanoTime() - startNanos),
                    failure);
            try {
                listener.onProgress(p);
            } catch (RuntimeException ignored) {
                // a faulty listener must not fail the file
            }
        }
    }

    /**
     * Deletes the stale temporary files of a folder the first time this batch writes into it (see
     * {@link AtomicFiles#removeStaleTemporaries}).
     */
    private void sweep(Path dir) throws IOException {
        if (swept.add(dir)) {
            AtomicFiles.removeStaleTemporaries(dir);
        }
    }

    /** The outputs of one file: temporary files, moved into place together by {@link #commit()}. */
    private final class Outputs implements BatchOutputs {
        private final BatchInput input;
        private final AtomicFiles.Group group = AtomicFiles.group();
        private final List<Path> written = new ArrayList<>();
        private final List<String> warnings = java.util.Collections.synchronizedList(new ArrayList<>());

        Outputs(BatchInput input) {
            this.input = input;
        }

        @Override
        public String baseName() {
            String base = input.outputBase();
            return base.substring(base.lastIndexOf('/') + 1);
        }

        @Override
        public Path write(String suffix, StreamWriter writer) throws IOException {
            Objects.requireNonNull(writer, "writer");
            if (suffix == null || suffix.isEmpty() || suffix.indexOf('/') >= 0 || suffix.indexOf('\\') >= 0) {
                throw new IllegalArgumentException("suffix must be a non-empty file name end, got '" + suffix + "'");
            }
            checkNotCancelled();
            Path target = outputDir.resolve(input.outputBase() + suffix);
            if (group.targets().contains(target.toAbsolutePath().normalize())) {
                throw new IllegalArgumentException("output " + target + " written twice for " + input.file());
            }
            Path dir = target.toAbsolutePath().normalize().getParent();
            Files.createDirectories(dir);
            sweep(dir);
            group.add(target, writer::writeTo);
            written.add(target);
            checkNotCancelled();
            return target;
        }

        @Override
        public void warn(String message) {
            warnings.add(Objects.requireNonNull(message, "message"));
        }

        List<String> warnings() {
            return List.copyOf(warnings);
        }

        private void checkNotCancelled() {
            if (cancelled.get()) {
                throw new CancellationException("batch cancelled");
            }
        }

        List<Path> commit() throws IOException {
            group.commit();
            List<Path> committed = List.copyOf(written);
            written.clear();
            return committed;
        }

        void discard() {
            written.clear();
            group.close();
        }
    }
}
