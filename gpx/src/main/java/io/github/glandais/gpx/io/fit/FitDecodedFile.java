package io.github.glandais.gpx.io.fit;

import com.garmin.fit.ActivityMesg;
import com.garmin.fit.CoursePointMesg;
import com.garmin.fit.DateTime;
import com.garmin.fit.Decode;
import com.garmin.fit.DeviceInfoMesg;
import com.garmin.fit.Event;
import com.garmin.fit.EventMesg;
import com.garmin.fit.EventType;
import com.garmin.fit.Field;
import com.garmin.fit.FieldDefinition;
import com.garmin.fit.File;
import com.garmin.fit.FileIdMesg;
import com.garmin.fit.Fit;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgDefinition;
import com.garmin.fit.MesgDefinitionListener;
import com.garmin.fit.MesgListener;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.SessionMesg;
import com.garmin.fit.Sport;
import com.garmin.fit.TimestampCorrelationMesg;
import com.garmin.fit.plugins.HrToRecordMesgBroadcastPlugin;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.ReadLimits;
import java.io.ByteArrayInputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * One FIT file of the input (one part of a chain), decoded by the Garmin SDK into plain values:
 * the file type, course name, sessions, course points and the {@link FitRecords}. HR-only {@code hr}
 * messages (heart-rate monitors that store beats and upload them after the activity) are merged
 * into the records by the SDK's own {@link HrToRecordMesgBroadcastPlugin}.
 */
final class FitDecodedFile implements MesgListener, MesgDefinitionListener {

    /** A session: where it starts, its sport and the device's totals. */
    record Session(long startFitS, String sport, FitSessionTotals totals) {}

    /** A timer event: raw FIT time (possibly device-relative) and whether the timer started. */
    record TimerEvent(long fitTime, boolean start) {}

    /** A course point: a named place of a course. */
    record CoursePoint(String name, int latSc, int lonSc, long fitTime, String symbol) {}

    /** The SDK's own error position, "Error at byte: N" (from the start of the decoded stream). */
    private static final Pattern SDK_BYTE = Pattern.compile("(?:Error )?at byte: (\\d+)\\.?");

    private final FitRecords records;
    private final List<Session> sessions = new ArrayList<>();
    private final List<CoursePoint> coursePoints = new ArrayList<>();
    private final List<GPXWaypoint> locations = new ArrayList<>();
    private final List<TimerEvent> timerEvents = new ArrayList<>();
    private final List<DeviceInfoMesg> deviceInfos = new ArrayList<>();
    private Long localOffsetS;
    private final HrToRecordMesgBroadcastPlugin hrPlugin = new HrToRecordMesgBroadcastPlugin();
    private File fileType;
    private String courseName;
    private String courseSport;
    private String creatorName;
    private String sessionName;
    private int hrMessageCount;
    private int messageCount;
    private long systemTimeOffsetS = Long.MIN_VALUE;
    private boolean timerStopped;
    private boolean newSegmentPending;
    private int segment;

    private ReadLimits limits = ReadLimits.defaults();
    private String source;
    private int messageBase;
    private int recordBase;
    private PositionStream input;

    /** The document being built, {@code null} when messages are not kept. */
    private final FitDocument.Builder document;

    /** Per record (in {@link #records} order), the index of its message in {@link #document}. */
    private int[] recordMessage = new int[0];

    /** The current definition of each local message number (only when messages are kept). */
    private final MesgDefinition[] localDefinitions = new MesgDefinition[16];

    /** The SDK's decoder of this part ({@link #decoder()}). */
    private final Decode decoder = decoder();

    /** Whether the decoder expands components (from the first definition that needs it on). */
    private boolean expanding;

    private FitDecodedFile(FitDocument.Builder document, FitRecords records) {
        this.document = document;
        this.records = records;
    }

    /**
     * The SDK's decoder as the reader and the document use it: without the expansion of components
     * ({@code enhanced_speed} from {@code speed}, {@code enhanced_altitude} from {@code altitude}, …),
     * a third of the SDK's decoding time, whose results the reader does not need (it reads {@code
     * enhanced_*} when the file has them, the base field otherwise, as the same numbers) and the
     * document removes. A part whose values need it turns it on at the definition that does ({@link
     * #needsExpansion}), for the rest of the part.
     *
     * @return a new decoder
     */
    static Decode decoder() {
        Decode d = new Decode();
        d.enableSkipExpandComponents(true);
        return d;
    }

