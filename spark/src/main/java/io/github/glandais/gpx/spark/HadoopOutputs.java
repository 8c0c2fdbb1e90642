package io.github.glandais.gpx.spark;

import io.github.glandais.gpx.batch.BatchOutputs;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.apache.hadoop.fs.FileAlreadyExistsException;
import org.apache.hadoop.fs.FileSystem;
import org.apache.hadoop.fs.Path;

/**
 * The outputs of one input file in a Spark task, written through a Hadoop {@link FileSystem} so
 * that a task attempt that fails, is retried, or runs twice (speculation) leaves exactly one
 * complete file per output:
 *
 * <ol>
 *   <li>every {@link #write} goes to a file of the task attempt's own folder ({@code
 *       OUT/_gpx2web/tmp-<run>/<attempt>/<name><suffix>}), never to the output folder;
 *   <li>only once the whole file succeeded, {@link #commit()} renames each one into place; a
 *       rename is atomic on HDFS and local disks (on S3 it is a copy: see docs/spark.md), and when
 *       the target exists (an earlier run, or the twin attempt of a speculative task, which wrote the
 *       same bytes) it is replaced; if one rename fails, the outputs already moved are deleted;
 *   <li>{@link #discard()} (in a {@code finally}) deletes whatever was not committed; the driver
 *       deletes the run's temporary folder at the end, which also removes the files of an attempt
 *       whose executor died.
 * </ol>
 *
 * <p>Not thread-safe: one instance per file of a task.
 */
final class HadoopOutputs implements BatchOutputs {

    private final FileSystem fs;
    private final Path outputDir;
    private final String outputBase;
    private final Path attemptDir;
    private final Map<Path, Path> pending = new LinkedHashMap<>();
    private final List<String> warnings = new ArrayList<>();

    /**
     * @param fs the output file system
     * @param outputDir the output folder
     * @param outputBase the outputs' path under it, without extension
     * @param attemptDir the task attempt's temporary folder (on the same file system)
     */
    HadoopOutputs(FileSystem fs, Path outputDir, String outputBase, Path attemptDir) {
        this.fs = Objects.requireNonNull(fs, "fs");
        this.outputDir = Objects.requireNonNull(outputDir, "outputDir");
        this.outputBase = Objects.requireNonNull(outputBase, "outputBase");
        this.attemptDir = Objects.requireNonNull(attemptDir, "attemptDir");
    }

    @Override
    public String baseName() {
        return outputBase.substring(outputBase.lastIndexOf('/') + 1);
    }

    /**
     * {@inheritDoc}
     *
     * @return the final path, as a local path of the same text for a non-local file system
     */
    @Override
    public java.nio.file.Path write(String suffix, StreamWriter writer) throws IOException {
        Objects.requireNonNull(writer, "writer");
        if (suffix == null || suffix.isEmpty() || suffix.indexOf('/') >= 0 || suffix.indexOf('\\') >= 0) {
            throw new IllegalArgumentException("suffix must be a non-empty file name end, got '" + suffix + "'");
        }
        Path target = new Path(outputDir, outputBase + suffix);
        if (pending.containsKey(target)) {
            throw new IllegalArgumentException("output " + target + " written twice");
        }
        Path temp = new Path(attemptDir, outputBase + suffix);
        pending.put(target, temp);
        try (OutputStream out = new BufferedOutputStream(fs.create(temp, true), 1 << 16)) {
            writer.writeTo(out);
        }
        return java.nio.file.Path.of(target.toUri().getPath());
    }

    @Override
    public void warn(String message) {
        warnings.add(Objects.requireNonNull(message, "message"));
    }

    /** @return the warnings recorded for this file, in order */
    List<String> warnings() {
        return List.copyOf(warnings);
    }

    /** @return the outputs written so far, not yet committed, in writing order */
    List<Path> pendingTargets() {
        return new ArrayList<>(pending.keySet());
    }

    /**
     * Moves every output into place.
     *
     * @return the final paths, in writing order
     * @throws IOException when a rename fails (the outputs already moved are deleted)
     */
    List<String> commit() throws IOException {
        List<Path> committed = new ArrayList<>();
        try {
            for (Map.Entry<Path, Path> e : pending.entrySet()) {
                move(e.getValue(), e.getKey());
                committed.add(e.getKey());
            }
        } catch (IOException | RuntimeException e) {
            for (Path p : committed) {
                try {
                    fs.delete(p, false);
                } catch (IOException suppressed) {
                    e.addSuppressed(suppressed);
                }
            }
            throw e;
        }
        pending.clear();
        List<String> result = new ArrayList<>();
        for (Path p : committed) {
            result.add(p.toString());
        }
        return result;
    }

    /** Deletes the temporary files not committed (best effort). */
    void discard() {
        for (Path temp : pending.values()) {
            try {
                fs.delete(temp, false);
            } catch (IOException ignored) {
                // the driver deletes the run's temporary folder anyway
            }
        }
        pending.clear();
    }

    private void move(Path temp, Path target) throws IOException {
        Path parent = target.getParent();
        if (parent != null && !fs.mkdirs(parent)) {
            throw new IOException("cannot create the folder " + parent);
        }
        if (rename(temp, target)) {
            return;
        }
        // the target exists (an earlier run, or a speculative twin that committed first): replace it
        fs.delete(target, false);
        if (!rename(temp, target)) {
            throw new IOException("cannot rename " + temp + " to " + target);
        }
    }

    private boolean rename(Path temp, Path target) throws IOException {
        try {
            return fs.rename(temp, target);
        } catch (FileAlreadyExistsException e) {
            return false;
        }
    }
}
