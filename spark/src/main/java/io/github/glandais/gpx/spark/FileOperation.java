package io.github.glandais.gpx.spark;

import io.github.glandais.gpx.batch.BatchOperation;
import io.github.glandais.gpx.batch.BatchOutputs;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.nio.file.Files;

/**
 * What the Spark batch does to one file, in three stages that the failures table names: {@code
 * read} (the bytes into a {@link GPX}), {@code process} (change it in place) and {@code write}
 * (through {@link BatchOutputs}, whose files are committed afterwards, the {@code commit} stage).
 * Built once per executor ({@link Services}) and called from several task threads at once: it must
 * be thread-safe, as the built-in ones are ({@link FileOperations}).
 */
public interface FileOperation {

    /**
     * Reads one input, GPX or FIT recognised by content as {@link
     * io.github.glandais.gpx.io.TrackFiles#read} does (strict), by default within the library's
     * default {@link ReadLimits} (the built-in operations use the job's, {@link
     * JobOptions#readLimits()}).
     *
     * @param source the name of the input, used in error messages
     * @param bytes its content
     * @return the document
     * @throws IOException when the input is malformed
     */
    default GPX read(String source, byte[] bytes) throws IOException {
        return readTrack(source, bytes);
    }

    /**
     * @param gpx the document, changed in place
     * @throws IOException when the change needs data it cannot get
     */
    void process(GPX gpx) throws IOException;

    /**
     * @param gpx the processed document
     * @param outputs where to write, named after the input
     * @return the number of points written, {@code >= 0}
     * @throws IOException when writing fails
     */
    long write(GPX gpx, BatchOutputs outputs) throws IOException;

    /**
     * @return this operation as a {@link BatchOperation} for the single-machine {@link
     *     io.github.glandais.gpx.batch.BatchRunner}: the same bytes from the same input (a file
     *     longer than {@link JobOptions#DEFAULT_MAX_FILE_BYTES} refused before it is read)
     */
    default BatchOperation asBatchOperation() {
        return (input, outputs) -> {
            long size = Files.size(input);
            if (size > JobOptions.DEFAULT_MAX_FILE_BYTES) {
                throw io.github.glandais.gpx.data.LimitExceededException.ofRead(
                        input.toString(),
                        "bytes in one file",
                        size,
                        false,
                        JobOptions.DEFAULT_MAX_FILE_BYTES,
                        "--max-file-bytes",
                        null);
            }
            GPX gpx = read(input.toString(), Files.readAllBytes(input));
            process(gpx);
            return write(gpx, outputs);
        };
    }

    /**
     * @param bytes a file's content
     * @return whether its header carries the {@code .FIT} signature
     */
    static boolean isFit(byte[] bytes) {
        return bytes.length >= 12 && bytes[8] == '.' && bytes[9] == 'F' && bytes[10] == 'I' && bytes[11] == 'T';
    }

    /**
     * Reads GPX or FIT bytes, strictly, within the library's default {@link ReadLimits}, FIT
     * recognised by the {@code .FIT} signature of its header.
     *
     * @param source the name used in error messages
     * @param bytes the content
     * @return the document
     * @throws IOException when the content is malformed
     * @throws io.github.glandais.gpx.data.LimitExceededException when it passes a read limit
     */
    static GPX readTrack(String source, byte[] bytes) throws IOException {
        return readTrack(source, bytes, ReadLimits.defaults());
    }

    /**
     * Reads GPX, TCX or FIT bytes, strictly, within limits ({@link JobOptions#readLimits()} for the
     * job's), the format recognised by content ({@link TrackFiles#detect(byte[], int)}).
     *
     * @param source the name used in error messages
     * @param bytes the content
     * @param limits the bounds of the document
     * @return the document
     * @throws IOException when the content is malformed
     * @throws io.github.glandais.gpx.data.LimitExceededException when it passes one of the limits
     *     (naming the source, the limit and where)
     */
    static GPX readTrack(String source, byte[] bytes, ReadLimits limits) throws IOException {
        // content decides: FIT header, else the XML root (<gpx> or <TrainingCenterDatabase>)
        return TrackFiles.readDetailed(bytes, source, new GPXFileReader().withReadLimits(limits))
                .gpx();
    }
}
