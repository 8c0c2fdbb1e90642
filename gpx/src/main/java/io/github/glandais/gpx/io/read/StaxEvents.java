package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.LimitExceededException;
import java.util.Locale;
import javax.xml.stream.Location;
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
        Location loc = r.getLocation();
        int line = loc == null ? -1 : loc.getLineNumber();
        int column = loc == null ? -1 : loc.getColumnNumber();
        return new GPXParseException(source, line, column, reason, null);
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
        Location loc = r.getLocation();
        String where = loc == null
                ? null
                : String.format(Locale.ROOT, "line %d, column %d", loc.getLineNumber(), loc.getColumnNumber());
        return LimitExceededException.ofRead(source, unit, count, false, max, "ReadLimits." + name, where);
    }

    /** @param s a text @return at most 40 characters of it */
    static String abbreviate(String s) {
        return s.length() <= 40 ? s : s.substring(0, 37) + "...";
    }
}
