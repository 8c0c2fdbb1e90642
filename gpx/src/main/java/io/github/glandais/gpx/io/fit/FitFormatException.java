package io.github.glandais.gpx.io.fit;

import java.io.IOException;

/**
 * A FIT input that cannot be read: not a FIT file, bad header, truncated, bad CRC, or a message the
 * Garmin SDK cannot decode. The message names the source and the location: the byte offset in the
 * input and, when decoding had started, the index of the message (0-based, over the whole input)
 * and how many {@code record} messages had been read.
 */
public class FitFormatException extends IOException {

    private static final long serialVersionUID = 1L;

    private final String sourceName;
    private final long byteOffset;
    private final int messageIndex;
    private final int recordCount;

    /**
     * @param sourceName the file or stream name, used in the message
     * @param detail what is wrong
     * @param byteOffset the 0-based byte offset of the problem in the input, {@code -1} if unknown
     * @param messageIndex the 0-based index of the message being decoded, {@code -1} if none
     * @param recordCount how many record messages were decoded before the problem, {@code -1} if
     *     decoding had not started
     * @param cause the underlying error, may be {@code null}
     */
    public FitFormatException(
            String sourceName, String detail, long byteOffset, int messageIndex, int recordCount, Throwable cause) {
        super(format(sourceName, detail, byteOffset, messageIndex, recordCount), cause);
        this.sourceName = sourceName;
        this.byteOffset = byteOffset;
        this.messageIndex = messageIndex;
        this.recordCount = recordCount;
    }

    private static String format(String sourceName, String detail, long byteOffset, int messageIndex, int recordCount) {
        StringBuilder sb = new StringBuilder();
        sb.append(sourceName == null ? "<FIT input>" : sourceName).append(": ").append(detail);
        if (byteOffset >= 0) {
            sb.append(" at byte ").append(byteOffset);
        }
        if (messageIndex >= 0) {
            sb.append(", message ").append(messageIndex);
        }
        if (recordCount >= 0) {
            sb.append(" (after ").append(recordCount).append(" records)");
        }
        return sb.toString();
    }

    /** @return the source name given to the reader (a file path or a stream name) */
    public String getSourceName() {
        return sourceName;
    }

    /** @return the 0-based byte offset of the problem, {@code -1} when unknown */
    public long getByteOffset() {
        return byteOffset;
    }

    /** @return the 0-based index of the message being decoded, {@code -1} when decoding had not started */
    public int getMessageIndex() {
        return messageIndex;
    }

    /** @return how many record messages were decoded before the problem, {@code -1} when decoding had not started */
    public int getRecordCount() {
        return recordCount;
    }
}
