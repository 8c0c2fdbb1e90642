package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.ReadLimits;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * The event cursor of the GPX and TCX parsers: every event goes through {@link #next()}, which keeps
 * the element depth (so that an unreadable point can be skipped to its end tag in lenient mode),
 * refuses nesting deeper than {@link ReadLimits#maxElementDepth()}, and, on a parser other than the
 * JDK's, refuses the names the JDK's parser refuses ({@link StaxEvents#checkNameLengths}). One per
 * read; not thread-safe.
 */
final class StaxCursor {

    private final XMLStreamReader r;
    private final String source;
    private final int maxDepth;
    /** Whether the parser is not the JDK's: names are then bounded as the JDK's parser bounds them. */
    private final boolean checkNames;

    private int depth;

    /**
     * @param r the reader, before its first event
     * @param source the document's name, for errors
     * @param limits the bounds of the document
     */
    StaxCursor(XMLStreamReader r, String source, ReadLimits limits) {
        this.r = r;
        this.source = source;
        this.maxDepth = limits.maxElementDepth();
        this.checkNames = XmlParsers.checksNames(r);
    }

    /** @return the number of elements open at the current event (a start element counts itself) */
    int depth() {
        return depth;
    }

    /**
     * @return the next event's type
     * @throws XMLStreamException if the document is malformed or a name is too long
     * @throws LimitExceededException if elements nest deeper than the limit
     */
    int next() throws XMLStreamException {
        int e;
        try {
            e = r.next();
        } catch (RuntimeException ex) {
            throw StaxEvents.unchecked(ex);
        }
        if (e == XMLStreamConstants.START_ELEMENT) {
            if (++depth > maxDepth) {
                throw StaxEvents.limit(r, source, "levels of element nesting", depth, maxDepth, "maxElementDepth");
            }
            if (checkNames) {
                StaxEvents.checkNameLengths(r);
            }
        } else if (e == XMLStreamConstants.END_ELEMENT) {
            depth--;
        } else if (e == XMLStreamConstants.PROCESSING_INSTRUCTION && checkNames) {
            StaxEvents.checkNameLengths(r);
        }
        return e;
    }

    /**
     * @return the next start or end element's type (text, comments and instructions passed)
     * @throws XMLStreamException if the document is malformed
     * @throws GPXParseException if the document ends first
     */
    int nextTag() throws XMLStreamException, GPXParseException {
        while (true) {
            int e = next();
            if (e == XMLStreamConstants.START_ELEMENT || e == XMLStreamConstants.END_ELEMENT) {
                return e;
            }
            if (e == XMLStreamConstants.END_DOCUMENT) {
                throw StaxEvents.error(r, source, "unexpected end of document");
            }
        }
    }
}
