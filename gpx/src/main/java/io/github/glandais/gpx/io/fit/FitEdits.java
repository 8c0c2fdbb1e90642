package io.github.glandais.gpx.io.fit;

import com.garmin.fit.LapMesg;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.SessionMesg;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * FIT → FIT operations as edits of a {@link FitDocument} (DESIGN.md, "FIT → FIT is an edit"): only
 * what the operation changes is rewritten, every other message and field keeps the device's value
 * (file_id, sub_sport, laps, sessions, hrv, events, device_info, developer data, calories, NP, TSS,
 * training effect). The source document is never changed: the result shares its unchanged messages.
 *
 * <ul>
 *   <li>{@link #replaceAltitudes}: the record altitudes ({@code altitude} and {@code
 *       enhanced_altitude}, whichever the record has) from the GPX view after an elevation fix, then
 *       {@code total_ascent}, {@code total_descent} and the min/max/avg altitude fields (those the
 *       message has) of the laps and sessions whose time range holds a changed record, from the new
 *       altitudes of their records (sum of the positive and of the negative steps of that profile;
 *       the records without position, which keep the device's altitude, are left out).
 *   <li>{@link #dropSpikes}: removes the records the spike filter drops from the GPX view, then in the
 *       laps and sessions that held them: the maxima (speed, power, heart rate, cadence) from the
 *       records left when a dropped record reached the device's maximum, the averages (power, heart
 *       rate, cadence) with the dropped records' values taken out, and, when the device's distance
 *       counted the spike's detour, {@code total_distance}, average speed and the cumulative {@code
 *       distance} of the later records of the session less that detour.
 * </ul>
 *
 * <p>Nothing else is computed: a record never gains a position or a distance.
 */
public final class FitEdits {

    /** A detour shorter than this is the device's own path, not a spike's: metres. */
    static final double MIN_DETOUR_M = 10;

    private FitEdits() {}

    /** Field numbers of the totals, in a lap or a session. */
    private record Totals(
            int ascent,
            int descent,
            int avgAlt,
            int minAlt,
            int maxAlt,
            int enhAvgAlt,
            int enhMinAlt,
            int enhMaxAlt,
            int distance,
            int timer,
            int avgSpeed,
            int enhAvgSpeed,
            int maxSpeed,
            int enhMaxSpeed,
            int avgPower,
            int maxPower,
            int avgHr,
            int maxHr,
            int avgCadence,
            int maxCadence) {}

    private static final Totals LAP = new Totals(
            LapMesg.TotalAscentFieldNum,
            LapMesg.TotalDescentFieldNum,
            LapMesg.AvgAltitudeFieldNum,
            LapMesg.MinAltitudeFieldNum,
            LapMesg.MaxAltitudeFieldNum,
            LapMesg.EnhancedAvgAltitudeFieldNum,
            LapMesg.EnhancedMinAltitudeFieldNum,
            LapMesg.EnhancedMaxAltitudeFieldNum,
            LapMesg.TotalDistanceFieldNum,
            LapMesg.TotalTimerTimeFieldNum,
            LapMesg.AvgSpeedFieldNum,
            LapMesg.EnhancedAvgSpeedFieldNum,
            LapMesg.MaxSpeedFieldNum,
            LapMesg.EnhancedMaxSpeedFieldNum,
            LapMesg.AvgPowerFieldNum,
            LapMesg.MaxPowerFieldNum,
            LapMesg.AvgHeartRateFieldNum,
            LapMesg.MaxHeartRateFieldNum,
            LapMesg.AvgCadenceFieldNum,
            LapMesg.MaxCadenceFieldNum);

    private static final Totals SESSION = new Totals(
            SessionMesg.TotalAscentFieldNum,
            SessionMesg.TotalDescentFieldNum,
            SessionMesg.AvgAltitudeFieldNum,
            SessionMesg.MinAltitudeFieldNum,
            SessionMesg.MaxAltitudeFieldNum,
            SessionMesg.EnhancedAvgAltitudeFieldNum,
            SessionMesg.EnhancedMinAltitudeFieldNum,
            SessionMesg.EnhancedMaxAltitudeFieldNum,
            SessionMesg.TotalDistanceFieldNum,
            SessionMesg.TotalTimerTimeFieldNum,
            SessionMesg.AvgSpeedFieldNum,
            SessionMesg.EnhancedAvgSpeedFieldNum,
            SessionMesg.MaxSpeedFieldNum,
            SessionMesg.EnhancedMaxSpeedFieldNum,
            SessionMesg.AvgPowerFieldNum,
            SessionMesg.MaxPowerFieldNum,
            SessionMesg.AvgHeartRateFieldNum,
            SessionMesg.MaxHeartRateFieldNum,
            SessionMesg.AvgCadenceFieldNum,
            SessionMesg.MaxCadenceFieldNum);

