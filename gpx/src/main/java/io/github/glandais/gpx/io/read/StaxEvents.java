package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.LimitExceededException;
import java.util.Locale;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/** What the GPX and TCX parsers say about the StAX event they stand on. Stateless. */
final class StaxEvents {

    private StaxEvents() {}

    /**
     * @param r the reader, on a start element
     * @param name an attribute's local name
     * @return its value, {@code null} when absent
     */
    static String attribute(XMLStreamReader r, String name) {
        int n = r.getAttributeCount();
        for (int i = 0; i < n; i++) {
            if (name.equals(r.getAttributeLocalName(i))) {
                return r.getAttributeValue(i);
            }
        }
        return null;
    }

    /**
     * @param r the reader
     * @param source the document's name
     * @param reason what is wrong
     * @return the error at the reader's line and column
     */
    static GPXParseException error(XMLStreamReader r, String source, String reason) {
        int[] at = XmlParsers.position(r);
        return new GPXParseException(source, at[0], at[1], reason, null);
    }

    /**
     * A read limit passed at the current event (counts of the document: exact, not "at least").
     *
     * @param r the reader
     * @param source the document's name
     * @param unit what was counted
     * @param count how many
     * @param max the limit
     * @param name the limit's name in {@code ReadLimits}
     * @return the refusal, at the reader's line and column
     */
    static LimitExceededException limit(
            XMLStreamReader r, String source, String unit, long count, long max, String name) {
        int[] at = XmlParsers.position(r);
        String where = String.format(Locale.ROOT, "line %d, column %d", at[0], at[1]);
        return LimitExceededException.ofRead(source, unit, count, false, max, "ReadLimits." + name, where);
    }

    /**
     * A runtime exception out of the StAX parser, as the checked one the readers handle: Aalto
     * reports errors it finds while decoding a text lazily (in {@code getText}, not in {@code next})
     * as an unchecked exception around the {@link XMLStreamException}; anything else a parser is
     * not supposed to throw becomes a parser failure, never a crash.
     *
     * @param e what the parser threw
     * @return the exception to throw
     */
    static XMLStreamException unchecked(RuntimeException e) {
        if (e.getCause() instanceof XMLStreamException x) {
            return x;
        }
        return new XMLStreamException("XML parser failure: " + e, e);
    }

    /** @param s a text @return at most 40 characters of it */
    static String abbreviate(String s) {
        return s.length() <= 40 ? s : s.substring(0, 37) + "...";
    }
}
