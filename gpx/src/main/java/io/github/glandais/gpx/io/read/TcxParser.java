package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * One streaming read of a Training Center Database document (not thread-safe; {@link
 * TcxFileReader} makes one per read). Every event goes through {@link #next()}, which keeps the
 * element depth (a {@link StaxCursor}), so that an unreadable trackpoint can be skipped to its end tag in lenient mode.
 */
final class TcxParser {

    /** The namespaces of the Training Center Database ({@code …/TrainingCenterDatabase/v2}). */
    private static final String TCD_NS_PREFIX = "http://www.garmin.com/xmlschemas/TrainingCenterDatabase/";
    /** ActivityExtension v1/v2 ({@code TPX}: Speed, Watts, RunCadence). */
    private static final String AX_NS_PREFIX = "http://www.garmin.com/xmlschemas/ActivityExtension/";

    private static final PropertyKeys[] READ_KEYS = {
        PropertyKeys.ele,
        PropertyKeys.time,
        PropertyKeys.speed,
        PropertyKeys.heartRate,
        PropertyKeys.power,
        PropertyKeys.cadence
    };

    private static final int ELE = PropertyKeys.ele.ordinal();
    private static final int TIME = PropertyKeys.time.ordinal();
    private static final int SPEED = PropertyKeys.speed.ordinal();
    private static final int HR = PropertyKeys.heartRate.ordinal();
    private static final int POWER = PropertyKeys.power.ordinal();
    private static final int CADENCE = PropertyKeys.cadence.ordinal();

    private final XMLStreamReader r;

    private final String source;
    private final boolean lenient;
    private final ReadLimits limits;

    private final StaxCursor cursor;
    private long documentPoints;
    private char[] text = new char[128];
    private int textLen;
    private final double[] values = new double[PropertyKeys.COUNT];
    private double runCadence;
    private double lat;
    private double lon;
    private final IsoTimeParser times = new IsoTimeParser();
    private Instant pointTime;

    final GPX gpx = new GPX();
    int skippedPoints;
    /** Trackpoints without a position, per path (same order as the document's paths). */
    final List<int[]> positionless = new ArrayList<>();

    final List<String> warnings = new ArrayList<>();
    boolean rootStarted;

    TcxParser(XMLStreamReader r, String source, boolean lenient, ReadLimits limits) {
        this.r = r;
        this.cursor = new StaxCursor(r, source, limits);
        this.source = source;
        this.lenient = lenient;
        this.limits = limits;
    }

    /** Reads the whole document (the paths' derived arrays are not computed here). */
    void parse() throws XMLStreamException, GPXParseException {
        try {
            parseDocument();
        } catch (RuntimeException e) {
            if (e.getCause() instanceof XMLStreamException x) {
                throw x; // Aalto: an error found while decoding a text lazily, in getText
            }
            throw e;
        }
    }

    private void parseDocument() throws XMLStreamException, GPXParseException {
        while (true) {
            int e = next();
            if (e == XMLStreamConstants.START_ELEMENT) {
                break;
            }
            if (e == XMLStreamConstants.DTD) {
                throw error(MarkupGuard.MESSAGE);
            }
            if (e == XMLStreamConstants.END_DOCUMENT) {
                throw error("no root element: the input is empty or not XML");
            }
        }
        if (!"TrainingCenterDatabase".equals(r.getLocalName())) {
            throw error("root element is <" + rawName() + ">, expected <TrainingCenterDatabase>");
        }
        rootStarted = true;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Activities")) {
                readActivities();
            } else if (is("Courses")) {
                readCourses();
            } else {
                skipElement(); // Folders, Workouts, Author, Extensions
            }
        }
        while (r.hasNext()) {
            next();
        }
    }

    /** {@code <Activities>}: activities, and the activities of multisport sessions. */
    private void readActivities() throws XMLStreamException, GPXParseException {
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Activity")) {
                readActivity();
            } else if (is("MultiSportSession") || is("FirstSport") || is("NextSport")) {
                readActivities();
            } else {
                skipElement();
            }
        }
    }

    private void readActivity() throws XMLStreamException, GPXParseException {
        GPXPath path = newPath();
        String sport = attribute("Sport");
        if (sport != null && !sport.isBlank()) {
            path.setActivityType(sport.strip().toLowerCase(Locale.ROOT));
        }
        int[] segment = {-1};
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Id")) {
                path.setName(readString());
            } else if (is("Lap")) {
                readLap(path, segment);
            } else {
                skipElement(); // Notes, Training, Creator, Extensions
            }
        }
    }

    /**
     * A lap's first {@code <Track>} continues the activity's segment (a lap is no pause); each further
     * {@code <Track>} of the same lap, what a device writes after a timer stop, starts a new one.
     */
    private void readLap(GPXPath path, int[] segment) throws XMLStreamException, GPXParseException {
        boolean first = true;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Track")) {
                if (!first || segment[0] < 0) {
                    segment[0]++;
                }
                first = false;
                readTrack(path, segment[0]);
            } else {
                skipElement(); // the lap's totals: recomputed from the points
            }
        }
    }

    private void readCourses() throws XMLStreamException, GPXParseException {
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Course")) {
                readCourse();
            } else {
                skipElement();
            }
        }
    }

    private void readCourse() throws XMLStreamException, GPXParseException {
        GPXPath path = newPath();
        int segment = -1;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Name")) {
                path.setName(readString());
            } else if (is("Track")) {
                segment++;
                readTrack(path, segment);
            } else if (is("CoursePoint")) {
                readCoursePoint();
            } else {
                skipElement(); // Lap (totals), Notes, Creator, Extensions
            }
        }
    }

    private GPXPath newPath() throws GPXParseException {
        int paths = gpx.getPaths().size();
        if (paths >= limits.maxPathsPerDocument()) {
            throw limit(
                    "paths (activities and courses) in one document",
                    paths + 1L,
                    limits.maxPathsPerDocument(),
                    "maxPathsPerDocument");
        }
        GPXPath path = new GPXPath(null, PathType.TRACK);
        gpx.getPaths().add(path);
        positionless.add(new int[1]);
        return path;
    }

    private void readTrack(GPXPath path, int segment) throws XMLStreamException, GPXParseException {
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Trackpoint")) {
                readPoint(path, segment);
            } else {
                skipElement();
            }
        }
    }

    /** A {@code <Trackpoint>} ({@code path != null}) or {@code <CoursePoint>}; the current event is its start tag. */
    private void readPoint(GPXPath path, int segment) throws XMLStreamException, GPXParseException {
        if (path != null) {
            if (path.size() >= limits.maxPointsPerPath()) {
                throw limit("points in one path", path.size() + 1L, limits.maxPointsPerPath(), "maxPointsPerPath");
            }
            if (documentPoints >= limits.maxPointsPerDocument()) {
                throw limit(
                        "points in one document",
                        documentPoints + 1,
                        limits.maxPointsPerDocument(),
                        "maxPointsPerDocument");
            }
        }
        int pointDepth = cursor.depth();
        try {
            if (path != null) {
                readTrackpointBody(path, segment);
            } else {
                readCoursePointBody();
            }
        } catch (GPXParseException e) {
            if (!lenient) {
                throw e;
            }
            skippedPoints++;
            warn(e.getMessage() + " (<" + (path == null ? "CoursePoint" : "Trackpoint") + "> skipped)");
            while (cursor.depth() >= pointDepth) {
                next();
            }
        }
    }

    private void readCoursePoint() throws XMLStreamException, GPXParseException {
        int n = gpx.getWaypoints().size();
        if (n >= limits.maxWaypointsPerDocument()) {
            throw limit(
                    "waypoints (course points) in one document",
                    n + 1L,
                    limits.maxWaypointsPerDocument(),
                    "maxWaypointsPerDocument");
        }
        readPoint(null, 0);
    }

    private void resetPoint() {
        Arrays.fill(values, Double.NaN);
        runCadence = Double.NaN;
        lat = Double.NaN;
        lon = Double.NaN;
        pointTime = null;
    }

    private void readTrackpointBody(GPXPath path, int segment) throws XMLStreamException, GPXParseException {
        resetPoint();
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (!isTcd()) {
                skipElement();
                continue;
            }
            switch (r.getLocalName()) {
                case "Time" -> values[TIME] = readTime();
                case "Position" -> readPosition("Trackpoint");
                case "AltitudeMeters" -> values[ELE] = readNumber("AltitudeMeters");
                case "HeartRateBpm" -> values[HR] = readValue("HeartRateBpm");
                case "Cadence" -> values[CADENCE] = readNumber("Cadence");
                case "Extensions" -> readExtensions();
                default -> skipElement(); // DistanceMeters (recomputed), SensorState
            }
        }
        if (Double.isNaN(values[CADENCE]) && !Double.isNaN(runCadence)) {
            values[CADENCE] = runCadence;
        }
        if (Double.isNaN(lat)) {
            // a heart-rate (or cadence) only sample: no position is ever invented
            positionless.get(positionless.size() - 1)[0]++;
            return;
        }
        int i = path.addPoint(lat, lon);
        documentPoints++;
        for (PropertyKeys k : READ_KEYS) {
            double v = values[k.ordinal()];
            if (!Double.isNaN(v)) {
                path.set(k, i, v);
            }
        }
        if (segment > 0) {
            path.setSegment(i, segment);
        }
    }

    private void readCoursePointBody() throws XMLStreamException, GPXParseException {
        resetPoint();
        String name = null;
        String type = null;
        String notes = null;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (!isTcd()) {
                skipElement();
                continue;
            }
            switch (r.getLocalName()) {
                case "Name" -> name = readString();
                case "Time" -> values[TIME] = readTime();
                case "Position" -> readPosition("CoursePoint");
                case "AltitudeMeters" -> values[ELE] = readNumber("AltitudeMeters");
                case "PointType" -> type = readString();
                case "Notes" -> notes = readString();
                default -> skipElement();
            }
        }
        if (Double.isNaN(lat)) {
            throw error("<CoursePoint> without a <Position>");
        }
        gpx.getWaypoints().add(new GPXWaypoint(name, lat, lon, values[ELE], pointTime, notes, symbol(type)));
    }

    /**
     * @param pointType a TCX {@code PointType} ({@code Summit}, {@code First Aid}, {@code 4th
     *     Category}…), may be {@code null}
     * @return the FIT course point name in lower case ({@code summit}, {@code first_aid}, {@code
     *     fourth_category}…), what the FIT reader gives a course point's symbol; {@code null} for
     *     {@code Generic} or none
     */
    static String symbol(String pointType) {
        if (pointType == null || pointType.isBlank()) {
            return null;
        }
        String key =
                pointType.strip().toLowerCase(Locale.ROOT).replace(' ', '_').replace('-', '_');
        return switch (key) {
            case "generic" -> null;
            case "4th_category" -> "fourth_category";
            case "3rd_category" -> "third_category";
            case "2nd_category" -> "second_category";
            case "1st_category" -> "first_category";
            default -> key;
        };
    }

    private void readPosition(String element) throws XMLStreamException, GPXParseException {
        double la = Double.NaN;
        double lo = Double.NaN;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("LatitudeDegrees")) {
                la = coordinate(readNumber("LatitudeDegrees"), "LatitudeDegrees", 90);
            } else if (is("LongitudeDegrees")) {
                lo = coordinate(readNumber("LongitudeDegrees"), "LongitudeDegrees", 180);
            } else {
                skipElement();
            }
        }
        if (Double.isNaN(la) || Double.isNaN(lo)) {
            throw error("<" + element + "> <Position> without "
                    + (Double.isNaN(la) ? "<LatitudeDegrees>" : "<LongitudeDegrees>"));
        }
        lat = la;
        lon = lo;
    }

    private double coordinate(double v, String element, double bound) throws GPXParseException {
        if (!(v >= -bound && v <= bound)) {
            throw error("<" + element + "> value " + v + " is out of [-" + (int) bound + ", " + (int) bound + "]");
        }
        return v;
    }

    /** {@code <HeartRateBpm><Value>…</Value></HeartRateBpm>}. */
    private double readValue(String element) throws XMLStreamException, GPXParseException {
        double v = Double.NaN;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (is("Value")) {
                v = readNumber(element);
            } else {
                skipElement();
            }
        }
        return v;
    }

    /**
     * A trackpoint's {@code <Extensions>}: ActivityExtension {@code TPX} {@code Speed} (m/s), {@code
     * Watts} and {@code RunCadence}, at any depth, matched by local name in the ActivityExtension
     * namespaces (any prefix); everything else is ignored.
     */
    private void readExtensions() throws XMLStreamException, GPXParseException {
        int stop = cursor.depth() - 1;
        while (true) {
            int e = next();
            if (e == XMLStreamConstants.END_ELEMENT && cursor.depth() == stop) {
                return;
            }
            if (e == XMLStreamConstants.START_ELEMENT && ns().startsWith(AX_NS_PREFIX)) {
                switch (r.getLocalName()) {
                    case "Speed" -> values[SPEED] = readNumber("Speed");
                    case "Watts" -> values[POWER] = readNumber("Watts");
                    case "RunCadence" -> runCadence = readNumber("RunCadence");
                    default -> {
                        // TPX itself, or an element of no property: its children are looked at
                    }
                }
            }
        }
    }

    private double readNumber(String element) throws XMLStreamException, GPXParseException {
        readText();
        if (NumberParser.isBlank(text, 0, textLen)) {
            return Double.NaN;
        }
        double v = NumberParser.parse(text, 0, textLen);
        if (Double.isNaN(v)) {
            throw error("<" + element + "> value \"" + abbreviate(new String(text, 0, textLen).strip())
                    + "\" is not a number");
        }
        if (Double.isInfinite(v)) {
            throw error("<" + element + "> value \"" + abbreviate(new String(text, 0, textLen).strip())
                    + "\" is out of range");
        }
        return v;
    }

    private double readTime() throws XMLStreamException, GPXParseException {
        readText();
        if (NumberParser.isBlank(text, 0, textLen)) {
            return Double.NaN;
        }
        if (!times.parse(text, 0, textLen)) {
            throw error("<Time> value \"" + abbreviate(new String(text, 0, textLen).strip())
                    + "\" is not an ISO-8601 date-time");
        }
        pointTime = Instant.ofEpochSecond(times.epochSecond, times.nanos);
        return times.epochSecond + times.nanos / 1e9;
    }

    /** @return the trimmed text of the current element, {@code null} when blank */
    private String readString() throws XMLStreamException, GPXParseException {
        readText();
        int s = 0;
        int e = textLen;
        while (s < e && NumberParser.isXmlWhitespace(text[s])) {
            s++;
        }
        while (e > s && NumberParser.isXmlWhitespace(text[e - 1])) {
            e--;
        }
        return s == e ? null : new String(text, s, e - s);
    }

    /** The character data directly inside the current element, up to and including its end tag. */
    private void readText() throws XMLStreamException, GPXParseException {
        textLen = 0;
        long chars = 0;
        int inside = cursor.depth();
        while (true) {
            int e = next();
            switch (e) {
                case XMLStreamConstants.CHARACTERS, XMLStreamConstants.CDATA, XMLStreamConstants.SPACE -> {
                    if (cursor.depth() == inside) {
                        // past the cap the text is counted, not kept, to its end tag, where it is refused:
                        // there every StAX parser stands at the same line and column (they split a text
                        // into different events)
                        int len = r.getTextLength();
                        chars += len;
                        if (chars <= limits.maxTextChars()) {
                            append(r.getTextCharacters(), r.getTextStart(), len);
                        }
                    }
                }
                case XMLStreamConstants.END_ELEMENT -> {
                    if (cursor.depth() < inside) {
                        if (chars > limits.maxTextChars()) {
                            throw limit(
                                    "characters in the text of one element",
                                    chars,
                                    limits.maxTextChars(),
                                    "maxTextChars");
                        }
                        return;
                    }
                }
                case XMLStreamConstants.END_DOCUMENT -> throw error("unexpected end of document");
                default -> {
                    // comments, processing instructions, nested elements
                }
            }
        }
    }

    private void append(char[] c, int off, int len) {
        if (textLen + len > text.length) {
            text = Arrays.copyOf(text, Math.max(text.length * 2, textLen + len));
        }
        System.arraycopy(c, off, text, textLen, len);
        textLen += len;
    }

    private void skipElement() throws XMLStreamException, GPXParseException {
        int stop = cursor.depth() - 1;
        while (cursor.depth() > stop) {
            if (next() == XMLStreamConstants.END_DOCUMENT) {
                throw error("unexpected end of document");
            }
        }
    }

    private int nextTag() throws XMLStreamException, GPXParseException {
        return cursor.nextTag();
    }

    private int next() throws XMLStreamException {
        return cursor.next();
    }

    /** @return whether the current element is a Training Center Database one with that local name */
    private boolean is(String localName) {
        return localName.equals(r.getLocalName()) && isTcd();
    }

    private boolean isTcd() {
        String ns = ns();
        return ns.isEmpty() || ns.startsWith(TCD_NS_PREFIX);
    }

    private String ns() {
        String ns = r.getNamespaceURI();
        return ns == null ? "" : ns;
    }

    private String rawName() {
        String prefix = r.getPrefix();
        return prefix == null || prefix.isEmpty() ? r.getLocalName() : prefix + ":" + r.getLocalName();
    }

    private String attribute(String name) {
        return StaxEvents.attribute(r, name);
    }

    void warn(String message) {
        if (warnings.size() < GPXReadResult.MAX_WARNINGS) {
            warnings.add(message);
        }
    }

    private GPXParseException error(String reason) {
        return StaxEvents.error(r, source, reason);
    }

    private LimitExceededException limit(String unit, long count, long max, String name) {
        return StaxEvents.limit(r, source, unit, count, max, name);
    }

    private static String abbreviate(String s) {
        return StaxEvents.abbreviate(s);
    }
}