    /** Upper bound of FIT's {@code altitude} (uint16, scale 5, offset 500), metres. */
    private static final double MAX_ALTITUDE_M = (0xFFFE / 5.0) - 500;

    /**
     * Writes the elevations of the GPX view (after an elevation fix) into the records they were read
     * from, then recomputes the ascent, descent and altitude range of the laps and sessions holding
     * them. Records without position (not in the view) keep the device's altitude.
     *
     * @param document the document read with {@code view}
     * @param view the GPX view read with it, with the same points (elevations changed only)
     * @return the edited document and what changed
     * @throws IllegalArgumentException when the view's paths or points no longer match the document
     */
    public static FitEditResult replaceAltitudes(FitDocument document, GPX view) {
        checkView(document, view);
        List<Mesg> messages = new ArrayList<>(document.messages());
        boolean[] changed = new boolean[messages.size()];
        int replaced = 0;
        int gained = 0;
        int outOfRange = 0;
        for (int k = 0; k < view.getPaths().size(); k++) {
            GPXPath path = view.getPaths().get(k);
            int[] records = document.pathRecords()[k];
            for (int j = 0; j < records.length; j++) {
                double ele = path.get(PropertyKeys.ele, j);
                if (Double.isNaN(ele)) {
                    continue;
                }
                if (ele < -500 || ele > MAX_ALTITUDE_M) {
                    outOfRange++;
                    continue;
                }
                int idx = records[j];
                Mesg m = new Mesg(messages.get(idx));
                boolean hasAlt = m.hasField(RecordMesg.AltitudeFieldNum);
                boolean hasEnh = m.hasField(RecordMesg.EnhancedAltitudeFieldNum);
                if (hasEnh) {
                    m.setFieldValue(RecordMesg.EnhancedAltitudeFieldNum, (float) ele);
                }
                if (hasAlt || !hasEnh) {
                    m.setFieldValue(RecordMesg.AltitudeFieldNum, (float) ele);
                }
                if (!hasAlt && !hasEnh) {
                    gained++;
                }
                messages.set(idx, m);
                changed[idx] = true;
                replaced++;
            }
        }
        List<String> changes = new ArrayList<>();
        if (replaced > 0) {
            changes.add(String.format(
                    Locale.ROOT,
                    "altitude of %d record%s replaced (altitude, enhanced_altitude)",
                    replaced,
                    replaced == 1 ? "" : "s"));
        }
        if (gained > 0) {
            changes.add(gained + " of them had no altitude and got one (altitude)");
        }
        if (outOfRange > 0) {
            changes.add(outOfRange + " record" + (outOfRange == 1 ? "" : "s")
                    + " kept the device's altitude: the new one is outside FIT's range (-500 .. 12 606 m)");
        }
        int kept = countUnchangedRecords(messages, changed);
        if (replaced > 0 && kept > 0) {
            changes.add(kept + " record" + (kept == 1 ? "" : "s")
                    + " without a position (or elevation) kept the device's altitude");
        }
        if (replaced > 0) {
            RecordTimes times = new RecordTimes(messages);
            int[] updated = new int[2];
            java.util.Set<String> names = new java.util.LinkedHashSet<>();
            for (int i = 0; i < messages.size(); i++) {
                Mesg m = messages.get(i);
                Totals t = totalsOf(m);
                if (t == null) {
                    continue;
                }
                long[] range = range(m);
                if (range == null || !times.anyIn(range, changed)) {
                    continue;
                }
                Mesg copy = new Mesg(m);
                if (setAltitudeTotals(copy, t, times.altitudes(range, changed), names)) {
                    messages.set(i, copy);
                    updated[t == LAP ? 0 : 1]++;
                }
            }
            if (updated[0] + updated[1] > 0) {
                changes.add(String.join(", ", names) + " recomputed in " + lapsAndSessions(updated));
            }
        }
        return new FitEditResult(
                new FitDocument(messages, document.partStarts(), clone(document.pathRecords())), changes);
    }

