package io.github.glandais.gpx.util;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.ThreadLocalRandom;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Writes files atomically: into a hidden temporary file of the same folder, forced to disk, then
 * moved over the target (atomically where the file system allows). On any failure the temporary
 * file is deleted and the target is left as it was, so no half-written file is ever visible. The
 * target's folder is created when missing; the file gets the default permissions of a new file
 * (not the owner-only ones of {@link Files#createTempFile}). Every writer of the library (GPX, FIT,
 * JSON, CSV, PNG, models, tile caches, batch outputs) goes through it.
 *
 * <p><b>Temporary files</b> are named {@code .<name>.<pid>-<16 hex digits>.part} beside their target
 * ({@code .ride.gpx.4242-0f3a9c2e11d07b5a.part} for {@code ride.gpx} written by process 4242). A
 * process killed while writing ({@code kill -9}, a power cut) leaves its temporary files behind;
 * {@link #removeStaleTemporaries(Path)}, called by the batch runner and the command line before
 * they write into a folder, deletes those whose process is no longer running. Only names of exactly
 * that pattern are touched, and never those of a live process (another run writing into the same
 * folder at the same time keeps its files).
 *
 * <p><b>Several files as one</b>: a {@link Group} writes every output of one input to temporary
 * files and moves them into place only on {@link Group#commit()}, so the outputs of an input appear
 * all together or not at all.
 */
public final class AtomicFiles {

    /** The end of every temporary file name. */
    public static final String TEMPORARY_SUFFIX = ".part";

    /** {@code .<name>.<pid>-<16 hex>.part}; group 1 is the process id. */
    private static final Pattern TEMPORARY = Pattern.compile("\\..+\\.(\\d{1,19})-[0-9a-f]{16}\\.part");

    private static final long PID = ProcessHandle.current().pid();

    /** The content of a file. */
    @FunctionalInterface
    public interface Body {
        /**
         * @param out the stream to write to (closed by the caller)
         * @throws IOException on failure
         */
        void writeTo(OutputStream out) throws IOException;
    }

    private AtomicFiles() {}

    /**
     * @param file the target, replaced if it exists
     * @param body writes the content
     * @throws IOException if writing or moving fails (the target is then unchanged)
     */
    public static void write(Path file, Body body) throws IOException {
        try (Group group = group()) {
            group.add(file, body);
            group.commit();
        }
    }

    /**
     * @param file the target, replaced if it exists
     * @param bytes the whole content
     * @throws IOException if writing or moving fails (the target is then unchanged)
     */
    public static void write(Path file, byte[] bytes) throws IOException {
        write(file, out -> out.write(bytes));
    }

    /** @return a new, empty group of outputs committed together */
    public static Group group() {
        return new Group();
    }

    /**
     * @param fileName a file name (no folder)
     * @return whether it is the name of a temporary file of this class ({@code
     *     .<name>.<pid>-<16 hex>.part})
     */
    public static boolean isTemporaryName(String fileName) {
        return TEMPORARY.matcher(fileName).matches();
    }

    /**
     * Deletes the stale temporary files of a folder (not its sub-folders): those named as this class
     * names them whose writing process is not running any more. Temporary files of the current
     * process and of other live processes are kept (they may be in the middle of a write); a process
     * id reused by an unrelated live process keeps its file until a later call. Other files are never
     * touched. A missing folder has nothing to remove.
     *
     * @param dir the folder
     * @return the number of files deleted
     * @throws IOException when the folder cannot be listed or a stale file cannot be deleted
     */
    public static int removeStaleTemporaries(Path dir) throws IOException {
        Objects.requireNonNull(dir, "dir");
        if (!Files.isDirectory(dir)) {
            return 0;
        }
        int removed = 0;
        try (DirectoryStream<Path> files = Files.newDirectoryStream(dir, "." + "*" + TEMPORARY_SUFFIX)) {
            for (Path f : files) {
                Matcher m = TEMPORARY.matcher(f.getFileName().toString());
                if (!m.matches() || !Files.isRegularFile(f)) {
                    continue;
                }
                long pid;
                try {
                    pid = Long.parseLong(m.group(1));
                } catch (NumberFormatException e) {
                    continue;
                }
                if (pid != PID && ProcessHandle.of(pid).map(p -> !p.isAlive()).orElse(true)) {
                    if (Files.deleteIfExists(f)) {
                        removed++;
                    }
                }
            }
        } catch (NoSuchFileException | NotDirectoryException e) {
            return removed;
        }
        return removed;
    }

    /**
     * @param target a file to be written
     * @return a fresh temporary file name beside it
     */
    static Path temporaryFor(Path target) {
        String random = String.format("%016x", ThreadLocalRandom.current().nextLong());
        return target.resolveSibling("." + target.getFileName() + "." + PID + "-" + random + TEMPORARY_SUFFIX);
    }

    /**
     * The outputs of one unit of work (every output of one input file), written to temporary files
     * by {@link #add} and moved into place together by {@link #commit()}. {@link #close()} deletes
     * the temporary files not committed, so a try-with-resources block leaves either every output or
     * none:
     *
     * <pre>{@code
     * try (AtomicFiles.Group outputs = AtomicFiles.group()) {
     *     outputs.add(dir.resolve("ride.gpx"), out -> gpxWriter.write(gpx, out));
     *     outputs.add(dir.resolve("ride.fit"), out -> out.write(fitBytes));
     *     outputs.commit();
     * }
     * }</pre>
     *
     * Not thread-safe: one group per thread.
     */
    public static final class Group implements AutoCloseable {

        private final Map<Path, Path> pending = new LinkedHashMap<>();

        private Group() {}

        /**
         * Writes one output to its temporary file (forced to disk). On failure that temporary file is
         * deleted; the others stay pending.
         *
         * @param file the target, replaced on commit if it exists; its folder is created when missing
         * @param body writes the content
         * @return the target, absolute (it exists only after {@link #commit()})
         * @throws IOException if the temporary file cannot be written
         * @throws IllegalArgumentException when the target was already added to this group
         */
        public Path add(Path file, Body body) throws IOException {
            Objects.requireNonNull(body, "body");
            Path target = file.toAbsolutePath().normalize();
            if (pending.containsKey(target)) {
                throw new IllegalArgumentException("output " + target + " written twice");
            }
            Path dir = target.getParent();
            if (dir != null) {
                Files.createDirectories(dir);
            }
            Path tmp = temporaryFor(target);
            try {
                try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE);
                        OutputStream out = new BufferedOutputStream(Channels.newOutputStream(ch), 1 << 16)) {
                    body.writeTo(out);
                    out.flush();
                    ch.force(true);
                }
            } catch (Throwable t) {
                deleteQuietly(tmp, t);
                throw t;
            }
            pending.put(target, tmp);
            return target;
        }

        /** @return the targets added and not yet committed, in order */
        public List<Path> targets() {
            return List.copyOf(pending.keySet());
        }

        /**
         * Moves every temporary file over its target, in the order they were added. When a move fails
         * the targets already moved are deleted and the remaining temporary files too, so that no
         * output of the group is left.
         *
         * @return the targets, in order
         * @throws IOException when a move fails
         */
        public List<Path> commit() throws IOException {
            List<Path> committed = new ArrayList<>();
            try {
                for (Map.Entry<Path, Path> e : pending.entrySet()) {
                    move(e.getValue(), e.getKey());
                    committed.add(e.getKey());
                }
            } catch (IOException | RuntimeException | Error e) {
                for (Path p : committed) {
                    pending.remove(p);
                    deleteQuietly(p, e);
                }
                close();
                throw e;
            }
            pending.clear();
            return committed;
        }

        /** Deletes the temporary files not committed (best effort). */
        @Override
        public void close() {
            for (Path tmp : pending.values()) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // best effort: the name is one removeStaleTemporaries deletes once this process ended
                }
            }
            pending.clear();
        }

        private static void move(Path tmp, Path target) throws IOException {
            try {
                Files.move(tmp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
            }
        }
    }

    private static void deleteQuietly(Path file, Throwable failure) {
        try {
            Files.deleteIfExists(file);
        } catch (IOException suppressed) {
            failure.addSuppressed(suppressed);
        }
    }
}
