package io.github.glandais.gpx.io.write;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXLink;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.util.AtomicFiles;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.Objects;

/**
 * Writes a {@link GPX} as a GPX 1.1 document, valid against the GPX 1.1 schema with Garmin's
 * TrackPointExtension v2 and PowerExtension v1, with a hand-written streaming UTF-8 writer.
 *
 * <pre>{@code
 * new GPXFileWriter().write(gpx, Path.of("out.gpx"));                            // Garmin power
 * new GPXFileWriter(PowerEncoding.STRAVA_POWER).write(gpx, Path.of("strava.gpx")); // bare <power>
 * }</pre>
 *
 * <p><b>Layout.</b> {@code <metadata>} with the document's name, description, author, links, time
 * and keywords, when it has any (in schema order); the waypoints (ele,
 * time, name, desc, sym); then every {@link PathType#ROUTE} path as a {@code <rte>} of {@code
 * <rtept>} and every {@link PathType#TRACK} path as a {@code <trk>} (each in document order; the
 * schema puts all routes before all tracks), with {@code <name>} and {@code <type>} (the activity
 * type); a track gets a new {@code <trkseg>} wherever the point's segment index changes, and an
 * empty path is written without segment. The {@code creator} attribute is the document's, or
 * {@value #DEFAULT_CREATOR}.
 *
 * <p><b>Per point.</b> {@code lat}/{@code lon} with 7 decimals (longitude 180 written as -180, the
 * schema's range being [-180, 180)), {@code <ele>} with 1 decimal,
 * {@code <time>} in UTC ({@code 2024-05-18T07:50:00Z}, {@code .SSS} added when the milliseconds are
 * not zero); then in {@code <extensions>}: {@code <gpxtpx:TrackPointExtension>} with, in schema
 * order, {@code atemp} (°C, exactly as held: the shortest decimal that reads back the same), {@code hr} (whole bpm, written only in the schema's
 * 1–255), {@code cad} (whole rpm, 0–254) and {@code speed} (m/s, up to 3 decimals); and the power
 * as chosen by {@link PowerEncoding} (whole watts, 0–65535). Numbers use {@code Locale.ROOT} rules
 * and never an exponent; missing ({@code NaN}) or non-finite values are left out. Text is real
 * UTF-8, escaped; characters XML cannot carry become U+FFFD. The derived columns (distance, grade,
 * bearing, elapsed) are not written: the reader recomputes them. Nor, by default, is a column the
 * path computed itself ({@link GPXPath#isDerived(PropertyKeys)}: the speed of a recorded track that
 * had none, filled from its times), so a converted file says what its source said; {@link
 * #withDerivedValues(boolean)} writes it too.
 *
 * <p>Reading the output back gives the same points, segments, names and values, within the
 * rounding above. Instances are immutable and thread-safe.
 */
public final class GPXFileWriter {

    /** The {@code creator} written when the document has none. */
    public static final String DEFAULT_CREATOR = GPX.LIBRARY_CREATOR;
    /** GPX 1.1 namespace. */
    public static final String GPX11_NS = "http://www.topografix.com/GPX/1/1";
    /** Garmin TrackPointExtension v2 namespace (prefix {@code gpxtpx}). */
    public static final String TRACKPOINT_EXTENSION_V2_NS = "http://www.garmin.com/xmlschemas/TrackPointExtension/v2";
    /** Garmin PowerExtension v1 namespace (prefix {@code gpxpx}). */
    public static final String POWER_EXTENSION_V1_NS = "http://www.garmin.com/xmlschemas/PowerExtension/v1";

