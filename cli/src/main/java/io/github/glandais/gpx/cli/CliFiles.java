package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.batch.BatchFailure;
import io.github.glandais.gpx.batch.BatchFileResult;
import io.github.glandais.gpx.batch.BatchInput;
import io.github.glandais.gpx.batch.BatchOperation;
import io.github.glandais.gpx.batch.BatchProgress;
import io.github.glandais.gpx.batch.BatchProgressListener;
import io.github.glandais.gpx.batch.BatchRunner;
import io.github.glandais.gpx.batch.BatchSummary;
import io.github.glandais.gpx.util.AtomicFiles;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * What every command taking files shares: folders expanded recursively (for {@code .gpx} and {@code
 * .fit}), a progress bar on stderr ({@link ProgressBar}) when there is more than one file, per-file
 * errors printed as {@code gpx2web COMMAND: FILE: MESSAGE} without stopping, and the exit code (0
 * when every file succeeded, 1 otherwise).
 *
 * <p>Two shapes: {@link #forEach} for commands that read files and print (info, climbs), in input
 * order on the calling thread; {@link #convert} for commands that turn inputs into outputs under a
 * folder (convert, simplify, fix-elevation, virtualize), on the {@link BatchRunner}'s thread pool
 * with atomic outputs named after the inputs.
 */
final class CliFiles {

    /** Exit code when every file succeeded. */
    static final int OK = 0;
    /** Exit code when at least one file failed. */
    static final int FAILED = 1;

    private CliFiles() {}

    /** What a reading command does with one file. */
    @FunctionalInterface
    interface FileAction {
        /**
         * @param file the file
         * @return the number of points read (for the summary line)
         * @throws IOException when the file is unreadable or malformed (reported, the loop goes on)
         */
        long apply(Path file) throws IOException;
    }

    /** What a command of the form {@code IN OUT} does with one file in folder mode. */
    @FunctionalInterface
    interface IntoAction {
        /**
         * @param file the input file
         * @param target the file to write (its folder exists)
         * @return the number of points read (for the summary line)
         * @throws IOException when the file is unreadable or malformed, or the output cannot be written
         */
        long apply(Path file, Path target) throws IOException;
    }

    /**
     * @param input the command's IN
     * @param output the command's OUT
     * @return whether the command works folder to folder: IN is a folder, or OUT an existing folder
     */
    static boolean isFolderMode(Path input, Path output) {
        return Files.isDirectory(input) || Files.isDirectory(output);
    }

    /**
     * A command of the form {@code IN OUT}: with a folder as IN, {@link #forEachInto} over its files;
     * with a file, the action once, its failure reported the same way ({@code command: IN: message}).
     *
     * @param input a file or a folder
     * @param output the file, or the folder, to write
     * @param extension the extension of the outputs in folder mode, e.g. {@code ".png"}
     * @param err where failures go
     * @param command the start of error lines
     * @param action what to do with each file
     * @return {@link #OK} or {@link #FAILED}
     */
    static int inOut(Path input, Path output, String extension, PrintWriter err, String command, IntoAction action) {
        if (isFolderMode(input, output)) {
            return forEachInto(input, output, extension, err, command, action);
        }
        try {
            removeStaleTemporaries(output);
            action.apply(input, output);
            return OK;
        } catch (Exception | Error e) {
            // any failure, even OutOfMemoryError or StackOverflowError: one line naming the file
            err.println(command + ": " + Cli.failure(input, e));
            err.flush();
            Cli.trace(err, e);
            return FAILED;
        }
    }

    /**
     * The folder mode of the commands {@code IN OUT}: every .gpx/.fit file under IN (or IN itself
     * when it is a file) gives {@code OUT/<sub-folder>/<name><extension>}, in order, with progress and
     * per-file errors as {@link #forEach}.
     *
     * @param input a file or folder
     * @param outputDir the output folder (created when missing)
     * @param extension the outputs' extension, e.g. {@code ".png"}
     * @param err the command's stderr
     * @param command the start of error lines
     * @param action what to do with each file
     * @return {@link #OK} or {@link #FAILED}
     */
    static int forEachInto(
            Path input, Path outputDir, String extension, PrintWriter err, String command, IntoAction action) {
        List<BatchInput> files;
        try {
            files = BatchInput.expand(List.of(input), outputDir);
        } catch (IOException e) {
            err.println(command + ": " + Cli.message(e));
            err.flush();
            return FAILED;
        }
        java.util.Map<Path, Path> targets = new java.util.HashMap<>();
        for (BatchInput in : files) {
            targets.put(in.file(), outputDir.resolve(in.outputBase() + extension));
        }
        Set<Path> swept = new HashSet<>();
        return forEach(files.stream().map(BatchInput::file).toList(), true, err, command, file -> {
            Path target = targets.get(file);
            Path dir = target.toAbsolutePath().getParent();
            Files.createDirectories(dir);
            if (swept.add(dir)) {
                AtomicFiles.removeStaleTemporaries(dir);
            }
            return action.apply(file, target);
        });
    }

    /**
     * Deletes the temporary files that killed runs left in the folder a file is about to be written
     * into ({@link AtomicFiles#removeStaleTemporaries}): the commands writing one file call it before
     * writing.
     *
     * @param target the file to be written
     * @throws IOException when the folder exists but cannot be listed, or a stale file cannot be
     *     deleted
     */
    static void removeStaleTemporaries(Path target) throws IOException {
        Path dir = target.toAbsolutePath().getParent();
        if (dir != null) {
            AtomicFiles.removeStaleTemporaries(dir);
        }
    }

    /**
     * The files of {@link BatchInput#expand} (folders walked, output names made unique, files under
     * {@code outputDir} skipped), each with the output name its outputs get.
     *
     * @param inputs files and folders
     * @param outputDir the output folder
     * @param err the command's stderr
     * @param command the start of error lines
     * @param action what to do with each file and its output base (relative to {@code outputDir},
     *     {@code '/'}-separated, without extension)
     * @return {@link #OK} or {@link #FAILED}
     */
    static int forEachInput(List<Path> inputs, Path outputDir, PrintWriter err, String command, InputAction action) {
        List<BatchInput> files;
        try {
            files = BatchInput.expand(inputs, outputDir);
        } catch (IOException e) {
            err.println(command + ": " + Cli.message(e));
            err.flush();
            return FAILED;
        }
        java.util.Map<Path, BatchInput> byFile = new java.util.HashMap<>();
        for (BatchInput in : files) {
            byFile.put(in.file(), in);
        }
        return forEach(
                files.stream().map(BatchInput::file).toList(),
                isMany(inputs),
                err,
                command,
                file -> action.apply(byFile.get(file)));
    }

    /** What a command writing several outputs per input does with one input. */
    @FunctionalInterface
    interface InputAction {
        /**
         * @param input the file and the name of its outputs
         * @return the number of points read (for the summary line)
         * @throws IOException when the file is unreadable or malformed, or an output cannot be written
         */
        long apply(BatchInput input) throws IOException;
    }

    /**
     * @param inputs the paths given on the command line
     * @return whether they are more than one file or include a folder (progress is shown then)
     */
    static boolean isMany(List<Path> inputs) {
        return inputs.size() > 1 || inputs.stream().anyMatch(Files::isDirectory);
    }

    /**
     * Files and folders to files (folders walked recursively for .gpx/.fit, sorted).
     *
     * @param inputs the paths given on the command line
     * @return the files
     * @throws IOException when a folder cannot be listed
     */
    static List<Path> expand(List<Path> inputs) throws IOException {
        return BatchInput.expand(inputs, null).stream().map(BatchInput::file).toList();
    }

    /**
     * Applies an action to each file in order, on the calling thread.
     *
     * @param inputs files and folders
     * @param err the command's stderr
     * @param command the start of error lines, e.g. {@code "gpx2web info"}
     * @param action what to do with each file
     * @return {@link #OK} or {@link #FAILED}
     */
    static int forEach(List<Path> inputs, PrintWriter err, String command, FileAction action) {
        List<Path> files;
        try {
            files = expand(inputs);
        } catch (IOException e) {
            err.println(command + ": " + Cli.message(e));
            err.flush();
            return FAILED;
        }
        return forEach(files, isMany(inputs), err, command, action);
    }

    private static int forEach(List<Path> files, boolean many, PrintWriter err, String command, FileAction action) {
        ProgressBar bar = ProgressBar.forStderr(err, command);
        BatchProgressListener listener = many ? bar : BatchProgressListener.NONE;
        long start = System.nanoTime();
        int done = 0;
        long points = 0;
        List<BatchFileResult> ok = new ArrayList<>();
        List<BatchFailure> failed = new ArrayList<>();
        for (Path file : files) {
            listener.onProgress(new BatchProgress(
                    BatchProgress.Stage.STARTED, file, done, failed.size(), files.size(), since(start), null));
            long t0 = System.nanoTime();
            try {
                long n = action.apply(file);
                done++;
                points += n;
                ok.add(new BatchFileResult(file, List.of(), n, since(t0)));
                listener.onProgress(new BatchProgress(
                        BatchProgress.Stage.SUCCEEDED, file, done, failed.size(), files.size(), since(start), null));
            } catch (Exception | Error e) {
                // any failure, even OutOfMemoryError or StackOverflowError: one line, the loop goes on
                done++;
                BatchFailure failure = BatchFailure.of(file, e);
                failed.add(failure);
                if (many) {
                    listener.onProgress(new BatchProgress(
                            BatchProgress.Stage.FAILED,
                            file,
                            done,
                            failed.size(),
                            files.size(),
                            since(start),
                            failure));
                } else {
                    err.println(command + ": " + file + ": " + failure.message());
                }
                err.flush();
                Cli.trace(err, e);
            }
        }
        if (many) {
            bar.finish(new BatchSummary(
                    files.size(), ok.size(), failed.size(), 0, points, since(start), false, ok, failed));
        }
        err.flush();
        return failed.isEmpty() ? OK : FAILED;
    }

    /**
     * Converts files into an output folder with the batch runner (one thread per core), outputs
     * named after their inputs (sub-folders of an input folder kept).
     *
     * @param inputs files and folders
     * @param outputDir the output folder
     * @param operation the conversion
     * @param err the command's stderr
     * @param command the start of error lines, e.g. {@code "gpx2web convert"}
     * @return {@link #OK} or {@link #FAILED}
     */
    static int convert(List<Path> inputs, Path outputDir, BatchOperation operation, PrintWriter err, String command) {
        return convert(inputs, outputDir, operation, Runtime.getRuntime().availableProcessors(), err, command);
    }

    /**
     * As {@link #convert(List, Path, BatchOperation, PrintWriter, String)} with a number of threads.
     *
     * @param inputs files and folders
     * @param outputDir the output folder
     * @param operation the conversion
     * @param threads the number of files converted at once, {@code >= 1}
     * @param err the command's stderr
     * @param command the start of error lines
     * @return {@link #OK} or {@link #FAILED}
     */
    static int convert(
            List<Path> inputs, Path outputDir, BatchOperation operation, int threads, PrintWriter err, String command) {
        boolean many = isMany(inputs);
        ProgressBar bar = ProgressBar.forStderr(err, command);
        BatchProgressListener listener = many
                ? bar
                : p -> {
                    if (p.stage() == BatchProgress.Stage.FAILED) {
                        err.println(
                                command + ": " + p.file() + ": " + p.failure().message());
                    }
                };
        try {
            BatchSummary summary = new BatchRunner(threads, listener).run(inputs, outputDir, perFile(operation, err));
            if (many) {
                bar.finish(summary);
            }
            err.flush();
            return summary.allOk() ? OK : FAILED;
        } catch (IOException e) {
            err.println(command + ": " + Cli.message(e));
            err.flush();
            return FAILED;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            err.println(command + ": interrupted");
            err.flush();
            return FAILED;
        }
    }

    /**
     * The batch runner stops a whole batch on a virtual machine error (its documented rule for
     * embedders); on the command line that file fails, in one line, and the others go on: such an
     * error becomes an {@link IOException} whose message is its one-line description. With {@code
     * --debug} every failure's stack trace is printed as it happens.
     */
    private static BatchOperation perFile(BatchOperation operation, PrintWriter err) {
        return (input, outputs) -> {
            try {
                return operation.process(input, outputs);
            } catch (VirtualMachineError e) {
                Cli.trace(err, e);
                throw new FileFailedException(Cli.message(e), e);
            } catch (Exception | Error e) {
                Cli.trace(err, e);
                throw e;
            }
        };
    }

    /** A file's virtual machine error, as that file's failure only. */
    static final class FileFailedException extends IOException {
        private static final long serialVersionUID = 1L;

        FileFailedException(String message, Throwable cause) {
            super(message, cause);
        }
    }

    private static Duration since(long startNanos) {
        return Duration.ofNanos(System.nanoTime() - startNanos);
    }
}