    /**
     * @param def a message definition just read
     * @return whether the messages it defines need the SDK's expansion of components: {@code hr}
     *     (its {@code event_timestamp_12} holds the beat times the HR merge reads) and records
     *     with {@code compressed_speed_distance} (speed, and the accumulated distance)
     */
    static boolean needsExpansion(MesgDefinition def) {
        int num = def.getNum();
        if (num == MesgNum.HR) {
            return true;
        }
        if (num == MesgNum.RECORD) {
            for (FieldDefinition f : def.getFields()) {
                if (f.getNum() == RecordMesg.CompressedSpeedDistanceFieldNum) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Decodes one part of the input.
     *
     * @param data the whole input
     * @param part the part to decode, as checked by {@link FitContainer}
     * @param source the source name, for messages
     * @param lenient when true, a decoding error keeps what was decoded before it and adds a warning
     * @param messageBase the number of messages of the previous parts (for the message index)
     * @param recordBase the number of records of the previous parts
     * @param warnings receives lenient-mode problems
     * @param limits the bounds of the input: messages, records, sessions and course points are
     *     counted as they are decoded, before they are kept
     * @param document when not {@code null}, counts the decoded messages of this part (its {@link
     *     FitDocument} decodes them again with {@link #redecode} when it needs them)
     * @return the decoded file
     * @throws FitFormatException when the SDK cannot decode the part (strict mode)
     * @throws LimitExceededException when the input passes one of the limits (both modes)
     */
    static FitDecodedFile decode(
            byte[] data,
            FitContainer.Part part,
            String source,
            boolean lenient,
            int messageBase,
            int recordBase,
            List<String> warnings,
            ReadLimits limits,
            FitDocument.Builder document)
            throws FitFormatException {
        long remaining = Math.max(0L, (long) limits.maxPointsPerDocument() - recordBase);
        FitRecords records = new FitRecords(FitRecords.capacityFor(part.end() - part.offset(), remaining), (int)
                Math.min(remaining, Integer.MAX_VALUE - 16));
        FitDecodedFile file = new FitDecodedFile(document, records);
        if (document != null) {
            document.startPart(part.offset(), part.end() - part.offset());
        }
        PositionStream in = new PositionStream(data, part.offset(), part.end() - part.offset());
        file.limits = limits;
        file.source = source;
        file.messageBase = messageBase;
        file.recordBase = recordBase;
        file.input = in;
        Decode decode = file.decoder;
        decode.addListener((MesgDefinitionListener) file);
        try {
            decode.read(in, file);
        } catch (RuntimeException e) {
            for (Throwable t = e; t != null; t = t.getCause()) {
                if (t instanceof LimitExceededException l) {
                    throw l; // a limit is never a decoding error, in lenient mode neither
                }
            }
            String detail = sdkMessage(e);
            // the SDK reads ahead: its own "at byte: N" (from the start of this part) is exact
            long at = in.position();
            Matcher m = SDK_BYTE.matcher(detail);
            if (m.find()) {
                at = part.offset() + Long.parseLong(m.group(1));
                detail = (detail.substring(0, m.start()) + detail.substring(m.end())).trim();
                if (detail.endsWith(".")) {
                    detail = detail.substring(0, detail.length() - 1);
                }
            }
            if (!lenient) {
                throw new FitFormatException(
                        source,
                        "cannot decode FIT data: " + detail,
                        at,
                        messageBase + file.messageCount,
                        recordBase + file.records.size(),
                        e);
            }
            // the container already reported a bad CRC or a truncation at the end of this part
            boolean alreadyReported = (!part.complete() || !part.crcOk()) && at >= part.end() - 2;
            if (!alreadyReported) {
                warnings.add(String.format(
                        Locale.ROOT,
                        "decoding stopped at byte %d, message %d (after %d records): %s",
                        at,
                        messageBase + file.messageCount,
                        recordBase + file.records.size(),
                        detail));
            }
        }
        if (document != null) {
            document.endPart();
        }
        try {
            file.mergeHeartRates();
        } catch (RuntimeException e) {
            throw new FitFormatException(
                    source,
                    "cannot merge the hr messages into the records: " + sdkMessage(e),
                    part.offset(),
                    -1,
                    recordBase + file.records.size(),
                    e);
        }
        return file;
    }

    /**
     * Decodes a part again for its {@link FitDocument}, with the SDK's decoder as {@link #decode} did:
     * each message, its expansions removed ({@link #unexpand}), goes to {@code sink} as soon as it is
     * decoded; none is kept here. A decoding error ends the part (the reader, lenient, stopped there
     * too; strict, it had none).
     *
     * @param data the whole input
     * @param offset the offset of the part
     * @param length its length in bytes
     * @param expected the number of messages the reader counted: no more are given
     * @param sink receives the messages, in file order
     */
    static void redecode(byte[] data, int offset, int length, int expected, Consumer<Mesg> sink) {
        MesgDefinition[] local = new MesgDefinition[16];
        int[] n = new int[1];
        Decode decode = decoder();
        MesgListener listener = m -> {
            if (n[0]++ < expected) {
                int l = m.getLocalNum();
                unexpand(m, l >= 0 && l < local.length ? local[l] : null);
                sink.accept(m);
            }
        };
        MesgDefinitionListener definitions = def -> {
            int l = def.getLocalNum();
            if (l >= 0 && l < local.length) {
                local[l] = def;
            }
            if (decode.isSkipExpandComponentsEnabled() && needsExpansion(def)) {
                decode.enableSkipExpandComponents(false);
            }
        };
        try {
            decode.addListener(definitions);
            decode.read(new ByteArrayInputStream(data, offset, length), listener);
        } catch (RuntimeException e) {
            if (n[0] < expected) {
                throw new IllegalStateException(
                        "the FIT decoder failed again after " + n[0] + " of " + expected + " messages: "
                                + sdkMessage(e),
                        e);
            }
        }
    }

    /**
     * Gives a decoded message back the fields of the file: the decoder's expansions of components
     * ({@code enhanced_speed} from {@code speed}, {@code data} from {@code data16}, …) are removed,
     * including the values they appended to a field the file already had, and fields without any
     * value are dropped. An encoded copy then decodes to the same values (instead of carrying every
     * expansion twice).
     */
    static void unexpand(Mesg m, MesgDefinition def) {
        m.removeExpandedFields();
        List<Field> empty = null;
        for (Field f : m.getFields()) {
            if (f.getNumValues() == 0) {
                if (empty == null) {
                    empty = new ArrayList<>();
                }
                empty.add(f);
                continue;
            }
            FieldDefinition fd = def == null ? null : def.getField(f.getNum());
            if (fd == null) {
                continue;
            }
            int base = fd.getType() & Fit.BASE_TYPE_NUM_MASK;
            if (base == Fit.BASE_TYPE_STRING || base >= Fit.baseTypeSizes.length || Fit.baseTypeSizes[base] == 0) {
                continue;
            }
            int declared = fd.getSize() / Fit.baseTypeSizes[base];
            if (declared > 0 && f.getNumValues() > declared) {
                m.setField(new TrimmedField(f, declared));
            }
        }
        if (empty != null) {
            for (Field f : empty) {
                m.removeField(f);
            }
        }
    }

    @Override
    public void onMesgDefinition(MesgDefinition def) {
        if (document != null) {
            int local = def.getLocalNum();
            if (local >= 0 && local < localDefinitions.length) {
                localDefinitions[local] = def;
            }
        }
        if (!expanding && needsExpansion(def)) {
            expanding = true;
            decoder.enableSkipExpandComponents(false);
        }
    }

    private static String sdkMessage(RuntimeException e) {
        String m = e.getMessage();
        if (m == null) {
            return e.getClass().getSimpleName();
        }
        String prefix = "FIT decode error: ";
        return m.startsWith(prefix) ? m.substring(prefix.length()) : m;
    }

    @Override
    public void onMesg(Mesg mesg) {
        messageCount++;
        if ((long) messageBase + messageCount > limits.maxMessagesPerDocument()) {
            throw refused(
                    "messages in one FIT input",
                    (long) messageBase + messageCount,
                    limits.maxMessagesPerDocument(),
                    "maxMessagesPerDocument");
        }
        if (document != null) {
            if (mesg.getNum() == MesgNum.RECORD) {
                int r = records.size();
                if (r == recordMessage.length) {
                    recordMessage = java.util.Arrays.copyOf(recordMessage, Math.max(64, r * 2));
                }
                recordMessage[r] = document.size();
            }
        }
        switch (mesg.getNum()) {
            case MesgNum.RECORD:
                onRecord(mesg);
                break;
            case MesgNum.FILE_ID:
                if (fileType == null) {
                    FileIdMesg id = new FileIdMesg(mesg);
                    fileType = id.getType();
                    creatorName = FitDevices.creatorName(id.getManufacturer(), id.getProduct(), id.getProductName());
                }
                hrPlugin.onIncomingMesg(mesg);
                break;
            case MesgNum.HR:
                hrMessageCount++;
                hrPlugin.onIncomingMesg(mesg);
                break;
            case MesgNum.EVENT:
                onEvent(new EventMesg(mesg));
                break;
            case MesgNum.SESSION:
                onSession(new SessionMesg(mesg));
                break;
            case MesgNum.COURSE:
                onCourse(mesg);
                break;
            case MesgNum.COURSE_POINT:
                onCoursePoint(new CoursePointMesg(mesg));
                break;
            case FitLocations.LOCATION_MESG_NUM:
                GPXWaypoint location = FitLocations.fromLocation(mesg);
                if (location != null) {
                    if (locations.size() + coursePoints.size() >= limits.maxWaypointsPerDocument()) {
                        throw refused(
                                "locations and course points in one FIT file",
                                locations.size() + coursePoints.size() + 1L,
                                limits.maxWaypointsPerDocument(),
                                "maxWaypointsPerDocument");
                    }
                    locations.add(location);
                }
                break;
            case MesgNum.DEVICE_INFO:
                deviceInfos.add(new DeviceInfoMesg(mesg));
                break;
            case MesgNum.ACTIVITY:
                onActivity(new ActivityMesg(mesg));
                break;
            case MesgNum.TIMESTAMP_CORRELATION:
                onTimestampCorrelation(new TimestampCorrelationMesg(mesg));
                break;
            default:
                break;
        }
        if (document != null) {
            // after the view took its values: the record is given back the fields of the file in
            // place (nothing else keeps it); any other message is copied first (the hr plugin keeps
            // its messages, expanded, until the merge)
            int num = mesg.getNum();
            Mesg kept = num == MesgNum.FILE_ID || num == MesgNum.HR ? new Mesg(mesg) : mesg;
            if (expanding) {
                // without the expansion, the decoder gave the file's fields and nothing more
                int local = mesg.getLocalNum();
                unexpand(kept, local >= 0 && local < localDefinitions.length ? localDefinitions[local] : null);
            }
            document.add(kept);
        }
    }

    private void onRecord(Mesg m) {
        long n = (long) recordBase + records.size();
        if (n >= limits.maxPointsPerDocument()) {
            throw refused("records in one FIT input", n + 1, limits.maxPointsPerDocument(), "maxPointsPerDocument");
        }
        int i = records.add();
        // one pass over the fields the decoder read, their raw values scaled as the FIT profile
        // (and the SDK's getFieldDoubleValue) does: value / scale - offset; the decoder keeps no
        // invalid value, so a field is there only when it has one
        long time = FitRecords.NO_TIME;
        int lat = FitRecords.NO_POSITION;
        int lon = FitRecords.NO_POSITION;
        boolean hasLat = false;
        boolean hasLon = false;
        double altitude = Double.NaN;
        double enhancedAltitude = Double.NaN;
        double speed = Double.NaN;
        double enhancedSpeed = Double.NaN;
        long seen = 0;
        for (Field f : m.getFields()) {
            int num = f.getNum();
            long bit = readBit(num);
            // the first field of a number only, as the SDK's accessors by field number read it
            if (bit == 0 || (seen & bit) != 0) {
                continue;
            }
            seen |= bit;
            if (f.getNumValues() == 0 || !(f.getRawValue(0) instanceof Number v)) {
                continue;
            }
            switch (num) {
                case RecordMesg.TimestampFieldNum -> time = v.longValue();
                case RecordMesg.PositionLatFieldNum -> {
                    lat = v.intValue();
                    hasLat = true;
                }
                case RecordMesg.PositionLongFieldNum -> {
                    lon = v.intValue();
                    hasLon = true;
                }
                case RecordMesg.AltitudeFieldNum -> altitude = v.doubleValue() / ALTITUDE_SCALE - ALTITUDE_OFFSET_M;
                case RecordMesg.EnhancedAltitudeFieldNum ->
                    enhancedAltitude = v.doubleValue() / ALTITUDE_SCALE - ALTITUDE_OFFSET_M;
                case RecordMesg.SpeedFieldNum -> speed = v.doubleValue() / SPEED_SCALE;
                case RecordMesg.EnhancedSpeedFieldNum -> enhancedSpeed = v.doubleValue() / SPEED_SCALE;
                case RecordMesg.DistanceFieldNum -> records.distM[i] = v.doubleValue() / DISTANCE_SCALE;
                case RecordMesg.HeartRateFieldNum -> records.hrBpm[i] = v.doubleValue();
                case RecordMesg.CadenceFieldNum -> records.cadenceRpm[i] = v.doubleValue();
                case RecordMesg.PowerFieldNum -> records.powerW[i] = v.doubleValue();
                case RecordMesg.TemperatureFieldNum -> records.temperatureC[i] = v.doubleValue();
                default -> {
                    // not read
                }
            }
        }
        records.fitTime[i] = time;
        if (hasLat && hasLon) {
            records.latSc[i] = lat;
            records.lonSc[i] = lon;
        }
        records.eleM[i] = Double.isNaN(enhancedAltitude) ? altitude : enhancedAltitude;
        records.speedMs[i] = Double.isNaN(enhancedSpeed) ? speed : enhancedSpeed;
        records.segment[i] = segmentOfNextRecord(i);
    }

    /** @return a bit of its own for each record field {@link #onRecord} reads, 0 for the others */
    private static long readBit(int fieldNum) {
        return switch (fieldNum) {
            case RecordMesg.TimestampFieldNum -> 1L << 32;
            case RecordMesg.EnhancedSpeedFieldNum -> 1L << 33;
            case RecordMesg.EnhancedAltitudeFieldNum -> 1L << 34;
            default -> fieldNum >= 0 && fieldNum <= RecordMesg.TemperatureFieldNum ? 1L << fieldNum : 0L;
        };
    }

    /** FIT profile scale of {@code altitude} and {@code enhanced_altitude} (metres × 5). */
    private static final double ALTITUDE_SCALE = 5;

    /** FIT profile offset of {@code altitude} and {@code enhanced_altitude}, metres. */
    private static final double ALTITUDE_OFFSET_M = 500;

    /** FIT profile scale of {@code speed} and {@code enhanced_speed} (m/s × 1000). */
    private static final double SPEED_SCALE = 1000;

    /** FIT profile scale of {@code distance} (m × 100). */
    private static final double DISTANCE_SCALE = 100;

    /**
     * The segment of the record being added: the one place where records get their segment index.
     * A timer start that follows a timer stop ({@link #onEvent}) starts a new segment at the next
     * record (not before the first one).
     *
     * @param i the index of the record
     * @return its segment index
     */
    private int segmentOfNextRecord(int i) {
        if (newSegmentPending) {
            newSegmentPending = false;
            if (i > 0) {
                segment++;
            }
        }
        return segment;
    }

    private void onEvent(EventMesg e) {
        if (e.getEvent() != Event.TIMER || e.getEventType() == null) {
            return;
        }
        EventType t = e.getEventType();
        DateTime when = e.getTimestamp();
        boolean isStop = t == EventType.STOP
                || t == EventType.STOP_ALL
                || t == EventType.STOP_DISABLE
                || t == EventType.STOP_DISABLE_ALL;
        if (when != null && (t == EventType.START || isStop)) {
            timerEvents.add(new TimerEvent(when.getTimestamp(), t == EventType.START));
        }
        if (t == EventType.START) {
            if (timerStopped) {
                newSegmentPending = true;
            }
            timerStopped = false;
        } else if (isStop) {
            timerStopped = true;
        }
    }

    private void onActivity(ActivityMesg a) {
        DateTime ts = a.getTimestamp();
        Long local = a.getLocalTimestamp();
        if (ts != null && local != null && localOffsetS == null && ts.getTimestamp() >= FitUnits.MIN_UTC_FIT_S) {
            long offset = local - ts.getTimestamp();
            // real offsets are within ±18 h (java.time's range); anything else is a broken field
            if (Math.abs(offset) <= 18 * 3600) {
                localOffsetS = offset;
            }
        }
    }

    private void onSession(SessionMesg s) {
        if (sessionName == null
                && s.getSportProfileName() != null
                && !s.getSportProfileName().isBlank()) {
            sessionName = s.getSportProfileName().trim();
        }
        DateTime start = s.getStartTime();
        if (start == null) {
            start = s.getTimestamp();
        }
        if (start != null) {
            if (sessions.size() >= limits.maxPathsPerDocument()) {
                throw refused(
                        "sessions in one FIT file",
                        sessions.size() + 1L,
                        limits.maxPathsPerDocument(),
                        "maxPathsPerDocument");
            }
            sessions.add(new Session(start.getTimestamp(), sportName(s.getSport()), totals(s)));
        }
    }

    private static FitSessionTotals totals(SessionMesg s) {
        Float maxSpeed = s.getEnhancedMaxSpeed();
        if (maxSpeed == null) {
            maxSpeed = s.getMaxSpeed();
        }
        return new FitSessionTotals(
                num(s.getTotalTimerTime()),
                num(s.getTotalElapsedTime()),
                num(s.getTotalDistance()),
                num(s.getTotalAscent()),
                num(s.getTotalDescent()),
                num(maxSpeed),
                num(s.getAvgCadence()),
                num(s.getAvgPower()),
                num(s.getAvgHeartRate()),
                num(s.getTotalCalories()),
                num(s.getMaxPower()),
                num(s.getNormalizedPower()),
                num(s.getThresholdPower()),
                num(s.getIntensityFactor()),
                num(s.getTrainingStressScore()));
    }

    private static double num(Number n) {
        return n == null ? Double.NaN : n.doubleValue();
    }

    private void onCourse(Mesg mesg) {
        com.garmin.fit.CourseMesg c = new com.garmin.fit.CourseMesg(mesg);
        if (c.getName() != null && courseName == null) {
            courseName = c.getName();
        }
        if (c.getSport() != null && courseSport == null) {
            courseSport = sportName(c.getSport());
        }
    }

    private void onCoursePoint(CoursePointMesg p) {
        Integer lat = p.getPositionLat();
        Integer lon = p.getPositionLong();
        if (lat == null || lon == null) {
            return;
        }
        if (coursePoints.size() >= limits.maxWaypointsPerDocument()) {
            throw refused(
                    "course points in one FIT file",
                    coursePoints.size() + 1L,
                    limits.maxWaypointsPerDocument(),
                    "maxWaypointsPerDocument");
        }
        DateTime t = p.getTimestamp();
        coursePoints.add(new CoursePoint(
                p.getName(),
                lat,
                lon,
                t == null ? FitRecords.NO_TIME : t.getTimestamp(),
                FitLocations.symbol(p.getType())));
    }

    private void onTimestampCorrelation(TimestampCorrelationMesg m) {
        DateTime utc = m.getTimestamp();
        DateTime system = m.getSystemTimestamp();
        if (utc != null && system != null && systemTimeOffsetS == Long.MIN_VALUE) {
            systemTimeOffsetS = utc.getTimestamp() - system.getTimestamp();
        }
    }

    /** A limit passed at the current message: names the byte reached and the message and record index. */
    private LimitExceededException refused(String unit, long count, long limit, String name) {
        String where = String.format(
                Locale.ROOT,
                "byte %d, message %d, record %d",
                input.position(),
                (long) messageBase + messageCount - 1,
                (long) recordBase + records.size());
        return LimitExceededException.ofRead(source, unit, count, false, limit, "ReadLimits." + name, where);
    }

    static String sportName(Sport sport) {
        return sport == null || sport == Sport.INVALID ? null : sport.name().toLowerCase(Locale.ROOT);
    }

    /** Runs the SDK's HR merge on the timed records when the file has {@code hr} messages. */
    private void mergeHeartRates() {
        if (hrMessageCount == 0) {
            return;
        }
        int n = records.size();
        List<Mesg> timed = new ArrayList<>(n);
        int[] index = new int[n];
        for (int i = 0; i < n; i++) {
            long t = records.fitTime[i];
            if (t != FitRecords.NO_TIME) {
                RecordMesg r = new RecordMesg();
                r.setTimestamp(new DateTime(t));
                index[timed.size()] = i;
                timed.add(r);
            }
        }
        hrPlugin.onBroadcast(timed);
        for (int k = 0; k < timed.size(); k++) {
            Short hr = new RecordMesg(timed.get(k)).getHeartRate();
            if (hr != null) {
                records.hrBpm[index[k]] = hr;
            }
        }
    }

    /**
     * @param fitTime a raw record timestamp
     * @return seconds since the Unix epoch, or {@code NaN} when missing or device-relative without
     *     a timestamp correlation to convert it
     */
    double unixSeconds(long fitTime) {
        if (fitTime == FitRecords.NO_TIME) {
            return Double.NaN;
        }
        if (fitTime >= FitUnits.MIN_UTC_FIT_S) {
            return FitUnits.fitToUnixSeconds(fitTime);
        }
        if (systemTimeOffsetS != Long.MIN_VALUE) {
            return FitUnits.fitToUnixSeconds(fitTime + systemTimeOffsetS);
        }
        return Double.NaN;
    }

    /** @return the record columns */
    FitRecords records() {
        return records;
    }

    /** @return the sessions in file order (each with a start time) */
    List<Session> sessions() {
        return sessions;
    }

    /** @return the timer start/stop events, in file order */
    List<TimerEvent> timerEvents() {
        return timerEvents;
    }

    /** @return the device_info messages, in file order */
    List<DeviceInfoMesg> deviceInfos() {
        return deviceInfos;
    }

    /** @return local time minus UTC from the activity message, seconds, {@code null} when absent */
    Long localOffsetS() {
        return localOffsetS;
    }

    /** @return the course points */
    List<CoursePoint> coursePoints() {
        return coursePoints;
    }

    /** @return the {@code location} messages with a position, as waypoints ({@link FitLocations}) */
    List<GPXWaypoint> locations() {
        return locations;
    }

    /** @return the file_id type, {@code null} when absent */
    File fileType() {
        return fileType;
    }

    /** @return the course name, {@code null} when absent */
    String courseName() {
        return courseName;
    }

    /** @return the device that made the file, from file_id ({@link FitDevices#creatorName}), or null */
    String creatorName() {
        return creatorName;
    }

    /** @return the first session's sport profile name ("Road", "Zwift"), {@code null} when absent */
    String sessionName() {
        return sessionName;
    }

    /** @return the course sport in lower case, {@code null} when absent */
    String courseSport() {
        return courseSport;
    }

    /** @return how many {@code hr} messages the file has */
    int hrMessageCount() {
        return hrMessageCount;
    }

    /**
     * @param record a record index (in {@link #records()} order)
     * @return the index of its message in the document (only when messages are kept)
     */
    int recordMessage(int record) {
        return recordMessage[record];
    }

    /** @return how many messages were decoded */
    int messageCount() {
        return messageCount;
    }

    /** A copy of a field with only its first values (those the file declared). */
    private static final class TrimmedField extends Field {
        TrimmedField(Field f, int count) {
            super(f);
            while (values.size() > count) {
                values.remove(values.size() - 1);
            }
        }
    }

    /** A byte array stream that tells how far the decoder has read. */
    private static final class PositionStream extends ByteArrayInputStream {
        PositionStream(byte[] buf, int offset, int length) {
            super(buf, offset, length);
        }

        long position() {
            return pos;
        }
    }
}
