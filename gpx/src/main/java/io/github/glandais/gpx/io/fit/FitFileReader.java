package io.github.glandais.gpx.io.fit;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * Reads FIT activity and course files (and any FIT file with {@code record} messages) into a {@link
 * GPX}, with the Garmin FIT SDK.
 *
 * <p>What is read, per {@code record}: position (semicircles → degrees), altitude ({@code
 * enhanced_altitude} preferred over {@code altitude}), time (UTC; whole seconds), speed ({@code
 * enhanced_speed} preferred), heart rate, cadence, power and temperature. The file's distance is not
 * kept: {@link GPXPath#computeArrays()} recomputes it from the positions. Missing values stay
 * missing ({@code NaN}), never 0.
 *
 * <p>Decisions:
 *
 * <ul>
 *   <li><b>Paths.</b> One {@link GPXPath} (type {@link PathType#TRACK}) per FIT file, and per
 *       session when a file has several (multisport: records are assigned to the session whose
 *       start time is the latest one not after theirs). Chained FIT files (several FIT files
 *       concatenated in one input) are read one after the other; a file without records (settings,
 *       monitoring, workout) gives no path. The path's activity type is the session's (or course's)
 *       sport in lower case, e.g. {@code "cycling"}; its name is the course name for courses.
 *   <li><b>Segments.</b> A timer start that follows a timer stop starts a new segment (as
 *       GPSBabel does), so pauses survive a FIT → GPX conversion as {@code <trkseg>}s, and the move
 *       across the pause is a gap, not travel distance ({@link GPXPath#computeArrays()}) — unless the
 *       records' own {@code distance} grew across it by at least half the straight line between the
 *       two records (which lie at least {@value #MIN_COUNTED_MOVE_M} m apart): the device (or a
 *       writer emulating auto-pause over a long sampling interval) counted that move, so it stays in
 *       the segment.
 *   <li><b>Records without position</b>: see {@link PositionlessRecords}; skipped and counted by
 *       default ({@link FitReadResult}).
 *   <li><b>HR-only messages.</b> {@code hr} messages (heart rate stored by the strap and sent after
 *       the activity) are merged into the records by timestamp with the SDK's own {@code
 *       HrToRecordMesgBroadcastPlugin}: each record gets the rounded mean of the beats between the
 *       previous record and itself, replacing the record's own value (as the SDK does).
 *   <li><b>Device time.</b> Timestamps below 0x10000000 are device-relative; they are converted with
 *       the file's {@code timestamp_correlation} message when there is one, and otherwise left
 *       missing (never a 1990 date).
 *   <li><b>Course points</b> become {@link GPXWaypoint}s (name, position, time; the course point
 *       type, e.g. {@code summit}, as the symbol).
 *   <li><b>Locations</b> (message {@code location} of a FIT Locations file: a device's saved places)
 *       become {@link GPXWaypoint}s (name, position, altitude, time, description).
 * </ul>
 *
 * <p>Glitches (both modes): FIT's invalid position (0x7FFFFFFF) or one outside the globe is a
 * record without position; an altitude outside {@link GpsSpikeFilter#isPlausibleElevation} (such as
 * the −500 m of a raw 0) is read as missing; GPS spikes, positions at (0, 0), time glitches and
 * position jumps are reported in {@link FitReadResult#warnings()} and kept as read.
 *
 * <p>Errors: an input that is empty, not FIT, has a bad header or header CRC, is truncated, has a
 * bad file CRC, or that the SDK cannot decode raises a {@link FitFormatException} naming the source
 * and the byte offset (and the message index once decoding has started). The {@linkplain #lenient()
 * lenient} reader instead keeps everything decoded before the problem and reports it in {@link
 * FitReadResult#warnings()} (like GPSBabel's {@code recoverymode}); an input whose first header is
 * not FIT still fails.
 *
 * <p>Instances are immutable and thread-safe.
 *
 * <pre>{@code
 * GPX gpx = new FitFileReader().read(Path.of("ride.fit"));
 * FitReadResult r = FitFileReader.lenient().readDetailed(Path.of("broken.fit"));
 * }</pre>
 */
public final class FitFileReader {

    private static final GpsSpikeFilter SPIKES = new GpsSpikeFilter();
    private static final PowerSpikeFilter POWER_SPIKES = new PowerSpikeFilter();

    /** Data-quality warnings are no longer added once the warnings hold this many. */
    private static final int MAX_QUALITY_WARNINGS = 100;

    private final boolean lenient;
    private final PositionlessRecords positionless;
    private final ReadLimits limits;
    private final boolean keepDocument;

    /** A strict reader that skips records without position, with the default {@link ReadLimits}. */
    public FitFileReader() {
        this(false, PositionlessRecords.SKIP, ReadLimits.defaults(), false);
    }

    private FitFileReader(boolean lenient, PositionlessRecords positionless, ReadLimits limits, boolean keepDocument) {
        this.lenient = lenient;
        this.positionless = Objects.requireNonNull(positionless, "positionless");
        this.limits = Objects.requireNonNull(limits, "limits");
        this.keepDocument = keepDocument;
    }

    /** @return a lenient reader: keeps what could be decoded before a truncation or corruption */
    public static FitFileReader lenient() {
        return new FitFileReader(true, PositionlessRecords.SKIP, ReadLimits.defaults(), false);
    }

    /**
     * @param policy what to do with records that have no position
     * @return a reader like this one with that policy
     */
    public FitFileReader withPositionlessRecords(PositionlessRecords policy) {
        return new FitFileReader(lenient, policy, limits, keepDocument);
    }

    /**
     * The bounds of one input: its bytes ({@link ReadLimits#maxFitBytes()}, checked against the
     * file's size and each header's declared data size before the data is read, then while reading
     * a stream), messages, records (points per document and per path), sessions (paths) and course
     * points (waypoints), counted as they are decoded. Past a limit the read stops with a {@link
     * LimitExceededException} naming the source, the limit and the byte offset (and message and
     * record index), in lenient mode too.
     *
     * @param limits the bounds
     * @return a reader like this one with those limits
     */
    public FitFileReader withReadLimits(ReadLimits limits) {
        return new FitFileReader(lenient, positionless, limits, keepDocument);
    }

    /** @return the bounds of one input */
    public ReadLimits getReadLimits() {
        return limits;
    }

    /**
     * A reader like this one that also keeps the SDK's decoded messages ({@link
     * FitReadResult#document()}), what a FIT → FIT operation edits. Off by default: the reader then
     * also encodes every message (the unchanged document's bytes) and keeps the input. Positionless records are then always skipped
     * in the view ({@link PositionlessRecords#SKIP}): each point of the view is one record of the
     * document, which never gains a position it did not have.
     *
     * @return the reader
     */
    public FitFileReader keepingDocument() {
        return new FitFileReader(lenient, PositionlessRecords.SKIP, limits, true);
    }

    /** @return whether this reader keeps the {@link FitDocument} */
    public boolean isKeepingDocument() {
        return keepDocument;
    }

    /** @return whether this reader is lenient */
    public boolean isLenient() {
        return lenient;
    }

    /** @return the policy for records without position */
    public PositionlessRecords getPositionlessRecords() {
        return positionless;
    }

    /**
     * @param file a FIT file
     * @return its content
     * @throws FitFormatException when the file is not a readable FIT file (strict mode)
     * @throws IOException when it cannot be read
     */
    public GPX read(Path file) throws IOException {
        return readDetailed(file).gpx();
    }

    /**
     * @param in a FIT stream, read to its end (not closed)
     * @param sourceName the name used in error messages
     * @return its content
     * @throws FitFormatException when the stream is not readable FIT (strict mode)
     * @throws IOException when it cannot be read
     */
    public GPX read(InputStream in, String sourceName) throws IOException {
        return readDetailed(in, sourceName).gpx();
    }

    /**
     * @param file a FIT file
     * @return its content with counts and warnings
     * @throws FitFormatException when the file is not a readable FIT file (strict mode)
     * @throws IOException when it cannot be read
     */
    public FitReadResult readDetailed(Path file) throws IOException {
        long size = Files.size(file);
        if (size > limits.maxFitBytes()) {
            throw LimitExceededException.ofRead(
                    file.toString(),
                    "bytes in one FIT input",
                    size,
                    false,
                    limits.maxFitBytes(),
                    "ReadLimits.maxFitBytes",
                    "byte 0 (the file's size)");
        }
        try (InputStream in = Files.newInputStream(file)) {
            return readDetailed(readFit(in, file.toString(), size), file.toString());
        }
    }

    /**
     * @param in a FIT stream, read to its end (not closed)
     * @param sourceName the name used in error messages
     * @return its content with counts and warnings
     * @throws FitFormatException when the stream is not readable FIT (strict mode)
     * @throws IOException when it cannot be read
     */
    public FitReadResult readDetailed(InputStream in, String sourceName) throws IOException {
        return readDetailed(readFit(in, sourceName, -1), sourceName);
    }

    /**
     * Reads the whole input (at most {@link ReadLimits#maxFitBytes()}), after checking that it starts
     * with a FIT header: a large file that is not FIT (a video, a GPX) is refused after 12 bytes
     * instead of being loaded, a header declaring more data than the limit before its data is read.
     * A file whose size is known is read into one array of that size (no copies).
     *
     * @param knownSize the size of the file, {@code -1} for a stream
     */
    private byte[] readFit(InputStream in, String sourceName, long knownSize) throws IOException {
        byte[] head = in.readNBytes(FitContainer.MIN_HEADER_SIZE);
        boolean fit = head.length == FitContainer.MIN_HEADER_SIZE
                && head[8] == '.'
                && head[9] == 'F'
                && head[10] == 'I'
                && head[11] == 'T';
        if (!fit) {
            return head; // FitContainer reports what is wrong with it
        }
        long declared = (head[0] & 0xFFL)
                + ((head[4] & 0xFFL) | (head[5] & 0xFFL) << 8 | (head[6] & 0xFFL) << 16 | (head[7] & 0xFFL) << 24)
                + 2;
        long max = limits.maxFitBytes();
        if (declared > max) {
            throw LimitExceededException.ofRead(
                    sourceName,
                    "bytes in one FIT input (header size, data size declared at bytes 4-7, CRC)",
                    declared,
                    false,
                    max,
                    "ReadLimits.maxFitBytes",
                    "byte 4");
        }
        byte[] start = head;
        if (knownSize > head.length && knownSize <= max) {
            start = Arrays.copyOf(head, (int) knownSize);
            int n = in.readNBytes(start, head.length, start.length - head.length);
            if (n < start.length - head.length) {
                return Arrays.copyOf(start, head.length + n); // shorter than its size said
            }
            int next = in.read();
            if (next < 0) {
                return start;
            }
            // the file grew while read: read on, as a stream
            start = Arrays.copyOf(start, start.length + 1);
            start[start.length - 1] = (byte) next;
        }
        byte[] rest = in.readNBytes((int) Math.min(Integer.MAX_VALUE - 16, Math.max(0, max - start.length + 1)));
        if (start.length + (long) rest.length > max) {
            throw LimitExceededException.ofRead(
                    sourceName,
                    "bytes in one FIT input",
                    start.length + (long) rest.length,
                    true,
                    max,
                    "ReadLimits.maxFitBytes",
                    "byte " + max);
        }
        byte[] all = Arrays.copyOf(start, start.length + rest.length);
        System.arraycopy(rest, 0, all, start.length, rest.length);
        return all;
    }

    private FitReadResult readDetailed(byte[] input, String sourceName) throws FitFormatException {
        List<String> warnings = new ArrayList<>();
        FitDocument.Builder document = keepDocument ? new FitDocument.Builder() : null;
        List<FitDecodedFile> files = decode(input, sourceName, warnings, document);
        // the input is needed past this point only by the document: released otherwise (a large
        // file's bytes would stay beside its columns while the paths are built)
        byte[] data = document == null ? null : input;
        input = null;
        GPX gpx = new GPX();
        int recordCount = 0;
        int[] counts = new int[2]; // without position, skipped
        int hr = 0;
        List<FitSource> sources = new ArrayList<>();
        for (FitDecodedFile f : files) {
            recordCount += f.records().size();
            hr += f.hrMessageCount();
            if (gpx.getName() == null && f.courseName() != null) {
                gpx.setName(f.courseName());
            }
            int firstPath = gpx.getPaths().size();
            toPaths(f, gpx.getPaths(), sources, counts, sourceName, document);
            for (int k = firstPath; k < gpx.getPaths().size(); k++) {
                GPXPath path = gpx.getPaths().get(k);
                SpikeReport.Finding ele = GpsSpikeFilter.clearImplausibleElevations(path);
                if (ele.found()) {
                    path.computeArrays();
                }
                for (String w : GpsSpikeFilter.readerWarnings(k, ele, SPIKES.detect(path))) {
                    if (warnings.size() < MAX_QUALITY_WARNINGS) {
                        warnings.add(w);
                    }
                }
                for (String w : POWER_SPIKES.detect(path).describe()) {
                    if (warnings.size() < MAX_QUALITY_WARNINGS) {
                        warnings.add(GpsSpikeFilter.label(k, path.getName()) + w);
                    }
                }
            }
            for (FitDecodedFile.CoursePoint cp : f.coursePoints()) {
                double lat = FitUnits.semicirclesToDeg(cp.latSc());
                double lon = FitUnits.semicirclesToDeg(cp.lonSc());
                if (lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180) {
                    double t = f.unixSeconds(cp.fitTime());
                    Instant time = Double.isNaN(t) ? null : GPXPath.toInstant(t);
                    gpx.getWaypoints().add(new GPXWaypoint(cp.name(), lat, lon, Double.NaN, time, null, cp.symbol()));
                }
            }
            // a Locations file's saved places (message location)
            gpx.getWaypoints().addAll(f.locations());
        }
        describe(gpx, files);
        return new FitReadResult(
                gpx,
                recordCount,
                counts[0],
                counts[1],
                hr,
                warnings,
                sources,
                document == null ? null : document.build(data));
    }

    /**
     * The document's metadata from the file: creator = the device of {@code file_id} ({@link
     * FitDevices#creatorName}), time = the start of the first path, name = the course name, else the
     * session's sport profile name (else the sport) and the start date.
     */
    private static void describe(GPX gpx, List<FitDecodedFile> files) {
        if (files.isEmpty()) {
            return;
        }
        FitDecodedFile first = files.get(0);
        if (first.creatorName() != null) {
            gpx.setCreator(first.creatorName());
        }
        Instant start = null;
        String sport = null;
        for (GPXPath p : gpx.getPaths()) {
            Instant t = p.getStartTime().orElse(null);
            if (t != null && (start == null || t.isBefore(start))) {
                start = t;
                sport = p.getActivityType();
            }
        }
        if (start != null) {
            gpx.setTime(start);
        }
        if (gpx.getName() == null && start != null) {
            String what = first.sessionName() != null ? first.sessionName() : sport;
            if (what != null && !what.isBlank()) {
                Long offset = first.localOffsetS();
                Instant local = offset == null ? start : start.plusSeconds(offset);
                String w = what.replace('_', ' ');
                if (w.equals(w.toUpperCase(java.util.Locale.ROOT))) {
                    w = w.toLowerCase(java.util.Locale.ROOT); // "ROAD" -> "Road"
                }
                String label = w.substring(0, 1).toUpperCase(java.util.Locale.ROOT) + w.substring(1);
                gpx.setName(label.replace('_', ' ') + " "
                        + local.atOffset(ZoneOffset.UTC).toLocalDate());
            }
        }
    }

    /** Checks the container and decodes every chained file (package access for tests). */
    List<FitDecodedFile> decode(byte[] data, String sourceName, List<String> warnings) throws FitFormatException {
        return decode(data, sourceName, warnings, null);
    }

    private List<FitDecodedFile> decode(
            byte[] data, String sourceName, List<String> warnings, FitDocument.Builder document)
            throws FitFormatException {
        List<FitContainer.Part> parts = FitContainer.split(data, sourceName, lenient, warnings);
        List<FitDecodedFile> files = new ArrayList<>(parts.size());
        int messages = 0;
        int records = 0;
        for (FitContainer.Part part : parts) {
            FitDecodedFile f = FitDecodedFile.decode(
                    data, part, sourceName, lenient, messages, records, warnings, limits, document);
            messages += f.messageCount();
            records += f.records().size();
            files.add(f);
        }
        return files;
    }

    private void toPaths(
            FitDecodedFile f,
            List<GPXPath> out,
            List<FitSource> sources,
            int[] counts,
            String sourceName,
            FitDocument.Builder document) {
        FitRecords r = f.records();
        int n = r.size();
        if (n == 0) {
            return;
        }
        List<FitDecodedFile.Session> sessions = new ArrayList<>(f.sessions());
        sessions.sort((a, b) -> Long.compare(a.startFitS(), b.startFitS()));
        int[] sessionOf = new int[n];
        if (sessions.size() > 1) {
            int s = 0;
            for (int i = 0; i < n; i++) {
                long t = r.fitTime[i];
                if (t != FitRecords.NO_TIME) {
                    while (s + 1 < sessions.size() && t >= sessions.get(s + 1).startFitS()) {
                        s++;
                    }
                }
                sessionOf[i] = s;
            }
        }
        int from = 0;
        for (int i = 1; i <= n; i++) {
            if (i == n || sessionOf[i] != sessionOf[from]) {
                String sport = !sessions.isEmpty()
                        ? sessions.get(Math.min(sessionOf[from], sessions.size() - 1))
                                .sport()
                        : f.courseSport();
                int[] kept = new int[i - from];
                GPXPath path = toPath(f, from, i, sport, counts, kept);
                if (path != null && path.size() > limits.maxPointsPerPath()) {
                    throw LimitExceededException.ofRead(
                            sourceName,
                            "points in one path (session)",
                            path.size(),
                            false,
                            limits.maxPointsPerPath(),
                            "ReadLimits.maxPointsPerPath",
                            "record " + from);
                }
                if (path != null && out.size() >= limits.maxPathsPerDocument()) {
                    throw LimitExceededException.ofRead(
                            sourceName,
                            "paths (sessions) in one FIT input",
                            out.size() + 1L,
                            false,
                            limits.maxPathsPerDocument(),
                            "ReadLimits.maxPathsPerDocument",
                            "record " + from);
                }
                if (path != null) {
                    if (sessions.size() > 1 && path.getName() == null) {
                        // multisport: one path per session, named by sport and session
                        path.setName((sport == null ? "session" : sport) + " (session " + (sessionOf[from] + 1) + ")");
                    }
                    out.add(path);
                    if (document != null) {
                        int[] messages = new int[path.size()];
                        for (int k = 0; k < messages.length; k++) {
                            messages[k] = f.recordMessage(kept[k]);
                        }
                        document.addPath(messages);
                    }
                    FitSessionTotals totals = sessions.isEmpty()
                            ? null
                            : sessions.get(Math.min(sessionOf[from], sessions.size() - 1))
                                    .totals();
                    sources.add(source(f, from, i, totals, kept, path.size()));
                }
                from = i;
            }
        }
    }

    /**
     * The source of records [from, to): the timer events between its first and last timed record
     * (the last one before it moved to its first time, so that the timer state is known there), the
     * file's device_info messages, the activity's local offset and the session's totals.
     */
    private static FitSource source(
            FitDecodedFile f, int from, int to, FitSessionTotals totals, int[] kept, int keptCount) {
        FitRecords r = f.records();
        double[] distances = new double[keptCount];
        double[] speeds = new double[keptCount];
        for (int k = 0; k < keptCount; k++) {
            distances[k] = r.distM[kept[k]];
            speeds[k] = r.speedMs[kept[k]];
        }
        long t0 = Long.MAX_VALUE;
        long t1 = Long.MIN_VALUE;
        boolean speed = false;
        for (int i = from; i < to; i++) {
            double u = f.unixSeconds(r.fitTime[i]);
            if (!Double.isNaN(u)) {
                long t = FitUnits.unixToFitSeconds(u);
                t0 = Math.min(t0, t);
                t1 = Math.max(t1, t);
            }
            speed |= !Double.isNaN(r.speedMs[i]);
        }
        List<long[]> events = new ArrayList<>();
        long[] before = null;
        if (t0 <= t1) {
            for (FitDecodedFile.TimerEvent e : f.timerEvents()) {
                double u = f.unixSeconds(e.fitTime());
                if (Double.isNaN(u)) {
                    continue;
                }
                long t = FitUnits.unixToFitSeconds(u);
                long[] ev = {t, e.start() ? 1 : 0};
                if (t < t0) {
                    before = new long[] {t0, ev[1]};
                } else if (t <= t1) {
                    events.add(ev);
                }
            }
        }
        if (before != null) {
            events.add(0, before);
        }
        events.sort((a, b) -> Long.compare(a[0], b[0])); // stable: file order among equal times
        long[] times = new long[events.size()];
        boolean[] starts = new boolean[events.size()];
        for (int k = 0; k < times.length; k++) {
            times[k] = events.get(k)[0];
            starts[k] = events.get(k)[1] == 1;
        }
        Long offset = f.localOffsetS();
        return new FitSource(
                times,
                starts,
                f.deviceInfos(),
                offset == null ? null : ZoneOffset.ofTotalSeconds(offset.intValue()),
                totals,
                speed,
                distances,
                speeds);
    }

    /**
     * The path of records [from, to): the records kept (with a position, or held ones) are counted
     * first, then each column is written once, at its final size, and handed over to the path
     * ({@link GPXPath#replaceAll}); a column without any value is left out, as {@link GPXPath#set}
     * would.
     *
     * @param kept receives the index of the record of each point ({@code to - from} slots; the
     *     path's size are used)
     * @return the path, {@code null} when no record is kept
     */
    private GPXPath toPath(FitDecodedFile f, int from, int to, String sport, int[] counts, int[] kept) {
        FitRecords r = f.records();
        int firstFix = -1;
        for (int i = from; i < to; i++) {
            if (r.hasPosition(i)) {
                firstFix = i;
                break;
            }
        }
        int m = 0;
        for (int i = from; i < to; i++) {
            if (!r.hasPosition(i)) {
                counts[0]++;
                if (positionless == PositionlessRecords.SKIP || firstFix < 0) {
                    counts[1]++;
                    continue;
                }
                // held: the last position before it, the first one before the first fix
            }
            kept[m++] = i;
        }
        if (m == 0) {
            return null;
        }
        double[] lat = new double[m];
        double[] lon = new double[m];
        int[] segments = new int[m];
        int heldLat = r.latSc[firstFix];
        int heldLon = r.lonSc[firstFix];
        int segmentBase = r.segment[kept[0]];
        int joined = 0;
        for (int k = 0; k < m; k++) {
            int i = kept[k];
            if (r.hasPosition(i)) {
                heldLat = r.latSc[i];
                heldLon = r.lonSc[i];
            }
            lat[k] = FitUnits.semicirclesToDeg(heldLat);
            lon[k] = FitUnits.semicirclesToDeg(heldLon);
            // a timer break across which the records' own distance grew: travel, not a gap
            if (k > 0 && r.segment[i] != r.segment[kept[k - 1]] && deviceCountedTheMove(r, kept[k - 1], i)) {
                joined += r.segment[i] - r.segment[kept[k - 1]];
            }
            segments[k] = r.segment[i] - segmentBase - joined;
        }
        double[][] columns = new double[PropertyKeys.COUNT][];
        columns[PropertyKeys.lat.ordinal()] = lat;
        columns[PropertyKeys.lon.ordinal()] = lon;
        double[] time = new double[m];
        boolean timed = false;
        for (int k = 0; k < m; k++) {
            time[k] = f.unixSeconds(r.fitTime[kept[k]]);
            timed |= !Double.isNaN(time[k]);
        }
        columns[PropertyKeys.time.ordinal()] = timed ? time : null;
        columns[PropertyKeys.ele.ordinal()] = column(r.eleM, kept, m);
        columns[PropertyKeys.speed.ordinal()] = column(r.speedMs, kept, m);
        columns[PropertyKeys.heartRate.ordinal()] = column(r.hrBpm, kept, m);
        columns[PropertyKeys.cadence.ordinal()] = column(r.cadenceRpm, kept, m);
        columns[PropertyKeys.power.ordinal()] = column(r.powerW, kept, m);
        columns[PropertyKeys.temperature.ordinal()] = column(r.temperatureC, kept, m);
        GPXPath path = new GPXPath(f.courseName(), PathType.TRACK);
        path.setActivityType(sport);
        path.replaceAll(m, columns, segments);
        path.computeArrays();
        return path;
    }

    /**
     * Whether a timer stop/start between records {@code a} and {@code b} was travelled: both carry a
     * distance and a position, they lie at least {@value #MIN_COUNTED_MOVE_M} m apart, and the
     * recorded distance grew by at least half the straight line between them (the device, or the
     * writer that emulated an auto-pause, counted the move). Otherwise the break is a recording gap.
     */
    private static boolean deviceCountedTheMove(FitRecords r, int a, int b) {
        if (!r.hasPosition(a) || !r.hasPosition(b) || Double.isNaN(r.distM[a]) || Double.isNaN(r.distM[b])) {
            return false;
        }
        double line = Geo.distanceM(
                FitUnits.semicirclesToDeg(r.latSc[a]),
                FitUnits.semicirclesToDeg(r.lonSc[a]),
                FitUnits.semicirclesToDeg(r.latSc[b]),
                FitUnits.semicirclesToDeg(r.lonSc[b]));
        return line >= MIN_COUNTED_MOVE_M && r.distM[b] - r.distM[a] >= 0.5 * line;
    }

    /** The shortest move across a timer break that can count as travelled, metres. */
    static final double MIN_COUNTED_MOVE_M = 1.0;

    /** @return the values of {@code source} at the {@code m} first indexes of {@code kept}, {@code null} when all are NaN */
    private static double[] column(double[] source, int[] kept, int m) {
        double[] c = new double[m];
        boolean any = false;
        for (int k = 0; k < m; k++) {
            double v = source[kept[k]];
            c[k] = v;
            any |= !Double.isNaN(v);
        }
        return any ? c : null;
    }

    @Override
    public String toString() {
        return "FitFileReader{lenient=" + lenient + ", positionless=" + positionless + ", limits=" + limits + '}';
    }
}