    private static final byte[] XML_DECL = XmlOutput.ascii("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    private static final byte[] GPX_OPEN = XmlOutput.ascii("<gpx version=\"1.1\" creator=\"");
    private static final byte[] GPX_NS_GARMIN = XmlOutput.ascii("\" xmlns=\"" + GPX11_NS + "\""
            + " xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\""
            + " xmlns:gpxtpx=\"" + TRACKPOINT_EXTENSION_V2_NS + "\""
            + " xmlns:gpxpx=\"" + POWER_EXTENSION_V1_NS + "\""
            + " xsi:schemaLocation=\"" + GPX11_NS + " http://www.topografix.com/GPX/1/1/gpx.xsd "
            + TRACKPOINT_EXTENSION_V2_NS + " http://www.garmin.com/xmlschemas/TrackPointExtensionv2.xsd "
            + POWER_EXTENSION_V1_NS + " http://www.garmin.com/xmlschemas/PowerExtensionv1.xsd\">\n");
    private static final byte[] GPX_NS_STRAVA = XmlOutput.ascii("\" xmlns=\"" + GPX11_NS + "\""
            + " xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\""
            + " xmlns:gpxtpx=\"" + TRACKPOINT_EXTENSION_V2_NS + "\""
            + " xsi:schemaLocation=\"" + GPX11_NS + " http://www.topografix.com/GPX/1/1/gpx.xsd "
            + TRACKPOINT_EXTENSION_V2_NS + " http://www.garmin.com/xmlschemas/TrackPointExtensionv2.xsd\">\n");
    private static final byte[] GPX_CLOSE = XmlOutput.ascii("</gpx>\n");
    private static final byte[] METADATA_OPEN = XmlOutput.ascii(" <metadata>");
    private static final byte[] METADATA_CLOSE = XmlOutput.ascii("</metadata>\n");
    private static final byte[] AUTHOR_OPEN = XmlOutput.ascii("<author><name>");
    private static final byte[] AUTHOR_CLOSE = XmlOutput.ascii("</name></author>");
    private static final byte[] LINK_OPEN = XmlOutput.ascii("<link href=\"");
    private static final byte[] LINK_CLOSE = XmlOutput.ascii("</link>");
    private static final byte[] TEXT_OPEN = XmlOutput.ascii("<text>");
    private static final byte[] TEXT_CLOSE = XmlOutput.ascii("</text>");
    private static final byte[] KEYWORDS_OPEN = XmlOutput.ascii("<keywords>");
    private static final byte[] KEYWORDS_CLOSE = XmlOutput.ascii("</keywords>");
    private static final byte[] LAT = XmlOutput.ascii(" lat=\"");
    private static final byte[] LON = XmlOutput.ascii("\" lon=\"");
    private static final byte[] ATTR_END = XmlOutput.ascii("\">");
    private static final byte[] ELE_OPEN = XmlOutput.ascii("<ele>");
    private static final byte[] ELE_CLOSE = XmlOutput.ascii("</ele>");
    private static final byte[] TIME_OPEN = XmlOutput.ascii("<time>");
    private static final byte[] TIME_CLOSE = XmlOutput.ascii("</time>");
    private static final byte[] NAME_OPEN = XmlOutput.ascii("<name>");
    private static final byte[] NAME_CLOSE = XmlOutput.ascii("</name>");
    private static final byte[] DESC_OPEN = XmlOutput.ascii("<desc>");
    private static final byte[] DESC_CLOSE = XmlOutput.ascii("</desc>");
    private static final byte[] SYM_OPEN = XmlOutput.ascii("<sym>");
    private static final byte[] SYM_CLOSE = XmlOutput.ascii("</sym>");
    private static final byte[] TYPE_OPEN = XmlOutput.ascii("<type>");
    private static final byte[] TYPE_CLOSE = XmlOutput.ascii("</type>");
    private static final byte[] WPT_OPEN = XmlOutput.ascii(" <wpt");
    private static final byte[] WPT_CLOSE = XmlOutput.ascii("</wpt>\n");
    private static final byte[] RTE_OPEN = XmlOutput.ascii(" <rte>\n");
    private static final byte[] RTE_CLOSE = XmlOutput.ascii(" </rte>\n");
    private static final byte[] TRK_OPEN = XmlOutput.ascii(" <trk>\n");
    private static final byte[] TRK_CLOSE = XmlOutput.ascii(" </trk>\n");
    private static final byte[] TRKSEG_OPEN = XmlOutput.ascii("  <trkseg>\n");
    private static final byte[] TRKSEG_CLOSE = XmlOutput.ascii("  </trkseg>\n");
    private static final byte[] PATH_CHILD_INDENT = XmlOutput.ascii("  ");
    private static final byte[] RTEPT_OPEN = XmlOutput.ascii("  <rtept");
    private static final byte[] RTEPT_CLOSE = XmlOutput.ascii("</rtept>\n");
    private static final byte[] TRKPT_OPEN = XmlOutput.ascii("   <trkpt");
    private static final byte[] TRKPT_CLOSE = XmlOutput.ascii("</trkpt>\n");
    private static final byte[] EXT_OPEN = XmlOutput.ascii("<extensions>");
    private static final byte[] EXT_CLOSE = XmlOutput.ascii("</extensions>");
    private static final byte[] TPX_OPEN = XmlOutput.ascii("<gpxtpx:TrackPointExtension>");
    private static final byte[] TPX_CLOSE = XmlOutput.ascii("</gpxtpx:TrackPointExtension>");
    private static final byte[] ATEMP_OPEN = XmlOutput.ascii("<gpxtpx:atemp>");
    private static final byte[] ATEMP_CLOSE = XmlOutput.ascii("</gpxtpx:atemp>");
    private static final byte[] HR_OPEN = XmlOutput.ascii("<gpxtpx:hr>");
    private static final byte[] HR_CLOSE = XmlOutput.ascii("</gpxtpx:hr>");
    private static final byte[] CAD_OPEN = XmlOutput.ascii("<gpxtpx:cad>");
    private static final byte[] CAD_CLOSE = XmlOutput.ascii("</gpxtpx:cad>");
    private static final byte[] SPEED_OPEN = XmlOutput.ascii("<gpxtpx:speed>");
    private static final byte[] SPEED_CLOSE = XmlOutput.ascii("</gpxtpx:speed>");
    private static final byte[] GARMIN_POWER_OPEN = XmlOutput.ascii("<gpxpx:PowerInWatts>");
    private static final byte[] GARMIN_POWER_CLOSE = XmlOutput.ascii("</gpxpx:PowerInWatts>");
    private static final byte[] STRAVA_POWER_OPEN = XmlOutput.ascii("<power>");
    private static final byte[] STRAVA_POWER_CLOSE = XmlOutput.ascii("</power>");
    private static final byte[] NEWLINE = XmlOutput.ascii("\n");

