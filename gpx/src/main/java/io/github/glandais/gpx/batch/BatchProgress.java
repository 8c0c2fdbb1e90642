package io.github.glandais.gpx.batch;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Objects;

/**
 * One progress event of a batch.
 *
 * @param stage whether {@code file} was just started, finished or failed
 * @param file the file concerned
 * @param filesDone files finished so far (succeeded or failed), this one included for {@link
 *     Stage#SUCCEEDED} and {@link Stage#FAILED}
 * @param filesFailed files failed so far
 * @param filesTotal files in the batch
 * @param elapsed time since the batch started
 * @param failure the failure when {@code stage} is {@link Stage#FAILED}, else {@code null}
 */
public record BatchProgress(
        Stage stage,
        Path file,
        int filesDone,
        int filesFailed,
        int filesTotal,
        Duration elapsed,
        BatchFailure failure) {

    /** What happened to the file. */
    public enum Stage {
        /** A worker started on the file. */
        STARTED,
        /** The file was processed and its outputs committed. */
        SUCCEEDED,
        /** The file failed; see {@link BatchProgress#failure()}. */
        FAILED
    }

    /** Validates the record. */
    public BatchProgress {
        Objects.requireNonNull(stage, "stage");
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(elapsed, "elapsed");
        if (filesDone < 0 || filesFailed < 0 || filesFailed > filesDone || filesDone > filesTotal) {
            throw new IllegalArgumentException(
                    "inconsistent counts: done " + filesDone + ", failed " + filesFailed + ", total " + filesTotal);
        }
        if ((stage == Stage.FAILED) != (failure != null)) {
            throw new IllegalArgumentException("a failure is given exactly for the FAILED stage");
        }
    }

    /**
     * A linear estimate of the remaining time: elapsed time per finished file times the files left.
     *
     * @return the estimate, empty before the first file finished
     */
    public java.util.Optional<Duration> estimatedRemaining() {
        if (filesDone == 0) {
            return java.util.Optional.empty();
        }
        long nanosPerFile = elapsed.toNanos() / filesDone;
        return java.util.Optional.of(Duration.ofNanos(nanosPerFile * (filesTotal - filesDone)));
    }
}
