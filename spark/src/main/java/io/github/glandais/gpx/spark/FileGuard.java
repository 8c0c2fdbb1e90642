package io.github.glandais.gpx.spark;

import io.github.glandais.gpx.batch.BatchFailure;
import io.github.glandais.gpx.data.LimitExceededException;
import java.io.ByteArrayOutputStream;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.NoSuchFileException;
import java.util.Arrays;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FileStatus;
import org.apache.hadoop.fs.FileSystem;
import org.apache.hadoop.fs.Path;
import org.apache.spark.SparkContext;
import org.apache.spark.TaskContext;

/**
 * What keeps one input file from failing a Spark job: its length checked against {@link
 * JobOptions#maxFileBytes()} from the file system's {@link FileStatus} before a byte is read (and
 * never more read than that, should the file grow), and the rule that says which failures of a
 * file's processing are the file's (a failures row) and which are the task's (Spark retries it).
 */
final class FileGuard {

    private static final Pattern LOCAL_WITH_RETRIES =
            Pattern.compile("local\\[\\s*(?:\\*|[0-9]+)\\s*,\\s*([0-9]+)\\s*\\]");

    private FileGuard() {}

    /**
     * Reads one input whole, within the per-file limit.
     *
     * @param file the input, a qualified Hadoop path
     * @param conf the Hadoop configuration
     * @param maxBytes the largest file accepted, bytes
     * @return its content
     * @throws NoSuchFileException when it does not exist or is not a file
     * @throws LimitExceededException when it is longer than {@code maxBytes}, before reading it
     * @throws IOException when it cannot be read
     */
    static byte[] read(String file, Configuration conf, long maxBytes) throws IOException {
        Path path = new Path(file);
        FileSystem fs = HadoopInputs.fileSystem(path, conf);
        FileStatus status;
        try {
            status = fs.getFileStatus(path);
        } catch (FileNotFoundException e) {
            throw new NoSuchFileException(file);
        }
        if (!status.isFile()) {
            throw new NoSuchFileException(file, null, "not a readable file");
        }
        if (status.getLen() > maxBytes) {
            throw tooLarge(file, status.getLen(), false, maxBytes);
        }
        try (InputStream in = fs.open(path)) {
            // the length is known and within the limit: one array of that size, no copy
            byte[] bytes = new byte[(int) status.getLen()];
            int n = in.readNBytes(bytes, 0, bytes.length);
            if (n < bytes.length) {
                return Arrays.copyOf(bytes, n);
            }
            int next = in.read();
            if (next < 0) {
                return bytes;
            }
            // the file grew after its length was read: the rest, still within the limit
            ByteArrayOutputStream more = new ByteArrayOutputStream(bytes.length + (1 << 16));
            more.write(bytes);
            more.write(next);
            long total = bytes.length + 1L;
            byte[] buffer = new byte[1 << 16];
            for (int k; (k = in.read(buffer)) > 0; ) {
                total += k;
                if (total > maxBytes) {
                    throw tooLarge(file, total, true, maxBytes);
                }
                more.write(buffer, 0, k);
            }
            return more.toByteArray();
        } catch (FileNotFoundException e) {
            throw new NoSuchFileException(file);
        }
    }

    private static LimitExceededException tooLarge(String file, long bytes, boolean atLeast, long maxBytes) {
        return LimitExceededException.ofRead(
                file, "bytes in one file", bytes, atLeast, maxBytes, "--max-file-bytes", null);
    }

    /**
     * Whether a failure of a file's processing is the file's own, recorded as its failures row:
     * any {@link Exception}, and the errors a file's content can cause: {@link OutOfMemoryError}
     * and {@link StackOverflowError} (any {@link VirtualMachineError}), an {@link AssertionError}, a
     * {@link LinkageError} (a class the file's content makes the code load that the deployment
     * lacks: every such file fails alike, and says so). Any other {@link Error} fails the task
     * attempt, which Spark retries, unless it is the task's last attempt ({@link #lastAttempt}).
     *
     * @param t what the processing threw
     * @return whether it is the file's failure
     */
    static boolean isFileFailure(Throwable t) {
        return t instanceof Exception
                || t instanceof VirtualMachineError
                || t instanceof AssertionError
                || t instanceof LinkageError;
    }

    /**
     * @param maxTaskFailures the attempts Spark gives a task ({@link #maxTaskFailures})
     * @return whether the running task attempt is the last one Spark makes (or there is no task, as
     *     on the driver): a failure that is not the file's becomes its failures row there rather
     *     than aborting the job
     */
    static boolean lastAttempt(int maxTaskFailures) {
        TaskContext task = TaskContext.get();
        return task == null || task.attemptNumber() + 1 >= maxTaskFailures;
    }

    /**
     * @param sc the context
     * @return how many attempts Spark makes of a task: {@code F} on {@code local[N,F]}, 1 on any
     *     other {@code local} master, else {@code spark.task.maxFailures} (default 4)
     */
    static int maxTaskFailures(SparkContext sc) {
        String master = sc.master();
        Matcher m = LOCAL_WITH_RETRIES.matcher(master);
        if (m.matches()) {
            return Math.max(1, Integer.parseInt(m.group(1)));
        }
        if (master.equals("local") || master.startsWith("local[")) {
            return 1;
        }
        return Math.max(1, sc.getConf().getInt("spark.task.maxFailures", 4));
    }

    /**
     * The failure of a file as one line, without the file's name in front (the row names it).
     *
     * @param file the input, a qualified Hadoop path
     * @param error what its processing threw
     * @return the failure (its message and error type)
     */
    static BatchFailure failure(String file, Throwable error) {
        BatchFailure f = BatchFailure.of(java.nio.file.Path.of(file), error);
        String message = f.message();
        if (error instanceof OutOfMemoryError) {
            message = message + " (the file needs more memory than the executor has left: lower the read limits"
                    + " or give the executors more memory)";
        }
        for (String prefix : new String[] {file + ": ", new Path(file).toUri().getPath() + ": "}) {
            if (message.startsWith(prefix) && message.length() > prefix.length()) {
                message = message.substring(prefix.length());
            }
        }
        return new BatchFailure(f.file(), message.replaceAll("\\s*[\\r\\n]+\\s*", " "), f.errorType());
    }
}
