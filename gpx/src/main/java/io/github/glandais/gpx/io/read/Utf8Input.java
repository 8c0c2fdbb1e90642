package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.ReadLimits;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.Charset;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.IllegalCharsetNameException;
import java.nio.charset.StandardCharsets;
import java.nio.charset.UnsupportedCharsetException;
import java.util.Locale;

/**
 * Checks the bytes of UTF-8 documents before the XML parser decodes them. The JDK's parser, when it
 * meets an invalid byte sequence itself, prints "[Fatal Error] …" on the process's stderr before it
 * throws; this filter stops at the first invalid byte with a {@link MalformedUtf8Exception} naming
 * its offset, which the reader reports as a {@link GPXParseException}, and nothing is printed. The
 * check is a byte loop with an ASCII fast path, so the parser keeps its fast byte-decoding path; it
 * accepts exactly the well-formed sequences of RFC 3629 (no overlong forms, no surrogates, nothing
 * above U+10FFFF), a superset of what the JDK's decoder rejects. Both paths also refuse a {@code
 * <!DOCTYPE} before the parser reads it, and bound comments, processing instructions, tags and CDATA
 * sections ({@link MarkupGuard}).
 *
 * <p>Documents in any other encoding (a UTF-16/32 byte order mark or first bytes, or another
 * declared encoding) are decoded here, with a decoder that reports malformed or unmappable bytes,
 * and reach the parser as characters: the parser never decodes bytes it could complain about on
 * stderr. An encoding Java does not know is a {@link MalformedUtf8Exception} too ("unsupported
 * encoding").
 */
final class Utf8Input {

    private static final int PROLOG_BYTES = 256;

    private Utf8Input() {}

    /** An invalid UTF-8 byte sequence, at a byte offset of the document. */
    static class MalformedUtf8Exception extends IOException {
        // a plain IOException on purpose: the JDK parser prints a CharConversionException before
        // rethrowing it, but passes other I/O errors through silently
        private static final long serialVersionUID = 1L;

        /** The line and column (in characters) of the invalid byte, -1 when not known. */
        final int atLine;

        /** The column. */
        final int atColumn;

        MalformedUtf8Exception(String message) {
            super(message);
            atLine = -1;
            atColumn = -1;
        }

        MalformedUtf8Exception(long offset, int b, int line, int column) {
            super(
                    b < 0
                            ? "invalid UTF-8: the document ends inside a multi-byte character (byte " + offset + ")"
                            : String.format(Locale.ROOT, "invalid UTF-8 byte 0x%02X at byte %d", b, offset));
            atLine = line;
            atColumn = column;
        }
    }

    /**
     * Looks at the start of the stream (which must support mark/reset) without consuming it.
     *
     * @return whether the document is UTF-8 (see {@link #detect})
     */
    static boolean isUtf8(InputStream in) throws IOException {
        return in.markSupported() && detect(in).equals(StandardCharsets.UTF_8);
    }

    /**
     * The document's encoding, by the rules of the XML specification (appendix F), looking at the
     * start of the stream (which must support mark/reset) without consuming it: a byte order mark,
     * else the first bytes of {@code <?xml} in UTF-16/32, else the declared encoding, else UTF-8.
     *
     * @return the charset; {@code UTF-8} for UTF-8 (with or without a byte order mark)
     * @throws MalformedUtf8Exception when the declared encoding is unknown to Java
     */
    static Charset detect(InputStream in) throws IOException {
        in.mark(PROLOG_BYTES);
        byte[] head = in.readNBytes(PROLOG_BYTES);
        in.reset();
        int n = head.length;
        int b0 = n > 0 ? head[0] & 0xFF : -1;
        int b1 = n > 1 ? head[1] & 0xFF : -1;
        int b2 = n > 2 ? head[2] & 0xFF : -1;
        int b3 = n > 3 ? head[3] & 0xFF : -1;
        if (b0 == 0xEF && b1 == 0xBB && b2 == 0xBF) {
            return StandardCharsets.UTF_8;
        }
        if ((b0 == 0 && b1 == 0 && b2 == 0xFE && b3 == 0xFF) || (b0 == 0xFF && b1 == 0xFE && b2 == 0 && b3 == 0)) {
            return Charset.forName("UTF-32");
        }
        if ((b0 == 0xFE && b1 == 0xFF) || (b0 == 0xFF && b1 == 0xFE)) {
            return StandardCharsets.UTF_16;
        }
        if (b0 == 0 && b1 == 0 && b2 == 0 && b3 == '<') {
            return Charset.forName("UTF-32BE");
        }
        if (b0 == '<' && b1 == 0 && b2 == 0 && b3 == 0) {
            return Charset.forName("UTF-32LE");
        }
        if (b0 == 0 && b1 == '<' && b2 == 0 && b3 == '?') {
            return StandardCharsets.UTF_16BE;
        }
        if (b0 == '<' && b1 == 0 && b2 == '?' && b3 == 0) {
            return StandardCharsets.UTF_16LE;
        }
        String prolog = new String(head, 0, n, StandardCharsets.ISO_8859_1);
        if (!prolog.startsWith("<?xml")) {
            return StandardCharsets.UTF_8; // no declaration: UTF-8 by the XML specification
        }
        int end = prolog.indexOf("?>");
        String decl = end < 0 ? prolog : prolog.substring(0, end);
        int k = decl.indexOf("encoding");
        if (k < 0) {
            return StandardCharsets.UTF_8;
        }
        String rest = decl.substring(k + "encoding".length()).strip();
        if (!rest.startsWith("=")) {
            return StandardCharsets.UTF_8; // malformed declaration: the parser reports it
        }
        rest = rest.substring(1).strip();
        if (rest.isEmpty() || (rest.charAt(0) != '"' && rest.charAt(0) != '\'')) {
            return StandardCharsets.UTF_8;
        }
        int close = rest.indexOf(rest.charAt(0), 1);
        if (close < 0) {
            return StandardCharsets.UTF_8;
        }
        String name = rest.substring(1, close).strip();
        String upper = name.toUpperCase(Locale.ROOT);
        if (upper.equals("UTF-8") || upper.equals("UTF8") || upper.startsWith("UTF-16") || upper.startsWith("UTF-32")) {
            // UTF-16/32 declared in an ASCII-compatible prolog: the bytes say otherwise, read them as UTF-8
            return StandardCharsets.UTF_8;
        }
        try {
            Charset cs = Charset.forName(name);
            if (!cs.canEncode()) {
                throw new MalformedUtf8Exception("unsupported encoding '" + printable(name) + "'");
            }
            return cs;
        } catch (IllegalCharsetNameException | UnsupportedCharsetException e) {
            throw new MalformedUtf8Exception("unsupported encoding '" + printable(name) + "'");
        }
    }

