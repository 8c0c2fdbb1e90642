package io.github.glandais.gpx.io.read;

import java.io.IOException;
import java.io.InputStream;
import java.io.Reader;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;

/**
 * The characters of a document in an encoding other than UTF-8, decoded by a strict decoder, that
 * hands over every character before an undecodable byte sequence and only then fails: so {@link
 * MarkupGuard} (behind it) names the line and column of the bad bytes whatever the size of the
 * parser's reads ({@link java.io.InputStreamReader} fails the whole read, at a place that depends on
 * how much the parser asked for: the JDK's parser and Aalto ask for different amounts).
 */
final class DecodingReader extends Reader {

    private final InputStream in;
    private final CharsetDecoder decoder;
    private final ByteBuffer bytes = ByteBuffer.allocate(8192).flip();
    private boolean eof;
    private boolean flushed;
    private CoderResult error;

    /**
     * @param in the bytes
     * @param decoder a decoder that reports malformed and unmappable input
     */
    DecodingReader(InputStream in, CharsetDecoder decoder) {
        this.in = in;
        this.decoder = decoder;
    }

    @Override
    public int read(char[] buf, int off, int len) throws IOException {
        if (len == 0) {
            return 0;
        }
        CharBuffer out = CharBuffer.wrap(buf, off, len);
        while (true) {
            if (error != null) {
                if (out.position() > off) {
                    break; // the characters before the bad bytes first
                }
                error.throwException();
            }
            if (flushed) {
                break;
            }
            CoderResult r = decoder.decode(bytes, out, eof);
            if (r.isError()) {
                error = r;
                continue;
            }
            if (r.isOverflow()) {
                break;
            }
            if (eof) {
                decoder.flush(out);
                flushed = true;
                break;
            }
            if (out.position() > off) {
                break;
            }
            bytes.compact();
            int n = in.read(bytes.array(), bytes.position(), bytes.remaining());
            if (n < 0) {
                eof = true;
            } else {
                bytes.position(bytes.position() + n);
            }
            bytes.flip();
        }
        int n = out.position() - off;
        return n == 0 && flushed ? -1 : n;
    }

    @Override
    public void close() throws IOException {
        in.close();
    }
}
