package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.CharConversionException;
import java.io.FileInputStream;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.SequenceInputStream;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import javax.xml.stream.Location;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Reads GPX 1.0 and 1.1 documents into a {@link GPX}, streaming with the JDK's StAX parser.
 *
 * <pre>{@code
 * GPX gpx = new GPXFileReader().read(Path.of("ride.gpx"));
 * GPXPath track = gpx.getPaths().get(0);
 * double km = track.getTotalDistanceM() / 1000;
 *
 * GPXReadResult r = GPXFileReader.lenient().readDetailed(Path.of("broken.gpx"));
 * System.out.println(r.skippedPoints() + " points skipped: " + r.warnings());
 * }</pre>
 *
 * <p><b>What is read.</b> One {@link GPXPath} per {@code <trk>} ({@code TRACK}) and per {@code
 * <rte>} ({@code ROUTE}), in file order, named from {@code <name>}, with {@code <type>} as {@link
 * GPXPath#getActivityType()}; a track's {@code <trkseg>}s are concatenated and each point keeps the
 * index of its segment (0-based, the segment's position in the track). Empty tracks and routes are
 * kept as empty paths. Waypoints keep name, ele, time, desc and sym. The document's metadata —
 * name, desc, author name, links (href, text, type), time and keywords — comes from {@code
 * <metadata>} (GPX 1.1) or the root elements (GPX 1.0: {@code <url>}/{@code <urlname>} become a
 * link); the {@code creator} attribute is kept. Per point: {@code lat}, {@code lon}, {@code ele}, {@code time} (ISO-8601, offsets
 * normalised to UTC, fractional seconds kept, no zone = UTC), GPX 1.0 {@code <speed>}, and from
 * {@code <extensions>} (or, GPX 1.0 style, foreign elements directly in the point) at any depth:
 * heart rate {@code hr}/{@code heartrate}, cadence {@code cad}/{@code cadence}, temperature {@code
 * atemp}/{@code temp}/{@code Temperature}, power {@code power}/{@code PowerInWatts}, {@code speed}
 * (m/s). Extension elements are matched by local name whatever the prefix, when their namespace is
 * the document's, none, a Garmin {@code http://www.garmin.com/xmlschemas/…} namespace (TrackPoint
 * Extension v1/v2, GpxExtensions v3, PowerExtension v1, including the {@code …PowerExtensionv1.xsd}
 * URI some apps bind by mistake) or ClueTrust {@code gpxdata}; everything else is ignored. A missing
 * or empty {@code <ele>}/{@code <time>} stays {@code NaN} (never 0, never 1970). {@link
 * GPXPath#computeArrays()} is called on every path: a speed it fills from the times of a track that
 * had none is {@linkplain GPXPath#isDerived derived}, and {@code GPXFileWriter} leaves it out.
 *
 * <p><b>Glitches</b> (both modes). An elevation outside the plausible range of {@link
 * GpsSpikeFilter#isPlausibleElevation} (a {@code -9999} sentinel, {@code 1e300}) is read as missing,
 * with a warning. GPS spikes, positions at (0, 0), time glitches and position jumps ({@link
 * GpsSpikeFilter}) are reported in {@link GPXReadResult#warnings()} with their count, first point and
 * size, and kept as read: the pipeline and the analyses drop them, {@code convert} on request.
 *
 * <p><b>Security.</b> A document with a {@code <!DOCTYPE>} is refused, so no DTD is loaded and no
 * entity (external file or URL, or nested "billion laughs") is ever expanded. Element nesting is
 * limited ({@link ReadLimits#maxElementDepth()}). Declared encodings (and byte-order marks) are
 * honoured: the parser reads the bytes itself.
 *
 * <p><b>Strict mode</b> ({@code new GPXFileReader()}, the default) throws a {@link
 * GPXParseException} with the source name, line and column for: malformed XML (including truncated
 * input and unbound prefixes), a DOCTYPE, no root or a root other than {@code <gpx>}, a point
 * without {@code lat} or {@code lon}, a coordinate out of range or not a number, an {@code <ele>},
 * {@code <time>} or extension value that cannot be parsed, and an unknown element of the GPX
 * namespace outside {@code <extensions>} (a schema violation such as {@code <gpx><foo>}). It does
 * not require the {@code creator} or {@code version} attributes, which many real files omit.
 *
 * <p><b>Lenient mode</b> ({@link #lenient()}) never fails on a point: an unreadable {@code
 * <trkpt>}, {@code <rtept>} or {@code <wpt>} is left out and counted ({@link
 * GPXReadResult#skippedPoints()}), unknown GPX elements are skipped, and malformed XML after the
 * root started ends the read with what was complete so far ({@link GPXReadResult#truncated()});
 * a document whose only fault is an undeclared namespace prefix is re-read without namespace
 * processing (elements then matched by local name only). Input with no {@code <gpx>} root at all
 * (empty, binary, a DOCTYPE) still throws. A lenient read of a file opens it again for the second
 * pass; of a stream, it keeps the first {@value #REPLAY_BYTES} bytes for it (past them the second
 * pass is not tried and the result is the first pass's, truncated).
 *
 * <p><b>Limits</b> (both modes, {@link #withReadLimits}): the document is streamed, never held,
 * and counted as it is read: bytes, paths, points per path and per document, waypoints, element
 * depth, the text of an element, and, before the XML parser sees them, the bytes of every
 * comment, processing instruction, start tag and CDATA section (which the JDK parser would
 * otherwise buffer whole). Past a limit the read stops with a {@link LimitExceededException}
 * naming the source, the limit and the line and column, in lenient mode too.
 *
 * <p>Instances are immutable and thread-safe.
 */
public final class GPXFileReader {

    /** The deepest element nesting accepted by default ({@link ReadLimits#maxElementDepth()}). */
    public static final int MAX_ELEMENT_DEPTH = ReadLimits.DEFAULT_MAX_ELEMENT_DEPTH;

    private static final int BUFFER_SIZE = 1 << 16;

    /**
     * The bytes of an input stream a lenient read keeps to re-read it without namespace processing
     * (a file is simply opened again).
     */
    static final int REPLAY_BYTES = 8 << 20;

    /** Initialised only when the parser reports something (SLF4J itself may print when unconfigured). */
    private static final class Log {
        static final Logger LOG = LoggerFactory.getLogger(GPXFileReader.class);
    }

    private static final GpsSpikeFilter SPIKES = new GpsSpikeFilter();
    private static final PowerSpikeFilter POWER_SPIKES = new PowerSpikeFilter();

    /**
     * The system property that turns the {@linkplain #withFastPath fast path} off by default when
     * set to {@code false} ({@code -Dgpx2web.gpx.fastPath=false}).
     */
    public static final String FAST_PATH_PROPERTY = "gpx2web.gpx.fastPath";

    /** The largest document the fast path holds in memory (64 MiB, at most an eighth of the heap). */
    static final long FAST_PATH_MAX_BYTES =
            Math.min(64L << 20, Runtime.getRuntime().maxMemory() / 8);

    private final boolean lenient;
    private final ReadLimits limits;
    private final boolean fastPath;

    /** A strict reader with the default {@link ReadLimits}. */
    public GPXFileReader() {
        this(false, ReadLimits.defaults(), fastPathByDefault());
    }

    private GPXFileReader(boolean lenient, ReadLimits limits, boolean fastPath) {
        this.lenient = lenient;
        this.limits = Objects.requireNonNull(limits, "limits");
        this.fastPath = fastPath;
    }

    private static boolean fastPathByDefault() {
        return !"false"
                .equalsIgnoreCase(System.getProperty(FAST_PATH_PROPERTY, "true").strip());
    }

    /** @return a reader that skips unreadable points instead of failing (see the class comment) */
    public static GPXFileReader lenient() {
        return new GPXFileReader(true, ReadLimits.defaults(), fastPathByDefault());
    }

    /**
     * @param limits the bounds of one document (see {@link ReadLimits})
     * @return a reader like this one (strict or lenient, fast path or not) with those limits
     */
    public GPXFileReader withReadLimits(ReadLimits limits) {
        return new GPXFileReader(lenient, limits, fastPath);
    }

    /**
     * The fast path (on unless {@value #FAST_PATH_PROPERTY} is {@code false}): a document of at
     * most 64 MiB (and an eighth of the heap) is read whole into memory and scanned byte by byte
     * without an XML parser when it is plain UTF-8 GPX (no DOCTYPE, comment, processing instruction
     * or CDATA section, namespaces declared on the root, predefined entities and character
     * references only); the moment it is anything else, or anything the full parser would warn
     * about, fail on or refuse, the full StAX parser reads it from its start. Either way the
     * result, the warnings, the errors (line and column) and the limits are the full parser's:
     * turning it off changes only the speed.
     *
     * @param on whether to try the fast path first
     * @return a reader like this one with the fast path on or off
     */
    public GPXFileReader withFastPath(boolean on) {
        return new GPXFileReader(lenient, limits, on);
    }

    /** @return whether this reader tries the {@linkplain #withFastPath fast path} first */
    public boolean isFastPath() {
        return fastPath;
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
     * @param file a GPX file
     * @return the document
     * @throws GPXParseException if the file is not readable GPX (strict) or has no {@code <gpx>}
     *     root (lenient)
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the file cannot be read
     */
    public GPX read(Path file) throws IOException {
        return readDetailed(file).gpx();
    }

    /**
     * @param in GPX bytes, read to the end but not closed
     * @param sourceName the name used in error messages (a file name), may be {@code null}
     * @return the document
     * @throws GPXParseException if the input is not readable GPX (strict) or has no {@code <gpx>}
     *     root (lenient)
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the stream fails
     */
    public GPX read(InputStream in, String sourceName) throws IOException {
        return readDetailed(in, sourceName).gpx();
    }

    /**
     * @param file a GPX file
     * @return the document and what had to be left out
     * @throws GPXParseException as {@link #read(Path)}
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the file cannot be read
     */
    public GPXReadResult readDetailed(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        String name = file.toString();
        if (fastPath) {
            long size = Files.size(file);
            if (size <= FAST_PATH_MAX_BYTES && size <= limits.maxDocumentBytes()) {
                byte[] bytes = new byte[(int) size + 1];
                int n = readFully(file, bytes);
                if (n <= size) {
                    return readBytes(bytes, n, name);
                }
                // the file grew while it was read: the full parser streams it (and bounds it)
            }
        }
        try (InputStream in = new BufferedInputStream(Files.newInputStream(file), BUFFER_SIZE)) {
            if (!lenient) {
                return readStrict(in, name);
            }
            return readLenient(in, name, () -> new BufferedInputStream(Files.newInputStream(file), BUFFER_SIZE));
        }
    }

    /**
     * @param in GPX bytes, read to the end but not closed
     * @param sourceName the name used in error messages, may be {@code null}
     * @return the document and what had to be left out
     * @throws GPXParseException as {@link #read(InputStream, String)}
     * @throws LimitExceededException when the document passes one of the {@link ReadLimits}
     * @throws IOException if the stream fails
     */
    public GPXReadResult readDetailed(InputStream in, String sourceName) throws IOException {
        Objects.requireNonNull(in, "in");
        if (fastPath) {
            long max = Math.min(FAST_PATH_MAX_BYTES, limits.maxDocumentBytes());
            byte[] head = new byte[(int) Math.min(max + 1, Math.max(in.available(), 0) + 1L + BUFFER_SIZE)];
            int n = 0;
            while (true) {
                n = readChunks(in, head, n);
                if (n < head.length) {
                    return readBytes(head, n, sourceName); // the whole stream, within the bound
                }
                if (head.length > max) {
                    break;
                }
                head = Arrays.copyOf(head, (int) Math.min(max + 1, (long) head.length * 2));
            }
            // longer than the fast path holds: the full parser streams what was read, then the rest
            in = new SequenceInputStream(new ByteArrayInputStream(head, 0, n), in);
        }
        if (!lenient) {
            return readStrict(in, sourceName);
        }
        Replay replay = new Replay(in, REPLAY_BYTES);
        return readLenient(new BufferedInputStream(replay, BUFFER_SIZE), sourceName, replay::again);
    }

    /** The chunk of one {@code read} call: large enough to keep the calls few, small enough to stay in cache. */
    private static final int READ_CHUNK = 1 << 17;

    /**
     * Reads a file into {@code into} straight from a {@link FileInputStream}, in chunks of {@value
     * #READ_CHUNK} bytes: one copy from the page cache into the array, with a native buffer that
     * stays in the processor's cache (a single read of the whole file, as {@link
     * Files#readAllBytes} does, goes through a native buffer the size of the file: twice the
     * memory traffic; measured 2.4 against 4.6 ms of CPU for the 10.8 MB BWR file). A file of
     * another file system (a zip, an in-memory one) is read through {@link Files#newInputStream}.
     *
     * @return the number of bytes read: the file's length, or {@code into.length} when it is longer
     */
    private static int readFully(Path file, byte[] into) throws IOException {
        boolean local = file.getFileSystem() == FileSystems.getDefault();
        try (InputStream in = local ? new FileInputStream(file.toFile()) : Files.newInputStream(file)) {
            return readChunks(in, into, 0);
        }
    }

    /** Reads from {@code in} into {@code into[from..]} in chunks until it is full or the stream ends. */
    private static int readChunks(InputStream in, byte[] into, int from) throws IOException {
        int n = from;
        while (n < into.length) {
            int r = in.read(into, n, Math.min(READ_CHUNK, into.length - n));
            if (r < 0) {
                break;
            }
            n += r;
        }
        return n;
    }

    /** The fast path on a whole document, then, when it cannot, the full parser on the same bytes. */
    private GPXReadResult readBytes(byte[] bytes, int len, String source) throws IOException {
        GPX gpx = FastGpxScanner.scan(bytes, len, limits);
        if (gpx != null) {
            List<String> warnings = new ArrayList<>();
            qualityWarnings(gpx.getPaths(), warnings);
            return new GPXReadResult(gpx, 0, false, warnings);
        }
        InputStream in = new ByteArrayInputStream(bytes, 0, len);
        if (!lenient) {
            return readStrict(in, source);
        }
        return readLenient(in, source, () -> new ByteArrayInputStream(bytes, 0, len));
    }

    private GPXReadResult readStrict(InputStream in, String source) throws IOException {
        GpxParser parser = parse(in, source, true);
        try {
            parser.parse();
        } catch (XMLStreamException e) {
            throw toParseException(e, source);
        }
        return finish(parser, false);
    }

    /** Opens the input again for a second pass, or returns {@code null} when it cannot. */
    @FunctionalInterface
    private interface Reopen {
        InputStream open() throws IOException;
    }

    private GPXReadResult readLenient(InputStream in, String source, Reopen reopen) throws IOException {
        GpxParser parser = parse(in, source, true);
        XMLStreamException failure;
        try {
            parser.parse();
            return finish(parser, false);
        } catch (XMLStreamException e) {
            failure = e;
        }
        IOException first = toParseException(failure, source);
        if (!parser.rootStarted || !(first instanceof GPXParseException)) {
            throw first;
        }
        // an undeclared prefix is fatal to a namespace-aware parser: try again without namespaces
        InputStream again = reopen.open();
        if (again != null) {
            try (InputStream second = again) {
                GpxParser plain = parse(second, source, false);
                plain.parse();
                plain.warn(first.getMessage() + " (document re-read without namespace processing)");
                return finish(plain, false);
            } catch (XMLStreamException | GPXParseException e) {
                // the XML itself is broken: keep what the first pass completed
            }
        }
        parser.warn(first.getMessage() + " (reading stopped here)");
        return finish(parser, true);
    }

    /**
     * A stream that keeps the first bytes read from its source, so that a second pass can read them
     * again followed by the rest of the source: a lenient read never holds more than {@code max}
     * bytes of a stream.
     */
    private static final class Replay extends FilterInputStream {
        private final int max;
        private byte[] buf = new byte[0];
        private int keptLen;
        private boolean overflow;

        Replay(InputStream in, int max) {
            super(in);
            this.max = max;
        }

        @Override
        public int read() throws IOException {
            int b = in.read();
            if (b >= 0) {
                keep(new byte[] {(byte) b}, 0, 1);
            }
            return b;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = in.read(b, off, len);
            if (n > 0) {
                keep(b, off, n);
            }
            return n;
        }

        private void keep(byte[] b, int off, int n) {
            if (overflow) {
                return;
            }
            if (keptLen + n > max) {
                overflow = true;
                buf = null; // the replay is impossible: free what was kept
                return;
            }
            if (keptLen + n > buf.length) {
                buf = Arrays.copyOf(buf, Math.min(max, Math.max(keptLen + n, Math.max(4096, buf.length * 2))));
            }
            System.arraycopy(b, off, buf, keptLen, n);
            keptLen += n;
        }

        /** @return the bytes read so far then the rest of the source, or {@code null} past the bound */
        InputStream again() {
            if (overflow) {
                return null;
            }
            byte[] head = buf;
            int len = keptLen;
            buf = null;
            overflow = true; // once
            return new BufferedInputStream(
                    new SequenceInputStream(new ByteArrayInputStream(head, 0, len), new FilterInputStream(in) {
                        @Override
                        public void close() {
                            // the caller's stream stays open
                        }
                    }),
                    BUFFER_SIZE);
        }

        @Override
        public boolean markSupported() {
            return false;
        }
    }

    private GpxParser parse(InputStream in, String source, boolean namespaceAware) throws IOException {
        return new GpxParser(open(in, source, namespaceAware, limits), source, lenient, namespaceAware, limits);
    }

    /**
     * The one way both XML readers (GPX and {@link TcxFileReader TCX}) open a document: the encoding
     * detected from the bytes, UTF-8 validated, every construct bounded by {@link MarkupGuard}, a
     * DOCTYPE refused, through {@link #factory}.
     *
     * @param in the document's bytes
     * @param source the name used in error messages, may be {@code null}
     * @param namespaceAware whether the parser processes namespaces
     * @param limits the bounds of the document
     * @return a parser positioned before the root element
     * @throws GPXParseException when the prolog is malformed or holds a DOCTYPE
     * @throws LimitExceededException when the prolog passes one of the limits
     * @throws IOException when the stream fails
     */
    static XMLStreamReader open(InputStream in, String source, boolean namespaceAware, ReadLimits limits)
            throws IOException {
        XMLInputFactory factory = factory(namespaceAware, limits);
        InputStream marked = in.markSupported() ? in : new BufferedInputStream(in, BUFFER_SIZE);
        try {
            // the parser never decodes a byte it could complain about on stderr (see Utf8Input)
            Charset charset = Utf8Input.detect(marked);
            return charset.equals(StandardCharsets.UTF_8)
                    ? factory.createXMLStreamReader(Utf8Input.validating(marked, limits))
                    : factory.createXMLStreamReader(
                            MarkupGuard.guard(new InputStreamReader(marked, Utf8Input.strictDecoder(charset)), limits));
        } catch (MarkupGuard.DoctypeRefused e) {
            throw new GPXParseException(source, e.line, e.column, MarkupGuard.MESSAGE, e);
        } catch (MarkupGuard.LimitRefused e) {
            throw e.toException(source);
        } catch (Utf8Input.MalformedUtf8Exception e) {
            // Aalto reads its first buffer when it is created
            throw new GPXParseException(
                    source, e.atLine > 0 ? e.atLine : 1, e.atLine > 0 ? e.atColumn : 1, reason(e.getMessage()), e);
        } catch (XMLStreamException e) {
            // the parser reads the prolog when it is created: a failure there is at the start
            throw toParseException(e, source, 1, 1);
        }
    }

    private static GPXReadResult finish(GpxParser parser, boolean truncated) {
        List<String> warnings = new ArrayList<>(parser.warnings);
        qualityWarnings(parser.gpx.getPaths(), warnings);
        return new GPXReadResult(parser.gpx, parser.skippedPoints, truncated, warnings);
    }

    /**
     * What both XML readers do with the paths they read: elevations out of physical bounds cleared,
     * arrays computed, GPS and power spikes reported (at most {@link GPXReadResult#MAX_WARNINGS}
     * warnings in all).
     *
     * @param paths the paths read, trimmed and computed in place
     * @param warnings where the findings are added
     */
    static void qualityWarnings(List<GPXPath> paths, List<String> warnings) {
        for (int k = 0; k < paths.size(); k++) {
            GPXPath path = paths.get(k);
            path.trimToSize();
            SpikeReport.Finding ele = GpsSpikeFilter.clearImplausibleElevations(path);
            path.computeArrays();
            for (String w : GpsSpikeFilter.readerWarnings(k, ele, SPIKES.detect(path))) {
                if (warnings.size() < GPXReadResult.MAX_WARNINGS) {
                    warnings.add(w);
                }
            }
            for (String w : POWER_SPIKES.detect(path).describe()) {
                if (warnings.size() < GPXReadResult.MAX_WARNINGS) {
                    warnings.add(GpsSpikeFilter.label(k, path.getName()) + w);
                }
            }
        }
    }

    /**
     * The StAX factory of both XML readers (GPX and TCX): Aalto when present, else the JDK's parser
     * (see {@link XmlParsers}), DTDs and external entities refused, the parser's reports sent to
     * SLF4J.
     */
    static XMLInputFactory factory(boolean namespaceAware, ReadLimits limits) {
        return XmlParsers.factory(namespaceAware, limits);
    }

    static IOException toParseException(XMLStreamException e, String source) {
        return toParseException(e, source, -1, -1);
    }

    private static IOException toParseException(
            XMLStreamException e, String source, int defaultLine, int defaultColumn) {
        Throwable nested = e.getNestedException() != null ? e.getNestedException() : e.getCause();
        if (nested instanceof MarkupGuard.LimitRefused l) {
            throw l.toException(source);
        }
        if (nested instanceof LimitExceededException l) {
            throw l;
        }
        if (nested instanceof IOException
                && !(nested instanceof CharConversionException)
                && !(nested instanceof CharacterCodingException)
                && !(nested instanceof Utf8Input.MalformedUtf8Exception)) {
            // a failing stream, not bad content
            return (IOException) nested;
        }
        if (nested instanceof MarkupGuard.DoctypeRefused d) {
            return new GPXParseException(source, d.line, d.column, MarkupGuard.MESSAGE, e);
        }
        Location loc = e.getLocation();
        String message = e.getMessage() == null ? e.toString() : e.getMessage();
        if (nested instanceof Utf8Input.MalformedUtf8Exception m) {
            if (m.atLine > 0) {
                // where the invalid byte is, not where the parser was in its buffer
                return new GPXParseException(source, m.atLine, m.atColumn, reason(m.getMessage()), e);
            }
            message = nested.getMessage();
        } else if (nested instanceof CharacterCodingException) {
            message = "a byte sequence invalid in the document's encoding (" + nested + ")";
        }
        int marker = message.indexOf("Message: ");
        if (marker >= 0) {
            message = message.substring(marker + "Message: ".length());
        }
        // Aalto and Woodstox append the position, which the error carries already
        int at = message.indexOf("\n at [row,col");
        if (at >= 0) {
            message = message.substring(0, at);
        }
        message = explainNamespaceError(message.strip());
        return new GPXParseException(
                source,
                loc == null || loc.getLineNumber() < 0 ? defaultLine : loc.getLineNumber(),
                loc == null || loc.getColumnNumber() < 0 ? defaultColumn : loc.getColumnNumber(),
                reason(message),
                e);
    }

    /** A DOCTYPE refused before the parser read it is not malformed XML: say only that. */
    private static String reason(String message) {
        return MarkupGuard.MESSAGE.equals(message) ? message : "malformed XML: " + message;
    }

    /** The JDK reports namespace errors as bare message keys ("…#ElementPrefixUnbound?p&p:e"). */
    private static String explainNamespaceError(String message) {
        // Aalto: "Unbound namespace prefix 'p' (for element name 'p:e')", worded as the JDK's below
        String aalto = "Unbound namespace prefix '";
        if (message.startsWith(aalto)) {
            int q = message.indexOf('\'', aalto.length());
            String element = " (for element name '";
            int e = message.indexOf(element);
            if (q > 0 && e > q && message.endsWith("')")) {
                return "the prefix \"" + message.substring(aalto.length(), q) + "\" of element <"
                        + message.substring(e + element.length(), message.length() - 2)
                        + "> is not bound to a namespace";
            }
        }
        String marker = "REC-xml-names-19990114#";
        int k = message.indexOf(marker);
        if (k < 0) {
            return message;
        }
        String rest = message.substring(k + marker.length());
        int q = rest.indexOf('?');
        String key = q < 0 ? rest : rest.substring(0, q);
        String[] args = q < 0 ? new String[0] : rest.substring(q + 1).split("&");
        if ("ElementPrefixUnbound".equals(key) && args.length == 2) {
            return "the prefix \"" + args[0] + "\" of element <" + args[1] + "> is not bound to a namespace";
        }
        return "namespace error " + key + (args.length == 0 ? "" : " " + String.join(", ", args));
    }
}