    /** The earliest time GPX's {@code xs:dateTime} holds as written here (year 1). */
    public static final Instant MIN_TIME = Instant.parse("0001-01-01T00:00:00Z");

    /** The latest time GPX's {@code xs:dateTime} holds as written here (end of year 9999). */
    public static final Instant MAX_TIME = Instant.parse("9999-12-31T23:59:59Z");

    private static final double MIN_TIME_S = MIN_TIME.getEpochSecond();
    private static final double MAX_TIME_S = MAX_TIME.getEpochSecond() + 0.999;

    private final PowerEncoding powerEncoding;
    private final boolean writeDerived;

    /** A writer with Garmin PowerExtension power ({@link PowerEncoding#GARMIN_POWER_EXTENSION}). */
    public GPXFileWriter() {
        this(PowerEncoding.GARMIN_POWER_EXTENSION);
    }

    /** @param powerEncoding how power is written */
    public GPXFileWriter(PowerEncoding powerEncoding) {
        this(powerEncoding, false);
    }

    private GPXFileWriter(PowerEncoding powerEncoding, boolean writeDerived) {
        this.powerEncoding = Objects.requireNonNull(powerEncoding, "powerEncoding");
        this.writeDerived = writeDerived;
    }

    /**
     * @param write whether to write also the columns a path computed itself ({@link
     *     GPXPath#isDerived(PropertyKeys)}; in practice the speed of a timed track that had none)
     * @return a writer like this one with that choice
     */
    public GPXFileWriter withDerivedValues(boolean write) {
        return new GPXFileWriter(powerEncoding, write);
    }

    /** @return whether derived columns are written ({@link #withDerivedValues(boolean)}) */
    public boolean writesDerivedValues() {
        return writeDerived;
    }

