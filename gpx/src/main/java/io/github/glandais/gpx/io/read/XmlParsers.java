package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.ReadLimits;
import java.util.Locale;
import javax.xml.XMLConstants;
import javax.xml.stream.Location;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.codehaus.stax2.XMLStreamReader2;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The StAX parser under the full GPX and TCX parsers: Aalto ({@code com.fasterxml:aalto-xml}) when
 * it is on the class or module path, else the JDK's own parser, which an embedder who excludes the
 * dependency gets with the same results (the reader tests and a corpus test run with both).
 *
 * <p>Both parsers only ever see what {@link GPXFileReader#open} hands them: UTF-8 bytes validated by
 * {@link Utf8Input}, or characters decoded by the JDK (every other declared encoding), behind
 * {@link MarkupGuard} (DOCTYPE refused, comment, processing instruction, tag, CDATA section and text
 * bounded before the parser buffers them). The element depth and text caps are the parsers' own
 * ({@link GpxParser}, {@link TcxParser}), so no limit depends on the StAX implementation.
 *
 * <p>A document read without namespace processing (the lenient reader's second pass over an unbound
 * prefix) always uses the JDK's parser: Aalto is namespace-aware only.
 *
 * <p>The system property {@value #PROPERTY} chooses for tests and benchmarks: {@code aalto} (the
 * default), {@code jdk}, or {@code woodstox} (Woodstox 7, when on the class path: only for the
 * comparison of {@code docs/benchmarks.md}).
 */
final class XmlParsers {

    private static final Logger LOG = LoggerFactory.getLogger(XmlParsers.class);

    /** The system property that forces a parser: {@code aalto}, {@code jdk} or {@code woodstox}. */
    static final String PROPERTY = "gpx2web.xml.parser";

    /** The StAX implementations the reader knows. */
    enum Kind {
        /** Aalto 1.3 (the default when present). */
        AALTO,
        /** The JDK's parser (always present). */
        JDK,
        /** Woodstox 7 (only when asked for, for comparisons). */
        WOODSTOX
    }

    private static final String AALTO_FACTORY = "com.fasterxml.aalto.stax.InputFactoryImpl";
    private static final String WOODSTOX_FACTORY = "com.ctc.wstx.stax.WstxInputFactory";

    /** The parser used for namespace-aware reads when no property forces one. */
    private static final Kind DEFAULT = present(AALTO_FACTORY) ? Kind.AALTO : Kind.JDK;

    /** The parser this thread's reads use, set by {@link #using} (tests), else {@code null}. */
    private static final ThreadLocal<Kind> FORCED = new ThreadLocal<>();

    private XmlParsers() {}

    /** A read (or any work) that may fail. */
    @FunctionalInterface
    interface Work<T> {
        T run() throws Exception;
    }

    /**
     * Runs {@code work} with every read of this thread on the given parser (for the tests that
     * compare the parsers on the same inputs).
     *
     * @param kind the parser
     * @param work what to run
     * @param <T> its result
     * @return what it returns
     * @throws Exception what it throws
     */
    static <T> T using(Kind kind, Work<T> work) throws Exception {
        Kind before = FORCED.get();
        FORCED.set(kind);
        try {
            return work.run();
        } finally {
            FORCED.set(before);
        }
    }

    private static boolean present(String className) {
        try {
            Class.forName(className, false, XmlParsers.class.getClassLoader());
            return true;
        } catch (ClassNotFoundException | LinkageError e) {
            return false;
        }
    }

    /** @return the parser of namespace-aware reads: {@value #PROPERTY}, else Aalto when present */
    static Kind kind() {
        Kind local = FORCED.get();
        if (local != null) {
            return local;
        }
        String forced = System.getProperty(PROPERTY);
        if (forced == null || forced.isBlank()) {
            return DEFAULT;
        }
        Kind k;
        try {
            k = Kind.valueOf(forced.strip().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalStateException(PROPERTY + " must be aalto, jdk or woodstox, was " + forced, e);
        }
        if (k == Kind.AALTO && !present(AALTO_FACTORY) || k == Kind.WOODSTOX && !present(WOODSTOX_FACTORY)) {
            throw new IllegalStateException(PROPERTY + "=" + forced + " but the parser is not on the class path");
        }
        return k;
    }

    /**
     * The StAX factory of both XML readers: DTDs and external entities refused, entities other than
     * the predefined ones and character references an error, the parser's reports sent to SLF4J.
     *
     * @param namespaceAware whether the parser processes namespaces (if not: the JDK's parser)
     * @param limits the bounds of the document
     * @return a new factory
     */
    static XMLInputFactory factory(boolean namespaceAware, ReadLimits limits) {
        Kind k = namespaceAware ? kind() : Kind.JDK;
        XMLInputFactory f =
                switch (k) {
                    case AALTO -> instantiate(AALTO_FACTORY);
                    case WOODSTOX -> instantiate(WOODSTOX_FACTORY);
                    case JDK -> XMLInputFactory.newDefaultFactory();
                };
        f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, namespaceAware);
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        f.setProperty(XMLInputFactory.IS_COALESCING, false);
        if (k == Kind.JDK) {
            f.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            f.setProperty("http://www.oracle.com/xml/jaxp/properties/maxElementDepth", limits.maxElementDepth() + 2);
        } else if (k == Kind.WOODSTOX) {
            // our own caps (ReadLimits) apply first; Woodstox's must not refuse earlier
            f.setProperty("com.ctc.wstx.maxElementDepth", limits.maxElementDepth() + 2);
            f.setProperty("com.ctc.wstx.maxAttributeSize", Integer.MAX_VALUE);
        }
        // the parser's own warnings and recoverable errors go to SLF4J, never to stderr
        f.setXMLReporter((message, errorType, info, location) -> LOG.debug(
                "XML {} at line {}, column {}: {}",
                errorType,
                location == null ? -1 : location.getLineNumber(),
                location == null ? -1 : location.getColumnNumber(),
                message));
        f.setXMLResolver((publicId, systemId, baseUri, namespace) -> {
            throw new XMLStreamException("external entity refused: " + systemId);
        });
        return f;
    }

    private static XMLInputFactory instantiate(String className) {
        try {
            return (XMLInputFactory) Class.forName(className, true, XmlParsers.class.getClassLoader())
                    .getDeclaredConstructor()
                    .newInstance();
        } catch (ReflectiveOperationException | LinkageError e) {
            throw new IllegalStateException("cannot create the XML parser " + className, e);
        }
    }

    /**
     * Where the reader stands, in the JDK parser's convention whatever the parser: the position just
     * after the current event (after a start tag's {@code >}), 1-based line and column. The JDK's
     * {@code getLocation()} gives that; Aalto's and Woodstox's give the event's start, their end is
     * the Stax2 {@code getLocationInfo().getEndLocation()}.
     *
     * @param r the reader
     * @return the line (-1 when unknown) and column (-1 when unknown), as {@code {line, column}}
     */
    static int[] position(XMLStreamReader r) {
        Location loc = Stax2.present && Stax2.is(r) ? Stax2.end(r) : r.getLocation();
        return loc == null ? new int[] {-1, -1} : new int[] {loc.getLineNumber(), loc.getColumnNumber()};
    }

    /** The Stax2 API, referenced only when it is on the class path (it comes with Aalto). */
    private static final class Stax2 {
        static final boolean present = present("org.codehaus.stax2.XMLStreamReader2");

        static boolean is(XMLStreamReader r) {
            return r instanceof XMLStreamReader2;
        }

        static Location end(XMLStreamReader r) {
            try {
                return ((XMLStreamReader2) r).getLocationInfo().getEndLocation();
            } catch (XMLStreamException e) {
                return r.getLocation(); // the end is not known (a broken text): the start
            }
        }
    }
}
