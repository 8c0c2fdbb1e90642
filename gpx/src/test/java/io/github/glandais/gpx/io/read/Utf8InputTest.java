package io.github.glandais.gpx.io.read;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.ReadLimits;
import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

class Utf8InputTest {

    private static BufferedInputStream stream(byte[] bytes) {
        return new BufferedInputStream(new ByteArrayInputStream(bytes));
    }

    @Test
    void recognisesUtf8Documents() throws IOException {
        assertTrue(Utf8Input.isUtf8(stream("<gpx/>".getBytes(StandardCharsets.UTF_8))));
        assertTrue(Utf8Input.isUtf8(stream("<?xml version=\"1.0\"?><gpx/>".getBytes(StandardCharsets.UTF_8))));
        assertTrue(Utf8Input.isUtf8(
                stream("<?xml version='1.0' encoding='utf-8'?><gpx/>".getBytes(StandardCharsets.UTF_8))));
        assertTrue(Utf8Input.isUtf8(stream(new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF, '<', 'g', '/', '>'})));
        assertFalse(Utf8Input.isUtf8(
                stream("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><gpx/>".getBytes(StandardCharsets.ISO_8859_1))));
        assertFalse(Utf8Input.isUtf8(stream("<?xml version=\"1.0\"?><gpx/>".getBytes(StandardCharsets.UTF_16))));
    }

    @Test
    void theStreamIsNotConsumed() throws IOException {
        BufferedInputStream in = stream("<gpx version=\"1.1\"/>".getBytes(StandardCharsets.UTF_8));
        Utf8Input.isUtf8(in);
        assertEquals('<', in.read());
    }

    @Test
    void invalidUtf8IsAParseErrorWithItsPlaceAndPrintsNothing() {
        byte[] doc =
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gpx version=\"1.1\"><metadata><name>\u00ff\u00fe</name>"
                        .getBytes(StandardCharsets.ISO_8859_1);
        PrintStream err = System.err;
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        System.setErr(new PrintStream(captured, true, StandardCharsets.UTF_8));
        GPXParseException e;
        try {
            e = assertThrows(
                    GPXParseException.class, () -> new GPXFileReader().read(new ByteArrayInputStream(doc), "bad.gpx"));
        } finally {
            System.setErr(err);
        }
        int at = new String(doc, StandardCharsets.ISO_8859_1).indexOf('\u00ff'); // the first Latin-1 byte
        assertTrue(e.getMessage().contains("invalid UTF-8 byte 0xFF at byte " + at), e.getMessage());
        assertTrue(e.getMessage().startsWith("bad.gpx: line "), e.getMessage());
        assertEquals("", captured.toString(StandardCharsets.UTF_8), "the JDK parser must not print on stderr");
    }

    @Test
    void latin1DeclaredDocumentsAreStillHonoured() throws IOException {
        byte[] doc = ("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><gpx version=\"1.1\" creator=\"x\""
                        + " xmlns=\"http://www.topografix.com/GPX/1/1\"><metadata><name>Col de l'\u00c9p\u00e9e</name>"
                        + "</metadata></gpx>")
                .getBytes(StandardCharsets.ISO_8859_1);
        GPX gpx = new GPXFileReader().read(new ByteArrayInputStream(doc), "latin1.gpx");
        assertEquals("Col de l'\u00c9p\u00e9e", gpx.getName());
    }

    @Test
    void everyInvalidSequenceIsCaughtAcrossReads() throws IOException {
        // a valid 3-byte character split across reads, then a lone continuation byte
        byte[] bytes = {'a', (byte) 0xE2, (byte) 0x82, (byte) 0xAC, 'b', (byte) 0x80};
        InputStream in = Utf8Input.validating(new ByteArrayInputStream(bytes), ReadLimits.defaults());
        assertEquals('a', in.read());
        byte[] buf = new byte[2];
        assertEquals(2, in.read(buf, 0, 2));
        assertEquals(0xAC, in.read());
        assertEquals('b', in.read());
        IOException e = assertThrows(IOException.class, in::read);
        assertTrue(e.getMessage().contains("0x80 at byte 5"), e.getMessage());
        InputStream cut =
                Utf8Input.validating(new ByteArrayInputStream(new byte[] {'a', (byte) 0xC3}), ReadLimits.defaults());
        assertThrows(IOException.class, () -> cut.readAllBytes());
    }
}