    /** @return how power is written */
    public PowerEncoding getPowerEncoding() {
        return powerEncoding;
    }

    /**
     * Writes a file atomically (a temporary file in the same folder, then moved over {@code file}),
     * so a failure never leaves a partial file.
     *
     * @param gpx the document
     * @param file the target, replaced if it exists; its folder must exist
     * @throws IllegalArgumentException if a point has a latitude/longitude that is not finite or out of
     *     range
     * @throws IOException if the file cannot be written (the target is then unchanged)
     */
    public void write(GPX gpx, Path file) throws IOException {
        Objects.requireNonNull(gpx, "gpx");
        validate(gpx);
        AtomicFiles.write(file, out -> writeValidated(gpx, out));
    }

    /**
     * Writes one path as a document of its own named after it, atomically.
     *
     * @param path the track or route
     * @param file the target, replaced if it exists
     * @throws IllegalArgumentException if a latitude/longitude is not finite or out of range
     * @throws IOException if the file cannot be written (the target is then unchanged)
     */
    public void write(GPXPath path, Path file) throws IOException {
        write(new GPX(path.getName(), List.of(path), List.of()), file);
    }

    /**
     * @param gpx the document
     * @param out the stream, flushed but not closed
     * @throws IllegalArgumentException if a point has a latitude/longitude that is not finite or out of
     *     range (checked before anything is written)
     * @throws IOException if the stream fails
     */
    public void write(GPX gpx, OutputStream out) throws IOException {
        Objects.requireNonNull(gpx, "gpx");
        Objects.requireNonNull(out, "out");
        validate(gpx);
        writeValidated(gpx, out);
    }

    private static void validate(GPX gpx) {
        List<GPXPath> paths = gpx.getPaths();
        for (int p = 0; p < paths.size(); p++) {
            GPXPath path = paths.get(p);
            double[] lat = path.rawColumn(PropertyKeys.lat);
            double[] lon = path.rawColumn(PropertyKeys.lon);
            for (int i = 0; i < path.size(); i++) {
                if (!(lat[i] >= -90 && lat[i] <= 90) || !(lon[i] >= -180 && lon[i] <= 180)) {
                    throw new IllegalArgumentException("path " + p + " (" + path.getName() + ") point " + i
                            + ": latitude must be in [-90, 90] and longitude in [-180, 180], got " + lat[i] + ", "
                            + lon[i]);
                }
            }
            double[] time = path.hasColumn(PropertyKeys.time) ? path.rawColumn(PropertyKeys.time) : null;
            for (int i = 0; time != null && i < path.size(); i++) {
                if (Double.isFinite(time[i]) && !(time[i] >= MIN_TIME_S && time[i] <= MAX_TIME_S)) {
                    throw new IllegalArgumentException("path " + p + " (" + path.getName() + ") point " + i + ": time "
                            + GPXPath.toInstant(time[i]) + " cannot be written to GPX (xs:dateTime from " + MIN_TIME
                            + " to " + MAX_TIME + ")");
                }
            }
        }
        Instant t = gpx.getTime();
        if (t != null && (t.isBefore(MIN_TIME) || t.isAfter(MAX_TIME.plusMillis(999)))) {
            throw new IllegalArgumentException("metadata time " + t + " cannot be written to GPX (xs:dateTime from "
                    + MIN_TIME + " to " + MAX_TIME + ")");
        }
    }

    private void writeValidated(GPX gpx, OutputStream stream) throws IOException {
        XmlOutput x = new XmlOutput(stream);
        x.raw(XML_DECL);
        x.raw(GPX_OPEN);
        x.attribute(gpx.getCreator() == null ? DEFAULT_CREATOR : gpx.getCreator());
        x.raw(powerEncoding == PowerEncoding.GARMIN_POWER_EXTENSION ? GPX_NS_GARMIN : GPX_NS_STRAVA);
        writeMetadata(x, gpx);
        for (GPXWaypoint w : gpx.getWaypoints()) {
            writeWaypoint(x, w);
        }
        for (GPXPath path : gpx.getPaths()) {
            if (path.getType() == PathType.ROUTE) {
                writePath(x, path);
            }
        }
        for (GPXPath path : gpx.getPaths()) {
            if (path.getType() == PathType.TRACK) {
                writePath(x, path);
            }
        }
        x.raw(GPX_CLOSE);
        x.flush();
    }

