package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXLink;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.time.Instant;
import java.util.Arrays;

/**
 * The reader's fast path: a byte-level scanner for the common GPX document — UTF-8 without a
 * byte-order mark, an optional {@code <?xml version="1.0"?>} declaration (encoding UTF-8 when
 * given), no DOCTYPE, no comment, processing instruction or CDATA section, namespaces declared on
 * the root only, ASCII names, attribute values without references or line breaks, text with the
 * predefined entities and character references only — that builds the same {@link GPX} as {@link
 * GpxParser} in one pass over the bytes, without an XML parser.
 *
 * <p>It never reports anything: the moment the document leaves that subset, or would make the full
 * parser warn, fail or stop at a {@link ReadLimits} bound (malformed XML, an unknown GPX element, a
 * value that is not a number, a point past a count limit, a tag or a text past its size limit, a
 * nesting deeper than {@value #MAX_DEPTH} or than the limit), {@link #scan} returns {@code null}
 * and {@link GPXFileReader} reads the document again, from its start, with the full parser: every
 * warning, error (with its line and column) and refusal is the full parser's. What the scanner
 * accepts it checks as the full parser would (well-formedness, UTF-8 validity, XML characters,
 * matching end tags, duplicate attributes, bound prefixes).
 *
 * <p>Track points are predicted: the markup between the values of the points read in full is
 * learned into a trie and each next point is matched against it, its values parsed in place; a
 * point that differs in any byte of its markup is read by the general code from its start (see
 * "track point templates" below), so the prediction changes the speed only.
 *
 * <p>One instance per read (not thread-safe).
 */
final class FastGpxScanner {

    /** The deepest element nesting the fast path follows (GPX needs 7); deeper goes to the parser. */
    static final int MAX_DEPTH = 64;

    private static final int START = 1;
    private static final int END = 2;

    /** Namespace kinds of an element: a GPX element, an accepted extension namespace. */
    private static final int NS_GPX = 1;

    private static final int NS_EXT = 2;

    private static final int MAX_ATTRIBUTES = 32;

    /** The longest name followed (the JDK parser refuses names past 1 000 characters). */
    private static final int MAX_NAME = 256;

    private static final String XML_NS = "http://www.w3.org/XML/1998/namespace";
    private static final String XMLNS_NS = "http://www.w3.org/2000/xmlns/";

    /** Bytes of text skipped without a look: printable ASCII but {@code < & ]} and tab, LF, CR. */
    private static final boolean[] SKIP = new boolean[256];
    /** Bytes of text copied as they are: printable ASCII but {@code < & ]} and tab, LF (not CR). */
    private static final boolean[] COPY = new boolean[256];
    /** ASCII name characters (letters, digits, {@code . - _}); the colon is handled apart. */
    private static final boolean[] NAME = new boolean[256];
    /** ASCII name start characters (letters, {@code _}). */
    private static final boolean[] NAME_START = new boolean[256];

    static {
        for (int c = 0x20; c < 0x80; c++) {
            boolean special = c == '<' || c == '&' || c == ']';
            SKIP[c] = !special;
            COPY[c] = !special;
        }
        SKIP['\t'] = true;
        SKIP['\n'] = true;
        SKIP['\r'] = true;
        COPY['\t'] = true;
        COPY['\n'] = true;
        for (int c = 'a'; c <= 'z'; c++) {
            NAME[c] = true;
            NAME_START[c] = true;
            NAME[c - 'a' + 'A'] = true;
            NAME_START[c - 'a' + 'A'] = true;
        }
        for (int c = '0'; c <= '9'; c++) {
            NAME[c] = true;
        }
        NAME['.'] = true;
        NAME['-'] = true;
        NAME['_'] = true;
        NAME_START['_'] = true;
    }

