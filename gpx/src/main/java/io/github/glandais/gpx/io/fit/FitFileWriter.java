package io.github.glandais.gpx.io.fit;

import com.garmin.fit.Activity;
import com.garmin.fit.ActivityMesg;
import com.garmin.fit.CourseMesg;
import com.garmin.fit.CoursePoint;
import com.garmin.fit.CoursePointMesg;
import com.garmin.fit.DateTime;
import com.garmin.fit.DeviceInfoMesg;
import com.garmin.fit.Event;
import com.garmin.fit.EventMesg;
import com.garmin.fit.EventType;
import com.garmin.fit.Factory;
import com.garmin.fit.Field;
import com.garmin.fit.File;
import com.garmin.fit.FileCreatorMesg;
import com.garmin.fit.FileIdMesg;
import com.garmin.fit.Fit;
import com.garmin.fit.LapMesg;
import com.garmin.fit.LapTrigger;
import com.garmin.fit.Manufacturer;
import com.garmin.fit.Mesg;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.SessionMesg;
import com.garmin.fit.SessionTrigger;
import com.garmin.fit.SourceType;
import com.garmin.fit.Sport;
import com.garmin.fit.SubSport;
import com.garmin.fit.TimerTrigger;
import io.github.glandais.gpx.climb.Climb;
import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.climb.ClimbParameters;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.Geo;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.GainPreset;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.util.AtomicFiles;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Clock;
import java.time.Instant;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * Writes one {@link GPXPath} as a FIT file, with the Garmin FIT SDK encoder (protocol 2.0).
 *
 * <p><b>{@link FitFileType#COURSE}</b> (to follow on a device, the virtual partner riding it):
 * {@code file_id} (type course), {@code file_creator}, {@code course} (name, sport), {@code lap}
 * (start time and timestamp, elapsed/timer time, distance, ascent/descent, start and end
 * positions), {@code event} timer start, the {@code record}s (every one timestamped) with the
 * {@code course_point}s in time order, {@code event} timer {@code stop_disable_all}. A timed path
 * keeps its times; an untimed one (or one with an untimed point) is timed at the constant {@link
 * FitWriteOptions#courseSpeedMs() course speed} from the {@link FitWriteOptions#courseStart()
 * course start} (default the writer's clock). Waypoints ({@link FitWriteOptions#withWaypoints})
 * become course points at the nearest point of the path, with its distance and time; the type comes
 * from the waypoint's {@code <type>}, else its {@code <sym>}, where it names a FIT course-point type
 * (see {@link #coursePointType(String)} and docs/fit.md), generic otherwise. Optionally the start and the summit of every climb
 * are course points too.
 *
 * <p><b>{@link FitFileType#ACTIVITY}</b> (a ride for Garmin Connect or Strava): {@code file_id}
 * (type activity, first), {@code file_creator}, {@code device_info} (the creator, and the source's
 * devices for a FIT → FIT rewrite), {@code event} timer start, the {@code record}s with a timer
 * stop/start pair around every pause, {@code event} timer stop, then {@code lap}, {@code session}
 * and {@code activity}, all in ascending time order. A pause is a segment break or a gap longer than
 * the {@link FitWriteOptions#pauseThresholdS() pause threshold} (30 s), or, with a {@link
 * FitSource}, exactly where the source's timer stopped. Every point must have a time.
 *
 * <p>Per record, when the path has the value: timestamp (whole seconds, rounded to the nearest),
 * position (semicircles, ±4.2e-8° of rounding), altitude ({@code enhanced_altitude} and {@code
 * altitude}, 0.2 m resolution), distance (from the path's {@code dist} column, or computed),
 * speed ({@code enhanced_speed} and {@code speed}, mm/s), heart rate, cadence, power and
 * temperature (integers, rounded). A column that exists in the path is present in every record;
 * where a point lacks the value it is encoded as FIT's "invalid" marker, which decoders read as
 * absent (never 0). Values beyond the FIT range of a field are clamped to it (e.g. negative power to
 * 0 W, altitude to [-500, 12 607] m for {@code altitude}). Scale factors live in {@link FitUnits}.
 *
 * <p>Summaries (lap = session, one lap), as devices compute them: elapsed time = last − first
 * timestamp; timer time = the time the timer ran; distance; total ascent/descent with the
 * hysteresis {@link GainPreset} ({@link FitWriteOptions#gainPreset()}); average speed = distance /
 * timer time; max speed = the records' own maximum when they carried a speed (a FIT source's, or
 * the path's recorded speed column, not one derived from the positions), else the best 3 s average,
 * speeds and position steps faster than {@link io.github.glandais.gpx.filter.GpsSpikeFilter} allows
 * (150 km/h) left out; average heart rate, power (zeros included by default, {@link
 * FitWriteOptions#withAveragePowerIncludingZeros}) and cadence (zeros excluded, as Garmin's default
 * "cadence averaging") over the points recorded while the timer ran; max power; normalized power
 * (30 s rolling mean of the 1 Hz power, fourth-power mean, fourth root; see docs/fit.md); with a
 * threshold power ({@link FitWriteOptions#withThresholdPowerW}, else a FIT source's) the session's
 * {@code threshold_power}, {@code intensity_factor} and {@code training_stress_score} (the lap has
 * no such fields in FIT's profile: it gets the normalized power); {@code total_work} and total
 * calories from the work (Σ power × Δt, {@link FitUnits#KCAL_PER_KJ_OF_WORK}). Power values the
 * {@link io.github.glandais.gpx.filter.PowerSpikeFilter} flags are left out of every power figure
 * (the records keep them unless dropped). The sport is
 * the path's activity type when it names a FIT sport ({@code "running"}, {@code "hiking"}, …),
 * cycling otherwise; the sub-sport is {@code virtual_activity} for the activity type {@code
 * "VirtualRide"} or the option's. {@code activity.local_timestamp} uses the option's zone, else the
 * source's offset, else UTC.
 *
 * <p>Clock glitches: FIT needs ascending timestamps, real recordings sometimes step back a second
 * or jump years ahead for one point. A point earlier than the previous one is written at the
 * previous timestamp, and a lone point later than its successor (while the successor is in order)
 * at its predecessor's; see {@link #makeAscending(long[])}. Nothing else about the point changes.
 * Every such change is counted in the {@link FitWriteResult} of {@link #write(GPXPath,
 * OutputStream, FitFileType, FitWriteOptions)} ("15 of 21 record times moved forward to keep them
 * ascending (largest 12 min 0 s)"). The writer never moves or interpolates a position and never
 * drops a point.
 *
 * <p>Times that say a path is untimed ({@link PathTimes#saysUntimed()}: all one instant, or a step
 * back of more than {@link PathTimes#TOLERATED_STEP_BACK_S} s that the next time does not undo): a
 * COURSE ignores them and is timed at the course speed from the earliest time (or the course
 * start), with a warning; an ACTIVITY keeps them, moved forward, and fails when they then span more
 * than 49.7 days, naming the path and its first, last, earliest and latest times. A COURSE of a
 * timed path takes the stops out of its times by default ({@link
 * FitWriteOptions.CourseTiming#MOVING}). A waypoint farther than {@link
 * FitWriteOptions#coursePointMaxDistanceM()} (200 m) from the path is not a course point (a
 * warning counts them); an unnamed course takes {@link FitWriteOptions#courseName()}.
 *
 * <p>Misuse raises {@link IllegalArgumentException}: an empty path, a NaN position, a time outside
 * FIT's UTC range (1998-07-03 to 2126-02-06), an untimed point in an ACTIVITY. Stateless and thread-safe.
 *
 * <pre>{@code
 * FitFileWriter writer = new FitFileWriter();
 * writer.writeActivity(path, Path.of("ride.fit"));   // for Strava / Garmin Connect
 * writer.writeCourse(path, Path.of("route.fit"));    // to follow on a device
 * writer.write(path, Path.of("route.fit"), FitFileType.COURSE,
 *         FitWriteOptions.defaults().withWaypoints(gpx.getWaypoints()));
 * }</pre>
 */
public final class FitFileWriter {

    /** The earliest UTC time a FIT file holds (FIT {@code date_time} 0x10000000). */
    public static final Instant MIN_TIME = Instant.ofEpochSecond(FitUnits.FIT_EPOCH_UNIX_S + FitUnits.MIN_UTC_FIT_S);

    /** The latest time a FIT file holds (FIT {@code date_time} 0xFFFFFFFE). */
    public static final Instant MAX_TIME = Instant.ofEpochSecond(FitUnits.FIT_EPOCH_UNIX_S + FitUnits.MAX_FIT_S);

    /** Name written in {@code device_info.product_name} and {@code file_id.product_name}. */
    public static final String PRODUCT_NAME = "gpx2web";

    /** Product number under manufacturer {@code development} (255). */
    static final int PRODUCT = 1;

    /** Written in {@code file_creator.software_version} and {@code device_info.software_version}. */
    static final int SOFTWARE_VERSION = 100;

    /**
     * The total ascent/descent rule of a device recording one point per second: a 3 m hysteresis on
     * the recorded altitudes (at 1 Hz the altimeter's noise accumulates; devices filter it out).
     */
    public static final GainPreset RECORDED_1S = new GainPreset("recorded-1s", 3.0, 0.0);

    /** The rule for a sparser device recording (smart recording, 2–10 s between points): 2 m. */
    public static final GainPreset RECORDED_SPARSE = new GainPreset("recorded-sparse", 2.0, 0.0);

    /**
     * A jump ahead larger than this, seconds, that the clock later comes back from is a run of bad
     * timestamps (an Edge 500 of the corpus records 14 points 2.2 years ahead), see {@link
     * #makeAscending(long[])}.
     */
    static final long SPIKE_RUN_S = 3600;

    /** Longest string the SDK encodes (254 bytes with the terminating NUL). */
    private static final int MAX_STRING_BYTES = 253;

    /** Longest course-point name most devices show in full (FIT's own profile limit is 16 bytes). */
    private static final int MAX_COURSE_POINT_NAME_BYTES = 15;

    private final Clock clock;

    /** A writer whose clock (for the creation time of untimed courses) is the system UTC clock. */
    public FitFileWriter() {
        this(Clock.systemUTC());
    }

    /** @param clock gives {@code time_created} and the start of untimed courses (the only use of the clock) */
    public FitFileWriter(Clock clock) {
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    /**
     * Writes a course file, atomically (a temporary file in the same folder, then moved).
     *
     * @param path the path, at least one point
     * @param file the target file, replaced if it exists
     * @throws IOException when the file cannot be written
     * @throws IllegalArgumentException when the path cannot be written as FIT (see the class doc)
     */
    public void writeCourse(GPXPath path, Path file) throws IOException {
        write(path, file, FitFileType.COURSE);
    }

    /**
     * Writes an activity file, atomically (a temporary file in the same folder, then moved).
     *
     * @param path the path, at least one point, every point timed
     * @param file the target file, replaced if it exists
     * @throws IOException when the file cannot be written
     * @throws IllegalArgumentException when the path cannot be written as an activity
     */
    public void writeActivity(GPXPath path, Path file) throws IOException {
        write(path, file, FitFileType.ACTIVITY);
    }

    /**
     * Writes a FIT file atomically (a temporary file in the same folder, then moved).
     *
     * @param path the path
     * @param file the target file, replaced if it exists
     * @param type course or activity
     * @throws IOException when the file cannot be written
     * @throws IllegalArgumentException when the path cannot be written as {@code type}
     */
    public void write(GPXPath path, Path file, FitFileType type) throws IOException {
        write(path, file, type, FitWriteOptions.defaults());
    }

    /**
     * Writes a FIT file atomically (a temporary file in the same folder, then moved).
     *
     * @param path the path
     * @param file the target file, replaced if it exists
     * @param type course or activity
     * @param options course points, pauses, time zone, labels, FIT source
     * @return what the writer changed (moved times, retimed course, course points left out)
     * @throws IOException when the file cannot be written
     * @throws IllegalArgumentException when the path cannot be written as {@code type}
     */
    public FitWriteResult write(GPXPath path, Path file, FitFileType type, FitWriteOptions options) throws IOException {
        Objects.requireNonNull(path, "path");
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(options, "options");
        Clock once = Clock.fixed(clock.instant(), ZoneOffset.UTC);
        Counted counted = count(path, type, options, once); // checks the path before the file is created
        AtomicFiles.write(file, out -> writeTo(path, type, options, out, counted.dataBytes(), once));
        return counted.result();
    }

    /**
     * Writes a FIT file to a stream (not closed), saying what the writer changed.
     *
     * @param path the path
     * @param out the stream
     * @param type course or activity
     * @param options course points, pauses, time zone, labels, FIT source
     * @return what the writer changed (moved times, retimed course, course points left out)
     * @throws IOException when the stream fails
     * @throws IllegalArgumentException when the path cannot be written as {@code type}
     */
    public FitWriteResult write(GPXPath path, OutputStream out, FitFileType type, FitWriteOptions options)
            throws IOException {
        Objects.requireNonNull(path, "path");
        Objects.requireNonNull(out, "out");
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(options, "options");
        Clock once = Clock.fixed(clock.instant(), ZoneOffset.UTC);
        Counted counted = count(path, type, options, once);
        writeTo(path, type, options, out, counted.dataBytes(), once);
        out.flush();
        return counted.result();
    }

    /**
     * Writes a FIT file to a stream (not closed).
     *
     * @param path the path
     * @param out the stream
     * @param type course or activity
     * @throws IOException when the stream fails
     * @throws IllegalArgumentException when the path cannot be written as {@code type}
     */
    public void write(GPXPath path, OutputStream out, FitFileType type) throws IOException {
        Objects.requireNonNull(path, "path");
        Objects.requireNonNull(type, "type");
        FitWriteOptions options = FitWriteOptions.defaults();
        Clock once = Clock.fixed(clock.instant(), ZoneOffset.UTC);
        writeTo(path, type, options, out, count(path, type, options, once).dataBytes(), once);
        out.flush();
    }

    /*
     * Bounded memory: a file is encoded twice by a ChunkedFitEncoder, once to count its data bytes
     * (the header holds them), then to its stream; the clock is read once so both passes agree.
     */

    /** The data bytes of a file, and what its encoding changed. */
    private record Counted(long dataBytes, FitWriteResult result) {}

    private static Counted count(GPXPath path, FitFileType type, FitWriteOptions options, Clock once) {
        ChunkedFitEncoder counter = ChunkedFitEncoder.counting();
        Encoding encoding = new Encoding(path, type, options, once);
        encoding.encode(counter);
        try {
            return new Counted(
                    counter.finish(),
                    new FitWriteResult(
                            type, encoding.n, encoding.movedTimes, encoding.largestShiftS, encoding.warnings));
        } catch (IOException e) {
            throw new UncheckedIOException(e); // never: counting writes nowhere
        }
    }

    private static void writeTo(
            GPXPath path, FitFileType type, FitWriteOptions options, OutputStream out, long dataBytes, Clock once)
            throws IOException {
        ChunkedFitEncoder encoder = ChunkedFitEncoder.writing(out, dataBytes);
        try {
            new Encoding(path, type, options, once).encode(encoder);
        } catch (UncheckedIOException e) {
            throw e.getCause();
        }
        if (encoder.finish() != dataBytes) {
            throw new IllegalStateException("FIT encoding is not deterministic: " + dataBytes + " bytes counted");
        }
    }

    /**
     * Encodes a FIT file in memory, with the default options.
     *
     * @param path the path
     * @param type course or activity
     * @return the bytes of the FIT file
     * @throws IllegalArgumentException when the path cannot be written as {@code type}
     */
    public byte[] toBytes(GPXPath path, FitFileType type) {
        return toBytes(path, type, FitWriteOptions.defaults());
    }

    /**
     * Encodes a FIT file in memory.
     *
     * @param path the path
     * @param type course or activity
     * @param options course points, pauses, time zone, labels, FIT source
     * @return the bytes of the FIT file
     * @throws IllegalArgumentException when the path cannot be written as {@code type}
     */
    public byte[] toBytes(GPXPath path, FitFileType type, FitWriteOptions options) {
        Objects.requireNonNull(path, "path");
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(options, "options");
        Clock once = Clock.fixed(clock.instant(), ZoneOffset.UTC);
        long dataBytes = count(path, type, options, once).dataBytes();
        ByteArrayOutputStream out = new ByteArrayOutputStream((int) Math.min(Integer.MAX_VALUE - 16, dataBytes + 16));
        try {
            writeTo(path, type, options, out, dataBytes, once);
        } catch (IOException e) {
            throw new UncheckedIOException(e); // never: a byte array
        }
        return out.toByteArray();
    }

    /** A message to write among the records: just before record {@code beforeRecord} ({@code n}: after all). */
    private record Timed(int beforeRecord, Mesg mesg) {}

    /** One encoding run: the path's columns converted once to FIT units. */
    private static final class Encoding {
        private final GPXPath path;
        private final FitFileType type;
        private final FitWriteOptions options;
        private final int n;
        private final int[] latSc;
        private final int[] lonSc;
        private final long[] fitTime;
        private final int[] segment;
        private final double[] dist;
        private final double[] ele;
        private final double[] speed;
        private final double[] hr;
        private final double[] cad;
        private final double[] power;
        private final double[] temp;
        private final long createdFitS;
        private final List<String> warnings = new ArrayList<>();
        private int movedTimes;
        private long largestShiftS;
        private ChunkedFitEncoder encoder;

        Encoding(GPXPath path, FitFileType type, FitWriteOptions options, Clock clock) {
            this.path = path;
            this.type = type;
            this.options = options;
            n = path.size();
            if (n == 0) {
                throw new IllegalArgumentException("cannot write an empty path as FIT: it needs at least one point");
            }
            double[] lat = path.values(PropertyKeys.lat);
            double[] lon = path.values(PropertyKeys.lon);
            double[] time = path.values(PropertyKeys.time);
            latSc = new int[n];
            lonSc = new int[n];
            fitTime = new long[n];
            segment = new int[n];
            boolean allTimed = true;
            int timedPoints = 0;
            for (int i = 0; i < n; i++) {
                if (!(lat[i] >= -90 && lat[i] <= 90 && lon[i] >= -180 && lon[i] <= 180)) {
                    throw new IllegalArgumentException(String.format(
                            Locale.ROOT,
                            "point %d: position (%s, %s) is not a valid latitude/longitude",
                            i,
                            lat[i],
                            lon[i]));
                }
                latSc[i] = FitUnits.degToSemicircles(lat[i]);
                lonSc[i] = FitUnits.degToSemicircles(lon[i]);
                segment[i] = path.getSegment(i);
                if (Double.isNaN(time[i])) {
                    if (type == FitFileType.ACTIVITY) {
                        throw new IllegalArgumentException("point " + i + " has no time: a FIT ACTIVITY needs a time"
                                + " on every point (Strava rejects untimed records); write a COURSE instead");
                    }
                    allTimed = false;
                    continue;
                }
                timedPoints++;
                fitTime[i] = checkedFitTime(i, time[i]);
            }
            double[] deviceDist =
                    options.source() == null ? null : options.source().recordDistancesM(n);
            dist = deviceDist != null ? withDeviceDistances(deviceDist, lat, lon) : distances(path, lat, lon);
            PathTimes times = allTimed && n > 1 ? PathTimes.of(path) : null;
            boolean retime = type == FitFileType.COURSE
                    && times != null
                    && (times.saysUntimed() || options.courseTiming() == FitWriteOptions.CourseTiming.SPEED);
            if (retime) {
                // times that say the path is untimed (one instant, or stepping back): a course at the course speed
                // starts at the course start if given, else at the earliest time (a real instant at least)
                double start = options.courseStart() != null
                        ? options.courseStart().getEpochSecond()
                        : times.earliest().getEpochSecond();
                Arrays.fill(time, Double.NaN);
                time[0] = start;
                fillCourseTimes(time, clock);
                fitTime[0] = checkedFitTime(0, start);
                warnings.add(String.format(
                        Locale.ROOT,
                        "%s: %s; timed at the course speed instead (%.1f km/h)",
                        times.saysUntimed() ? "its times say it is untimed" : "its times are replaced",
                        times.describe(),
                        options.courseSpeedMs() * 3.6));
            } else if (!allTimed) {
                fillCourseTimes(time, clock);
                if (timedPoints > 0) {
                    warnings.add(String.format(
                            Locale.ROOT,
                            "%d of %d record times interpolated along the distance (those points had no time)",
                            n - timedPoints,
                            n));
                }
            }
            long[] stats = new long[3];
            movedTimes = makeAscending(fitTime, stats);
            largestShiftS = stats[0];
            if (movedTimes > 0) {
                long back = stats[2];
                warnings.add(String.format(
                        Locale.ROOT,
                        "%d of %d record times moved %s to keep them ascending (largest %s)",
                        movedTimes,
                        n,
                        back == 0 ? "forward" : back == movedTimes ? "back" : "forward or back",
                        PathTimes.duration(largestShiftS)));
            }
            if (type == FitFileType.COURSE
                    && !retime
                    && allTimed
                    && options.courseTiming() == FitWriteOptions.CourseTiming.MOVING) {
                withoutStops();
            }
            createdFitS = fitTime[0];
            if (type == FitFileType.ACTIVITY && fitTime[n - 1] - fitTime[0] > FitUnits.MAX_DURATION_S) {
                throw new IllegalArgumentException(describe(path)
                        + ": an activity cannot last longer than FIT's total_elapsed_time holds (49.7 days): its"
                        + " times run " + PathTimes.of(path).describe() + "; split it or write a COURSE");
            }
            // bounded memory at the point limit: one shared all-NaN array for every absent column
            double[][] absent = new double[1][];
            ele = column(path, PropertyKeys.ele, absent);
            speed = column(path, PropertyKeys.speed, absent);
            hr = column(path, PropertyKeys.heartRate, absent);
            cad = column(path, PropertyKeys.cadence, absent);
            power = column(path, PropertyKeys.power, absent);
            temp = column(path, PropertyKeys.temperature, absent);
        }

        /**
         * {@link FitWriteOptions.CourseTiming#MOVING}: every step slower than {@link
         * FitWriteOptions.CourseTiming#STOP_SPEED_MS} (a stop) lasts its distance at the path's moving
         * speed instead, so that the virtual partner does not wait where the rider stopped; the step
         * between two segments is kept.
         */
        private void withoutStops() {
            double movingM = 0;
            double movingS = 0;
            for (int i = 1; i < n; i++) {
                long dt = fitTime[i] - fitTime[i - 1];
                double d = dist[i] - dist[i - 1];
                if (dt > 0 && segment[i] == segment[i - 1] && d / dt >= FitWriteOptions.CourseTiming.STOP_SPEED_MS) {
                    movingM += d;
                    movingS += dt;
                }
            }
            if (!(movingS > 0 && movingM > 0)) {
                return; // never moving: nothing to compare stops with
            }
            double v = movingM / movingS;
            long[] moved = new long[n];
            moved[0] = fitTime[0];
            double at = fitTime[0];
            int stops = 0;
            boolean inStop = false;
            for (int i = 1; i < n; i++) {
                long dt = fitTime[i] - fitTime[i - 1];
                double d = dist[i] - dist[i - 1];
                // a segment break stays as recorded (the course's timer stops over it)
                boolean stop =
                        dt > 0 && segment[i] == segment[i - 1] && d / dt < FitWriteOptions.CourseTiming.STOP_SPEED_MS;
                at += stop ? d / v : dt;
                moved[i] = Math.max(moved[i - 1], Math.round(at));
                if (stop && !inStop) {
                    stops++;
                }
                inStop = stop;
            }
            long removed = (fitTime[n - 1] - fitTime[0]) - (moved[n - 1] - moved[0]);
            if (removed <= 0) {
                return;
            }
            System.arraycopy(moved, 0, fitTime, 0, n);
            warnings.add(String.format(
                    Locale.ROOT,
                    "%d %s (%s in all) taken out of the course's times: the virtual partner rides on at the"
                            + " moving speed (%.1f km/h)",
                    stops,
                    stops == 1 ? "stop" : "stops",
                    PathTimes.duration(removed),
                    v * 3.6));
        }

        /** The column's values, or the shared all-NaN array (read only) when the path has none. */
        private static double[] column(GPXPath path, PropertyKeys key, double[][] absent) {
            double[] c = path.rawColumn(key);
            if (c != null) {
                return c;
            }
            if (absent[0] == null) {
                absent[0] = new double[path.size()];
                Arrays.fill(absent[0], Double.NaN);
            }
            return absent[0];
        }

        /**
         * Times for the untimed points of a course: interpolated by distance between timed
         * neighbours, extrapolated at the course speed before the first and after the last timed
         * point; a path without any time starts at the course start (default the clock).
         */
        private void fillCourseTimes(double[] time, Clock clock) {
            double v = options.courseSpeedMs();
            int prev = -1;
            for (int i = 0; i < n; i++) {
                if (!Double.isNaN(time[i])) {
                    prev = i;
                    continue;
                }
                int next = i + 1;
                while (next < n && Double.isNaN(time[next])) {
                    next++;
                }
                double t;
                if (prev < 0 && next >= n) {
                    Instant start = options.courseStart() != null ? options.courseStart() : clock.instant();
                    t = start.getEpochSecond() + (dist[i] - dist[0]) / v;
                } else if (prev < 0) {
                    t = time[next] - (dist[next] - dist[i]) / v;
                } else if (next >= n) {
                    t = time[prev] + (dist[i] - dist[prev]) / v;
                } else {
                    double span = dist[next] - dist[prev];
                    double f = span > 0 ? (dist[i] - dist[prev]) / span : 0;
                    t = time[prev] + f * (time[next] - time[prev]);
                }
                fitTime[i] = checkedFitTime(i, t);
            }
        }

        private static long checkedFitTime(int i, double unixS) {
            long t = FitUnits.unixToFitSeconds(unixS);
            if (!FitUnits.isRepresentable(t)) {
                throw new IllegalArgumentException(
                        "point " + i + ": time " + GPXPath.toInstant(unixS)
                                + " cannot be written to FIT (UTC timestamps from 1998-07-03T21:24:16Z to 2126-02-06T06:28:14Z only)");
            }
            return t;
        }

        /**
         * The device's distances (a wheel sensor, the device's own filtering), rebased to start at 0
         * (a session of a multisport file starts where the previous one ended); a record without
         * one, or going backwards, advances by the step between the positions.
         */
        private static double[] withDeviceDistances(double[] device, double[] lat, double[] lon) {
            int n = device.length;
            double[] d = new double[n];
            double base = Double.NaN;
            for (int i = 0; i < n; i++) {
                double step = i == 0 ? 0 : Geo.distanceM(lat[i - 1], lon[i - 1], lat[i], lon[i]);
                double v = device[i];
                if (!Double.isNaN(v) && Double.isNaN(base)) {
                    base = v - (i == 0 ? 0 : d[i - 1] + step);
                }
                double fromDevice = Double.isNaN(v) ? Double.NaN : v - base;
                double prev = i == 0 ? 0 : d[i - 1];
                d[i] = !Double.isNaN(fromDevice) && fromDevice >= prev ? fromDevice : prev + step;
            }
            return d;
        }

        private static double[] distances(GPXPath path, double[] lat, double[] lon) {
            double[] d = path.values(PropertyKeys.dist);
            boolean complete = true;
            for (int i = 0; i < d.length; i++) {
                if (Double.isNaN(d[i]) || (i > 0 && d[i] < d[i - 1])) {
                    complete = false;
                    break;
                }
            }
            if (!complete) {
                // the travel distance: nothing across a segment break (a gap, not distance)
                double acc = 0;
                for (int i = 0; i < d.length; i++) {
                    if (i > 0 && !path.isSegmentStart(i)) {
                        acc += Geo.distanceM(lat[i - 1], lon[i - 1], lat[i], lon[i]);
                    }
                    d[i] = acc;
                }
            }
            return d;
        }

        void encode(ChunkedFitEncoder to) {
            encoder = to;
            FitSource source = options.source();
            FitTimer timer;
            if (type == FitFileType.COURSE) {
                // the virtual partner rides on over gaps; segment breaks stay timer stop/start pairs
                timer = FitTimer.fromGaps(fitTime, segment, Double.POSITIVE_INFINITY);
            } else if (source != null && source.timerFitS().length > 0) {
                timer = FitTimer.fromEvents(
                        fitTime, source.timerFitS(), source.timerStart(), options.pauseThresholdS());
            } else {
                timer = FitTimer.fromGaps(fitTime, segment, options.pauseThresholdS());
            }
            GainPreset gain = options.gainPreset() != null ? options.gainPreset() : defaultGain(source);
            double[] ownSpeed = source != null && source.recordsHaveSpeed() ? source.recordSpeedsMs(n) : null;
            if (source == null && path.hasColumn(PropertyKeys.speed) && !path.isDerived(PropertyKeys.speed)) {
                ownSpeed = speed; // a recorded (or simulated) speed, not one computed from the positions
            }
            FitSummary summary = FitSummary.of(
                    new FitSummary.Columns(fitTime, dist, ele, speed, hr, cad, power, temp),
                    timer,
                    gain,
                    ownSpeed,
                    new FitSummary.PowerRules(thresholdPowerW(source), options.averagePowerIncludesZeros()));
            Sport sport = sport(path.getActivityType());
            SubSport subSport = subSport(path.getActivityType(), options.subSport());

            FileIdMesg fileId = new FileIdMesg();
            fileId.setType(type == FitFileType.ACTIVITY ? File.ACTIVITY : File.COURSE);
            fileId.setManufacturer(Manufacturer.DEVELOPMENT);
            fileId.setProduct(PRODUCT);
            fileId.setSerialNumber(serialNumber());
            fileId.setTimeCreated(new DateTime(createdFitS));
            fileId.setProductName(PRODUCT_NAME);
            encoder.write(fileId);
            FileCreatorMesg creator = new FileCreatorMesg();
            creator.setSoftwareVersion(SOFTWARE_VERSION);
            encoder.write(creator);

            List<Timed> extras = new ArrayList<>();
            int[] startsAt = timer.firstPoints(fitTime);
            for (int k = 0; k < timer.start.length; k++) {
                if (k > 0) {
                    // stop then start, just before the first point of the next run
                    extras.add(new Timed(startsAt[k], timerEvent(timer.stop[k - 1], EventType.STOP_ALL)));
                }
                extras.add(new Timed(startsAt[k], timerEvent(timer.start[k], EventType.START)));
            }
            // the final stop where the timer stopped (a device may record a few points after it)
            long lastStop = timer.stop[timer.stop.length - 1];
            int afterLastStop = n;
            while (afterLastStop > 0 && fitTime[afterLastStop - 1] > lastStop) {
                afterLastStop--;
            }
            extras.add(new Timed(
                    afterLastStop,
                    timerEvent(
                            lastStop, type == FitFileType.ACTIVITY ? EventType.STOP_ALL : EventType.STOP_DISABLE_ALL)));
            if (type == FitFileType.ACTIVITY) {
                writeDevices(source, summary);
            } else {
                CourseMesg course = new CourseMesg();
                course.setName(truncate(courseName(path, options), MAX_STRING_BYTES));
                course.setSport(sport);
                course.setSubSport(subSport);
                encoder.write(course);
                encoder.write(lap(summary, sport, subSport));
                extras.addAll(coursePoints());
            }
            extras.sort(Comparator.comparingInt(Timed::beforeRecord)); // stable
            writeRecords(extras);
            if (type == FitFileType.ACTIVITY) {
                encoder.write(lap(summary, sport, subSport));
                encoder.write(session(summary, sport, subSport));
                ActivityMesg activity = new ActivityMesg();
                activity.setTimestamp(new DateTime(summary.endFitS));
                activity.setTotalTimerTime((float) summary.timerS);
                activity.setNumSessions(1);
                activity.setType(Activity.MANUAL);
                activity.setEvent(Event.ACTIVITY);
                activity.setEventType(EventType.STOP);
                activity.setLocalTimestamp(summary.endFitS + localOffsetS(source));
                encoder.write(activity);
            }
        }

        /** The option's threshold power, else the FIT source's session {@code threshold_power}, else NaN. */
        private double thresholdPowerW(FitSource source) {
            if (!Double.isNaN(options.thresholdPowerW())) {
                return options.thresholdPowerW();
            }
            if (source != null && source.deviceSession().isPresent()) {
                double w = source.deviceSession().get().thresholdPowerW();
                return w > 0 ? w : Double.NaN;
            }
            return Double.NaN;
        }

        /**
         * A FIT source's own altimeter: {@link #RECORDED_1S} for a 1 s recording, {@link
         * #RECORDED_SPARSE} for a sparser one (smart recording), as measured against the devices of the
         * corpus (docs/fit.md); {@link GainPreset#GPS} without a source (the elevation's origin unknown).
         */
        private GainPreset defaultGain(FitSource source) {
            if (source == null) {
                return GainPreset.GPS;
            }
            if (n < 3) {
                return RECORDED_1S;
            }
            long[] steps = new long[n - 1];
            for (int i = 1; i < n; i++) {
                steps[i - 1] = fitTime[i] - fitTime[i - 1];
            }
            Arrays.sort(steps);
            return steps[steps.length / 2] <= 1 ? RECORDED_1S : RECORDED_SPARSE;
        }

        /** Local time minus UTC: the option's zone at the start, else the source's offset, else 0. */
        private long localOffsetS(FitSource source) {
            if (options.zone() != null) {
                Instant at = Instant.ofEpochSecond((long) FitUnits.fitToUnixSeconds(fitTime[0]));
                return options.zone().getRules().getOffset(at).getTotalSeconds();
            }
            if (source != null && source.localOffset().isPresent()) {
                return source.localOffset().get().getTotalSeconds();
            }
            return 0;
        }

        /**
         * The creator's device_info (index 0) unless the source has its own creator, then the
         * source's device_info messages, timestamped within the activity.
         */
        private void writeDevices(FitSource source, FitSummary summary) {
            List<DeviceInfoMesg> kept = source == null ? List.of() : source.deviceInfoMesgs();
            boolean sourceCreator = false;
            for (DeviceInfoMesg d : kept) {
                Short index = d.getDeviceIndex();
                sourceCreator |= index != null && index == 0;
            }
            if (!sourceCreator) {
                DeviceInfoMesg device = new DeviceInfoMesg();
                device.setTimestamp(new DateTime(summary.startFitS));
                device.setDeviceIndex((short) 0); // the creator
                device.setManufacturer(Manufacturer.DEVELOPMENT);
                device.setProduct(PRODUCT);
                device.setSerialNumber(serialNumber());
                device.setProductName(PRODUCT_NAME);
                device.setSoftwareVersion(SOFTWARE_VERSION / 100f);
                device.setSourceType(SourceType.LOCAL);
                encoder.write(device);
            }
            for (DeviceInfoMesg d : kept) {
                if (d.getDeviceIndex() == null) {
                    continue; // a device_info that names no device (the Stryd sample has some): dropped
                }
                // device infos written at the start: the validator wants valid, in-range timestamps
                d.setTimestamp(new DateTime(summary.startFitS));
                encoder.write(d);
            }
        }

        private void writeRecords(List<Timed> extras) {
            boolean hasEle = has(ele);
            boolean hasSpeed = has(speed);
            boolean hasHr = has(hr);
            boolean hasCad = has(cad);
            boolean hasPower = has(power);
            boolean hasTemp = has(temp);
            int e = 0;
            for (int i = 0; i < n; i++) {
                long t = fitTime[i];
                while (e < extras.size() && extras.get(e).beforeRecord() <= i) {
                    encoder.write(extras.get(e++).mesg());
                }
                RecordMesg r = new RecordMesg();
                raw(r, RecordMesg.TimestampFieldNum, t);
                raw(r, RecordMesg.PositionLatFieldNum, latSc[i]);
                raw(r, RecordMesg.PositionLongFieldNum, lonSc[i]);
                if (hasEle) {
                    double v = ele[i];
                    boolean ok = !Double.isNaN(v);
                    raw(
                            r,
                            RecordMesg.EnhancedAltitudeFieldNum,
                            ok ? (Object) FitUnits.altitudeRaw32(v) : Fit.UINT32_INVALID);
                    raw(r, RecordMesg.AltitudeFieldNum, ok ? (Object) FitUnits.altitudeRaw16(v) : Fit.UINT16_INVALID);
                }
                raw(r, RecordMesg.DistanceFieldNum, FitUnits.distanceRaw(dist[i] - dist[0]));
                if (hasSpeed) {
                    double v = speed[i];
                    boolean ok = !Double.isNaN(v);
                    raw(r, RecordMesg.EnhancedSpeedFieldNum, ok ? (Object) FitUnits.speedRaw32(v) : Fit.UINT32_INVALID);
                    raw(r, RecordMesg.SpeedFieldNum, ok ? (Object) FitUnits.speedRaw16(v) : Fit.UINT16_INVALID);
                }
                if (hasHr) {
                    raw(r, RecordMesg.HeartRateFieldNum, uint8(hr[i]));
                }
                if (hasCad) {
                    raw(r, RecordMesg.CadenceFieldNum, uint8(cad[i]));
                }
                if (hasPower) {
                    double p = power[i];
                    raw(
                            r,
                            RecordMesg.PowerFieldNum,
                            Double.isNaN(p) ? Fit.UINT16_INVALID : (Object) FitUnits.uint16(p));
                }
                if (hasTemp) {
                    double v = temp[i];
                    raw(
                            r,
                            RecordMesg.TemperatureFieldNum,
                            Double.isNaN(v) ? Fit.SINT8_INVALID : (Object) FitUnits.sint8(v));
                }
                encoder.write(r);
            }
            while (e < extras.size()) {
                encoder.write(extras.get(e++).mesg());
            }
        }

        /** Waypoints, then climb starts and summits, as course points at their nearest point. */
        private List<Timed> coursePoints() {
            List<Timed> out = new ArrayList<>();
            List<Object[]> points = new ArrayList<>(); // {index, name, type}
            int far = 0;
            double farthestM = 0;
            String farthest = null;
            double maxM = options.coursePointMaxDistanceM();
            for (GPXWaypoint w : options.waypoints()) {
                double[] offM = new double[1];
                int k = nearest(w.latDeg(), w.lonDeg(), offM);
                String name = w.name() == null || w.name().isBlank() ? w.symbol() : w.name();
                if (offM[0] > maxM) {
                    far++;
                    if (offM[0] > farthestM) {
                        farthestM = offM[0];
                        farthest = name;
                    }
                    continue;
                }
                points.add(new Object[] {k, name, coursePointType(w.type(), w.symbol())});
            }
            if (far > 0) {
                warnings.add(String.format(
                        Locale.ROOT,
                        "%d of %d waypoints farther than %.0f m from the route not made course points"
                                + " (farthest %s%s)",
                        far,
                        options.waypoints().size(),
                        maxM,
                        farthestM >= 1000
                                ? String.format(Locale.ROOT, "%.1f km", farthestM / 1000)
                                : String.format(Locale.ROOT, "%.0f m", farthestM),
                        farthest == null ? "" : ": \"" + farthest + "\""));
            }
            if (options.climbCoursePoints()) {
                for (Climb c : climbs()) {
                    CoursePoint startType =
                            switch (c.category()) {
                                case CAT_4 -> CoursePoint.FOURTH_CATEGORY;
                                case CAT_3 -> CoursePoint.THIRD_CATEGORY;
                                case CAT_2 -> CoursePoint.SECOND_CATEGORY;
                                case CAT_1 -> CoursePoint.FIRST_CATEGORY;
                                case HC -> CoursePoint.HORS_CATEGORY;
                                default -> CoursePoint.GENERIC;
                            };
                    String label = String.format(Locale.ROOT, "%.1fkm %.0f%%", c.lengthM() / 1000, c.gradePct());
                    points.add(new Object[] {atDistance(c.startDistM()), "Climb " + label, startType});
                    points.add(new Object[] {atDistance(c.endDistM()), "Summit", CoursePoint.SUMMIT});
                }
            }
            points.sort(Comparator.comparingInt(p -> (Integer) p[0]));
            int index = 0;
            for (Object[] p : points) {
                int k = (Integer) p[0];
                CoursePointMesg m = new CoursePointMesg();
                m.setMessageIndex(index++);
                m.setTimestamp(new DateTime(fitTime[k]));
                m.setPositionLat(latSc[k]);
                m.setPositionLong(lonSc[k]);
                m.setDistance((float) (dist[k] - dist[0]));
                m.setType((CoursePoint) p[2]);
                String name = (String) p[1];
                if (name != null && !name.isBlank()) {
                    m.setName(truncate(name, MAX_COURSE_POINT_NAME_BYTES));
                }
                out.add(new Timed(k + 1, m)); // after its point
            }
            return out;
        }

        /** The climbs of the profile smoothed over 150 m (the climb analysis's own smoothing). */
        private List<Climb> climbs() {
            double[] d = new double[n];
            double[] e = new double[n];
            int m = 0;
            for (int i = 0; i < n; i++) {
                if (!Double.isNaN(ele[i]) && (m == 0 || dist[i] >= d[m - 1])) {
                    d[m] = dist[i];
                    e[m] = ele[i];
                    m++;
                }
            }
            if (m < 2) {
                return List.of();
            }
            d = Arrays.copyOf(d, m);
            e = SmoothService.smooth(d, Arrays.copyOf(e, m), SmoothService.ELE_HALF_WIDTH_M);
            return ClimbDetector.getClimbs(d, e, ClimbParameters.defaults());
        }

        /** @return the nearest point; {@code offM[0]} receives its distance, metres */
        private int nearest(double latDeg, double lonDeg, double[] offM) {
            int best = 0;
            double bestD = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                double d = Geo.distanceM(
                        latDeg, lonDeg, FitUnits.semicirclesToDeg(latSc[i]), FitUnits.semicirclesToDeg(lonSc[i]));
                if (d < bestD) {
                    bestD = d;
                    best = i;
                }
            }
            offM[0] = bestD;
            return best;
        }

        /** @return the first point at or after a distance along the path (the last point beyond it) */
        private int atDistance(double m) {
            int i = Arrays.binarySearch(dist, m);
            if (i < 0) {
                i = -i - 1;
            }
            return Math.min(i, n - 1);
        }

        private static Short uint8(double v) {
            return Double.isNaN(v) ? Fit.UINT8_INVALID : Short.valueOf(FitUnits.uint8(v));
        }

        private static boolean has(double[] v) {
            for (double x : v) {
                if (!Double.isNaN(x)) {
                    return true;
                }
            }
            return false;
        }

        /** Sets a field from its raw (unscaled) value, in the field's own Java type. */
        private static void raw(Mesg m, int fieldNum, Object rawValue) {
            Field f = Factory.createField(m.getNum(), fieldNum);
            f.addRawValue(rawValue);
            m.setField(f);
        }

        private static EventMesg timerEvent(long fitS, EventType eventType) {
            EventMesg e = new EventMesg();
            e.setTimestamp(new DateTime(fitS));
            e.setEvent(Event.TIMER);
            e.setEventType(eventType);
            e.setTimerTrigger(TimerTrigger.MANUAL);
            e.setEventGroup((short) 0);
            return e;
        }

        private LapMesg lap(FitSummary s, Sport sport, SubSport subSport) {
            LapMesg lap = new LapMesg();
            lap.setMessageIndex(0);
            // an activity's summaries close it; a course's lap comes before its records (ascending times)
            lap.setTimestamp(new DateTime(type == FitFileType.ACTIVITY ? s.endFitS : s.startFitS));
            lap.setStartTime(new DateTime(s.startFitS));
            lap.setTotalElapsedTime((float) Math.min(s.elapsedS, FitUnits.MAX_DURATION_S));
            lap.setTotalTimerTime((float) Math.min(s.timerS, FitUnits.MAX_DURATION_S));
            lap.setEvent(Event.LAP);
            lap.setEventType(EventType.STOP);
            lap.setLapTrigger(LapTrigger.SESSION_END);
            lap.setSport(sport);
            lap.setSubSport(subSport);
            lap.setStartPositionLat(latSc[0]);
            lap.setStartPositionLong(lonSc[0]);
            lap.setEndPositionLat(latSc[n - 1]);
            lap.setEndPositionLong(lonSc[n - 1]);
            lap.setTotalDistance((float) s.distanceM);
            if (!Double.isNaN(s.ascentM)) {
                lap.setTotalAscent(FitUnits.uint16(s.ascentM));
                lap.setTotalDescent(FitUnits.uint16(s.descentM));
            }
            if (!Double.isNaN(s.avgSpeedMs)) {
                lap.setEnhancedAvgSpeed((float) s.avgSpeedMs);
                lap.setAvgSpeed((float) Math.min(s.avgSpeedMs, FitUnits.MAX_SPEED16_MS));
            }
            if (!Double.isNaN(s.maxSpeedMs)) {
                lap.setEnhancedMaxSpeed((float) s.maxSpeedMs);
                lap.setMaxSpeed((float) Math.min(s.maxSpeedMs, FitUnits.MAX_SPEED16_MS));
            }
            if (!Double.isNaN(s.avgHrBpm)) {
                lap.setAvgHeartRate(uint8(s.avgHrBpm));
                lap.setMaxHeartRate(uint8(s.maxHrBpm));
            }
            if (!Double.isNaN(s.avgCadenceRpm)) {
                lap.setAvgCadence(uint8(s.avgCadenceRpm));
                lap.setMaxCadence(uint8(s.maxCadenceRpm));
            }
            if (!Double.isNaN(s.avgPowerW)) {
                lap.setAvgPower(FitUnits.uint16(s.avgPowerW));
                lap.setMaxPower(FitUnits.uint16(s.maxPowerW));
            }
            if (!Double.isNaN(s.normalizedPowerW)) {
                lap.setNormalizedPower(FitUnits.uint16(s.normalizedPowerW));
            }
            if (!Double.isNaN(s.workKj)) {
                lap.setTotalWork(Math.round(s.workKj * 1000));
            }
            if (!Double.isNaN(s.avgTemperatureC)) {
                lap.setAvgTemperature(FitUnits.sint8(s.avgTemperatureC));
                lap.setMaxTemperature(FitUnits.sint8(s.maxTemperatureC));
            }
            if (!Double.isNaN(s.caloriesKcal)) {
                lap.setTotalCalories(FitUnits.uint16(s.caloriesKcal));
            }
            return lap;
        }

        private SessionMesg session(FitSummary s, Sport sport, SubSport subSport) {
            SessionMesg session = new SessionMesg();
            session.setMessageIndex(0);
            session.setTimestamp(new DateTime(s.endFitS));
            session.setStartTime(new DateTime(s.startFitS));
            session.setTotalElapsedTime((float) s.elapsedS);
            session.setTotalTimerTime((float) s.timerS);
            session.setEvent(Event.SESSION);
            session.setEventType(EventType.STOP);
            session.setTrigger(SessionTrigger.ACTIVITY_END);
            session.setSport(sport);
            session.setSubSport(subSport);
            session.setFirstLapIndex(0);
            session.setNumLaps(1);
            session.setStartPositionLat(latSc[0]);
            session.setStartPositionLong(lonSc[0]);
            session.setTotalDistance((float) s.distanceM);
            if (!Double.isNaN(s.ascentM)) {
                session.setTotalAscent(FitUnits.uint16(s.ascentM));
                session.setTotalDescent(FitUnits.uint16(s.descentM));
            }
            if (!Double.isNaN(s.avgSpeedMs)) {
                session.setEnhancedAvgSpeed((float) s.avgSpeedMs);
                session.setAvgSpeed((float) Math.min(s.avgSpeedMs, FitUnits.MAX_SPEED16_MS));
            }
            if (!Double.isNaN(s.maxSpeedMs)) {
                session.setEnhancedMaxSpeed((float) s.maxSpeedMs);
                session.setMaxSpeed((float) Math.min(s.maxSpeedMs, FitUnits.MAX_SPEED16_MS));
            }
            if (!Double.isNaN(s.avgHrBpm)) {
                session.setAvgHeartRate(uint8(s.avgHrBpm));
                session.setMaxHeartRate(uint8(s.maxHrBpm));
            }
            if (!Double.isNaN(s.avgCadenceRpm)) {
                session.setAvgCadence(uint8(s.avgCadenceRpm));
                session.setMaxCadence(uint8(s.maxCadenceRpm));
            }
            if (!Double.isNaN(s.avgPowerW)) {
                session.setAvgPower(FitUnits.uint16(s.avgPowerW));
                session.setMaxPower(FitUnits.uint16(s.maxPowerW));
            }
            if (!Double.isNaN(s.normalizedPowerW)) {
                session.setNormalizedPower(FitUnits.uint16(s.normalizedPowerW));
            }
            if (!Double.isNaN(s.thresholdPowerW)) {
                session.setThresholdPower(FitUnits.uint16(s.thresholdPowerW));
            }
            if (!Double.isNaN(s.intensityFactor)) {
                session.setIntensityFactor((float) Math.min(s.intensityFactor, FitUnits.MAX_INTENSITY_FACTOR));
                session.setTrainingStressScore(
                        (float) Math.min(s.trainingStressScore, FitUnits.MAX_TRAINING_STRESS_SCORE));
            }
            if (!Double.isNaN(s.workKj)) {
                session.setTotalWork(Math.round(s.workKj * 1000));
            }
            if (!Double.isNaN(s.avgTemperatureC)) {
                session.setAvgTemperature(FitUnits.sint8(s.avgTemperatureC));
                session.setMaxTemperature(FitUnits.sint8(s.maxTemperatureC));
            }
            if (!Double.isNaN(s.caloriesKcal)) {
                session.setTotalCalories(FitUnits.uint16(s.caloriesKcal));
            }
            return session;
        }

        /** A stable serial number derived from the content, so the same path gives the same file. */
        private long serialNumber() {
            long h = 1125899906842597L;
            h = 31 * h + n;
            h = 31 * h + latSc[0];
            h = 31 * h + lonSc[0];
            h = 31 * h + latSc[n - 1];
            h = 31 * h + lonSc[n - 1];
            h = 31 * h + fitTime[0];
            h = 31 * h + fitTime[n - 1];
            long serial = (h ^ (h >>> 32)) & 0xFFFFFFFFL;
            return serial == 0 ? 1 : serial; // uint32z: 0 is invalid
        }

        private static String truncate(String name, int maxBytes) {
            byte[] utf8 = name.getBytes(StandardCharsets.UTF_8);
            if (utf8.length <= maxBytes) {
                return name;
            }
            int end = name.length();
            while (name.substring(0, end).getBytes(StandardCharsets.UTF_8).length > maxBytes) {
                end--;
                if (end > 0
                        && Character.isLowSurrogate(name.charAt(end))
                        && Character.isHighSurrogate(name.charAt(end - 1))) {
                    end--;
                }
            }
            return name.substring(0, end);
        }
    }

    /**
     * The FIT course-point type of a waypoint symbol ({@code <sym>}): the FIT type of that name
     * (case, spaces and dashes ignored: {@code "Summit"}, {@code "first aid"}, {@code "U-Turn"}), or a
     * common GPX symbol ({@code "Drinking Water"} → water, {@code "Restaurant"} → food, {@code
     * "Danger Area"} → danger, {@code "Campground"} → campsite, {@code "Restroom"} → toilet, {@code
     * "Left"}/{@code "Right"}…); generic otherwise.
     */
    static CoursePoint coursePointType(String symbol) {
        return coursePointType(null, symbol);
    }

    /**
     * The FIT course-point type of a waypoint: from its {@code <type>} when that names one (see
     * {@link #coursePointType(String)}), else from its {@code <sym>}, else generic.
     */
    static CoursePoint coursePointType(String type, String symbol) {
        CoursePoint fromType = coursePointTypeOf(type);
        return fromType != CoursePoint.GENERIC ? fromType : coursePointTypeOf(symbol);
    }

    /** The course name: the path's, else the option's (the input file's name), else "Course". */
    static String courseName(GPXPath path, FitWriteOptions options) {
        if (path.getName() != null && !path.getName().isBlank()) {
            return path.getName();
        }
        return options.courseName() != null ? options.courseName() : "Course";
    }

    private static CoursePoint coursePointTypeOf(String symbol) {
        if (symbol == null || symbol.isBlank()) {
            return CoursePoint.GENERIC;
        }
        String key = symbol.trim().toUpperCase(Locale.ROOT).replace(' ', '_').replace('-', '_');
        for (CoursePoint c : CoursePoint.values()) {
            if (c != CoursePoint.INVALID && c.name().equals(key)) {
                return c;
            }
        }
        return switch (key) {
            case "DRINKING_WATER", "WATER_SOURCE", "FOUNTAIN", "SPRING", "DRINKING_FOUNTAIN" -> CoursePoint.WATER;
            case "RESTAURANT", "FOOD_SOURCE", "FAST_FOOD", "PIZZA", "CAFE", "BAR", "BAKERY" -> CoursePoint.FOOD;
            case "DANGER_AREA", "SKULL_AND_CROSSBONES", "DANGEROUS", "HAZARD", "WARNING" -> CoursePoint.DANGER;
            case "MEDICAL_FACILITY", "AID", "HOSPITAL", "FIRST_AID_STATION" -> CoursePoint.FIRST_AID;
            case "CAMPGROUND", "CAMP" -> CoursePoint.CAMPSITE;
            case "RESTROOM", "WC", "TOILETS" -> CoursePoint.TOILET;
            case "SHOPPING_CENTER", "CONVENIENCE_STORE", "SHOP", "SUPERMARKET" -> CoursePoint.STORE;
            case "PEAK", "MOUNTAIN", "TOP", "PASS", "COL" -> CoursePoint.SUMMIT;
            case "VALLEY_BOTTOM", "LOW_POINT" -> CoursePoint.VALLEY;
            case "SCENIC_AREA", "VIEWPOINT", "VIEW_POINT" -> CoursePoint.OVERLOOK;
            case "REST_STOP", "PICNIC_AREA" -> CoursePoint.REST_AREA;
            case "TURN_LEFT" -> CoursePoint.LEFT;
            case "TURN_RIGHT" -> CoursePoint.RIGHT;
            case "STRAIGHT_ON", "CONTINUE", "GO_STRAIGHT" -> CoursePoint.STRAIGHT;
            case "SPRINT_POINT", "FINISH_SPRINT" -> CoursePoint.SPRINT;
            case "CHECK_POINT", "CONTROL" -> CoursePoint.CHECKPOINT;
            default -> CoursePoint.GENERIC;
        };
    }

    /**
     * The path in a message.
     *
     * @param path the path
     * @return {@code track "name"}, {@code unnamed route}
     */
    public static String describe(GPXPath path) {
        String kind = path.getType() == null ? "path" : path.getType().name().toLowerCase(Locale.ROOT);
        return path.getName() == null || path.getName().isBlank()
                ? "unnamed " + kind
                : kind + " \"" + path.getName() + "\"";
    }

    /**
     * The FIT type a path is written as when none is asked for ("auto"): an ACTIVITY when every point
     * is timed and the times can be an activity's, a COURSE otherwise. A route whose times say it is
     * untimed ({@link PathTimes#saysUntimed()}) is a course, and so is a track at one instant or one
     * whose times, made ascending, span more than FIT's 49.7 days; a track whose clock stepped back
     * stays an activity, its times moved forward (the {@link FitWriteResult} says how many).
     *
     * @param path the path
     * @return the type
     */
    public static FitFileType autoType(GPXPath path) {
        PathTimes times = PathTimes.of(path);
        if (!times.allTimed()) {
            return FitFileType.COURSE;
        }
        if (times.oneInstant() || times.spanS() > FitUnits.MAX_DURATION_S) {
            return FitFileType.COURSE;
        }
        if (times.disordered() && path.getType() == io.github.glandais.gpx.data.PathType.ROUTE) {
            return FitFileType.COURSE;
        }
        return FitFileType.ACTIVITY;
    }

    /** The sub-sport: the option's, else virtual_activity for a "VirtualRide" activity type, else generic. */
    static SubSport subSport(String activityType, String option) {
        if (option != null) {
            return FitWriteOptions.subSportOf(option);
        }
        if (activityType != null
                && activityType.trim().replace(" ", "").replace("_", "").equalsIgnoreCase("virtualride")) {
            return SubSport.VIRTUAL_ACTIVITY;
        }
        return SubSport.GENERIC;
    }

    /**
     * Makes whole-second timestamps non-decreasing, in place, for FIT (which needs ascending
     * timestamps) while real recordings have clock glitches: a timestamp earlier than the last one
     * kept becomes that one (a step back), and a single timestamp later than its successor while the
     * successor is in order (a spike ahead, such as a point two years in the future) becomes its
     * predecessor's. A run of points after a jump ahead of more than {@link #SPIKE_RUN_S} that the
     * clock later comes back from (by more than that, to a time not before the jump) takes the time
     * before the jump. Missing times ({@link FitRecords#NO_TIME}) are ignored.
     *
     * @param fitTime timestamps, {@link FitRecords#NO_TIME} where missing
     * @return how many timestamps were changed
     */
    static int makeAscending(long[] fitTime) {
        return makeAscending(fitTime, new long[3]);
    }

    /**
     * {@link #makeAscending(long[])}, measuring what it moved.
     *
     * @param fitTime timestamps, {@link FitRecords#NO_TIME} where missing
     * @param stats receives {@code [0]} the largest shift of any timestamp, seconds, {@code [1]} the
     *     largest shift of a step back that the next time does not undo (the lone glitches and the
     *     repairs of spikes ahead left out), seconds, and when it has a third
     *     element {@code [2]} how many timestamps were moved back (spikes ahead repaired)
     * @return how many timestamps were changed
     */
    static int makeAscending(long[] fitTime, long[] stats) {
        int changed = 0;
        int movedBack = 0;
        long largest = 0;
        long largestStepBack = 0;
        long last = FitRecords.NO_TIME;
        int runStart = -1; // first point of a jump ahead by more than SPIKE_RUN_S, while it lasts
        long beforeRun = FitRecords.NO_TIME;
        long runTime = FitRecords.NO_TIME;
        for (int i = 0; i < fitTime.length; i++) {
            long t = fitTime[i];
            if (t == FitRecords.NO_TIME) {
                continue;
            }
            if (last != FitRecords.NO_TIME) {
                if (t < last && runStart >= 0 && t >= beforeRun && runTime - t > SPIKE_RUN_S) {
                    // the clock comes back from a run of points ahead: that run was the glitch
                    for (int k = runStart; k < i; k++) {
                        if (fitTime[k] != FitRecords.NO_TIME && fitTime[k] != beforeRun) {
                            largest = Math.max(largest, Math.abs(fitTime[k] - beforeRun));
                            movedBack++;
                            fitTime[k] = beforeRun;
                            changed++;
                        }
                    }
                    runStart = -1;
                    last = t;
                    continue;
                }
                long next = FitRecords.NO_TIME;
                for (int j = i + 1; j < fitTime.length; j++) {
                    if (fitTime[j] != FitRecords.NO_TIME) {
                        next = fitTime[j];
                        break;
                    }
                }
                boolean stepBack = t < last;
                boolean spike = next != FitRecords.NO_TIME && next < t && next >= last;
                if (stepBack || spike) {
                    largest = Math.max(largest, Math.abs(t - last));
                    if (stepBack) {
                        if (next == FitRecords.NO_TIME || next < last) {
                            // the clock stepped back (a lone point behind, the next one in order, is a glitch)
                            largestStepBack = Math.max(largestStepBack, last - t);
                        }
                    } else {
                        movedBack++;
                    }
                    fitTime[i] = last;
                    changed++;
                    continue;
                }
                if (t - last > SPIKE_RUN_S) {
                    runStart = i;
                    beforeRun = last;
                    runTime = t;
                }
            }
            last = t;
        }
        stats[0] = largest;
        stats[1] = largestStepBack;
        if (stats.length > 2) {
            stats[2] = movedBack;
        }
        return changed;
    }

    /**
     * The FIT sport for a path's free-text activity type: a FIT sport name ({@code "running"},
     * {@code "e_biking"}, case and spaces ignored) or a common synonym ({@code "ride"}, {@code
     * "bike"}, {@code "run"}, {@code "walk"}, {@code "hike"}); cycling otherwise.
     */
    static Sport sport(String activityType) {
        if (activityType == null || activityType.isBlank()) {
            return Sport.CYCLING;
        }
        String key =
                activityType.trim().toUpperCase(Locale.ROOT).replace(' ', '_').replace('-', '_');
        switch (key) {
            case "RIDE":
            case "BIKE":
            case "BIKING":
            case "ROAD_BIKING":
            case "VIRTUALRIDE":
                return Sport.CYCLING;
            case "RUN":
                return Sport.RUNNING;
            case "WALK":
                return Sport.WALKING;
            case "HIKE":
                return Sport.HIKING;
            default:
                break;
        }
        for (Sport s : Sport.values()) {
            if (s != Sport.INVALID && s.name().equals(key)) {
                return s;
            }
        }
        return Sport.CYCLING;
    }
}