    private static void writeMetadata(XmlOutput x, GPX gpx) throws IOException {
        if (gpx.getName() == null
                && gpx.getDescription() == null
                && gpx.getAuthor() == null
                && gpx.getLinks().isEmpty()
                && gpx.getTime() == null
                && gpx.getKeywords() == null) {
            return;
        }
        x.raw(METADATA_OPEN);
        element(x, NAME_OPEN, gpx.getName(), NAME_CLOSE);
        element(x, DESC_OPEN, gpx.getDescription(), DESC_CLOSE);
        element(x, AUTHOR_OPEN, gpx.getAuthor(), AUTHOR_CLOSE);
        for (GPXLink link : gpx.getLinks()) {
            x.raw(LINK_OPEN);
            x.attribute(link.href());
            x.raw(ATTR_END);
            element(x, TEXT_OPEN, link.text(), TEXT_CLOSE);
            element(x, TYPE_OPEN, link.type(), TYPE_CLOSE);
            x.raw(LINK_CLOSE);
        }
        if (gpx.getTime() != null) {
            x.raw(TIME_OPEN);
            x.time(GPXPath.toEpochSeconds(gpx.getTime()));
            x.raw(TIME_CLOSE);
        }
        element(x, KEYWORDS_OPEN, gpx.getKeywords(), KEYWORDS_CLOSE);
        x.raw(METADATA_CLOSE);
    }

    private static void writeWaypoint(XmlOutput x, GPXWaypoint w) throws IOException {
        x.raw(WPT_OPEN);
        writeLatLon(x, w.latDeg(), w.lonDeg());
        if (Double.isFinite(w.eleM())) {
            x.raw(ELE_OPEN);
            x.decimal(w.eleM(), 1, false);
            x.raw(ELE_CLOSE);
        }
        if (w.time() != null) {
            x.raw(TIME_OPEN);
            x.time(w.time().getEpochSecond() + w.time().getNano() / 1e9);
            x.raw(TIME_CLOSE);
        }
        element(x, NAME_OPEN, w.name(), NAME_CLOSE);
        element(x, DESC_OPEN, w.description(), DESC_CLOSE);
        element(x, SYM_OPEN, w.symbol(), SYM_CLOSE);
        element(x, TYPE_OPEN, w.type(), TYPE_CLOSE);
        x.raw(WPT_CLOSE);
    }

    private static void element(XmlOutput x, byte[] open, String text, byte[] close) throws IOException {
        if (text != null) {
            x.raw(open);
            x.text(text);
            x.raw(close);
        }
    }

    private static void writeLatLon(XmlOutput x, double lat, double lon) throws IOException {
        if (lon >= 180 - 5e-8) {
            // the schema's longitude is in [-180, 180): the same meridian
            lon -= 360;
        }
        x.raw(LAT);
        x.decimal(lat, 7, false);
        x.raw(LON);
        x.decimal(lon, 7, false);
        x.raw(ATTR_END);
    }

