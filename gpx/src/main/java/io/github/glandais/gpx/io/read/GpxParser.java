package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXLink;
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
import java.util.Set;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * One streaming read of a GPX document (not thread-safe; {@link GPXFileReader} makes one per
 * read). Every event goes through {@link #next()}, which keeps the element depth (a {@link StaxCursor}), so a point that
 * turns out unreadable can be skipped to its end tag in lenient mode.
 */
final class GpxParser {

    static final String GPX10_NS = "http://www.topografix.com/GPX/1/0";
    static final String GPX11_NS = "http://www.topografix.com/GPX/1/1";
    private static final String GARMIN_NS_PREFIX = "http://www.garmin.com/xmlschemas/";
    private static final String GARMIN_NS_PREFIX_HTTPS = "https://www.garmin.com/xmlschemas/";
    private static final String CLUETRUST_NS = "http://www.cluetrust.com/XML/GPXDATA/1/0";

    /** Children of {@code <gpx>} in GPX 1.0 or 1.1 that are skipped without complaint. */
    static final Set<String> GPX_CHILDREN = Set.of(
            "metadata",
            "wpt",
            "rte",
            "trk",
            "extensions",
            "name",
            "desc",
            "author",
            "email",
            "url",
            "urlname",
            "time",
            "keywords",
            "bounds",
            "copyright",
            "link");
    /** Children of {@code <trk>} and {@code <rte>} in GPX 1.0 or 1.1. */
    static final Set<String> PATH_CHILDREN = Set.of(
            "name", "cmt", "desc", "src", "url", "urlname", "link", "number", "type", "extensions", "trkseg", "rtept");
    /** Children of {@code <trkseg>}. */
    static final Set<String> SEGMENT_CHILDREN = Set.of("trkpt", "extensions");
    /** Children of {@code <wpt>}, {@code <rtept>}, {@code <trkpt>} in GPX 1.0 or 1.1. */
    static final Set<String> POINT_CHILDREN = Set.of(
            "ele",
            "time",
            "course",
            "speed",
            "magvar",
            "geoidheight",
            "name",
            "cmt",
            "desc",
            "src",
            "url",
            "urlname",
            "link",
            "sym",
            "type",
            "fix",
            "sat",
            "hdop",
            "vdop",
            "pdop",
            "ageofdgpsdata",
            "dgpsid",
            "extensions");

    /** The properties a point can carry in a file, the others being computed. */
    private static final PropertyKeys[] READ_KEYS = {
        PropertyKeys.ele,
        PropertyKeys.time,
        PropertyKeys.speed,
        PropertyKeys.heartRate,
        PropertyKeys.power,
        PropertyKeys.cadence,
        PropertyKeys.temperature
    };

    private static final int ELE = PropertyKeys.ele.ordinal();
    private static final int TIME = PropertyKeys.time.ordinal();
    private static final int SPEED = PropertyKeys.speed.ordinal();

    private final XMLStreamReader r;

    private final String source;
    private final boolean lenient;
    private final boolean namespaceAware;
    private final ReadLimits limits;

    private final StaxCursor cursor;
    private long documentPoints;
    private String gpxNs = "";
    private char[] text = new char[128];
    private int textLen;
    private final double[] values = new double[PropertyKeys.COUNT];
    private final IsoTimeParser times = new IsoTimeParser();
    private String wptName;
    private String wptDesc;
    private String wptSym;
    private String wptType;
    private Instant wptTime;
    private String url10;
    private String urlName10;

    final GPX gpx = new GPX();
    int skippedPoints;
    final List<String> warnings = new ArrayList<>();
    boolean rootStarted;

    GpxParser(XMLStreamReader r, String source, boolean lenient, boolean namespaceAware, ReadLimits limits) {
        this.r = r;
        this.cursor = new StaxCursor(r, source, limits);
        this.limits = limits;
        this.source = source;
        this.lenient = lenient;
        this.namespaceAware = namespaceAware;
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
                throw error("DOCTYPE declarations are refused (no DTD, no external or internal entities)");
            }
            if (e == XMLStreamConstants.END_DOCUMENT) {
                throw error("no root element: the input is empty or not XML");
            }
        }
        String root = localName();
        if (!"gpx".equals(root)) {
            throw error("root element is <" + rawName() + ">, expected <gpx>");
        }
        gpxNs = namespaceAware ? ns() : "";
        gpx.setCreator(attribute("creator"));
        rootStarted = true;
        readGpxChildren();
        if (url10 != null) {
            gpx.getLinks().add(new GPXLink(url10, urlName10, null));
        }
        while (r.hasNext()) {
            next();
        }
    }

    private void readGpxChildren() throws XMLStreamException, GPXParseException {
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (!isGpxElement()) {
                skipElement();
                continue;
            }
            String ln = localName();
            switch (ln) {
                case "metadata":
                    readMetadata();
                    break;
                case "wpt":
                    readPoint(null, 0, "wpt");
                    break;
                case "rte":
                    readPath(PathType.ROUTE);
                    break;
                case "trk":
                    readPath(PathType.TRACK);
                    break;
                default:
                    // GPX 1.0 keeps the document's metadata directly in <gpx>
                    if (!readMetadataElement(ln, false)) {
                        skipKnownOrUnknown(GPX_CHILDREN, ln, "gpx");
                    }
            }
        }
    }

    /** GPX 1.1 {@code <metadata>}: name, desc, author name, links, time and keywords are kept. */
    private void readMetadata() throws XMLStreamException, GPXParseException {
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (!isGpxElement() || !readMetadataElement(localName(), true)) {
                skipElement();
            }
        }
    }

    /**
     * Reads one element of the document's metadata, the current event being its start tag.
     *
     * @param ln its local name
     * @param inMetadata in a GPX 1.1 {@code <metadata>} (author is a person, links are {@code <link>}),
     *     else directly in a GPX 1.0 {@code <gpx>} (author is a name, the link is {@code <url>}/{@code
     *     <urlname>})
     * @return whether it was read; {@code false} leaves the element to the caller
     */
    private boolean readMetadataElement(String ln, boolean inMetadata) throws XMLStreamException, GPXParseException {
        switch (ln) {
            case "name" -> gpx.setName(readString());
            case "desc" -> gpx.setDescription(readString());
            case "time" -> gpx.setTime(readMetadataTime());
            case "keywords" -> gpx.setKeywords(readString());
            case "author" -> {
                if (inMetadata) {
                    readAuthor();
                } else {
                    gpx.setAuthor(readString());
                }
            }
            case "link" -> {
                if (!inMetadata) {
                    return false;
                }
                readLink();
            }
            case "url", "urlname" -> {
                if (inMetadata) {
                    return false;
                }
                if (ln.equals("url")) {
                    url10 = readString();
                } else {
                    urlName10 = readString();
                }
            }
            default -> {
                return false;
            }
        }
        return true;
    }

    private void readAuthor() throws XMLStreamException, GPXParseException {
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (isGpxElement() && "name".equals(localName())) {
                gpx.setAuthor(readString());
            } else {
                skipElement();
            }
        }
    }

    private void readLink() throws XMLStreamException, GPXParseException {
        String href = attribute("href");
        String linkText = null;
        String linkType = null;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            String ln = localName();
            if (isGpxElement() && "text".equals(ln)) {
                linkText = readString();
            } else if (isGpxElement() && "type".equals(ln)) {
                linkType = readString();
            } else {
                skipElement();
            }
        }
        if (href != null && !href.isBlank()) {
            gpx.getLinks().add(new GPXLink(href.strip(), linkText, linkType));
        }
    }

    /** @return the metadata time, {@code null} when blank (or, lenient, unreadable: with a warning) */
    private Instant readMetadataTime() throws XMLStreamException, GPXParseException {
        readText();
        if (NumberParser.isBlank(text, 0, textLen)) {
            return null;
        }
        if (!times.parse(text, 0, textLen)) {
            GPXParseException e = error("<time> value \"" + abbreviate(new String(text, 0, textLen).strip())
                    + "\" is not an ISO-8601 date-time");
            if (!lenient) {
                throw e;
            }
            warn(e.getMessage() + " (metadata time ignored)");
            return null;
        }
        return Instant.ofEpochSecond(times.epochSecond, times.nanos);
    }

    private void readPath(PathType type) throws XMLStreamException, GPXParseException {
        int paths = gpx.getPaths().size();
        if (paths >= limits.maxPathsPerDocument()) {
            throw limit(
                    "paths (tracks and routes) in one document",
                    paths + 1L,
                    limits.maxPathsPerDocument(),
                    "maxPathsPerDocument");
        }
        GPXPath path = new GPXPath(null, type);
        gpx.getPaths().add(path);
        boolean track = type == PathType.TRACK;
        int segment = -1;
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (!isGpxElement()) {
                skipElement();
                continue;
            }
            String ln = localName();
            switch (ln) {
                case "name":
                    path.setName(readString());
                    break;
                case "type":
                    path.setActivityType(readString());
                    break;
                case "trkseg":
                    if (track) {
                        segment++;
                        readSegment(path, segment);
                    } else {
                        unknown("trkseg", "rte");
                    }
                    break;
                case "rtept":
                    if (track) {
                        unknown("rtept", "trk");
                    } else {
                        readPoint(path, 0, "rtept");
                    }
                    break;
                default:
                    skipKnownOrUnknown(PATH_CHILDREN, ln, track ? "trk" : "rte");
            }
        }
    }

    private void readSegment(GPXPath path, int segment) throws XMLStreamException, GPXParseException {
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (!isGpxElement()) {
                skipElement();
                continue;
            }
            String ln = localName();
            if ("trkpt".equals(ln)) {
                readPoint(path, segment, "trkpt");
            } else {
                skipKnownOrUnknown(SEGMENT_CHILDREN, ln, "trkseg");
            }
        }
    }

    /**
     * Reads a {@code <trkpt>}, {@code <rtept>} ({@code path != null}) or {@code <wpt>} ({@code path
     * == null}); the current event is its start tag.
     */
    private void readPoint(GPXPath path, int segment, String element) throws XMLStreamException, GPXParseException {
        if (path == null) {
            int n = gpx.getWaypoints().size();
            if (n >= limits.maxWaypointsPerDocument()) {
                throw limit(
                        "waypoints in one document",
                        n + 1L,
                        limits.maxWaypointsPerDocument(),
                        "maxWaypointsPerDocument");
            }
        } else {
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
            readPointBody(path, segment, element);
        } catch (GPXParseException e) {
            if (!lenient) {
                throw e;
            }
            skippedPoints++;
            warn(e.getMessage() + " (<" + element + "> skipped)");
            while (cursor.depth() >= pointDepth) {
                next();
            }
        }
    }

    private void readPointBody(GPXPath path, int segment, String element) throws XMLStreamException, GPXParseException {
        Arrays.fill(values, Double.NaN);
        wptName = null;
        wptDesc = null;
        wptSym = null;
        wptType = null;
        wptTime = null;
        boolean waypoint = path == null;
        String latText = null;
        String lonText = null;
        int n = r.getAttributeCount();
        for (int i = 0; i < n; i++) {
            String an = r.getAttributeLocalName(i);
            if ("lat".equals(an)) {
                latText = r.getAttributeValue(i);
            } else if ("lon".equals(an)) {
                lonText = r.getAttributeValue(i);
            }
        }
        double lat = coordinate(latText, "lat", element, 90);
        double lon = coordinate(lonText, "lon", element, 180);
        while (nextTag() == XMLStreamConstants.START_ELEMENT) {
            if (!isGpxElement()) {
                readExtensions();
                continue;
            }
            String ln = localName();
            switch (ln) {
                case "ele":
                    values[ELE] = readNumber("ele");
                    break;
                case "time":
                    values[TIME] = readTime(waypoint);
                    break;
                case "speed":
                    values[SPEED] = readNumber("speed");
                    break;
                case "extensions":
                    readExtensions();
                    break;
                case "name":
                    if (waypoint) {
                        wptName = readString();
                    } else {
                        skipElement();
                    }
                    break;
                case "desc":
                    if (waypoint) {
                        wptDesc = readString();
                    } else {
                        skipElement();
                    }
                    break;
                case "sym":
                    if (waypoint) {
                        wptSym = readString();
                    } else {
                        skipElement();
                    }
                    break;
                case "type":
                    if (waypoint) {
                        wptType = readString();
                    } else {
                        skipElement();
                    }
                    break;
                default:
                    skipKnownOrUnknown(POINT_CHILDREN, ln, element);
            }
        }
        if (waypoint) {
            gpx.getWaypoints().add(new GPXWaypoint(wptName, lat, lon, values[ELE], wptTime, wptDesc, wptSym, wptType));
        } else {
            int i = path.addPoint(lat, lon);
            documentPoints++;
            for (PropertyKeys k : READ_KEYS) {
                double v = values[k.ordinal()];
                if (!Double.isNaN(v)) {
                    path.set(k, i, v);
                }
            }
            if (segment != 0) {
                path.setSegment(i, segment);
            }
        }
    }

    private double coordinate(String s, String name, String element, double limit) throws GPXParseException {
        if (s == null) {
            throw error("<" + element + "> without a " + name + " attribute");
        }
        double v = NumberParser.parse(s);
        if (Double.isNaN(v)) {
            throw error("<" + element + "> " + name + "=\"" + abbreviate(s) + "\" is not a number");
        }
        if (!(v >= -limit && v <= limit)) {
            throw error("<" + element + "> " + name + "=\"" + abbreviate(s) + "\" is out of [-" + (int) limit + ", "
                    + (int) limit + "]");
        }
        return v;
    }

    /**
     * Reads an extension subtree whose start tag is the current event: every element with a known
     * local name in an accepted namespace, at any depth, sets its property.
     */
    private void readExtensions() throws XMLStreamException, GPXParseException {
        int stop = cursor.depth() - 1;
        int e = XMLStreamConstants.START_ELEMENT;
        while (true) {
            if (e == XMLStreamConstants.START_ELEMENT) {
                int key = extensionKey();
                if (key >= 0) {
                    values[key] = readNumber(localName());
                    if (cursor.depth() == stop) {
                        return;
                    }
                }
            }
            e = next();
            if (e == XMLStreamConstants.END_ELEMENT && cursor.depth() == stop) {
                return;
            }
        }
    }

    /** @return the property ordinal of the current extension element, or -1 */
    private int extensionKey() {
        String ln = localName();
        PropertyKeys k;
        switch (ln) {
            case "hr":
            case "heartrate":
                k = PropertyKeys.heartRate;
                break;
            case "cad":
            case "cadence":
                k = PropertyKeys.cadence;
                break;
            case "atemp":
            case "temp":
            case "Temperature":
                k = PropertyKeys.temperature;
                break;
            case "power":
            case "PowerInWatts":
                k = PropertyKeys.power;
                break;
            case "speed":
                k = PropertyKeys.speed;
                break;
            default:
                return -1;
        }
        return isExtensionNamespace() ? k.ordinal() : -1;
    }

    private boolean isExtensionNamespace() {
        if (!namespaceAware) {
            return true;
        }
        String ns = ns();
        return ns.equals(gpxNs) || ns.equals(GPX11_NS) || ns.equals(GPX10_NS) || isExtensionNamespace(ns);
    }

    /**
     * @param ns a namespace URI, {@code ""} for none
     * @return whether extension elements in it are read, besides the GPX namespaces: none, Garmin's,
     *     ClueTrust's
     */
    static boolean isExtensionNamespace(String ns) {
        return ns.isEmpty()
                || ns.startsWith(GARMIN_NS_PREFIX)
                || ns.startsWith(GARMIN_NS_PREFIX_HTTPS)
                || ns.equals(CLUETRUST_NS);
    }

    private void skipKnownOrUnknown(Set<String> known, String ln, String parent)
            throws XMLStreamException, GPXParseException {
        if (known.contains(ln)) {
            skipElement();
        } else {
            unknown(ln, parent);
        }
    }

    private void unknown(String ln, String parent) throws XMLStreamException, GPXParseException {
        GPXParseException e = error("unexpected element <" + ln + "> in <" + parent + ">");
        if (!lenient) {
            throw e;
        }
        warn(e.getMessage() + " (ignored)");
        skipElement();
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

    private double readTime(boolean waypoint) throws XMLStreamException, GPXParseException {
        readText();
        if (NumberParser.isBlank(text, 0, textLen)) {
            return Double.NaN;
        }
        if (!times.parse(text, 0, textLen)) {
            throw error("<time> value \"" + abbreviate(new String(text, 0, textLen).strip())
                    + "\" is not an ISO-8601 date-time");
        }
        if (waypoint) {
            wptTime = Instant.ofEpochSecond(times.epochSecond, times.nanos);
        }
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

    /**
     * Collects the character data directly inside the current element (nested elements are skipped)
     * into {@link #text}, up to and including its end tag.
     */
    private void readText() throws XMLStreamException, GPXParseException {
        textLen = 0;
        long chars = 0;
        int inside = cursor.depth();
        while (true) {
            int e = next();
            switch (e) {
                case XMLStreamConstants.CHARACTERS:
                case XMLStreamConstants.CDATA:
                case XMLStreamConstants.SPACE:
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
                    break;
                case XMLStreamConstants.END_ELEMENT:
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
                    break;
                default:
                    break;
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

    private void skipElement() throws XMLStreamException {
        int stop = cursor.depth() - 1;
        while (cursor.depth() > stop) {
            next();
        }
    }

    private int nextTag() throws XMLStreamException, GPXParseException {
        return cursor.nextTag();
    }

    private int next() throws XMLStreamException {
        return cursor.next();
    }

    private boolean isGpxElement() {
        if (!namespaceAware) {
            return r.getLocalName().indexOf(':') < 0;
        }
        String ns = ns();
        return ns.equals(gpxNs) || ns.equals(GPX11_NS) || ns.equals(GPX10_NS);
    }

    private String localName() {
        String ln = r.getLocalName();
        if (!namespaceAware) {
            int colon = ln.indexOf(':');
            return colon < 0 ? ln : ln.substring(colon + 1);
        }
        return ln;
    }

    private String rawName() {
        String prefix = namespaceAware ? r.getPrefix() : null;
        return prefix == null || prefix.isEmpty() ? r.getLocalName() : prefix + ":" + r.getLocalName();
    }

    private String ns() {
        String ns = r.getNamespaceURI();
        return ns == null ? "" : ns;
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

    /** A read limit passed at the current event (counts of the document: exact, not "at least"). */
    private LimitExceededException limit(String unit, long count, long max, String name) {
        return StaxEvents.limit(r, source, unit, count, max, name);
    }

    private static String abbreviate(String s) {
        return StaxEvents.abbreviate(s);
    }
}
