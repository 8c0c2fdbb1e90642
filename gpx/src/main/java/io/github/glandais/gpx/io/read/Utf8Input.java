package io.github.glandais.gpx.io.read;

import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.Locale;

/**
 * Checks the bytes of UTF-8 documents before the XML parser decodes them. The JDK's parser, when it
 * meets an invalid byte sequence itself, prints "[Fatal Error] …" on the process's stderr before it
 * throws; this filter stops at the first invalid byte with a {@link MalformedUtf8Exception} naming
 * its offset, which the reader reports as a {@link GPXParseException}, and nothing is printed. The
 * check is a byte loop with an ASCII fast path, so the parser keeps its fast byte-decoding path.
 * Documents in any other declared encoding (or with a UTF-16/32 byte order mark) are left to the
 * parser, which honours their declaration.
 */
final class Utf8Input {

    private static final int PROLOG_BYTES = 256;

    private Utf8Input() {}

    /** An invalid UTF-8 byte sequence, at a byte offset of the document. */
    static final class MalformedUtf8Exception extends IOException {
        // a plain IOException on purpose: the JDK parser prints a CharConversionException before
        // rethrowing it, but passes other I/O errors through silently
        private static final long serialVersionUID = 1L;

        MalformedUtf8Exception(long offset, int b) {
            super(
                    b < 0
                            ? "invalid UTF-8: the document ends inside a multi-byte character (byte " + offset + ")"
                            : String.format(Locale.ROOT, "invalid UTF-8 byte 0x%02X at byte %d", b, offset));
        }
    }

    /**
     * Looks at the start of the stream (which must support mark/reset) without consuming it.
     *
     * @return whether the document is UTF-8: a UTF-8 byte order mark, or no UTF-16/32 mark and an XML
     *     declaration that declares UTF-8 or no encoding (or no declaration at all)
     */
    static boolean isUtf8(InputStream in) throws IOException {
        if (!in.markSupported()) {
            return false;
        }
        in.mark(PROLOG_BYTES);
        byte[] head = in.readNBytes(PROLOG_BYTES);
        in.reset();
        int n = head.length;
        int start = 0;
        if (n >= 3 && (head[0] & 0xFF) == 0xEF && (head[1] & 0xFF) == 0xBB && (head[2] & 0xFF) == 0xBF) {
            start = 3;
        } else if (n >= 2 && (head[0] == 0 || head[1] == 0 || (head[0] & 0xFF) >= 0xFE)) {
            return false; // UTF-16/32, with or without a byte order mark
        }
        String prolog = new String(head, start, n - start, StandardCharsets.ISO_8859_1);
        if (!prolog.startsWith("<?xml")) {
            return true; // no declaration: UTF-8 by the XML specification
        }
        int end = prolog.indexOf("?>");
        String decl = (end < 0 ? prolog : prolog.substring(0, end)).toLowerCase(Locale.ROOT);
        int k = decl.indexOf("encoding");
        if (k < 0) {
            return true;
        }
        String rest = decl.substring(k + "encoding".length()).replaceFirst("^\\s*=\\s*", "");
        return rest.startsWith("\"utf-8\"") || rest.startsWith("'utf-8'") || rest.startsWith("\"utf8\"");
    }

    /**
     * @param in a UTF-8 stream
     * @return the same bytes, failing with {@link MalformedUtf8Exception} at the first invalid one
     */
    static InputStream validating(InputStream in) {
        return new Validating(in);
    }

    private static final class Validating extends FilterInputStream {
        private long offset;
        private int pending;

        Validating(InputStream in) {
            super(in);
        }

        @Override
        public int read() throws IOException {
            int b = in.read();
            if (b < 0) {
                checkEnd();
            } else {
                check(b);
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
            for (int i = off, end = off + n; i < end; i++) {
                byte b = buf[i];
                if (b >= 0 && pending == 0) {
                    offset++;
                } else {
                    check(b & 0xFF);
                }
            }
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
                if ((b & 0xC0) != 0x80) {
                    throw new MalformedUtf8Exception(offset, b);
                }
                pending--;
            } else if (b >= 0xC2 && b <= 0xDF) {
                pending = 1;
            } else if (b >= 0xE0 && b <= 0xEF) {
                pending = 2;
            } else if (b >= 0xF0 && b <= 0xF4) {
                pending = 3;
            } else if (b >= 0x80) {
                throw new MalformedUtf8Exception(offset, b);
            }
            offset++;
        }

        private void checkEnd() throws MalformedUtf8Exception {
            if (pending > 0) {
                throw new MalformedUtf8Exception(offset, -1);
            }
        }
    }
}
