package io.github.glandais.gpx.io.fit;

import com.garmin.fit.BufferEncoder;
import com.garmin.fit.DeveloperField;
import com.garmin.fit.Field;
import com.garmin.fit.Fit;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgDefinition;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import io.github.glandais.gpx.util.AtomicFiles;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * A FIT file as the Garmin SDK decoded it: every message in file order ({@code file_id}, {@code
 * developer_data_id}, {@code field_description}, records with their developer field values, laps,
 * sessions, {@code hrv}, events, {@code device_info}, …), over every chained FIT file of the input.
 * Message definitions are the SDK's business: the encoder writes one before each message whose
 * layout changed. Fields the SDK's decoder expands from components (e.g. {@code enhanced_speed} from
 * {@code speed}) are removed once decoded, so that the messages are those of the file and an encoded
 * copy decodes to the same values.
 *
 * <p>{@link FitFileReader#keepingDocument()} keeps one beside the {@code GPX} view ({@link
 * FitReadResult#document()}); it is what every FIT → FIT operation edits: {@link FitEdits} returns a
 * new document that shares the messages it did not change. The document is immutable from outside:
 * the SDK's messages are not handed out (package code gets copies); {@link #toBytes()} encodes with the SDK's own {@link
 * BufferEncoder} (no hand-written encoding), one FIT file per chained part.
 *
 * <p>A document read keeps no decoded message (tens of bytes of SDK objects per byte of FIT): the
 * reader encoded each message as soon as it was decoded, which is what {@link #toBytes()} returns
 * while the document is unchanged, and the messages are decoded again, by the SDK, the first time an
 * edit, a count or a diff needs them.
 *
 * <p>Points of the {@code GPX} view map to record messages: {@link #pathRecordMessages(int)} gives,
 * for each point of a path (as read, before any change to the view), the index of its record message.
 */
public final class FitDocument {

    /** The messages once decoded ({@code null} until needed when the document holds the source). */
    private volatile List<Mesg> messages;

    /** The source the messages are decoded from on demand ({@code null} for an edited document). */
    private final Source source;

    private final int messageCount;
    private final int[] partStarts;
    private final int[][] pathRecords;

    /**
     * @param messages the messages, in file order (kept, not copied: the caller hands them over)
     * @param partStarts the index of the first message of each chained FIT file, ascending, the
     *     first one 0
     * @param pathRecords per path of the GPX view, the message index of each of its points
     */
    FitDocument(List<Mesg> messages, int[] partStarts, int[][] pathRecords) {
        this.messages = Collections.unmodifiableList(messages);
        this.source = null;
        this.messageCount = messages.size();
        this.partStarts = partStarts.length == 0 ? new int[] {0} : partStarts;
        this.pathRecords = pathRecords;
    }

    /**
     * A document read from {@code source}: its messages are decoded again by the SDK only when
     * needed (an edit, a count, a diff), so that reading keeps no decoded message alive; {@link
     * #toBytes()} of the unchanged document is the encoding made while reading.
     */
    private FitDocument(Source source, int[] partStarts, int[][] pathRecords) {
        this.messages = null;
        this.source = source;
        int n = 0;
        for (int c : source.counts) {
            n += c;
        }
        this.messageCount = n;
        this.partStarts = partStarts.length == 0 ? new int[] {0} : partStarts;
        this.pathRecords = pathRecords;
    }

    /**
     * The input of a read document: the bytes (owned by the document, never handed out), each
     * decoded part ({@code offset}, {@code length}), the number of messages the reader kept of it, and
     * those messages as the SDK's encoder wrote them while they were decoded ({@code null} when it
     * refused one).
     */
    private record Source(byte[] data, int[] offsets, int[] lengths, int[] counts, byte[] encoded) {}

    /** @return the number of messages (definitions aside), over every chained file */
    public int messageCount() {
        return messageCount;
    }

    /** @return the number of chained FIT files (1 for an ordinary file) */
    public int partCount() {
        return partStarts.length;
    }

    /**
     * @param index a message index, {@code 0 <= index < messageCount()}
     * @return a copy of that message (changing it does not change the document)
     * @throws IndexOutOfBoundsException when the index is out of range
     */
    Mesg message(int index) {
        return new Mesg(messages().get(index));
    }

    /**
     * @param index a message index
     * @return its global message number ({@link MesgNum})
     * @throws IndexOutOfBoundsException when the index is out of range
     */
    public int messageNumber(int index) {
        return messages().get(index).getNum();
    }

    /**
     * @param mesgNum a global message number, e.g. {@link MesgNum#RECORD}
     * @return how many messages of that number the document holds
     */
    public int count(int mesgNum) {
        int n = 0;
        for (Mesg m : messages()) {
            if (m.getNum() == mesgNum) {
                n++;
            }
        }
        return n;
    }

    /** @return message name → count, in the order the names first appear */
    public Map<String, Integer> countsByName() {
        Map<String, Integer> counts = new LinkedHashMap<>();
        for (Mesg m : messages()) {
            counts.merge(name(m), 1, Integer::sum);
        }
        return counts;
    }

    /** @return how many developer field values the messages carry (one per developer field) */
    public int developerFieldCount() {
        int n = 0;
        for (Mesg m : messages()) {
            for (DeveloperField ignored : m.getDeveloperFields()) {
                n++;
            }
        }
        return n;
    }

    /** @return how many record messages have a valid position (latitude and longitude) */
    public int recordsWithPosition() {
        int n = 0;
        for (Mesg m : messages()) {
            if (m.getNum() == MesgNum.RECORD && hasPosition(m)) {
                n++;
            }
        }
        return n;
    }

    /**
     * @param pathIndex a path of the GPX view read with this document
     * @return for each point of that path as read, the index of its record message (a copy)
     * @throws IndexOutOfBoundsException when there is no such path
     */
    public int[] pathRecordMessages(int pathIndex) {
        return pathRecords[pathIndex].clone();
    }

    /**
     * A view of every record for the outputs that need no position (JSON, CSV), such as an indoor
     * ride's: one path (named by the first session's sport) holding every record in file order, with
     * its time, altitude, speed, heart rate, cadence, power and temperature; latitude and longitude
     * are missing ({@code NaN}) where the record has no position, and {@code dist} is the device's
     * own {@code distance} (missing where the record has none), never one computed from positions.
     * The derived columns are not computed.
     *
     * @return the view, without any path when the document has no record
     */
    public io.github.glandais.gpx.data.GPX recordsView() {
        io.github.glandais.gpx.data.GPX gpx = new io.github.glandais.gpx.data.GPX();
        String sport = null;
        int n = 0;
        for (Mesg m : messages()) {
            if (m.getNum() == MesgNum.RECORD) {
                n++;
            } else if (sport == null && m.getNum() == MesgNum.SESSION) {
                sport = FitDecodedFile.sportName(new com.garmin.fit.SessionMesg(m).getSport());
            }
        }
        if (n == 0) {
            return gpx;
        }
        io.github.glandais.gpx.data.GPXPath path =
                new io.github.glandais.gpx.data.GPXPath(null, io.github.glandais.gpx.data.PathType.TRACK);
        path.setActivityType(sport);
        double[] dist = new double[n];
        int k = 0;
        for (Mesg m : messages()) {
            if (m.getNum() != MesgNum.RECORD) {
                continue;
            }
            double lat = Double.NaN;
            double lon = Double.NaN;
            if (hasPosition(m)) {
                lat = FitUnits.semicirclesToDeg(m.getFieldIntegerValue(RecordMesg.PositionLatFieldNum));
                lon = FitUnits.semicirclesToDeg(m.getFieldIntegerValue(RecordMesg.PositionLongFieldNum));
            }
            int i = path.addPoint(lat, lon);
            Long ts = m.getFieldLongValue(RecordMesg.TimestampFieldNum);
            path.set(
                    io.github.glandais.gpx.data.PropertyKeys.time,
                    i,
                    ts == null || ts < FitUnits.MIN_UTC_FIT_S ? Double.NaN : FitUnits.fitToUnixSeconds(ts));
            path.set(
                    io.github.glandais.gpx.data.PropertyKeys.ele,
                    i,
                    num(m, RecordMesg.EnhancedAltitudeFieldNum, RecordMesg.AltitudeFieldNum));
            path.set(
                    io.github.glandais.gpx.data.PropertyKeys.speed,
                    i,
                    num(m, RecordMesg.EnhancedSpeedFieldNum, RecordMesg.SpeedFieldNum));
            path.set(io.github.glandais.gpx.data.PropertyKeys.heartRate, i, num(m, RecordMesg.HeartRateFieldNum, -1));
            path.set(io.github.glandais.gpx.data.PropertyKeys.cadence, i, num(m, RecordMesg.CadenceFieldNum, -1));
            path.set(io.github.glandais.gpx.data.PropertyKeys.power, i, num(m, RecordMesg.PowerFieldNum, -1));
            path.set(
                    io.github.glandais.gpx.data.PropertyKeys.temperature,
                    i,
                    num(m, RecordMesg.TemperatureFieldNum, -1));
            dist[k++] = num(m, RecordMesg.DistanceFieldNum, -1);
        }
        path.setValues(io.github.glandais.gpx.data.PropertyKeys.dist, dist);
        gpx.getPaths().add(path);
        return gpx;
    }

    private static double num(Mesg m, int field, int fallback) {
        Double v = m.getFieldDoubleValue(field);
        if (v == null && fallback >= 0) {
            v = m.getFieldDoubleValue(fallback);
        }
        return v == null ? Double.NaN : v;
    }

    /** @return the number of paths of the GPX view read with this document */
    public int pathCount() {
        return pathRecords.length;
    }

    /**
     * Encodes the document with the SDK's encoder (protocol 2.0), one FIT file per chained part.
     *
     * @return the FIT bytes
     * @throws IllegalStateException when the SDK refuses a message (its message names it)
     */
    public byte[] toBytes() {
        if (messages == null && source.encoded != null) {
            // unchanged since read: the SDK's encoding of the messages, made while decoding them
            return source.encoded.clone();
        }
        List<Mesg> decoded = messages();
        byte[][] files = new byte[partStarts.length][];
        for (int p = 0; p < partStarts.length; p++) {
            int to = p + 1 < partStarts.length ? partStarts[p + 1] : decoded.size();
            Encoder encoder = new Encoder(partStarts[p]);
            for (int i = partStarts[p]; i < to; i++) {
                encoder.write(decoded.get(i));
            }
            files[p] = encoder.close();
        }
        return concat(files);
    }

    private static byte[] concat(byte[][] files) {
        if (files.length == 1) {
            return files[0];
        }
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] f : files) {
            out.writeBytes(f);
        }
        return out.toByteArray();
    }

    /**
     * Writes {@link #toBytes()} to a file (through a temporary, moved into place once complete).
     *
     * @param file the file
     * @throws IOException when it cannot be written
     */
    public void write(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        AtomicFiles.write(file, toBytes());
    }

    /** One FIT file written by the SDK's encoder, a definition before each change of layout. */
    private static final class Encoder {
        private final BufferEncoder encoder = new BufferEncoder(Fit.ProtocolVersion.V2_0);
        private final int[][] layouts = new int[16][];
        private int[] layout = new int[64];
        private int index;

        /** @param firstIndex the document index of the first message (for messages) */
        Encoder(int firstIndex) {
            this.index = firstIndex;
        }

        void write(Mesg m) {
            try {
                // one definition per field layout: the encoder would otherwise reuse a wider
                // definition and fill the missing fields with invalid values of the wrong base type
                int local = m.getLocalNum() & 0x0F;
                layout = layout(m, layout);
                int[] last = layouts[local];
                if (last == null || !Arrays.equals(last, 0, last.length, layout, 1, layout[0] + 1)) {
                    encoder.write(new MesgDefinition(m));
                    layouts[local] = Arrays.copyOfRange(layout, 1, layout[0] + 1);
                }
                encoder.write(m);
            } catch (RuntimeException e) {
                throw new IllegalStateException(
                        "the FIT encoder refused message " + index + " (" + name(m) + "): " + e.getMessage(), e);
            }
            index++;
        }

        byte[] close() {
            return encoder.close();
        }
    }

    /**
     * Decodes the messages of a document read from a source, with the SDK's decoder as the reader
     * did (its expansions removed by {@link FitDecodedFile#unexpand}).
     *
     * @return the messages, read-only
     */
    private List<Mesg> decodeAll() {
        List<Mesg> all = new ArrayList<>(messageCount);
        for (int p = 0; p < source.counts.length; p++) {
            decodePart(p, all::add);
        }
        return Collections.unmodifiableList(all);
    }

    /**
     * Decodes one part again, giving {@code sink} exactly the messages the reader counted: a lenient
     * read that stopped at a decoding error stops at the same message.
     */
    private void decodePart(int part, java.util.function.Consumer<Mesg> sink) {
        int expected = source.counts[part];
        int[] n = new int[1];
        FitDecodedFile.redecode(source.data, source.offsets[part], source.lengths[part], expected, m -> {
            n[0]++;
            sink.accept(m);
        });
        if (n[0] != expected) {
            throw new IllegalStateException("the FIT decoder gave " + n[0] + " messages for part " + part
                    + " where the reader kept " + expected);
        }
    }

    /**
     * The field layout of a message, cheap to compare: message number, then per field its number,
     * type and value count (and for a string its length), then the same for the developer fields.
     *
     * @return {@code buf} (or a larger copy) with the length at index 0
     */
    private static int[] layout(Mesg m, int[] buf) {
        int n = 1;
        buf[n++] = m.getNum();
        for (Field f : m.getFields()) {
            if (n + 6 > buf.length) {
                buf = Arrays.copyOf(buf, buf.length * 2);
            }
            buf[n++] = f.getNum();
            buf[n++] = f.getType();
            buf[n++] = f.getNumValues();
            buf[n++] = (f.getType() & Fit.BASE_TYPE_NUM_MASK) == Fit.BASE_TYPE_STRING ? stringSize(f) : 0;
        }
        buf[n++] = -1;
        for (DeveloperField f : m.getDeveloperFields()) {
            if (n + 6 > buf.length) {
                buf = Arrays.copyOf(buf, buf.length * 2);
            }
            buf[n++] = f.getDeveloperDataIndex();
            buf[n++] = f.getNum();
            buf[n++] = f.getType();
            buf[n++] = f.getNumValues();
            buf[n++] = (f.getType() & Fit.BASE_TYPE_NUM_MASK) == Fit.BASE_TYPE_STRING ? stringSize(f) : 0;
        }
        if (n + 1 > buf.length) {
            buf = Arrays.copyOf(buf, buf.length * 2);
        }
        buf[0] = n - 1;
        return buf;
    }

    private static int stringSize(com.garmin.fit.FieldBase f) {
        int size = 0;
        for (int k = 0; k < f.getNumValues(); k++) {
            Object v = f.getValue(k);
            size = size * 31 + (v == null ? 0 : v.toString().getBytes(java.nio.charset.StandardCharsets.UTF_8).length);
        }
        return size;
    }

    /** @return the messages, read-only, for the edits and the diff (never handed out) */
    List<Mesg> messages() {
        List<Mesg> m = messages;
        if (m == null) {
            synchronized (this) {
                m = messages;
                if (m == null) {
                    m = decodeAll();
                    messages = m;
                }
            }
        }
        return m;
    }

    int[][] pathRecords() {
        return pathRecords;
    }

    int[] partStarts() {
        return partStarts.clone();
    }

    static boolean hasPosition(Mesg m) {
        Integer lat = m.getFieldIntegerValue(RecordMesg.PositionLatFieldNum);
        Integer lon = m.getFieldIntegerValue(RecordMesg.PositionLongFieldNum);
        return lat != null && lon != null && FitRecords.validPosition(lat, lon);
    }

    static String name(Mesg m) {
        String n = m.getName();
        return n == null || n.isEmpty() || "unknown".equals(n) ? "mesg_" + m.getNum() : n;
    }

    @Override
    public String toString() {
        return "FitDocument{messages=" + messageCount + ", parts=" + partStarts.length + ", paths=" + pathRecords.length
                + '}';
    }

    /**
     * Builds a document while decoding: counts the messages of each part and encodes each of them,
     * as soon as decoded, with the SDK's encoder (what {@link #toBytes()} of the unchanged document
     * gives); keeps none of them.
     */
    static final class Builder {
        private final List<Integer> partStarts = new ArrayList<>();
        private final List<int[]> parts = new ArrayList<>();
        private final List<int[]> paths = new ArrayList<>();
        private final ByteArrayOutputStream encoded = new ByteArrayOutputStream();
        private Encoder encoder;
        private boolean encodingFailed;
        private int size;
        private int partCount;

        /**
         * @param offset the offset of the part in the input
         * @param length its length in bytes
         */
        void startPart(int offset, int length) {
            endPart();
            partStarts.add(size);
            parts.add(new int[] {offset, length, 0});
            partCount = 0;
            encoder = new Encoder(size);
        }

        /** Ends the current part (if any): its message count, its encoded file. */
        void endPart() {
            if (encoder == null) {
                return;
            }
            parts.get(parts.size() - 1)[2] = partCount;
            if (!encodingFailed) {
                encoded.writeBytes(encoder.close());
            }
            encoder = null;
        }

        /** @param m a decoded message, its expansions removed (the builder does not keep it) */
        void add(Mesg m) {
            size++;
            partCount++;
            if (!encodingFailed) {
                try {
                    encoder.write(m);
                } catch (IllegalStateException e) {
                    // not a reading problem: toBytes() encodes the decoded messages and reports it
                    encodingFailed = true;
                }
            }
        }

        int size() {
            return size;
        }

        void addPath(int[] recordMessages) {
            paths.add(recordMessages);
        }

        /** @param data the whole input (handed over: the document keeps it, the caller drops it) */
        FitDocument build(byte[] data) {
            endPart();
            int[] starts = new int[partStarts.size()];
            int[] offsets = new int[parts.size()];
            int[] lengths = new int[parts.size()];
            int[] counts = new int[parts.size()];
            for (int i = 0; i < starts.length; i++) {
                starts[i] = partStarts.get(i);
                offsets[i] = parts.get(i)[0];
                lengths[i] = parts.get(i)[1];
                counts[i] = parts.get(i)[2];
            }
            byte[] bytes = encodingFailed || parts.isEmpty() ? null : encoded.toByteArray();
            return new FitDocument(
                    new Source(data, offsets, lengths, counts, bytes), starts, paths.toArray(new int[0][]));
        }
    }
}