    /**
     * A strict decoder of a non-UTF-8 document.
     *
     * @param cs the document's charset
     * @return a decoder that reports malformed input and unmappable characters
     */
    static CharsetDecoder strictDecoder(Charset cs) {
        return cs.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
    }

    private static String printable(String s) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < s.length() && i < 40; i++) {
            char c = s.charAt(i);
            b.append(c >= 0x20 && c < 0x7F ? c : '?');
        }
        return b.toString();
    }

    /**
     * @param in a UTF-8 stream
     * @param limits the bounds of the {@link MarkupGuard}
     * @return the same bytes, failing with {@link MalformedUtf8Exception} at the first invalid one
     *     (and with the guard's refusals)
     */
    static InputStream validating(InputStream in, ReadLimits limits) {
        return new Validating(in, new MarkupGuard(limits, true));
    }

    private static final class Validating extends FilterInputStream {
        private final MarkupGuard guard;
        private long offset;
        private int pending;
        // the range of the next continuation byte (narrower right after E0, ED, F0, F4)
        private int lo = 0x80;
        private int hi = 0xBF;

        Validating(InputStream in, MarkupGuard guard) {
            super(in);
            this.guard = guard;
        }

        @Override
        public int read() throws IOException {
            int b = in.read();
            if (b < 0) {
                checkEnd();
            } else {
                check(b);
                guard.accept(b);
            }
            return b;
        }

        @Override
        public int read(byte[] buf, int off, int len) throws IOException {
            int n = in.read(buf, off, len);
            if (n < 0) {
                checkEnd();
                return n;
            }
            int i = off;
            try {
                for (int end = off + n; i < end; i++) {
                    byte b = buf[i];
                    if (b >= 0 && pending == 0) {
                        offset++;
                    } else {
                        check(b & 0xFF);
                    }
                }
            } catch (MalformedUtf8Exception e) {
                // the bytes before the invalid one go through the guard (which may refuse them
                // first), so that the error names the invalid byte's line and column, whatever
                // part of its buffer the parser had read
                guard.acceptAll(buf, off, i - off);
                throw new MalformedUtf8Exception(offset, buf[i] & 0xFF, guard.line(), guard.column());
            }
            guard.acceptAll(buf, off, n);
            return n;
        }

        @Override
        public long skip(long n) throws IOException {
            // keep every byte checked
            byte[] sink = new byte[(int) Math.min(n, 8192)];
            int r = read(sink, 0, sink.length);
            return Math.max(r, 0);
        }

        @Override
        public boolean markSupported() {
            return false;
        }

        private void check(int b) throws MalformedUtf8Exception {
            if (pending > 0) {
                if (b < lo || b > hi) {
                    throw new MalformedUtf8Exception(offset, b, guard.line(), guard.column());
                }
                pending--;
                lo = 0x80;
                hi = 0xBF;
            } else if (b >= 0xC2 && b <= 0xDF) {
                pending = 1;
            } else if (b >= 0xE0 && b <= 0xEF) {
                pending = 2;
                if (b == 0xE0) {
                    lo = 0xA0; // no overlong form
                } else if (b == 0xED) {
                    hi = 0x9F; // no surrogate
                }
            } else if (b >= 0xF0 && b <= 0xF4) {
                pending = 3;
                if (b == 0xF0) {
                    lo = 0x90; // no overlong form
                } else if (b == 0xF4) {
                    hi = 0x8F; // nothing above U+10FFFF
                }
            } else if (b >= 0x80) {
                throw new MalformedUtf8Exception(offset, b, guard.line(), guard.column());
            }
            offset++;
        }

        private void checkEnd() throws MalformedUtf8Exception {
            if (pending > 0) {
                throw new MalformedUtf8Exception(offset, -1, guard.line(), guard.column());
            }
        }
    }
}
