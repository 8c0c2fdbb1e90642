package io.github.glandais.gpx.testsupport;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * A minimal GPX reader for tests that must not depend on the real reader: tracks (segments kept as
 * segment indexes) and routes with lat, lon, ele and time. No extensions.
 */
public final class SimpleGpx {

    private SimpleGpx() {}

    /** @return the tracks and routes of the file, in order, with their derived columns computed */
    public static List<GPXPath> read(Path file) {
        XMLInputFactory f = XMLInputFactory.newFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        List<GPXPath> paths = new ArrayList<>();
        try (InputStream in = Files.newInputStream(file)) {
            XMLStreamReader r = f.createXMLStreamReader(in);
            GPXPath current = null;
            int segment = -1;
            int point = -1;
            String text = null;
            while (r.hasNext()) {
                int ev = r.next();
                if (ev == XMLStreamReader.START_ELEMENT) {
                    String name = r.getLocalName();
                    text = null;
                    if (name.equals("trk") || name.equals("rte")) {
                        current = new GPXPath(null, name.equals("trk") ? PathType.TRACK : PathType.ROUTE);
                        segment = -1;
                    } else if (name.equals("trkseg")) {
                        segment++;
                    } else if ((name.equals("trkpt") || name.equals("rtept")) && current != null) {
                        point = current.addPoint(Double.parseDouble(r.getAttributeValue(null, "lat")),
                                Double.parseDouble(r.getAttributeValue(null, "lon")));
                        current.setSegment(point, Math.max(segment, 0));
                    }
                } else if (ev == XMLStreamReader.CHARACTERS || ev == XMLStreamReader.CDATA) {
                    text = text == null ? r.getText() : text + r.getText();
                } else if (ev == XMLStreamReader.END_ELEMENT) {
                    String name = r.getLocalName();
                    if (current != null && point >= 0 && text != null && !text.isBlank()) {
                        if (name.equals("ele")) {
                            current.set(PropertyKeys.ele, point, Double.parseDouble(text.trim()));
                        } else if (name.equals("time")) {
                            Instant t = Instant.parse(text.trim());
                            current.set(PropertyKeys.time, point, GPXPath.toEpochSeconds(t));
                        }
                    }
                    if (name.equals("name") && current != null && point < 0 && text != null) {
                        current.setName(text.trim());
                    }
                    if (name.equals("trkpt") || name.equals("rtept")) {
                        point = -1;
                    } else if ((name.equals("trk") || name.equals("rte")) && current != null) {
                        current.computeArrays();
                        paths.add(current);
                        current = null;
                    }
                    text = null;
                }
            }
            r.close();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (XMLStreamException e) {
            throw new IllegalStateException(file + ": " + e.getMessage(), e);
        }
        return paths;
    }
}
