package io.github.glandais.gpx.io.write;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;

/**
 * A minimal buffered UTF-8 XML writer: raw ASCII markup, escaped text and attribute values (real
 * UTF-8, no numeric character references), plain decimals and ISO-8601 times. Characters that XML
 * 1.0 forbids (controls other than tab/LF/CR, unpaired surrogates, U+FFFE/U+FFFF) are written as
 * U+FFFD so the output is always well-formed. Not thread-safe; does not close the stream.
 */
final class XmlOutput {

    private static final int BUFFER_SIZE = 1 << 16;
    private static final byte[] AMP = ascii("&amp;");
    private static final byte[] LT = ascii("&lt;");
    private static final byte[] GT = ascii("&gt;");
    private static final byte[] QUOT = ascii("&quot;");
    private static final byte[] CR = ascii("&#13;");
    private static final byte[] TAB_REF = ascii("&#9;");
    private static final byte[] LF_REF = ascii("&#10;");

    private final OutputStream out;
    private final byte[] buf = new byte[BUFFER_SIZE];
    private int pos;

    XmlOutput(OutputStream out) {
        this.out = out;
    }

    /** @return the ASCII bytes of a markup constant */
    static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    private void ensure(int n) throws IOException {
        if (pos + n > buf.length) {
            flushBuffer();
        }
    }

    private void flushBuffer() throws IOException {
        out.write(buf, 0, pos);
        pos = 0;
    }

    /** Writes markup bytes as they are. */
    void raw(byte[] b) throws IOException {
        if (b.length > buf.length - pos) {
            flushBuffer();
            if (b.length > buf.length) {
                out.write(b);
                return;
            }
        }
        System.arraycopy(b, 0, buf, pos, b.length);
        pos += b.length;
    }

    /** Writes one ASCII character of markup. */
    void raw(char c) throws IOException {
        ensure(1);
        buf[pos++] = (byte) c;
    }

    /** Writes ASCII markup given as a string (names, constants). */
    void raw(String ascii) throws IOException {
        for (int i = 0; i < ascii.length(); i++) {
            raw(ascii.charAt(i));
        }
    }

    /** Writes character data, escaping {@code & < >} (and CR). */
    void text(String s) throws IOException {
        escaped(s, false);
    }

    /** Writes an attribute value (without the quotes), escaping {@code & < > "} and whitespace. */
    void attribute(String s) throws IOException {
        escaped(s, true);
    }

    private void escaped(String s, boolean attribute) throws IOException {
        int n = s.length();
        for (int i = 0; i < n; i++) {
            char c = s.charAt(i);
            ensure(8);
            if (c < 0x80) {
                if (c >= 0x20) {
                    switch (c) {
                        case '&':
                            rawInBuffer(AMP);
                            break;
                        case '<':
                            rawInBuffer(LT);
                            break;
                        case '>':
                            rawInBuffer(GT);
                            break;
                        case '"':
                            if (attribute) {
                                rawInBuffer(QUOT);
                            } else {
                                buf[pos++] = (byte) c;
                            }
                            break;
                        default:
                            buf[pos++] = (byte) c;
                    }
                } else if (c == '\r') {
                    rawInBuffer(CR);
                } else if (c == '\n') {
                    if (attribute) {
                        rawInBuffer(LF_REF);
                    } else {
                        buf[pos++] = '\n';
                    }
                } else if (c == '\t') {
                    if (attribute) {
                        rawInBuffer(TAB_REF);
                    } else {
                        buf[pos++] = '\t';
                    }
                } else {
                    replacement();
                }
            } else if (c < 0x800) {
                buf[pos++] = (byte) (0xC0 | (c >> 6));
                buf[pos++] = (byte) (0x80 | (c & 0x3F));
            } else if (Character.isHighSurrogate(c) && i + 1 < n && Character.isLowSurrogate(s.charAt(i + 1))) {
                int cp = Character.toCodePoint(c, s.charAt(++i));
                buf[pos++] = (byte) (0xF0 | (cp >> 18));
                buf[pos++] = (byte) (0x80 | ((cp >> 12) & 0x3F));
                buf[pos++] = (byte) (0x80 | ((cp >> 6) & 0x3F));
                buf[pos++] = (byte) (0x80 | (cp & 0x3F));
            } else if (Character.isSurrogate(c) || c == 0xFFFE || c == 0xFFFF) {
                replacement();
            } else {
                buf[pos++] = (byte) (0xE0 | (c >> 12));
                buf[pos++] = (byte) (0x80 | ((c >> 6) & 0x3F));
                buf[pos++] = (byte) (0x80 | (c & 0x3F));
            }
        }
    }

    private void replacement() {
        buf[pos++] = (byte) 0xEF;
        buf[pos++] = (byte) 0xBF;
        buf[pos++] = (byte) 0xBD;
    }

    private void rawInBuffer(byte[] b) {
        System.arraycopy(b, 0, buf, pos, b.length);
        pos += b.length;
    }

    /** Writes a finite value rounded to {@code decimals}, see {@link Formats#decimal}. */
    void decimal(double v, int decimals, boolean stripZeros) throws IOException {
        ensure(Formats.MAX_FAST_LENGTH);
        int p = Formats.decimal(buf, pos, v, decimals, stripZeros);
        if (p >= 0) {
            pos = p;
        } else {
            raw(Formats.slowDecimal(v, decimals, stripZeros));
        }
    }

    /** Writes the shortest plain decimal that reads back as exactly {@code v} (finite). */
    void shortest(double v) throws IOException {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            if (v < 0) {
                raw('-');
            }
            integer((long) Math.abs(v));
        } else {
            raw(Formats.shortest(v));
        }
    }

    /** Writes a non-negative whole number. */
    void integer(long v) throws IOException {
        ensure(Formats.MAX_FAST_LENGTH);
        pos = Formats.positive(buf, pos, v);
    }

    /** Writes an ISO-8601 UTC time, see {@link Formats#time}. */
    void time(double epochSeconds) throws IOException {
        ensure(Formats.MAX_FAST_LENGTH);
        int p = Formats.time(buf, pos, epochSeconds);
        if (p >= 0) {
            pos = p;
        } else {
            raw(Formats.slowTime(epochSeconds));
        }
    }

    /** Writes the buffer out and flushes the stream. */
    void flush() throws IOException {
        flushBuffer();
        out.flush();
    }
}
