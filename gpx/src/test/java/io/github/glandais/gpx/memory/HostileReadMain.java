package io.github.glandais.gpx.memory;

import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;

/**
 * Reads a generated hostile GPX stream (never written to disk) in {@link ReadLimitsMemoryTest}'s
 * child JVM ({@code -Xmx256m}): prints {@code refused: MESSAGE} when the reader refuses it with a
 * {@link LimitExceededException}, and fails otherwise.
 */
public final class HostileReadMain {

    private HostileReadMain() {}

    /** The bytes {@code head + filler × n + tail}, generated as they are read. */
    static InputStream generated(String head, byte filler, long n, String tail) {
        byte[] h = head.getBytes(StandardCharsets.UTF_8);
        byte[] t = tail.getBytes(StandardCharsets.UTF_8);
        return new InputStream() {
            private long pos;

            @Override
            public int read() {
                byte[] one = new byte[1];
                return read(one, 0, 1) < 0 ? -1 : one[0] & 0xFF;
            }

            @Override
            public int read(byte[] b, int off, int len) {
                long total = h.length + n + t.length;
                if (pos >= total) {
                    return -1;
                }
                int k = 0;
                while (k < len && pos < total) {
                    if (pos < h.length) {
                        b[off + k] = h[(int) pos];
                    } else if (pos < h.length + n) {
                        b[off + k] = filler;
                    } else {
                        b[off + k] = t[(int) (pos - h.length - n)];
                    }
                    k++;
                    pos++;
                }
                return k;
            }
        };
    }

    /**
     * @param args {@code comment}, {@code pi}, {@code attribute}, {@code cdata} or {@code text}, the
     *     size in bytes, and {@code strict} or {@code lenient}
     * @throws Exception when the input is read without a refusal, or fails otherwise
     */
    public static void main(String[] args) throws Exception {
        String kind = args[0];
        long size = Long.parseLong(args[1]);
        GPXFileReader reader = "lenient".equals(args[2]) ? GPXFileReader.lenient() : new GPXFileReader();
        String root = "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"t\""
                + " xmlns=\"http://www.topografix.com/GPX/1/1\">\n";
        InputStream in =
                switch (kind) {
                    case "comment" -> generated(root + "<!--", (byte) 'x', size, "--></gpx>");
                    case "pi" -> generated(root + "<?big ", (byte) 'x', size, "?></gpx>");
                    case "attribute" -> generated(root + "<trk><name a=\"", (byte) 'x', size, "\"/></trk></gpx>");
                    case "cdata" ->
                        generated(root + "<trk><name><![CDATA[", (byte) 'x', size, "]]></name></trk></gpx>");
                    case "text" -> generated(root + "<trk><name>", (byte) 'x', size, "</name></trk></gpx>");
                    default -> throw new IllegalArgumentException(kind);
                };
        try {
            reader.read(in, "hostile.gpx");
        } catch (LimitExceededException e) {
            System.out.println("refused: " + e.getMessage());
            return;
        }
        throw new AssertionError("read without a refusal");
    }
}