    /**
     * Drops from the document the records that {@code filter} drops from the view (GPS spikes,
     * positions at (0, 0)), in place in the view too, then recomputes the totals of the laps and
     * sessions that held them (see the class comment). Timestamps the filter finds jumping years are
     * cleared in the view only: a FIT record keeps its time.
     *
     * @param document the document read with {@code view}
     * @param view the GPX view read with it, unchanged since; its paths are changed in place
     * @param filter the spike filter
     * @return the edited document (whose paths match the changed view) and what changed, starting
     *     with the filter's findings per path
     * @throws IllegalArgumentException when the view's paths or points no longer match the document
     */
    public static FitEditResult dropSpikes(FitDocument document, GPX view, GpsSpikeFilter filter) {
        Objects.requireNonNull(filter, "filter");
        checkView(document, view);
        List<Mesg> source = document.messages();
        boolean[] drop = new boolean[source.size()];
        List<String> changes = new ArrayList<>();
        int[][] pathRecords = clone(document.pathRecords());
        int dropped = 0;
        for (int k = 0; k < view.getPaths().size(); k++) {
            GPXPath path = view.getPaths().get(k);
            int n = path.size();
            double[] marker = new double[n];
            for (int j = 0; j < n; j++) {
                marker[j] = j;
            }
            boolean hadMarkerColumn = path.has(PropertyKeys.speedMax);
            double[] before = hadMarkerColumn ? path.values(PropertyKeys.speedMax) : null;
            path.setValues(PropertyKeys.speedMax, marker);
            SpikeReport report = filter.drop(path);
            double[] after = path.values(PropertyKeys.speedMax);
            for (String line : report.describe()) {
                changes.add(GpsSpikeFilter.label(k, report.pathName()) + line);
            }
            if (report.timeGlitches().found()) {
                changes.add(GpsSpikeFilter.label(k, report.pathName())
                        + report.timeGlitches().count()
                        + " record time" + (report.timeGlitches().count() == 1 ? "" : "s")
                        + " kept in the FIT file (a FIT record keeps its timestamp)");
            }
            int[] records = pathRecords[k];
            boolean[] keptPoint = new boolean[n];
            int[] keptRecords = new int[after.length];
            double[] restored = before == null ? null : new double[after.length];
            for (int j = 0; j < after.length; j++) {
                int original = (int) after[j];
                keptPoint[original] = true;
                keptRecords[j] = records[original];
                if (restored != null) {
                    restored[j] = before[original];
                }
            }
            if (restored != null) {
                path.setValues(PropertyKeys.speedMax, restored);
            } else {
                path.clear(PropertyKeys.speedMax);
            }
            for (int j = 0; j < n; j++) {
                if (!keptPoint[j]) {
                    drop[records[j]] = true;
                    dropped++;
                }
            }
            pathRecords[k] = keptRecords;
        }
        if (dropped == 0) {
            return new FitEditResult(new FitDocument(source, document.partStarts(), pathRecords), changes);
        }
        changes.add(dropped + " record" + (dropped == 1 ? "" : "s") + " dropped from the FIT file");
        List<Mesg> messages = new ArrayList<>(source);
        int[] laps = new int[2];
        double detourM = removeDetours(messages, drop, laps, changes);
        recomputeTotals(messages, drop, laps);
        if (laps[0] + laps[1] > 0) {
            changes.add("maxima and averages (speed, power, heart rate, cadence) recomputed without them in "
                    + lapsAndSessions(laps));
        }
        if (detourM > 0) {
            changes.add(String.format(Locale.ROOT, "distance reduced by the spikes' detour: %.0f m", detourM));
        }
        // remove the dropped messages, renumbering the paths' record indexes
        int[] newIndex = new int[messages.size()];
        List<Mesg> kept = new ArrayList<>(messages.size() - dropped);
        for (int i = 0; i < messages.size(); i++) {
            newIndex[i] = kept.size();
            if (!drop[i]) {
                kept.add(messages.get(i));
            }
        }
        int[] parts = document.partStarts();
        for (int p = 0; p < parts.length; p++) {
            parts[p] = parts[p] < newIndex.length ? newIndex[parts[p]] : kept.size();
        }
        for (int[] records : pathRecords) {
            for (int j = 0; j < records.length; j++) {
                records[j] = newIndex[records[j]];
            }
        }
        return new FitEditResult(new FitDocument(kept, parts, pathRecords), changes);
    }

