package io.github.glandais.gpx.io.fit;

import com.garmin.fit.BufferEncoder;
import com.garmin.fit.CRC;
import com.garmin.fit.Fit;
import com.garmin.fit.Mesg;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;

/**
 * Encodes a FIT file in bounded memory: the SDK's {@link BufferEncoder} (its message validation
 * and definitions) on chunks of {@value #CHUNK_MESSAGES} messages, whose data sections are
 * concatenated (each chunk starts by redefining the local message types it uses, which FIT allows).
 * The header holds the data size, so a file is encoded twice: once to {@linkplain #counting()
 * count} its data bytes, then {@linkplain #writing(OutputStream, long) to its stream} with the
 * header first and the file CRC at the end. Memory: one chunk (about 2 MB), whatever the number of
 * records, instead of the whole file two or three times over.
 */
final class ChunkedFitEncoder {

    /** Messages per chunk. */
    static final int CHUNK_MESSAGES = 50_000;

    private static final int HEADER_SIZE = 14;

    private final OutputStream out;
    private BufferEncoder chunk;
    private int inChunk;
    private long dataBytes;
    private int crc;

    private ChunkedFitEncoder(OutputStream out) {
        this.out = out;
    }

    /** @return an encoder that only counts the data bytes ({@link #finish()} returns them) */
    static ChunkedFitEncoder counting() {
        return new ChunkedFitEncoder(null);
    }

    /**
     * @param out the stream, not closed
     * @param dataBytes the data size a {@link #counting()} pass of the same messages returned
     * @return an encoder writing the header now, the messages as they come, the CRC at {@link
     *     #finish()}
     * @throws IOException when the stream fails
     */
    static ChunkedFitEncoder writing(OutputStream out, long dataBytes) throws IOException {
        if (dataBytes > 0xFFFFFFFFL) {
            throw new IllegalArgumentException("a FIT file holds at most 4 GB of data, not " + dataBytes + " bytes");
        }
        ChunkedFitEncoder e = new ChunkedFitEncoder(out);
        byte[] h = new byte[HEADER_SIZE];
        h[0] = HEADER_SIZE;
        h[1] = (byte) Fit.ProtocolVersion.V2_0.getVersion();
        h[2] = (byte) (Fit.PROFILE_VERSION & 0xFF);
        h[3] = (byte) ((Fit.PROFILE_VERSION >> 8) & 0xFF);
        for (int k = 0; k < 4; k++) {
            h[4 + k] = (byte) ((dataBytes >>> (8 * k)) & 0xFF);
        }
        h[8] = '.';
        h[9] = 'F';
        h[10] = 'I';
        h[11] = 'T';
        int headerCrc = 0;
        for (int k = 0; k < 12; k++) {
            headerCrc = CRC.get16(headerCrc, h[k]);
        }
        h[12] = (byte) (headerCrc & 0xFF);
        h[13] = (byte) ((headerCrc >> 8) & 0xFF);
        e.emit(h, 0, HEADER_SIZE);
        return e;
    }

    /**
     * @param mesg the next message
     * @throws com.garmin.fit.FitRuntimeException when the SDK refuses the message
     */
    void write(Mesg mesg) {
        if (chunk == null) {
            chunk = new BufferEncoder(Fit.ProtocolVersion.V2_0);
        }
        chunk.write(mesg);
        if (++inChunk == CHUNK_MESSAGES) {
            flushChunk();
        }
    }

    private void flushChunk() {
        if (chunk == null) {
            return;
        }
        byte[] bytes = chunk.close();
        chunk = null;
        inChunk = 0;
        int headerSize = bytes[0] & 0xFF;
        int len = bytes.length - headerSize - 2; // the chunk's own header and CRC are left out
        dataBytes += len;
        if (out != null) {
            try {
                emit(bytes, headerSize, len);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
    }

    private void emit(byte[] b, int off, int len) throws IOException {
        for (int i = off; i < off + len; i++) {
            crc = CRC.get16(crc, b[i]);
        }
        out.write(b, off, len);
    }

    /**
     * Ends the file.
     *
     * @return the data bytes written (or counted)
     * @throws IOException when the stream fails
     */
    long finish() throws IOException {
        try {
            flushChunk();
        } catch (UncheckedIOException e) {
            throw e.getCause();
        }
        if (out != null) {
            out.write(crc & 0xFF);
            out.write((crc >> 8) & 0xFF);
        }
        return dataBytes;
    }
}
