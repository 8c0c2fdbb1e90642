package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import javax.xml.stream.XMLStreamException;

/**
 * Reads Garmin Training Center Database v2 documents (TCX) into the same {@link GPX} model as the
 * GPX reader, streaming, with the GPX reader's conventions: the same StAX factory (DTDs and external
 * entities refused), the same {@link ReadLimits} enforced while streaming (bytes, comments,
 * processing instructions, tags, element depth, text, paths, points, waypoints), {@link
 * GPXParseException} with line and column, strict and lenient modes and the same data-quality
 * report (implausible elevations read as missing, GPS and power spikes). TCX is read, not written.
 *
 * <pre>{@code
 * GPX gpx = new TcxFileReader().read(Path.of("ride.tcx"));
 * GPXReadResult r = TcxFileReader.lenient().readDetailed(Path.of("broken.tcx"));
 * }</pre>
 *
 * <p><b>What is read.</b>
 *
 * <ul>
 *   <li>One {@link GPXPath} ({@code TRACK}) per {@code <Activity>} (also inside a {@code
 *       <MultiSportSession>}), in file order, named from its {@code <Id>} (its start time, as
 *       GPSBabel names it), with the {@code Sport} attribute in lower case ({@code biking}, {@code
 *       running}, {@code other}) as {@link GPXPath#getActivityType()}; and one per {@code <Course>}
 *       named from its {@code <Name>}. A multi-activity file gives several paths.
 *   <li><b>Segments.</b> An activity's laps and tracks are concatenated in order. A lap is no pause:
 *       the first {@code <Track>} of a lap continues the current segment; each further {@code
 *       <Track>} of the same lap (what a device writes after a timer stop) starts a new segment, as
 *       does each {@code <Track>} of a course after its first. Each point keeps its 0-based segment
 *       index, as the GPX reader's {@code <trkseg>}s.
 *   <li>Per {@code <Trackpoint>}: {@code Time} (ISO-8601, offsets normalised to UTC), {@code
 *       Position/LatitudeDegrees} and {@code LongitudeDegrees}, {@code AltitudeMeters}, {@code
 *       HeartRateBpm/Value}, {@code Cadence}, and from {@code Extensions} ActivityExtension v2 {@code
 *       TPX} (any prefix): {@code Speed} (m/s), {@code Watts}, {@code RunCadence} (the cadence when
 *       {@code Cadence} is absent). {@code DistanceMeters} is not read: distance is recomputed from
 *       the positions (within segments). Lap totals are not read either.
 *   <li><b>Trackpoints without a position</b> (heart-rate only samples, indoor rides) are not points:
 *       no position is ever invented. They are counted and said in one warning per path (as the FIT
 *       reader skips positionless records; GPSBabel drops them too).
 *   <li>Each {@code <CoursePoint>} becomes a waypoint: {@code Name}, {@code Position}, {@code
 *       AltitudeMeters}, {@code Time}, {@code Notes} as the description, and {@code PointType} as the
 *       symbol in the FIT reader's words ({@code summit}, {@code water}, {@code first_aid}, {@code
 *       fourth_category}…; {@code Generic} gives none).
 *   <li>Unknown elements (Folders, Workouts, Author, Creator, Training, other extensions) are
 *       ignored without error.
 * </ul>
 *
 * <p><b>Strict mode</b> ({@code new TcxFileReader()}) throws a {@link GPXParseException} naming the
 * source, line and column for malformed XML, a DOCTYPE, a root other than {@code
 * <TrainingCenterDatabase>}, a {@code <Position>} missing a coordinate, a coordinate out of range,
 * a number or time that cannot be parsed, and a course point without a position. <b>Lenient
 * mode</b> ({@link #lenient()}) leaves such a trackpoint or course point out and counts it ({@link
 * GPXReadResult#skippedPoints()}), and malformed XML after the root started ends the read with what
 * was complete ({@link GPXReadResult#truncated()}). Past a limit both modes throw a {@link
 * LimitExceededException}.
 *
 * <p>Instances are immutable and thread-safe.
 */
public final class TcxFileReader {

    private static final int BUFFER_SIZE = 1 << 16;

