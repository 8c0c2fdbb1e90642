package io.github.glandais.gpx.batch;

import io.github.glandais.gpx.data.GPX;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Objects;

/**
 * Batch operations built from three steps: read a file into a {@link GPX}, transform it in place,
 * write it as one or more outputs. The operation reports the points of the document after the
 * transformation (the points written).
 */
public final class BatchOperations {

    private BatchOperations() {}

    /** Reads one input file. Must be thread-safe. */
    @FunctionalInterface
    public interface Reader {
        /**
         * @param file the input
         * @return the document
         * @throws IOException when the file is unreadable or malformed
         */
        GPX read(Path file) throws IOException;
    }

    /** Changes a document in place. Must be thread-safe (it sees a different document each call). */
    @FunctionalInterface
    public interface Transform {
        /** The transformation that leaves the document as read. */
        Transform NONE = gpx -> {};

        /**
         * @param gpx the document, modified in place
         * @throws IOException when the transformation needs data it cannot get
         */
        void apply(GPX gpx) throws IOException;
    }

    /** Writes a document as the outputs of its input. Must be thread-safe. */
    @FunctionalInterface
    public interface Writer {
        /**
         * @param gpx the document
         * @param outputs where to write, named after the input
         * @throws IOException when writing fails
         */
        void write(GPX gpx, BatchOutputs outputs) throws IOException;
    }

    /**
     * @param reader reads each input
     * @param transform changes the document
     * @param writer writes the outputs
     * @return the operation read → transform → write, reporting the document's point count after the
     *     transformation
     */
    public static BatchOperation of(Reader reader, Transform transform, Writer writer) {
        Objects.requireNonNull(reader, "reader");
        Objects.requireNonNull(transform, "transform");
        Objects.requireNonNull(writer, "writer");
        return (input, outputs) -> {
            GPX gpx = reader.read(input);
            transform.apply(gpx);
            writer.write(gpx, outputs);
            return gpx.getPointCount();
        };
    }
}