    /**
     * For each run of dropped records between two kept ones that both have a position and a
     * distance, the device's distance beyond the straight line between them is the spike's detour:
     * it is taken from the later records' distance (up to the end of their session) and from the
     * total distance (and average speed) of the laps and sessions holding the run.
     *
     * @return the sum of the detours removed, metres
     */
    private static double removeDetours(List<Mesg> messages, boolean[] drop, int[] counts, List<String> changes) {
        double total = 0;
        int shifted = 0;
        boolean[] touched = new boolean[messages.size()];
        int prev = -1;
        int i = 0;
        int n = messages.size();
        while (i < n) {
            Mesg m = messages.get(i);
            if (m.getNum() != MesgNum.RECORD) {
                i++;
                continue;
            }
            if (!drop[i]) {
                prev = i;
                i++;
                continue;
            }
            int next = i;
            while (next < n && (messages.get(next).getNum() != MesgNum.RECORD || drop[next])) {
                next++;
            }
            long runStart = time(messages.get(i));
            i = next;
            if (prev < 0 || next >= n) {
                continue;
            }
            Mesg p = messages.get(prev);
            Mesg q = messages.get(next);
            Double dp = p.getFieldDoubleValue(RecordMesg.DistanceFieldNum);
            Double dq = q.getFieldDoubleValue(RecordMesg.DistanceFieldNum);
            if (dp == null || dq == null || !FitDocument.hasPosition(p) || !FitDocument.hasPosition(q)) {
                continue;
            }
            double straight = Geo.distanceM(lat(p), lon(p), lat(q), lon(q));
            double detour = dq - dp - straight;
            if (detour < MIN_DETOUR_M) {
                continue;
            }
            total += detour;
            long qTime = time(q);
            long sessionEnd = Long.MAX_VALUE;
            for (Mesg s : messages) {
                long[] r = s.getNum() == MesgNum.SESSION ? range(s) : null;
                if (r != null && qTime >= r[0] && qTime <= r[1]) {
                    sessionEnd = r[1];
                }
            }
            for (int j = next; j < n; j++) {
                Mesg r = messages.get(j);
                if (r.getNum() != MesgNum.RECORD || drop[j]) {
                    continue;
                }
                long t = time(r);
                if (t != Long.MIN_VALUE && t > sessionEnd) {
                    break;
                }
                Double d = r.getFieldDoubleValue(RecordMesg.DistanceFieldNum);
                if (d != null) {
                    Mesg c = new Mesg(r);
                    c.setFieldValue(RecordMesg.DistanceFieldNum, (float) Math.max(0, d - detour));
                    messages.set(j, c);
                    shifted++;
                }
            }
            for (int j = 0; j < n; j++) {
                Mesg s = messages.get(j);
                Totals t = totalsOf(s);
                long[] r = t == null ? null : range(s);
                if (r == null || runStart < r[0] || runStart > r[1]) {
                    continue;
                }
                Double dist = s.getFieldDoubleValue(t.distance());
                if (dist == null) {
                    continue;
                }
                Mesg c = new Mesg(s);
                double newDist = Math.max(0, dist - detour);
                c.setFieldValue(t.distance(), (float) newDist);
                Double timer = s.getFieldDoubleValue(t.timer());
                if (timer != null && timer > 0) {
                    setIfPresent(c, t.avgSpeed(), (float) (newDist / timer));
                    setIfPresent(c, t.enhAvgSpeed(), (float) (newDist / timer));
                }
                messages.set(j, c);
                if (!touched[j]) {
                    touched[j] = true;
                    counts[t == LAP ? 0 : 1]++;
                }
            }
        }
        if (shifted > 0) {
            changes.add("cumulative distance of " + shifted + " later record" + (shifted == 1 ? "" : "s")
                    + " reduced by the spikes' detour");
        }
        return total;
    }

    private static void recomputeTotals(List<Mesg> messages, boolean[] drop, int[] counts) {
        List<Mesg> droppedRecords = new ArrayList<>();
        for (int i = 0; i < messages.size(); i++) {
            if (drop[i]) {
                droppedRecords.add(messages.get(i));
            }
        }
        for (int i = 0; i < messages.size(); i++) {
            Mesg s = messages.get(i);
            Totals t = totalsOf(s);
            long[] r = t == null ? null : range(s);
            if (r == null) {
                continue;
            }
            boolean holds = false;
            for (Mesg d : droppedRecords) {
                long time = time(d);
                holds |= time != Long.MIN_VALUE && time >= r[0] && time <= r[1];
            }
            if (!holds) {
                continue;
            }
            Mesg c = new Mesg(s);
            boolean changed = false;
            changed |= recompute(messages, drop, r, c, t.maxSpeed(), t.enhMaxSpeed(), -1, -1, true);
            changed |= recompute(messages, drop, r, c, t.maxPower(), -1, t.avgPower(), RecordMesg.PowerFieldNum, false);
            changed |= recompute(messages, drop, r, c, t.maxHr(), -1, t.avgHr(), RecordMesg.HeartRateFieldNum, false);
            changed |= recompute(
                    messages, drop, r, c, t.maxCadence(), -1, t.avgCadence(), RecordMesg.CadenceFieldNum, false);
            if (changed) {
                messages.set(i, c);
                counts[t == LAP ? 0 : 1]++;
            }
        }
    }

