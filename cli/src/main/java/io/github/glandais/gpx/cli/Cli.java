package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.batch.BatchFailure;
import java.nio.file.Path;

/** Small helpers shared by the commands. */
final class Cli {

    private Cli() {}

    /**
     * A one-line, user-facing description of a failure: the message, never a stack trace.
     *
     * @param e the failure
     * @return the text to print after the file name
     */
    static String message(Throwable e) {
        return BatchFailure.describe(e);
    }

    /**
     * @param file the file the failure is about
     * @param e the failure
     * @return {@code "file: message"}, the file named once even when the message starts with it
     */
    static String failure(Path file, Throwable e) {
        return BatchFailure.of(file, e).toString();
    }
}