    private final boolean lenient;
    private final ReadLimits limits;

    /** A strict reader with the default {@link ReadLimits}. */
    public TcxFileReader() {
        this(false, ReadLimits.defaults());
    }

    private TcxFileReader(boolean lenient, ReadLimits limits) {
        this.lenient = lenient;
        this.limits = Objects.requireNonNull(limits, "limits");
    }

    /** @return a reader that skips unreadable points instead of failing (see the class comment) */
    public static TcxFileReader lenient() {
        return new TcxFileReader(true, ReadLimits.defaults());
    }

    /**
     * @param gpxReader a GPX reader
     * @return a TCX reader with its mode (strict or lenient) and its limits
     */
    public static TcxFileReader like(GPXFileReader gpxReader) {
        return new TcxFileReader(gpxReader.isLenient(), gpxReader.getReadLimits());
    }

    /**
     * @param limits the bounds of one document (see {@link ReadLimits})
     * @return a reader like this one (strict or lenient) with those limits
     */
    public TcxFileReader withReadLimits(ReadLimits limits) {
        return new TcxFileReader(lenient, limits);
    }

    /** @return whether this reader is lenient */
    public boolean isLenient() {
        return lenient;
    }

    /** @return the bounds of one document */
    public ReadLimits getReadLimits() {
        return limits;
    }

    /**
     * @param file a TCX file
     * @return the document
     * @throws GPXParseException if the file is not readable TCX (see the class comment)
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the file cannot be read
     */
    public GPX read(Path file) throws IOException {
        return readDetailed(file).gpx();
    }

    /**
     * @param in TCX bytes, read to the end but not closed
     * @param sourceName the name used in error messages, may be {@code null}
     * @return the document
     * @throws GPXParseException if the input is not readable TCX
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the stream fails
     */
    public GPX read(InputStream in, String sourceName) throws IOException {
        return readDetailed(in, sourceName).gpx();
    }

    /**
     * @param file a TCX file
     * @return the document and what had to be left out
     * @throws GPXParseException if the file is not readable TCX
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the file cannot be read
     */
    public GPXReadResult readDetailed(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        try (InputStream in = new BufferedInputStream(Files.newInputStream(file), BUFFER_SIZE)) {
            return readDetailed(in, file.toString());
        }
    }

    /**
     * @param in TCX bytes, read to the end but not closed
     * @param sourceName the name used in error messages, may be {@code null}
     * @return the document and what had to be left out
     * @throws GPXParseException if the input is not readable TCX
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the stream fails
     */
    public GPXReadResult readDetailed(InputStream in, String sourceName) throws IOException {
        Objects.requireNonNull(in, "in");
        TcxParser parser = new TcxParser(GPXFileReader.open(in, sourceName, true, limits), sourceName, lenient, limits);
        boolean truncated = false;
        try {
            parser.parse();
        } catch (XMLStreamException e) {
            IOException failure = GPXFileReader.toParseException(e, sourceName);
            if (!lenient || !parser.rootStarted || !(failure instanceof GPXParseException)) {
                throw failure;
            }
            parser.warn(failure.getMessage() + " (reading stopped here)");
            truncated = true;
        } catch (GPXParseException e) {
            if (!lenient || !parser.rootStarted) {
                throw e;
            }
            parser.warn(e.getMessage() + " (reading stopped here)");
            truncated = true;
        }
        List<String> warnings = new ArrayList<>(parser.warnings);
        List<GPXPath> paths = parser.gpx.getPaths();
        for (int k = 0; k < paths.size(); k++) {
            int n = parser.positionless.get(k)[0];
            if (n > 0 && warnings.size() < GPXReadResult.MAX_WARNINGS) {
                warnings.add(GpsSpikeFilter.label(k, paths.get(k).getName()) + n
                        + (n == 1 ? " trackpoint" : " trackpoints")
                        + " without a position (heart rate, cadence or power only) not read as "
                        + (n == 1 ? "a point" : "points"));
            }
        }
        GPXFileReader.qualityWarnings(paths, warnings);
        return new GPXReadResult(parser.gpx, parser.skippedPoints, truncated, warnings);
    }
}
