package io.github.glandais.gpx.batch;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;

/**
 * The outputs of one input file in a batch, named after the input: {@code write(".gpx", …)} for the
 * input {@code rides/2024/ride.fit} creates {@code <output folder>/2024/ride.gpx} when the batch was
 * given the folder {@code rides}.
 *
 * <p>Each {@link #write} goes to a hidden temporary file beside its destination. The runner moves
 * the temporary files into place (an atomic rename) only after the operation returned normally and
 * the batch was not cancelled; otherwise they are deleted. So an output either appears complete or
 * not at all, whatever happens to the batch.
 */
public interface BatchOutputs {

    /** Writes the bytes of one output. */
    @FunctionalInterface
    interface StreamWriter {
        /**
         * @param out the stream to write to; closed by the caller afterwards (closing it here is
         *     harmless)
         * @throws IOException when writing fails
         */
        void writeTo(OutputStream out) throws IOException;
    }

    /**
     * @return the input's name without its extension, e.g. {@code "ride"} for {@code ride.fit}
     *     (disambiguated by the runner when two inputs share it, see {@link BatchInput})
     */
    String baseName();

    /**
     * Writes one output file named {@code baseName() + suffix}.
     *
     * @param suffix the end of the file name, e.g. {@code ".gpx"}, {@code "-2.fit"}; no path
     *     separator
     * @param writer writes the content
     * @return the final path of the output (it exists only once the file is committed)
     * @throws IOException when the temporary file cannot be written
     * @throws IllegalArgumentException when the suffix is empty, contains a path separator, or was
     *     already written for this input
     * @throws java.util.concurrent.CancellationException when the batch was cancelled
     */
    Path write(String suffix, StreamWriter writer) throws IOException;

    /**
     * Records a warning about this input: something the operation changed or could not keep (times
     * moved to keep them ascending, a path not written, a waypoint too far to pin). The batch runner
     * keeps them in the file's {@link BatchFileResult#warnings()} (and the Spark job in its files
     * report); operations also log them. The default does nothing, for outputs that have nowhere to
     * keep them.
     *
     * @param message one line, naming what it is about (e.g. the path)
     */
    default void warn(String message) {}
}
