package io.github.glandais.gpx.io.fit;

import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.LocalDateTime;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.time.format.DateTimeParseException;
import java.util.ArrayList;
import java.util.List;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamReader;

/**
 * A minimal reader of the expected (GPSBabel-written) GPX files: track points with lat, lon, ele
 * and time, and their segment. Test-only, so the FIT tests do not depend on the GPX reader.
 */
final class ExpectedGpx {

    record Pt(double lat, double lon, double ele, Instant time, int segment) {}

    private ExpectedGpx() {}

    /** ISO-8601 with an offset, or without one (then UTC, as GPSBabel writes some). */
    static Instant parseTime(String text) {
        try {
            return OffsetDateTime.parse(text).toInstant();
        } catch (DateTimeParseException e) {
            return LocalDateTime.parse(text).toInstant(ZoneOffset.UTC);
        }
    }

    static List<Pt> trackPoints(Path file) throws Exception {
        List<Pt> pts = new ArrayList<>();
        XMLInputFactory f = XMLInputFactory.newFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        try (InputStream in = Files.newInputStream(file)) {
            XMLStreamReader r = f.createXMLStreamReader(in);
            int segment = -1;
            double lat = 0;
            double lon = 0;
            double ele = Double.NaN;
            Instant time = null;
            boolean inPt = false;
            while (r.hasNext()) {
                int ev = r.next();
                if (ev == XMLStreamConstants.START_ELEMENT) {
                    String name = r.getLocalName();
                    if (name.equals("trkseg")) {
                        segment++;
                    } else if (name.equals("trkpt")) {
                        inPt = true;
                        lat = Double.parseDouble(r.getAttributeValue(null, "lat"));
                        lon = Double.parseDouble(r.getAttributeValue(null, "lon"));
                        ele = Double.NaN;
                        time = null;
                    } else if (inPt && name.equals("ele")) {
                        ele = Double.parseDouble(r.getElementText().trim());
                    } else if (inPt && name.equals("time")) {
                        time = parseTime(r.getElementText().trim());
                    }
                } else if (ev == XMLStreamConstants.END_ELEMENT
                        && r.getLocalName().equals("trkpt")) {
                    pts.add(new Pt(lat, lon, ele, time, segment));
                    inPt = false;
                }
            }
        }
        return pts;
    }
}