    /**
     * Recomputes one maximum (and average) of a lap or session over its records in {@code range}.
     *
     * @return whether a value changed
     */
    private static boolean recompute(
            List<Mesg> messages,
            boolean[] drop,
            long[] range,
            Mesg target,
            int maxField,
            int enhMaxField,
            int avgField,
            int recordField,
            boolean speed) {
        double keptMax = Double.NEGATIVE_INFINITY;
        double droppedMax = Double.NEGATIVE_INFINITY;
        double droppedSum = 0;
        int droppedCount = 0;
        int allCount = 0;
        for (int i = 0; i < messages.size(); i++) {
            Mesg m = messages.get(i);
            if (m.getNum() != MesgNum.RECORD) {
                continue;
            }
            long t = time(m);
            if (t == Long.MIN_VALUE || t < range[0] || t > range[1]) {
                continue;
            }
            Double v = speed ? speed(m) : m.getFieldDoubleValue(recordField);
            if (v == null) {
                continue;
            }
            allCount++;
            if (drop[i]) {
                droppedMax = Math.max(droppedMax, v);
                droppedSum += v;
                droppedCount++;
            } else {
                keptMax = Math.max(keptMax, v);
            }
        }
        if (droppedCount == 0) {
            return false;
        }
        boolean changed = false;
        for (int field : new int[] {maxField, enhMaxField}) {
            Double max = field < 0 ? null : target.getFieldDoubleValue(field);
            if (max != null && droppedMax >= max - 1e-6 && keptMax > Double.NEGATIVE_INFINITY && keptMax < max) {
                target.setFieldValue(field, speed ? (Object) (float) keptMax : (Object) (int) Math.round(keptMax));
                changed = true;
            }
        }
        Double avg = avgField < 0 ? null : target.getFieldDoubleValue(avgField);
        if (avg != null && allCount > droppedCount) {
            double newAvg = (avg * allCount - droppedSum) / (allCount - droppedCount);
            int rounded = (int) Math.round(Math.max(0, newAvg));
            if (rounded != Math.round(avg)) {
                target.setFieldValue(avgField, rounded);
                changed = true;
            }
        }
        return changed;
    }

    private static boolean setAltitudeTotals(Mesg m, Totals t, double[] alt, java.util.Set<String> names) {
        if (alt.length == 0) {
            return false;
        }
        double up = 0;
        double down = 0;
        double min = alt[0];
        double max = alt[0];
        double sum = alt[0];
        for (int i = 1; i < alt.length; i++) {
            double d = alt[i] - alt[i - 1];
            if (d > 0) {
                up += d;
            } else {
                down -= d;
            }
            min = Math.min(min, alt[i]);
            max = Math.max(max, alt[i]);
            sum += alt[i];
        }
        int[] fields = {
            t.ascent(), t.descent(), t.minAlt(), t.maxAlt(), t.avgAlt(), t.enhMinAlt(), t.enhMaxAlt(), t.enhAvgAlt()
        };
        Object[] values = {
            (int) Math.round(up),
            (int) Math.round(down),
            (float) min,
            (float) max,
            (float) (sum / alt.length),
            (float) min,
            (float) max,
            (float) (sum / alt.length)
        };
        boolean changed = false;
        for (int f = 0; f < fields.length; f++) {
            if (setIfPresent(m, fields[f], values[f])) {
                changed = true;
                names.add(m.getField(fields[f]).getName());
            }
        }
        return changed;
    }

    private static boolean setIfPresent(Mesg m, int field, Object value) {
        if (field < 0 || !m.hasField(field)) {
            return false;
        }
        m.setFieldValue(field, value);
        return true;
    }

    private static int countUnchangedRecords(List<Mesg> messages, boolean[] changed) {
        int n = 0;
        for (int i = 0; i < messages.size(); i++) {
            if (!changed[i] && messages.get(i).getNum() == MesgNum.RECORD) {
                n++;
            }
        }
        return n;
    }

