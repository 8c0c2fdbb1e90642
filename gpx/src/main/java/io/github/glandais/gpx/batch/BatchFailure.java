package io.github.glandais.gpx.batch;

import java.nio.file.Path;
import java.util.Objects;

/**
 * A file the batch could not process.
 *
 * @param file the input file
 * @param message what went wrong, as the reader or writer said it (with line/column or record
 *     position for malformed input); never {@code null} or blank
 * @param errorType the simple class name of the exception, e.g. {@code "GPXParseException"}
 */
public record BatchFailure(Path file, String message, String errorType) {

    /** Validates the record. */
    public BatchFailure {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(errorType, "errorType");
        if (message == null || message.isBlank()) {
            throw new IllegalArgumentException("message must not be blank");
        }
    }

    /**
     * @param file the input
     * @param error the failure
     * @return the failure with the error's message (its class name when it has none; "no such file"
     *     and "access denied" for those file-system errors, whose message is only the path)
     */
    static BatchFailure of(Path file, Throwable error) {
        String message = error.getMessage();
        if (error instanceof java.nio.file.NoSuchFileException) {
            message = "no such file";
        } else if (error instanceof java.nio.file.AccessDeniedException) {
            message = "access denied";
        } else if (message == null || message.isBlank()) {
            message = error.getClass().getName();
        }
        return new BatchFailure(file, message, error.getClass().getSimpleName());
    }

    @Override
    public String toString() {
        return file + ": " + message;
    }
}
