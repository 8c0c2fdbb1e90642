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

    private final FitRecords records = new FitRecords();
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

    /** The definition of each kept message, in order (only when messages are kept). */
    private final List<MesgDefinition> definitions = new ArrayList<>();

    private FitDecodedFile(FitDocument.Builder document) {
        this.document = document;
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
     * @param document when not {@code null}, receives every decoded message (its expanded fields
     *     removed once the file is decoded)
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
        FitDecodedFile file = new FitDecodedFile(document);
        int firstMessage = document == null ? 0 : document.size();
        if (document != null) {
            document.startPart();
        }
        PositionStream in = new PositionStream(data, part.offset(), part.end() - part.offset());
        file.limits = limits;
        file.source = source;
        file.messageBase = messageBase;
        file.recordBase = recordBase;
        file.input = in;
        Decode decode = new Decode();
        try {
            if (document != null) {
                decode.read(in, file, file);
            } else {
                decode.read(in, file);
            }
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
        if (document != null) {
            List<Mesg> all = document.messagesFrom(firstMessage);
            for (int i = 0; i < all.size(); i++) {
                unexpand(all.get(i), file.definitions.get(i));
            }
        }
        return file;
    }

    /**
     * Gives a decoded message back the fields of the file: the decoder's expansions of components
     * ({@code enhanced_speed} from {@code speed}, {@code data} from {@code data16}, …) are removed,
     * including the values they appended to a field the file already had, and fields without any
     * value are dropped. An encoded copy then decodes to the same values (instead of carrying every
     * expansion twice).
     */
    private static void unexpand(Mesg m, MesgDefinition def) {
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
        int local = def.getLocalNum();
        if (local >= 0 && local < localDefinitions.length) {
            localDefinitions[local] = def;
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
            document.add(mesg);
            int local = mesg.getLocalNum();
            definitions.add(local >= 0 && local < localDefinitions.length ? localDefinitions[local] : null);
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
    }

    private void onRecord(Mesg m) {
        long n = (long) recordBase + records.size();
        if (n >= limits.maxPointsPerDocument()) {
            throw refused("records in one FIT input", n + 1, limits.maxPointsPerDocument(), "maxPointsPerDocument");
        }
        int i = records.add();
        Long ts = m.getFieldLongValue(RecordMesg.TimestampFieldNum);
        if (ts != null) {
            records.fitTime[i] = ts;
        }
        Integer lat = m.getFieldIntegerValue(RecordMesg.PositionLatFieldNum);
        Integer lon = m.getFieldIntegerValue(RecordMesg.PositionLongFieldNum);
        if (lat != null && lon != null) {
            records.latSc[i] = lat;
            records.lonSc[i] = lon;
        }
        records.eleM[i] = first(
                m.getFieldDoubleValue(RecordMesg.EnhancedAltitudeFieldNum),
                m.getFieldDoubleValue(RecordMesg.AltitudeFieldNum));
        records.speedMs[i] = first(
                m.getFieldDoubleValue(RecordMesg.EnhancedSpeedFieldNum),
                m.getFieldDoubleValue(RecordMesg.SpeedFieldNum));
        records.distM[i] = first(m.getFieldDoubleValue(RecordMesg.DistanceFieldNum), null);
        records.hrBpm[i] = first(m.getFieldDoubleValue(RecordMesg.HeartRateFieldNum), null);
        records.cadenceRpm[i] = first(m.getFieldDoubleValue(RecordMesg.CadenceFieldNum), null);
        records.powerW[i] = first(m.getFieldDoubleValue(RecordMesg.PowerFieldNum), null);
        records.temperatureC[i] = first(m.getFieldDoubleValue(RecordMesg.TemperatureFieldNum), null);
        if (newSegmentPending) {
            newSegmentPending = false;
            if (i > 0) {
                segment++;
            }
        }
        records.segment[i] = segment;
    }

    private static double first(Double a, Double b) {
        if (a != null && !a.isNaN()) {
            return a;
        }
        return b == null ? Double.NaN : b;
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