    private static String lapsAndSessions(int[] counts) {
        List<String> parts = new ArrayList<>();
        if (counts[0] > 0) {
            parts.add(counts[0] + " lap" + (counts[0] == 1 ? "" : "s"));
        }
        if (counts[1] > 0) {
            parts.add(counts[1] + " session" + (counts[1] == 1 ? "" : "s"));
        }
        return String.join(" and ", parts);
    }

    private static void checkView(FitDocument document, GPX view) {
        Objects.requireNonNull(document, "document");
        Objects.requireNonNull(view, "view");
        int[][] paths = document.pathRecords();
        if (view.getPaths().size() != paths.length) {
            throw new IllegalArgumentException("the GPX view has "
                    + view.getPaths().size() + " paths but the FIT document was read with " + paths.length);
        }
        for (int k = 0; k < paths.length; k++) {
            int size = view.getPaths().get(k).size();
            if (size != paths[k].length) {
                throw new IllegalArgumentException("path " + (k + 1) + " of the GPX view has " + size
                        + " points but the FIT document has " + paths[k].length
                        + " records for it: points were added or removed");
            }
        }
    }

    private static int[][] clone(int[][] a) {
        int[][] c = new int[a.length][];
        for (int i = 0; i < a.length; i++) {
            c[i] = a[i].clone();
        }
        return c;
    }

    private static Totals totalsOf(Mesg m) {
        return switch (m.getNum()) {
            case MesgNum.LAP -> LAP;
            case MesgNum.SESSION -> SESSION;
            default -> null;
        };
    }

    /** @return [start_time, timestamp] of a lap or session, {@code null} when either is missing */
    private static long[] range(Mesg m) {
        Long start = m.getFieldLongValue(LapMesg.StartTimeFieldNum);
        Long end = m.getFieldLongValue(LapMesg.TimestampFieldNum);
        if (start == null || end == null) {
            return null;
        }
        return new long[] {start, Math.max(start, end)};
    }

    private static long time(Mesg m) {
        Long t = m.getFieldLongValue(RecordMesg.TimestampFieldNum);
        return t == null ? Long.MIN_VALUE : t;
    }

    private static Double speed(Mesg m) {
        Double v = m.getFieldDoubleValue(RecordMesg.EnhancedSpeedFieldNum);
        return v != null ? v : m.getFieldDoubleValue(RecordMesg.SpeedFieldNum);
    }

    private static double lat(Mesg m) {
        return FitUnits.semicirclesToDeg(m.getFieldIntegerValue(RecordMesg.PositionLatFieldNum));
    }

    private static double lon(Mesg m) {
        return FitUnits.semicirclesToDeg(m.getFieldIntegerValue(RecordMesg.PositionLongFieldNum));
    }

    /** The records' times and altitudes, in file order. */
    private static final class RecordTimes {
        private final int[] index;
        private final long[] time;
        private final double[] alt;

        RecordTimes(List<Mesg> messages) {
            int n = 0;
            int[] idx = new int[messages.size()];
            long[] t = new long[messages.size()];
            double[] a = new double[messages.size()];
            for (int i = 0; i < messages.size(); i++) {
                Mesg m = messages.get(i);
                if (m.getNum() != MesgNum.RECORD) {
                    continue;
                }
                idx[n] = i;
                t[n] = time(m);
                Double e = m.getFieldDoubleValue(RecordMesg.EnhancedAltitudeFieldNum);
                if (e == null) {
                    e = m.getFieldDoubleValue(RecordMesg.AltitudeFieldNum);
                }
                a[n] = e == null ? Double.NaN : e;
                n++;
            }
            index = Arrays.copyOf(idx, n);
            time = Arrays.copyOf(t, n);
            alt = Arrays.copyOf(a, n);
        }

        boolean anyIn(long[] range, boolean[] changed) {
            for (int k = 0; k < index.length; k++) {
                if (changed[index[k]] && time[k] >= range[0] && time[k] <= range[1]) {
                    return true;
                }
            }
            return false;
        }

        /** @return the new altitudes in the range, in file order (the device's ones left out) */
        double[] altitudes(long[] range, boolean[] changed) {
            double[] out = new double[index.length];
            int n = 0;
            for (int k = 0; k < index.length; k++) {
                if (changed[index[k]] && time[k] >= range[0] && time[k] <= range[1] && !Double.isNaN(alt[k])) {
                    out[n++] = alt[k];
                }
            }
            return Arrays.copyOf(out, n);
        }
    }
}
