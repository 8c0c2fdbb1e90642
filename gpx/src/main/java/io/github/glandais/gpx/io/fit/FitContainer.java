package io.github.glandais.gpx.io.fit;

import com.garmin.fit.CRC;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The container layer of a FIT input, checked before any message is decoded: one or more chained
 * FIT files, each a header (12 or 14 bytes, {@code ".FIT"} at bytes 8-11, the data size at bytes
 * 4-7, an optional header CRC at bytes 12-13), the data records, and a 2-byte CRC over header and
 * data.
 */
final class FitContainer {

    static final int MIN_HEADER_SIZE = 12;

    /**
     * One FIT file of a (possibly chained) input.
     *
     * @param offset byte offset of its header in the input
     * @param headerSize header length, bytes
     * @param end offset just after its last available byte (after the CRC when complete)
     * @param complete whether data and CRC are all present
     * @param crcOk whether the file CRC matches (false when incomplete)
     */
    record Part(int offset, int headerSize, int end, boolean complete, boolean crcOk) {}

    private FitContainer() {}

    /**
     * Splits and checks the input.
     *
     * @param data the whole input
     * @param source the source name, for messages
     * @param lenient when true, a truncated last file, a bad CRC or trailing bytes that are not a FIT
     *     header are reported in {@code warnings} instead of failing (the first header must still be
     *     valid)
     * @param warnings receives the lenient-mode problems
     * @return the parts, at least one
     * @throws FitFormatException when the input is not FIT, or (strict mode) is corrupt
     */
    static List<Part> split(byte[] data, String source, boolean lenient, List<String> warnings)
            throws FitFormatException {
        List<Part> parts = new ArrayList<>();
        int offset = 0;
        while (offset < data.length || parts.isEmpty()) {
            String problem = headerProblem(data, offset);
            if (problem != null) {
                if (parts.isEmpty() || !lenient) {
                    String what = parts.isEmpty() ? problem : "chained FIT file: " + problem;
                    throw new FitFormatException(source, what, offset, -1, -1, null);
                }
                warnings.add(String.format(
                        Locale.ROOT,
                        "ignored %d trailing bytes at byte %d: %s",
                        data.length - offset,
                        offset,
                        problem));
                break;
            }
            int headerSize = data[offset] & 0xFF;
            long dataSize = (data[offset + 4] & 0xFFL)
                    | (data[offset + 5] & 0xFFL) << 8
                    | (data[offset + 6] & 0xFFL) << 16
                    | (data[offset + 7] & 0xFFL) << 24;
            long declaredEnd = offset + headerSize + dataSize + 2;
            if (declaredEnd > data.length) {
                String msg = String.format(
                        Locale.ROOT,
                        "truncated FIT file: the header at byte %d declares %d data bytes (file CRC expected at byte %d) but the input ends",
                        offset,
                        dataSize,
                        declaredEnd - 2);
                if (!lenient) {
                    throw new FitFormatException(source, msg, data.length, -1, -1, null);
                }
                warnings.add(msg + " at byte " + data.length);
                parts.add(new Part(offset, headerSize, data.length, false, false));
                break;
            }
            int crcAt = (int) (declaredEnd - 2);
            int stored = (data[crcAt] & 0xFF) | (data[crcAt + 1] & 0xFF) << 8;
            int computed = crc(data, offset, crcAt);
            boolean crcOk = stored == computed;
            if (!crcOk) {
                String msg = String.format(
                        Locale.ROOT, "file CRC mismatch (stored 0x%04X, computed 0x%04X)", stored, computed);
                if (!lenient) {
                    throw new FitFormatException(source, msg, crcAt, -1, -1, null);
                }
                warnings.add(msg + " at byte " + crcAt);
            }
            parts.add(new Part(offset, headerSize, (int) declaredEnd, true, crcOk));
            offset = (int) declaredEnd;
        }
        return parts;
    }

    /** @return why the bytes at {@code offset} are not a valid FIT header, or {@code null} */
    private static String headerProblem(byte[] data, int offset) {
        int available = data.length - offset;
        if (available <= 0) {
            return "empty input (0 bytes)";
        }
        int headerSize = data[offset] & 0xFF;
        if (headerSize < MIN_HEADER_SIZE) {
            return "not a FIT file: header size " + headerSize + " (12 or 14 expected)";
        }
        if (available < MIN_HEADER_SIZE || available < headerSize) {
            return "not a FIT file: " + available + " bytes, shorter than a FIT header (" + Math.max(headerSize, 12)
                    + " bytes)";
        }
        if (data[offset + 8] != '.'
                || data[offset + 9] != 'F'
                || data[offset + 10] != 'I'
                || data[offset + 11] != 'T') {
            return "not a FIT file: no \".FIT\" signature in the header";
        }
        if (headerSize >= 14) {
            int stored = (data[offset + 12] & 0xFF) | (data[offset + 13] & 0xFF) << 8;
            if (stored != 0) {
                int computed = crc(data, offset, offset + 12);
                if (stored != computed) {
                    return String.format(
                            Locale.ROOT, "FIT header CRC mismatch (stored 0x%04X, computed 0x%04X)", stored, computed);
                }
            }
        }
        long dataSize = (data[offset + 4] & 0xFFL)
                | (data[offset + 5] & 0xFFL) << 8
                | (data[offset + 6] & 0xFFL) << 16
                | (data[offset + 7] & 0xFFL) << 24;
        if (dataSize == 0) {
            return "FIT header declares no data";
        }
        return null;
    }

    /**
     * The FIT CRC-16 of {@code data[from, to)}: the SDK's {@code CRC.get16} (CRC-16/ARC: reflected
     * polynomial 0xA001, initial value 0), a byte per table lookup instead of its two nibbles.
     */
    static int crc(byte[] data, int from, int to) {
        int crc = 0;
        for (int i = from; i < to; i++) {
            crc = (crc >>> 8) ^ CRC_TABLE[(crc ^ data[i]) & 0xFF];
        }
        return crc;
    }

    /** The CRC of each byte value, from the SDK's own {@code CRC.get16}. */
    private static final int[] CRC_TABLE = new int[256];

    static {
        for (int b = 0; b < 256; b++) {
            CRC_TABLE[b] = CRC.get16(0, (byte) b);
        }
    }
}
