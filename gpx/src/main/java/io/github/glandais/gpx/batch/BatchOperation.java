package io.github.glandais.gpx.batch;

import java.io.IOException;
import java.nio.file.Path;

/**
 * What a batch does to one input file: read it, transform it, and write its results through the
 * {@link BatchOutputs} the runner hands over (never directly to the output folder, so that every
 * output is written atomically).
 *
 * <p>An operation is called concurrently from several worker threads with different inputs: it must
 * be thread-safe (the built-in ones are: they only share thread-safe services).
 *
 * <pre>{@code
 * BatchOperation copyNames = (input, outputs) -> {
 *     GPX gpx = TrackFiles.read(input);
 *     outputs.write(".gpx", out -> new GPXFileWriter().write(gpx, out));
 *     return gpx.getPointCount();
 * };
 * }</pre>
 */
@FunctionalInterface
public interface BatchOperation {

    /**
     * Processes one file.
     *
     * @param input the input file (GPX or FIT, or whatever the operation reads)
     * @param outputs where to write the results, named after the input
     * @return the number of track points processed, counted in the batch summary ({@code >= 0})
     * @throws IOException when the input is unreadable or malformed, or an output cannot be written:
     *     the file is reported as failed, the batch goes on
     */
    long process(Path input, BatchOutputs outputs) throws IOException;
}