    private static final VarHandle LONGS = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);
    private static final long SPACES = 0x2020202020202020L;

    private static final int ELE = PropertyKeys.ele.ordinal();
    private static final int TIME = PropertyKeys.time.ordinal();
    private static final int SPEED = PropertyKeys.speed.ordinal();
    private static final int HR = PropertyKeys.heartRate.ordinal();
    private static final int CAD = PropertyKeys.cadence.ordinal();
    private static final int TEMP = PropertyKeys.temperature.ordinal();
    private static final int POWER = PropertyKeys.power.ordinal();

    /** The properties a point can carry in a file, in {@link GpxParser}'s order. */
    private static final PropertyKeys[] READ_KEYS = {
        PropertyKeys.ele,
        PropertyKeys.time,
        PropertyKeys.speed,
        PropertyKeys.heartRate,
        PropertyKeys.power,
        PropertyKeys.cadence,
        PropertyKeys.temperature
    };

    /** Leaving the fast path (never escapes {@link #scan}). */
    private static final class Fallback extends Exception {
        private static final long serialVersionUID = 1L;
        static final Fallback INSTANCE = new Fallback();

        private Fallback() {
            super("outside the fast path", null, false, false);
        }
    }

    private final byte[] b;
    private final int end;
    private final ReadLimits limits;
    private int pos;

    // the element stack: name offsets into b
    private final int[] stackStart = new int[MAX_DEPTH + 1];
    private final int[] stackLen = new int[MAX_DEPTH + 1];
    private int depth;
    private boolean pendingEnd;

    // the current start tag
    private int nameStart;
    private int nameLen;
    private int localStart;
    private int localLen;
    private int kind;
    private final int[] attrNameStart = new int[MAX_ATTRIBUTES];
    private final int[] attrNameLen = new int[MAX_ATTRIBUTES];
    private final int[] attrColon = new int[MAX_ATTRIBUTES];
    private final int[] attrValueStart = new int[MAX_ATTRIBUTES];
    private final int[] attrValueLen = new int[MAX_ATTRIBUTES];
    private int attrCount;

    // namespaces, declared on the root only
    private boolean inRoot;
    private String defaultNs;
    private final int[] prefixStart = new int[MAX_ATTRIBUTES];
    private final int[] prefixLen = new int[MAX_ATTRIBUTES];
    private final String[] prefixUri = new String[MAX_ATTRIBUTES];
    private final int[] prefixKind = new int[MAX_ATTRIBUTES];
    private int prefixCount;
    private int lastPrefix = -1;
    private int defaultKind;

    // text of the current element
    private char[] text = new char[128];
    private int textLen;

    private final double[] values = new double[PropertyKeys.COUNT];
    private final IsoTimeParser times = new IsoTimeParser();
    private String wptName;
    private String wptDesc;
    private String wptSym;
    private Instant wptTime;
    private String url10;
    private String urlName10;
    private long documentPoints;

    private final GPX gpx = new GPX();

    private FastGpxScanner(byte[] b, int len, ReadLimits limits) {
        this.b = b;
        this.end = len;
        this.limits = limits;
    }

    /**
     * @param bytes the whole document (when longer than {@code len}, {@code bytes[len]} is
     *     overwritten)
     * @param len its length in {@code bytes}
     * @param limits the bounds of the read
     * @return the document as {@link GpxParser} reads it (paths not finished: no derived arrays),
     *     or {@code null} when the full parser must read it
     */
    static GPX scan(byte[] bytes, int len, ReadLimits limits) {
        if (len > limits.maxDocumentBytes()) {
            return null;
        }
        if (len < bytes.length) {
            // past the document, a zero byte: no construct accepts it, so nothing is read past len
            bytes[len] = 0;
        }
        FastGpxScanner s = new FastGpxScanner(bytes, len, limits);
        try {
            s.document();
            return s.gpx;
        } catch (Fallback | ArrayIndexOutOfBoundsException e) {
            // out of the subset, or the bytes ended inside a construct: the full parser says what
            return null;
        }
    }

    /**
     * For tests: how many track points of a document the templates read.
     *
     * @param bytes the whole document
     * @param limits the bounds of the read
     * @return the number of points read through {@link #matchPoint}, or -1 when the full parser
     *     must read the document
     */
    static int templatePoints(byte[] bytes, ReadLimits limits) {
        FastGpxScanner s = new FastGpxScanner(bytes.clone(), bytes.length, limits);
        try {
            s.document();
            return s.templatePoints;
        } catch (Fallback | ArrayIndexOutOfBoundsException e) {
            return -1;
        }
    }

    private static Fallback fallback() {
        return Fallback.INSTANCE;
    }

    // ---------------------------------------------------------------- document structure

    private void document() throws Fallback {
        prolog();
        if (next() != START) {
            throw fallback();
        }
        if (!local("gpx")) {
            throw fallback();
        }
        gpx.setCreator(attribute("creator"));
        readGpxChildren();
        if (url10 != null) {
            gpx.getLinks().add(new GPXLink(url10, urlName10, null));
        }
        // after the root: whitespace only
        while (pos < end) {
            int c = b[pos];
            if (c != ' ' && c != '\n' && c != '\r' && c != '\t') {
                throw fallback();
            }
            pos++;
        }
    }

    /** The XML declaration (if any) and the whitespace up to the root's {@code <}. */
    private void prolog() throws Fallback {
        if (startsWith(0, "<?xml") && end > 5 && isWs(b[5])) {
            pos = 5;
            requireWs();
            pseudoAttribute("version");
            if (!value().equals("1.0")) {
                throw fallback();
            }
            boolean ws = skipWs();
            if (ws && startsWith(pos, "encoding")) {
                pseudoAttribute("encoding");
                if (!value().equalsIgnoreCase("UTF-8")) {
                    throw fallback();
                }
                ws = skipWs();
            }
            if (ws && startsWith(pos, "standalone")) {
                pseudoAttribute("standalone");
                String v = value();
                if (!v.equals("yes") && !v.equals("no")) {
                    throw fallback();
                }
                skipWs();
            }
            if (b[pos] != '?' || b[pos + 1] != '>') {
                throw fallback();
            }
            pos += 2;
        }
        skipWs();
        if (b[pos] != '<') {
            throw fallback(); // a byte-order mark, text, or nothing
        }
    }

    private void pseudoAttribute(String name) throws Fallback {
        if (!startsWith(pos, name)) {
            throw fallback();
        }
        pos += name.length();
        skipWs();
        if (b[pos] != '=') {
            throw fallback();
        }
        pos++;
        skipWs();
    }

    /** A quoted ASCII value of the XML declaration. */
    private String value() throws Fallback {
        int q = b[pos];
        if (q != '"' && q != '\'') {
            throw fallback();
        }
        int s = ++pos;
        while (b[pos] != q) {
            int c = b[pos];
            if (c < 0x20 || c >= 0x7F || c == '<' || c == '&') {
                throw fallback();
            }
            pos++;
        }
        String v = new String(b, s, pos - s, StandardCharsets.ISO_8859_1);
        pos++;
        return v;
    }

    private void readGpxChildren() throws Fallback {
        while (next() == START) {
            if ((kind & NS_GPX) == 0) {
                skipElement();
                continue;
            }
            if (local("trk")) {
                readPath(PathType.TRACK);
            } else if (local("metadata")) {
                readMetadata();
            } else if (local("wpt")) {
                readPoint(null, 0);
            } else if (local("rte")) {
                readPath(PathType.ROUTE);
            } else if (!readMetadataElement(false)) {
                skipKnown(GpxParser.GPX_CHILDREN);
            }
        }
    }

    private void readMetadata() throws Fallback {
        while (next() == START) {
            if ((kind & NS_GPX) == 0 || !readMetadataElement(true)) {
                skipElement();
            }
        }
    }

    /** As {@link GpxParser}'s: the current event is the element's start tag. */
    private boolean readMetadataElement(boolean inMetadata) throws Fallback {
        if (local("name")) {
            gpx.setName(readString());
        } else if (local("desc")) {
            gpx.setDescription(readString());
        } else if (local("time")) {
            gpx.setTime(readMetadataTime());
        } else if (local("keywords")) {
            gpx.setKeywords(readString());
        } else if (local("author")) {
            if (inMetadata) {
                readAuthor();
            } else {
                gpx.setAuthor(readString());
            }
        } else if (local("link")) {
            if (!inMetadata) {
                return false;
            }
            readLink();
        } else if (local("url")) {
            if (inMetadata) {
                return false;
            }
            url10 = readString();
        } else if (local("urlname")) {
            if (inMetadata) {
                return false;
            }
            urlName10 = readString();
        } else {
            return false;
        }
        return true;
    }

    private void readAuthor() throws Fallback {
        while (next() == START) {
            if ((kind & NS_GPX) != 0 && local("name")) {
                gpx.setAuthor(readString());
            } else {
                skipElement();
            }
        }
    }

    private void readLink() throws Fallback {
        String href = attribute("href");
        String linkText = null;
        String linkType = null;
        while (next() == START) {
            if ((kind & NS_GPX) != 0 && local("text")) {
                linkText = readString();
            } else if ((kind & NS_GPX) != 0 && local("type")) {
                linkType = readString();
            } else {
                skipElement();
            }
        }
        if (href != null && !href.isBlank()) {
            gpx.getLinks().add(new GPXLink(href.strip(), linkText, linkType));
        }
    }

    private Instant readMetadataTime() throws Fallback {
        readText();
        if (NumberParser.isBlank(text, 0, textLen)) {
            return null;
        }
        if (!times.parse(text, 0, textLen)) {
            throw fallback();
        }
        return Instant.ofEpochSecond(times.epochSecond, times.nanos);
    }

    private void readPath(PathType type) throws Fallback {
        if (gpx.getPaths().size() >= limits.maxPathsPerDocument()) {
            throw fallback();
        }
        GPXPath path = new GPXPath(null, type);
        gpx.getPaths().add(path);
        boolean track = type == PathType.TRACK;
        int segment = -1;
        while (next() == START) {
            if ((kind & NS_GPX) == 0) {
                skipElement();
            } else if (track && local("trkseg")) {
                segment++;
                readSegment(path, segment);
            } else if (!track && local("rtept")) {
                readPoint(path, 0);
            } else if (local("name")) {
                path.setName(readString());
            } else if (local("type")) {
                path.setActivityType(readString());
            } else if (local("trkseg") || local("rtept")) {
                throw fallback(); // in the wrong kind of path: the parser's error or warning
            } else {
                skipKnown(GpxParser.PATH_CHILDREN);
            }
        }
    }

    private void readSegment(GPXPath path, int segment) throws Fallback {
        while (true) {
            if (predicting && nodeFirst[0] >= 0 && !pendingEnd) {
                skipText();
                if (matchPoint(path, segment)) {
                    continue;
                }
                // a document whose points the templates do not predict stops trying them
                if (++templateMisses > 256 && templateMisses > 4 * templatePoints) {
                    predicting = false;
                    learning = false;
                }
            }
            if (next() != START) {
                return;
            }
            if ((kind & NS_GPX) == 0) {
                skipElement();
            } else if (local("trkpt")) {
                if (learning) {
                    int start = nameStart - 1;
                    recording = true;
                    recordOk = true;
                    recCount = 0;
                    readPoint(path, segment);
                    recording = false;
                    if (recordOk) {
                        learn(start, pos);
                    }
                } else {
                    readPoint(path, segment);
                }
            } else {
                skipKnown(GpxParser.SEGMENT_CHILDREN);
            }
        }
    }

    /** A {@code <trkpt>}/{@code <rtept>} ({@code path != null}) or {@code <wpt>}. */
    private void readPoint(GPXPath path, int segment) throws Fallback {
        boolean waypoint = path == null;
        if (waypoint) {
            if (gpx.getWaypoints().size() >= limits.maxWaypointsPerDocument()) {
                throw fallback();
            }
        } else if (path.size() >= limits.maxPointsPerPath() || documentPoints >= limits.maxPointsPerDocument()) {
            throw fallback();
        }
        double[] v = values;
        v[ELE] = Double.NaN;
        v[TIME] = Double.NaN;
        v[SPEED] = Double.NaN;
        v[HR] = Double.NaN;
        v[CAD] = Double.NaN;
        v[TEMP] = Double.NaN;
        v[POWER] = Double.NaN;
        wptName = null;
        wptDesc = null;
        wptSym = null;
        wptTime = null;
        int latAt = -1;
        int lonAt = -1;
        for (int i = 0; i < attrCount; i++) {
            int ln = attrNameLen[i] - attrColon[i] - 1;
            int ls = attrNameStart[i] + attrColon[i] + 1;
            if (ln == 3 && b[ls] == 'l') {
                if (b[ls + 1] == 'a' && b[ls + 2] == 't') {
                    latAt = i;
                } else if (b[ls + 1] == 'o' && b[ls + 2] == 'n') {
                    lonAt = i;
                }
            }
        }
        double lat = coordinate(latAt, 90);
        double lon = coordinate(lonAt, 180);
        if (recording) {
            boolean latFirst = attrValueStart[latAt] < attrValueStart[lonAt];
            record(SLOT_LAT + (latFirst ? 0 : 1), latFirst ? latAt : lonAt);
            record(SLOT_LAT + (latFirst ? 1 : 0), latFirst ? lonAt : latAt);
        }
        while (next() == START) {
            if ((kind & NS_GPX) == 0) {
                readExtensions();
            } else if (local("ele")) {
                v[ELE] = readNumber();
                recordText(ELE);
            } else if (local("time")) {
                v[TIME] = readTime(waypoint);
                recordText(TIME);
            } else if (local("extensions")) {
                readExtensions();
            } else if (local("speed")) {
                v[SPEED] = readNumber();
                recordText(SPEED);
            } else if (waypoint) {
                // anything else a waypoint carries is the full parser's to read
                if (local("name")) {
                    wptName = readString();
                } else if (local("desc")) {
                    wptDesc = readString();
                } else if (local("sym")) {
                    wptSym = readString();
                } else {
                    throw fallback();
                }
            } else {
                skipKnown(GpxParser.POINT_CHILDREN);
            }
        }
        if (waypoint) {
            gpx.getWaypoints().add(new GPXWaypoint(wptName, lat, lon, v[ELE], wptTime, wptDesc, wptSym));
        } else {
            addPoint(path, segment, lat, lon);
        }
    }

    private double coordinate(int attr, double limit) throws Fallback {
        if (attr < 0) {
            throw fallback();
        }
        int s = attrValueStart[attr];
        int n = attrValueLen[attr];
        for (int i = s; i < s + n; i++) {
            if (b[i] < 0) {
                throw fallback(); // not a number anyway
            }
        }
        double v = NumberParser.parse(b, s, n);
        if (!(v >= -limit && v <= limit)) {
            throw fallback(); // NaN too
        }
        return v;
    }

    /** As {@link GpxParser}'s: the current event is the start tag of the subtree's root. */
    private void readExtensions() throws Fallback {
        int stop = depth - 1;
        int e = START;
        while (true) {
            if (e == START) {
                int key = extensionKey();
                if (key >= 0) {
                    values[key] = readNumber();
                    recordText(key);
                    if (depth == stop) {
                        return;
                    }
                }
            }
            e = next();
            if (e == END && depth == stop) {
                return;
            }
        }
    }

    private int extensionKey() {
        if ((kind & NS_EXT) == 0) {
            return -1;
        }
        int s = localStart;
        switch (localLen) {
            case 2:
                return b[s] == 'h' && b[s + 1] == 'r' ? HR : -1;
            case 3:
                return local("cad") ? CAD : -1;
            case 4:
                return local("temp") ? TEMP : -1;
            case 5:
                if (b[s] == 'p') {
                    return local("power") ? POWER : -1;
                }
                if (b[s] == 'a') {
                    return local("atemp") ? TEMP : -1;
                }
                return local("speed") ? SPEED : -1;
            case 7:
                return local("cadence") ? CAD : -1;
            case 9:
                return local("heartrate") ? HR : -1;
            case 11:
                return local("Temperature") ? TEMP : -1;
            case 12:
                return local("PowerInWatts") ? POWER : -1;
            default:
                return -1;
        }
    }

    private void skipKnown(java.util.Set<String> known) throws Fallback {
        if (!known.contains(new String(b, localStart, localLen, StandardCharsets.ISO_8859_1))) {
            throw fallback(); // an unknown GPX element: the parser's error (strict) or warning
        }
        skipElement();
    }

    /**
     * The text of the current element when it is plain ASCII without a reference or CR, straight
     * from the bytes, consuming the end tag: its offset in {@link #b}, its length in {@link
     * #plainLen}; or -1 (nothing consumed) when it is not.
     */
    private int plainText() throws Fallback {
        if (pendingEnd) {
            pendingEnd = false;
            depth--;
            plainLen = 0;
            valueAt = NO_VALUE;
            return pos;
        }
        final byte[] buf = b;
        int s = pos;
        int p = s;
        while (COPY[buf[p] & 0xFF]) {
            p++;
        }
        if (buf[p] != '<' || buf[p + 1] != '/' || p - s > limits.maxTextChars()) {
            valueAt = NOT_PLAIN;
            return -1;
        }
        plainLen = p - s;
        valueAt = s;
        pos = p;
        endTag();
        return s;
    }

    private int plainLen;

    private double readNumber() throws Fallback {
        int s = plainText();
        if (s >= 0) {
            if (NumberParser.isBlank(b, s, plainLen)) {
                return Double.NaN;
            }
            double v = NumberParser.parse(b, s, plainLen);
            if (Double.isNaN(v) || Double.isInfinite(v)) {
                throw fallback();
            }
            return v;
        }
        readText();
        if (NumberParser.isBlank(text, 0, textLen)) {
            return Double.NaN;
        }
        double v = NumberParser.parse(text, 0, textLen);
        if (Double.isNaN(v) || Double.isInfinite(v)) {
            throw fallback();
        }
        return v;
    }

    private double readTime(boolean waypoint) throws Fallback {
        int s = plainText();
        if (s >= 0) {
            if (NumberParser.isBlank(b, s, plainLen)) {
                return Double.NaN;
            }
            if (!times.parse(b, s, plainLen)) {
                throw fallback();
            }
        } else {
            readText();
            if (NumberParser.isBlank(text, 0, textLen)) {
                return Double.NaN;
            }
            if (!times.parse(text, 0, textLen)) {
                throw fallback();
            }
        }
        if (waypoint) {
            wptTime = Instant.ofEpochSecond(times.epochSecond, times.nanos);
        }
        return times.epochSecond + times.nanos / 1e9;
    }

    private String readString() throws Fallback {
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

    private void skipElement() throws Fallback {
        int stop = depth - 1;
        while (depth > stop) {
            next();
        }
    }

    // ---------------------------------------------------------------- track point templates

    /*
     * A track point is read twice as fast when its markup is predicted. The points read by the
     * general code above teach a trie of "gaps": the bytes between two values of a point (from the
     * point's "<" to its first value, between values, from the last value to the end of its
     * "</trkpt>"), each ending on a slot saying what the next value is (lat, lon, ele, time, an
     * extension channel) or that the point ends. The next point is then matched against the trie:
     * each gap is one comparison of bytes (eight at a time), each value is scanned and parsed in
     * place. A gap is learned only from a point the general code read in full, at the same depth
     * of the same kind of element, and only if it holds no attribute value, comment, PI, CDATA,
     * reference or non-ASCII byte (so that every '<' and '>' in it is markup): the same bytes then
     * mean the same tags, end tags, names, namespaces, depths and sizes, which the general code
     * already checked. What still depends on the values is checked again here: the size of the
     * start tag holding an attribute value, the text cap, the number and time grammars, the
     * coordinate ranges, the point count limits. Any mismatch reads the point with the general
     * code from its start (nothing was consumed), which decides as before.
     */

    private static final int SLOT_END = -1;
    private static final int SLOT_LAT = PropertyKeys.COUNT;
    private static final int SLOT_LON = SLOT_LAT + 1;
    private static final int MAX_NODES = 256;
    private static final int MAX_GAP = 1024;
    private static final int MAX_TEMPLATE_BYTES = 16 * 1024;
    private static final int MAX_RECORDED = 64;
    /** The longest value a template reads (longer ones go through the general code). */
    private static final int MAX_VALUE = 64;

    private static final int NO_VALUE = -1;
    private static final int NOT_PLAIN = -2;

    /** Bytes of a value a template reads: ASCII letters, digits, {@code . + - :}. */
    private static final boolean[] VALUE = new boolean[256];
    /** Bytes a learned gap may hold (besides its quotes): whitespace, name characters, {@code : < / > =}. */
    private static final boolean[] GAP = new boolean[256];

    static {
        for (int c = 0; c < 256; c++) {
            VALUE[c] = NAME[c] && c != '_';
            GAP[c] = NAME[c];
        }
        VALUE['+'] = true;
        VALUE[':'] = true;
        for (char c : new char[] {' ', '\t', '\n', '\r', ':', '<', '/', '>', '='}) {
            GAP[c] = true;
        }
    }

    // the trie: node 0 is the root (no gap); a node's gap leads to its slot
    private byte[] tmpl = new byte[1024];
    private int tmplLen;
    private final int[] nodeOff = new int[MAX_NODES];
    private final int[] nodeLen = new int[MAX_NODES];
    private final int[] nodeSlot = new int[MAX_NODES];
    private final int[] nodeFirst = newFilled(MAX_NODES);
    private final int[] nodeNext = newFilled(MAX_NODES);
    /** Offset in the gap of the '<' opening the start tag that holds the slot's attribute, or -1. */
    private final int[] nodeLt = newFilled(MAX_NODES);
    /** Offset in the gap of the '>' closing the start tag of the previous attribute slot, or -1. */
    private final int[] nodeGt = newFilled(MAX_NODES);

    private int nodeCount = 1;
    private int templatePoints;
    private int templateMisses;
    private boolean predicting = true;
    private boolean learning = true;

    // the values of the point being read by the general code, when it is recorded
    private boolean recording;
    private boolean recordOk;
    private int recCount;
    private final int[] recStart = new int[MAX_RECORDED];
    private final int[] recLen = new int[MAX_RECORDED];
    private final int[] recSlot = new int[MAX_RECORDED];
    /** Where {@link #plainText} found the value: its offset, {@link #NO_VALUE} or {@link #NOT_PLAIN}. */
    private int valueAt;

    private static int[] newFilled(int n) {
        int[] a = new int[n];
        Arrays.fill(a, -1);
        return a;
    }

    private void record(int slot, int attr) {
        add(slot, attrValueStart[attr], attrValueLen[attr]);
    }

    /** After {@link #readNumber} or {@link #readTime} of a point's value. */
    private void recordText(int slot) {
        if (!recording) {
            return;
        }
        if (valueAt == NOT_PLAIN) {
            recordOk = false;
        } else if (valueAt >= 0) {
            add(slot, valueAt, plainLen);
        }
        // an empty element has no value: its bytes stay in the gap
    }

    private void add(int slot, int start, int len) {
        if (recCount == MAX_RECORDED) {
            recordOk = false;
            return;
        }
        recSlot[recCount] = slot;
        recStart[recCount] = start;
        recLen[recCount] = len;
        recCount++;
    }

    /** Adds the gaps of the point the general code read in {@code b[start, stop)} to the trie. */
    private void learn(int start, int stop) {
        int node = 0;
        int from = start;
        for (int r = 0; r <= recCount; r++) {
            int to = r < recCount ? recStart[r] : stop;
            int slot = r < recCount ? recSlot[r] : SLOT_END;
            if (to < from || !learnable(from, to, r > 0 && recSlot[r - 1] >= SLOT_LAT, slot >= SLOT_LAT)) {
                return; // the point still counts: what was added before stays valid
            }
            int child = find(node, from, to - from, slot);
            if (child < 0) {
                child = addNode(node, from, to - from, slot, r > 0 && recSlot[r - 1] >= SLOT_LAT);
                if (child < 0) {
                    learning = false;
                    return;
                }
            }
            node = child;
            if (r < recCount) {
                from = recStart[r] + recLen[r];
            }
        }
    }

    private boolean learnable(int from, int to, boolean afterAttribute, boolean beforeAttribute) {
        int s = from;
        int e = to;
        if (e - s > MAX_GAP) {
            return false;
        }
        if (afterAttribute) {
            if (s == e || (b[s] != '"' && b[s] != '\'')) {
                return false;
            }
            s++;
        }
        if (beforeAttribute) {
            if (e == s || (b[e - 1] != '"' && b[e - 1] != '\'')) {
                return false;
            }
            e--;
        }
        for (int i = s; i < e; i++) {
            if (!GAP[b[i] & 0xFF]) {
                return false;
            }
        }
        return true;
    }

    private int find(int node, int from, int len, int slot) {
        for (int c = nodeFirst[node]; c >= 0; c = nodeNext[c]) {
            if (nodeSlot[c] == slot
                    && nodeLen[c] == len
                    && Arrays.equals(tmpl, nodeOff[c], nodeOff[c] + len, b, from, from + len)) {
                return c;
            }
        }
        return -1;
    }

    private int addNode(int parent, int from, int len, int slot, boolean afterAttribute) {
        if (nodeCount == MAX_NODES || tmplLen + len > MAX_TEMPLATE_BYTES) {
            return -1;
        }
        if (tmplLen + len > tmpl.length) {
            tmpl = Arrays.copyOf(tmpl, Math.max(tmplLen + len, tmpl.length * 2));
        }
        System.arraycopy(b, from, tmpl, tmplLen, len);
        int n = nodeCount++;
        nodeOff[n] = tmplLen;
        nodeLen[n] = len;
        nodeSlot[n] = slot;
        tmplLen += len;
        if (slot >= SLOT_LAT) {
            for (int i = len - 1; i >= 0; i--) {
                if (b[from + i] == '<') {
                    nodeLt[n] = i;
                    break;
                }
            }
        }
        if (afterAttribute) {
            for (int i = 0; i < len; i++) {
                if (b[from + i] == '>') {
                    nodeGt[n] = i;
                    break;
                }
            }
        }
        // appended last among its siblings: the first learned layout is tried first
        if (nodeFirst[parent] < 0) {
            nodeFirst[parent] = n;
        } else {
            int c = nodeFirst[parent];
            while (nodeNext[c] >= 0) {
                c = nodeNext[c];
            }
            nodeNext[c] = n;
        }
        return n;
    }

    /**
     * A track point at {@link #pos} read through the trie, added to {@code path}.
     *
     * @return whether it was (otherwise nothing was consumed)
     */
    private boolean matchPoint(GPXPath path, int segment) {
        if (path.size() >= limits.maxPointsPerPath() || documentPoints >= limits.maxPointsPerDocument()) {
            return false;
        }
        final byte[] buf = b;
        final byte[] t = tmpl;
        final int stop = end;
        final int maxTag = limits.maxAttributeBytes();
        final int maxValue = Math.min(MAX_VALUE, limits.maxTextChars());
        double[] v = values;
        v[ELE] = Double.NaN;
        v[TIME] = Double.NaN;
        v[SPEED] = Double.NaN;
        v[HR] = Double.NaN;
        v[CAD] = Double.NaN;
        v[TEMP] = Double.NaN;
        v[POWER] = Double.NaN;
        double lat = Double.NaN;
        double lon = Double.NaN;
        int p = pos;
        int node = 0;
        int openTag = p;
        while (true) {
            int c = nodeFirst[node];
            while (c >= 0 && !sameAt(buf, p, stop, t, nodeOff[c], nodeLen[c])) {
                c = nodeNext[c];
            }
            if (c < 0) {
                return false;
            }
            int gt = nodeGt[c];
            if (gt >= 0 && p + gt + 1 - openTag >= maxTag) {
                return false;
            }
            int lt = nodeLt[c];
            if (lt >= 0) {
                openTag = p + lt;
            }
            p += nodeLen[c];
            int slot = nodeSlot[c];
            if (slot == SLOT_END) {
                break;
            }
            int s = p;
            if (slot != TIME) {
                // the common number, [-]digits[.digits], read in place in one pass
                int q = s;
                boolean negative = buf[q] == '-';
                if (negative) {
                    q++;
                }
                int d0 = q;
                long m = 0;
                int d;
                while ((d = buf[q] - '0') >= 0 && d <= 9) {
                    m = m * 10 + d;
                    q++;
                }
                int digits = q - d0;
                int frac = 0;
                if (buf[q] == '.') {
                    int f0 = ++q;
                    while ((d = buf[q] - '0') >= 0 && d <= 9) {
                        m = m * 10 + d;
                        q++;
                    }
                    frac = q - f0;
                    digits += frac;
                }
                if (digits > 0 && digits <= 15 && !VALUE[buf[q] & 0xFF]) {
                    double x = NumberParser.plainDecimal(m, frac, negative);
                    p = q;
                    if (slot == SLOT_LAT) {
                        if (!(x >= -90 && x <= 90)) {
                            return false;
                        }
                        lat = x;
                    } else if (slot == SLOT_LON) {
                        if (!(x >= -180 && x <= 180)) {
                            return false;
                        }
                        lon = x;
                    } else {
                        v[slot] = x;
                    }
                    node = c;
                    continue;
                }
            }
            while (p < stop && VALUE[buf[p] & 0xFF]) {
                p++;
            }
            int n = p - s;
            if (n > maxValue) {
                return false;
            }
            if (slot == TIME) {
                if (n == 0) {
                    v[TIME] = Double.NaN;
                } else if (times.parse(buf, s, n)) {
                    v[TIME] = times.epochSecond + times.nanos / 1e9;
                } else {
                    return false;
                }
            } else {
                double x = n == 0 ? Double.NaN : NumberParser.parse(buf, s, n);
                if (slot == SLOT_LAT) {
                    if (!(x >= -90 && x <= 90)) {
                        return false;
                    }
                    lat = x;
                } else if (slot == SLOT_LON) {
                    if (!(x >= -180 && x <= 180)) {
                        return false;
                    }
                    lon = x;
                } else if (n == 0) {
                    v[slot] = Double.NaN;
                } else if (Double.isNaN(x) || Double.isInfinite(x)) {
                    return false;
                } else {
                    v[slot] = x;
                }
            }
            node = c;
        }
        if (Double.isNaN(lat) || Double.isNaN(lon)) {
            return false; // not learned that way, but cheap to be sure
        }
        pos = p;
        templatePoints++;
        addPoint(path, segment, lat, lon);
        return true;
    }

    /** Appends a track point read at {@code lat, lon} with the values of {@link #values} to {@code path}. */
    private void addPoint(GPXPath path, int segment, double lat, double lon) {
        int i = path.addPoint(lat, lon);
        documentPoints++;
        for (PropertyKeys k : READ_KEYS) {
            double x = values[k.ordinal()];
            if (!Double.isNaN(x)) {
                path.set(k, i, x);
            }
        }
        if (segment != 0) {
            path.setSegment(i, segment);
        }
    }

    /** @return whether {@code buf[p, p + n)} (within {@code stop}) equals {@code t[off, off + n)} */
    private static boolean sameAt(byte[] buf, int p, int stop, byte[] t, int off, int n) {
        if (p + n > stop) {
            return false;
        }
        if (n < 8) {
            for (int i = 0; i < n; i++) {
                if (buf[p + i] != t[off + i]) {
                    return false;
                }
            }
            return true;
        }
        int last = n - 8;
        for (int i = 0; i < last; i += 8) {
            if ((long) LONGS.get(buf, p + i) != (long) LONGS.get(t, off + i)) {
                return false;
            }
        }
        return (long) LONGS.get(buf, p + last) == (long) LONGS.get(t, off + last);
    }

    // ---------------------------------------------------------------- tokens

    /**
     * The text of the current element (just after its start tag) up to and including its end tag,
     * into {@link #text}; a child element, comment, PI or CDATA section leaves the fast path.
     */
    private void readText() throws Fallback {
        textLen = 0;
        if (pendingEnd) {
            pendingEnd = false;
            depth--;
            return;
        }
        char[] t = text;
        int n = 0;
        int p = pos;
        final byte[] buf = b;
        while (true) {
            int c = buf[p] & 0xFF;
            if (COPY[c]) {
                if (n == t.length) {
                    t = growText(n + 1);
                }
                t[n++] = (char) c;
                p++;
                continue;
            }
            if (c == '<') {
                if (buf[p + 1] != '/') {
                    throw fallback();
                }
                if (n > limits.maxTextChars()) {
                    throw fallback();
                }
                textLen = n;
                pos = p;
                endTag();
                return;
            }
            int cp;
            if (c == '\r') {
                cp = '\n';
                p++;
                if (buf[p] == '\n') {
                    p++;
                }
            } else if (c == '&') {
                pos = p;
                cp = reference();
                p = pos;
            } else if (c == ']') {
                if (buf[p + 1] == ']' && buf[p + 2] == '>') {
                    throw fallback();
                }
                cp = ']';
                p++;
            } else if (c >= 0x80) {
                pos = p;
                cp = utf8();
                p = pos;
            } else {
                throw fallback(); // a control character
            }
            if (n + 2 > t.length) {
                t = growText(n + 2);
            }
            if (cp >= 0x10000) {
                t[n++] = Character.highSurrogate(cp);
                t[n++] = Character.lowSurrogate(cp);
            } else {
                t[n++] = (char) cp;
            }
        }
    }

    private char[] growText(int min) throws Fallback {
        if (min > limits.maxTextChars()) {
            throw fallback();
        }
        text = Arrays.copyOf(text, Math.max(min, Math.min(text.length * 2, limits.maxTextChars())));
        return text;
    }

    /** The next start or end tag (skipping text, which is checked); depth kept as the parser's. */
    private int next() throws Fallback {
        if (pendingEnd) {
            pendingEnd = false;
            depth--;
            return END;
        }
        skipText();
        if (b[pos + 1] == '/') {
            endTag();
            return END;
        }
        startTag();
        return START;
    }

    /** Skips character data up to the next {@code <}, checking it. */
    private void skipText() throws Fallback {
        final byte[] buf = b;
        final int last = end - 8;
        int p = pos;
        while (true) {
            int c = buf[p] & 0xFF;
            if (c == ' ' && p <= last) {
                // indentation: eight bytes at a time up to the first that is not a space
                long x = (long) LONGS.get(buf, p) ^ SPACES;
                if (x == 0) {
                    p += 8;
                    continue;
                }
                p += Long.numberOfTrailingZeros(x) >>> 3;
                c = buf[p] & 0xFF;
            }
            if (c == '<') {
                pos = p;
                return;
            }
            if (SKIP[c]) {
                p++;
                continue;
            }
            if (c == '&') {
                pos = p;
                reference();
                p = pos;
            } else if (c == ']') {
                if (buf[p + 1] == ']' && buf[p + 2] == '>') {
                    throw fallback();
                }
                p++;
            } else if (c >= 0x80) {
                pos = p;
                utf8();
                p = pos;
            } else {
                throw fallback();
            }
        }
    }

    /** An end tag at {@link #pos} ({@code </}): it must close the current element. */
    private void endTag() throws Fallback {
        if (depth == 0) {
            throw fallback();
        }
        int s = stackStart[depth - 1];
        int n = stackLen[depth - 1];
        int p = pos + 2;
        if (p + n > end || !sameBytes(s, p, n)) {
            throw fallback();
        }
        p += n;
        int c = b[p];
        while (c == ' ' || c == '\n' || c == '\t' || c == '\r') {
            c = b[++p];
        }
        if (c != '>' || p + 1 - pos >= limits.maxAttributeBytes()) {
            throw fallback(); // a longer name, garbage, or a tag past its size limit
        }
        pos = p + 1;
        depth--;
    }

    /** A start tag at {@link #pos} ({@code <} then a name start). */
    private void startTag() throws Fallback {
        int tagStart = pos;
        pos++;
        int colon = name();
        nameStart = tagStart + 1;
        nameLen = pos - nameStart;
        localStart = nameStart + colon + 1;
        localLen = nameLen - colon - 1;
        attrCount = 0;
        boolean root = depth == 0;
        inRoot = root;
        boolean empty;
        while (true) {
            boolean ws = skipWs();
            int c = b[pos];
            if (c == '>') {
                pos++;
                empty = false;
                break;
            }
            if (c == '/') {
                if (b[pos + 1] != '>') {
                    throw fallback();
                }
                pos += 2;
                empty = true;
                break;
            }
            if (!ws) {
                throw fallback();
            }
            attribute();
        }
        if (pos - tagStart >= limits.maxAttributeBytes()) {
            throw fallback(); // the parser's guard measures and refuses it
        }
        if (depth >= MAX_DEPTH || depth >= limits.maxElementDepth()) {
            throw fallback();
        }
        if (root) {
            resolveRootNamespaces();
        }
        kind = colon < 0 ? defaultKind : prefixKind(nameStart, colon);
        for (int i = 0; i < attrCount; i++) {
            int ac = attrColon[i];
            if (ac >= 0 && !(ac == 3 && startsWith(attrNameStart[i], "xml:"))) {
                prefixKind(attrNameStart[i], ac); // bound, or out
            }
        }
        stackStart[depth] = nameStart;
        stackLen[depth] = nameLen;
        depth++;
        pendingEnd = empty;
    }

    /**
     * An ASCII QName at {@link #pos}, at most one colon, neither first nor last.
     *
     * @return the colon's offset in the name, or -1
     */
    private int name() throws Fallback {
        final byte[] buf = b;
        final boolean[] nameChar = NAME;
        int s = pos;
        int p = s;
        if (!NAME_START[buf[p] & 0xFF]) {
            throw fallback();
        }
        p++;
        int colon = -1;
        while (true) {
            int c = buf[p] & 0xFF;
            if (nameChar[c]) {
                p++;
            } else if (c == ':' && colon < 0) {
                colon = p - s;
                p++;
                if (!NAME_START[buf[p] & 0xFF]) {
                    throw fallback();
                }
            } else {
                if (p - s > MAX_NAME) {
                    throw fallback();
                }
                pos = p;
                return colon;
            }
        }
    }

    /** One attribute at {@link #pos}; namespace declarations (root only) are kept apart. */
    private void attribute() throws Fallback {
        int s = pos;
        int colon = name();
        int n = pos - s;
        skipWs();
        if (b[pos] != '=') {
            throw fallback();
        }
        pos++;
        skipWs();
        int q = b[pos];
        if (q != '"' && q != '\'') {
            throw fallback();
        }
        int vs = ++pos;
        while (true) {
            int c = b[pos];
            if (c == q) {
                break;
            }
            if (c < 0) {
                utf8();
            } else if (c < 0x20 || c == '<' || c == '&') {
                throw fallback(); // a reference, or whitespace the parser normalises
            } else {
                pos++;
            }
        }
        int vn = pos - vs;
        pos++;
        boolean xmlns = colon < 0 ? n == 5 && startsWith(s, "xmlns") : colon == 5 && startsWith(s, "xmlns:");
        if (xmlns) {
            if (!inRoot) {
                throw fallback();
            }
            declare(s, n, colon, vs, vn);
            return;
        }
        for (int i = 0; i < attrCount; i++) {
            if (sameLocal(i, s, n, colon)) {
                throw fallback(); // maybe a duplicate: the parser decides
            }
        }
        if (attrCount == MAX_ATTRIBUTES) {
            throw fallback();
        }
        attrNameStart[attrCount] = s;
        attrNameLen[attrCount] = n;
        attrColon[attrCount] = colon;
        attrValueStart[attrCount] = vs;
        attrValueLen[attrCount] = vn;
        attrCount++;
    }

    private boolean sameLocal(int i, int s, int n, int colon) {
        int ls = attrNameStart[i] + attrColon[i] + 1;
        int ln = attrNameLen[i] - attrColon[i] - 1;
        int ms = s + colon + 1;
        int mn = n - colon - 1;
        if (ln != mn) {
            return false;
        }
        for (int k = 0; k < ln; k++) {
            if (b[ls + k] != b[ms + k]) {
                return false;
            }
        }
        return true;
    }

    private void declare(int s, int n, int colon, int vs, int vn) throws Fallback {
        String uri = new String(b, vs, vn, StandardCharsets.UTF_8);
        if (uri.equals(XML_NS) || uri.equals(XMLNS_NS)) {
            throw fallback();
        }
        if (colon < 0) {
            if (defaultNs != null) {
                throw fallback();
            }
            defaultNs = uri;
            return;
        }
        int ps = s + 6;
        int pn = n - 6;
        if (uri.isEmpty() || (pn == 3 && startsWith(ps, "xml")) || (pn == 5 && startsWith(ps, "xmlns"))) {
            throw fallback();
        }
        for (int i = 0; i < prefixCount; i++) {
            if (prefixLen[i] == pn && Arrays.equals(b, prefixStart[i], prefixStart[i] + pn, b, ps, ps + pn)) {
                throw fallback();
            }
        }
        if (prefixCount == MAX_ATTRIBUTES) {
            throw fallback();
        }
        prefixStart[prefixCount] = ps;
        prefixLen[prefixCount] = pn;
        prefixUri[prefixCount] = uri;
        prefixCount++;
    }

    /** After the root's start tag: the namespace kinds, the root's namespace being the GPX one. */
    private void resolveRootNamespaces() throws Fallback {
        int colon = localStart - nameStart - 1;
        String rootNs;
        if (colon < 0) {
            rootNs = defaultNs == null ? "" : defaultNs;
        } else {
            int k = prefixIndex(nameStart, colon);
            if (k < 0) {
                throw fallback();
            }
            rootNs = prefixUri[k];
        }
        defaultKind = kindOf(defaultNs == null ? "" : defaultNs, rootNs);
        for (int i = 0; i < prefixCount; i++) {
            prefixKind[i] = kindOf(prefixUri[i], rootNs);
        }
    }

    private static int kindOf(String ns, String gpxNs) {
        boolean isGpx = ns.equals(gpxNs) || ns.equals(GpxParser.GPX11_NS) || ns.equals(GpxParser.GPX10_NS);
        boolean ext = isGpx || GpxParser.isExtensionNamespace(ns);
        return (isGpx ? NS_GPX : 0) | (ext ? NS_EXT : 0);
    }

    private int prefixKind(int s, int colon) throws Fallback {
        int k = prefixIndex(s, colon);
        if (k < 0) {
            throw fallback(); // unbound (or declared below the root)
        }
        return prefixKind[k];
    }

    private int prefixIndex(int s, int n) {
        int last = lastPrefix;
        if (last >= 0 && prefixLen[last] == n && sameBytes(prefixStart[last], s, n)) {
            return last;
        }
        for (int i = 0; i < prefixCount; i++) {
            if (prefixLen[i] == n) {
                int ps = prefixStart[i];
                int k = 0;
                while (k < n && b[ps + k] == b[s + k]) {
                    k++;
                }
                if (k == n) {
                    lastPrefix = i;
                    return i;
                }
            }
        }
        return -1;
    }

    /**
     * A reference at {@link #pos} ({@code &}): one of the five predefined entities or a character
     * reference to an XML character; anything else leaves the fast path.
     *
     * @return the code point
     */
    private int reference() throws Fallback {
        int p = pos + 1;
        int cp;
        if (b[p] == '#') {
            p++;
            int radix = 10;
            if (b[p] == 'x') {
                radix = 16;
                p++;
            }
            cp = 0;
            int digits = 0;
            while (b[p] != ';') {
                int d = Character.digit(b[p], radix);
                if (d < 0 || ++digits > 7) {
                    throw fallback();
                }
                cp = cp * radix + d;
                p++;
            }
            if (digits == 0 || !isXmlChar(cp)) {
                throw fallback();
            }
        } else if (startsWith(p, "lt;")) {
            cp = '<';
            p += 2;
        } else if (startsWith(p, "gt;")) {
            cp = '>';
            p += 2;
        } else if (startsWith(p, "amp;")) {
            cp = '&';
            p += 3;
        } else if (startsWith(p, "quot;")) {
            cp = '"';
            p += 4;
        } else if (startsWith(p, "apos;")) {
            cp = '\'';
            p += 4;
        } else {
            throw fallback();
        }
        pos = p + 1;
        return cp;
    }

    private static boolean isXmlChar(int cp) {
        return cp == 0x9
                || cp == 0xA
                || cp == 0xD
                || (cp >= 0x20 && cp <= 0xD7FF)
                || (cp >= 0xE000 && cp <= 0xFFFD)
                || (cp >= 0x10000 && cp <= 0x10FFFF);
    }

    /**
     * A multi-byte UTF-8 sequence at {@link #pos}: well-formed (shortest form, no surrogate, at
     * most U+10FFFF) and an XML character.
     *
     * @return the code point
     */
    private int utf8() throws Fallback {
        int c = b[pos] & 0xFF;
        int cp;
        if (c >= 0xC2 && c <= 0xDF) {
            cp = ((c & 0x1F) << 6) | cont(pos + 1);
            pos += 2;
        } else if (c >= 0xE0 && c <= 0xEF) {
            int c1 = b[pos + 1] & 0xFF;
            if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 > 0x9F)) {
                throw fallback();
            }
            cp = ((c & 0x0F) << 12) | (cont(pos + 1) << 6) | cont(pos + 2);
            pos += 3;
        } else if (c >= 0xF0 && c <= 0xF4) {
            int c1 = b[pos + 1] & 0xFF;
            if ((c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 > 0x8F)) {
                throw fallback();
            }
            cp = ((c & 0x07) << 18) | (cont(pos + 1) << 12) | (cont(pos + 2) << 6) | cont(pos + 3);
            pos += 4;
        } else {
            throw fallback();
        }
        if (!isXmlChar(cp)) {
            throw fallback();
        }
        return cp;
    }

    private int cont(int p) throws Fallback {
        int c = b[p] & 0xFF;
        if ((c & 0xC0) != 0x80) {
            throw fallback();
        }
        return c & 0x3F;
    }

    // ---------------------------------------------------------------- small helpers

    /** The value of the first attribute of the current tag with that local name, or {@code null}. */
    private String attribute(String localName) {
        for (int i = 0; i < attrCount; i++) {
            int ls = attrNameStart[i] + attrColon[i] + 1;
            int ln = attrNameLen[i] - attrColon[i] - 1;
            if (ln == localName.length() && startsWith(ls, localName)) {
                int s = attrValueStart[i];
                int n = attrValueLen[i];
                boolean ascii = true;
                for (int k = s; k < s + n; k++) {
                    if (b[k] < 0) {
                        ascii = false;
                        break;
                    }
                }
                return new String(b, s, n, ascii ? StandardCharsets.ISO_8859_1 : StandardCharsets.UTF_8);
            }
        }
        return null;
    }

    /** @return whether {@code b[x, x + n)} and {@code b[y, y + n)} are equal ({@code y + n <= end}) */
    private boolean sameBytes(int x, int y, int n) {
        // names are short: a plain loop (eight bytes at a time when it can) beats Arrays.equals' set-up
        final byte[] buf = b;
        int i = 0;
        for (; i + 8 <= n; i += 8) {
            if ((long) LONGS.get(buf, x + i) != (long) LONGS.get(buf, y + i)) {
                return false;
            }
        }
        for (; i < n; i++) {
            if (buf[x + i] != buf[y + i]) {
                return false;
            }
        }
        return true;
    }

    /** @return whether the current element's local name is {@code s} (ASCII) */
    private boolean local(String s) {
        return localLen == s.length() && startsWith(localStart, s);
    }

    private boolean startsWith(int at, String s) {
        int n = s.length();
        if (at + n > end) {
            return false;
        }
        for (int i = 0; i < n; i++) {
            if (b[at + i] != s.charAt(i)) {
                return false;
            }
        }
        return true;
    }

    private static boolean isWs(int c) {
        return c == ' ' || c == '\n' || c == '\r' || c == '\t';
    }

    /** @return whether at least one whitespace byte was skipped */
    private boolean skipWs() {
        int p = pos;
        while (p < end && isWs(b[p])) {
            p++;
        }
        boolean any = p > pos;
        pos = p;
        return any;
    }

    private void requireWs() throws Fallback {
        if (!skipWs()) {
            throw fallback();
        }
    }
}
