package io.github.glandais.gpx.testsupport;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URL;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.xml.XMLConstants;
import javax.xml.transform.Source;
import javax.xml.transform.stream.StreamSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import javax.xml.validation.Validator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;

/**
 * Validates GPX 1.1 documents against {@code xsd/gpx11.xsd} of the corpus together with Garmin's
 * TrackPointExtension v1 and v2 and GpxExtensions v3 schemas (corpus) and a PowerExtension v1
 * schema written for these tests (test resource). Because the schemas of the extension namespaces
 * are loaded in the same {@link Schema}, the GPX schema's {@code processContents="lax"} makes the
 * validator check extension content for real; elements of other namespaces are still skipped.
 *
 * <p>No network: the schemas come from local files, and a {@link Schema} built from sources ignores
 * the documents' {@code xsi:schemaLocation} hints.
 */
public final class GpxSchemas {

    private static volatile Schema schema;

    private GpxSchemas() {}

    /** @return the combined schema; skips the calling test when the corpus XSDs are absent */
    public static Schema gpx11WithGarminExtensions() {
        Schema s = schema;
        if (s == null) {
            synchronized (GpxSchemas.class) {
                s = schema;
                if (s == null) {
                    s = build();
                    schema = s;
                }
            }
        }
        return s;
    }

    private static Schema build() {
        Path xsd = TestData.file("xsd/gpx11.xsd").getParent();
        List<Source> sources = new ArrayList<>();
        for (String name :
                List.of("gpx11.xsd", "TrackPointExtensionv1.xsd", "TrackPointExtensionv2.xsd", "GpxExtensionsv3.xsd")) {
            Path p = xsd.resolve(name);
            sources.add(new StreamSource(p.toFile()));
        }
        URL power = GpxSchemas.class.getResource("PowerExtensionv1.xsd");
        if (power == null) {
            throw new IllegalStateException("test resource PowerExtensionv1.xsd missing");
        }
        sources.add(new StreamSource(power.toExternalForm()));
        try {
            SchemaFactory f = SchemaFactory.newInstance(XMLConstants.W3C_XML_SCHEMA_NS_URI);
            f.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            f.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "file,jar");
            return f.newSchema(sources.toArray(new Source[0]));
        } catch (SAXException e) {
            throw new IllegalStateException("cannot load the GPX schemas", e);
        }
    }

    /**
     * @param gpx a document
     * @return {@code null} when valid, else the first error with its line and column
     */
    public static String validationError(byte[] gpx) {
        Validator v = gpx11WithGarminExtensions().newValidator();
        try {
            v.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            v.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            v.validate(new StreamSource(new ByteArrayInputStream(gpx)));
            return null;
        } catch (SAXParseException e) {
            return "line " + e.getLineNumber() + ", column " + e.getColumnNumber() + ": " + e.getMessage();
        } catch (SAXException e) {
            return e.getMessage();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
