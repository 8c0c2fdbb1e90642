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
     * The failure of a file, with a one-line message: the error's message for an {@link
     * java.io.IOException} or an {@link IllegalArgumentException} (malformed input, with its
     * location), "no such file" and "permission denied" for those file-system errors (whose message
     * is only the path), the class name followed by the message for any other exception. An {@link
     * java.io.UncheckedIOException} is reported by its own message when it has one, else as its
     * cause.
     *
     * @param file the input
     * @param error the failure
     * @return the failure
     */
    public static BatchFailure of(Path file, Throwable error) {
        Throwable t = cause(error);
        String message = describe(error);
        // readers name their source first ("file: line 3, column 7: …"): do not say it twice
        for (String prefix : new String[] {file + ": ", file.toAbsolutePath() + ": ", file.getFileName() + ": "}) {
            if (message.startsWith(prefix) && message.length() > prefix.length()) {
                message = message.substring(prefix.length());
                break;
            }
        }
        return new BatchFailure(file, message, t.getClass().getSimpleName());
    }

    /**
     * The one-line, user-facing text of a failure, never a stack trace (the rules of {@link #of}).
     *
     * @param error the failure
     * @return its description
     */
    public static String describe(Throwable error) {
        Throwable t = cause(error);
        if (t != error
                && error.getMessage() != null
                && !error.getMessage().isBlank()
                && !error.getMessage().equals(t.toString())) {
            // an UncheckedIOException with its own message (e.g. naming the tile and URL that failed)
            return error.getMessage();
        }
        if (t instanceof java.nio.file.NoSuchFileException) {
            return "no such file";
        }
        if (t instanceof java.nio.file.AccessDeniedException) {
            return "permission denied";
        }
        String message = t.getMessage();
        if (message == null || message.isBlank()) {
            return t.getClass().getSimpleName();
        }
        if (!(t instanceof java.io.IOException) && !(t instanceof IllegalArgumentException)) {
            return t.getClass().getSimpleName() + ": " + message;
        }
        return message;
    }

    private static Throwable cause(Throwable error) {
        return error instanceof java.io.UncheckedIOException && error.getCause() != null ? error.getCause() : error;
    }

    @Override
    public String toString() {
        return file + ": " + message;
    }
}