    private void writePath(XmlOutput x, GPXPath path) throws IOException {
        boolean track = path.getType() == PathType.TRACK;
        x.raw(track ? TRK_OPEN : RTE_OPEN);
        if (path.getName() != null) {
            x.raw(PATH_CHILD_INDENT);
            element(x, NAME_OPEN, path.getName(), NAME_CLOSE);
            x.raw(NEWLINE);
        }
        if (path.getActivityType() != null) {
            x.raw(PATH_CHILD_INDENT);
            element(x, TYPE_OPEN, path.getActivityType(), TYPE_CLOSE);
            x.raw(NEWLINE);
        }
        int n = path.size();
        double[] lat = path.rawColumn(PropertyKeys.lat);
        double[] lon = path.rawColumn(PropertyKeys.lon);
        double[] ele = column(path, PropertyKeys.ele);
        double[] time = column(path, PropertyKeys.time);
        double[] atemp = column(path, PropertyKeys.temperature);
        double[] hr = column(path, PropertyKeys.heartRate);
        double[] cad = column(path, PropertyKeys.cadence);
        double[] speed = column(path, PropertyKeys.speed);
        double[] power = column(path, PropertyKeys.power);
        boolean garminPower = powerEncoding == PowerEncoding.GARMIN_POWER_EXTENSION;
        int segment = -1;
        for (int i = 0; i < n; i++) {
            if (track) {
                int s = path.getSegment(i);
                if (i == 0 || s != segment) {
                    if (i > 0) {
                        x.raw(TRKSEG_CLOSE);
                    }
                    x.raw(TRKSEG_OPEN);
                    segment = s;
                }
                x.raw(TRKPT_OPEN);
            } else {
                x.raw(RTEPT_OPEN);
            }
            writeLatLon(x, lat[i], lon[i]);
            if (ele != null && Double.isFinite(ele[i])) {
                x.raw(ELE_OPEN);
                x.decimal(ele[i], 1, false);
                x.raw(ELE_CLOSE);
            }
            if (time != null && Double.isFinite(time[i])) {
                x.raw(TIME_OPEN);
                x.time(time[i]);
                x.raw(TIME_CLOSE);
            }
            double t = atemp == null ? Double.NaN : atemp[i];
            long h = hr == null ? -1 : wholeInRange(hr[i], 1, 255);
            long c = cad == null ? -1 : wholeInRange(cad[i], 0, 254);
            double v = speed == null ? Double.NaN : speed[i];
            long w = power == null ? -1 : wholeInRange(power[i], 0, 65_535);
            boolean hasT = Double.isFinite(t);
            boolean hasV = Double.isFinite(v);
            boolean tpx = hasT || h >= 0 || c >= 0 || hasV;
            if (tpx || w >= 0) {
                x.raw(EXT_OPEN);
                if (w >= 0 && !garminPower) {
                    x.raw(STRAVA_POWER_OPEN);
                    x.integer(w);
                    x.raw(STRAVA_POWER_CLOSE);
                }
                if (tpx) {
                    x.raw(TPX_OPEN);
                    if (hasT) {
                        x.raw(ATEMP_OPEN);
                        x.shortest(t);
                        x.raw(ATEMP_CLOSE);
                    }
                    if (h >= 0) {
                        x.raw(HR_OPEN);
                        x.integer(h);
                        x.raw(HR_CLOSE);
                    }
                    if (c >= 0) {
                        x.raw(CAD_OPEN);
                        x.integer(c);
                        x.raw(CAD_CLOSE);
                    }
                    if (hasV) {
                        x.raw(SPEED_OPEN);
                        x.decimal(v, 3, true);
                        x.raw(SPEED_CLOSE);
                    }
                    x.raw(TPX_CLOSE);
                }
                if (w >= 0 && garminPower) {
                    x.raw(GARMIN_POWER_OPEN);
                    x.integer(w);
                    x.raw(GARMIN_POWER_CLOSE);
                }
                x.raw(EXT_CLOSE);
            }
            x.raw(track ? TRKPT_CLOSE : RTEPT_CLOSE);
        }
        if (track && n > 0) {
            x.raw(TRKSEG_CLOSE);
        }
        x.raw(track ? TRK_CLOSE : RTE_CLOSE);
    }

    /** @return the column to write, {@code null} when absent or derived and derived columns are not written */
    private double[] column(GPXPath path, PropertyKeys key) {
        return !writeDerived && path.isDerived(key) ? null : path.rawColumn(key);
    }

    /** @return {@code v} rounded to a whole number if that is in [min, max], else -1 */
    private static long wholeInRange(double v, long min, long max) {
        if (!(v >= min - 0.5 && v < max + 0.5)) {
            return -1;
        }
        long r = Math.round(v);
        return r >= min && r <= max ? r : -1;
    }
}
