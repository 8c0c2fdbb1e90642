package io.github.glandais.gpx.spark;

import java.io.Serializable;
import java.util.List;

/**
 * What a Spark task did with one file.
 *
 * @param file the input, a qualified Hadoop path
 * @param outputBase its outputs' name under the output folder, without extension
 * @param stage {@code null} when the file succeeded, else where it failed: {@code read}, {@code
 *     process}, {@code write} or {@code commit}
 * @param errorType the simple class name of the error, or {@code null}
 * @param error the one-line message of the error, as the reader or writer said it, or {@code null}
 * @param points the points written (0 for a failed file)
 * @param outputs the files written, qualified Hadoop paths, in writing order
 * @param durationMs the time spent on the file, ms
 * @param warnings what the operation changed or could not keep (times moved, a path not written…)
 */
public record FileResult(
        String file,
        String outputBase,
        String stage,
        String errorType,
        String error,
        long points,
        List<String> outputs,
        long durationMs,
        List<String> warnings)
        implements Serializable {

    private static final long serialVersionUID = 1L;

    /** Copies the lists. */
    public FileResult {
        outputs = List.copyOf(outputs);
        warnings = List.copyOf(warnings);
    }

    /** @return whether the file succeeded */
    public boolean ok() {
        return stage == null;
    }
}
