package io.github.glandais.gpx.fuzz;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;
import java.util.Random;

/**
 * Seeded mutations of GPX (text-aware) and FIT (binary-aware) files: byte flips, interesting values,
 * truncations, chunk duplications, deletions and splices, numbers replaced by hostile ones, points
 * duplicated or dropped, timestamps jumping years, and for FIT the header sizes and CRCs fixed up
 * half of the time so that mutations reach the record decoder.
 */
public final class Mutator {

    private static final String[] HOSTILE_NUMBERS = {
        "1e300",
        "-1e300",
        "-9999",
        "NaN",
        "Infinity",
        "-Infinity",
        "-0",
        "0",
        "90",
        "-90",
        "90.0000001",
        "180",
        "-180",
        "179.9999999",
        "1e-300",
        "99999999999999999999",
        "4294967296",
        "2147483648",
        "-2147483649",
        "0.000000000000000000001",
        "1E3",
        "0x10",
        "",
        "-",
        ".",
        "1..2",
        "8848",
        "9000.1",
        "-500"
    };

    private static final String[] HOSTILE_TEXT = {
        "<trkpt lat=\"0\" lon=\"0\">",
        "</trkpt>",
        "<trkseg>",
        "</trkseg>",
        "<trk>",
        "</trk>",
        "<rte>",
        "<rtept",
        "<extensions>",
        "</extensions>",
        "<!DOCTYPE gpx [<!ENTITY a \"aaaa\">]>",
        "<![CDATA[",
        "]]>",
        "&amp;",
        "&#0;",
        "&#xD800;",
        "&bogus;",
        "<?pi x?>",
        "<!--",
        "-->",
        "<ele>",
        "</ele>",
        "<time>",
        "</time>",
        "<time>1970-01-01T00:00:00Z</time>",
        "<time>9999-12-31T23:59:59.999999999Z</time>",
        "<hr>300</hr>",
        "<gpxtpx:hr>",
        "xmlns:x=\"u\"",
        "x:",
        "<gpx>",
        "</gpx>",
        "<Trackpoint>",
        "</Trackpoint>",
        "<Position><LatitudeDegrees>",
        "</LatitudeDegrees>",
        "<Track>",
        "<Lap>",
        "<Activity Sport=\"Biking\">",
        "<CoursePoint>",
        "<ns3:Watts>",
        "\u0000",
        "\uFFFF",
        "\"",
        "'",
        "<",
        ">",
        "="
    };

    private static final int[] INTERESTING_INTS = {
        0, 1, -1, 0x7F, 0x80, 0xFF, 0x7FFF, 0x8000, 0xFFFF, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0x10000
    };

    private final Random random;
    private final List<byte[]> pool;

    /**
     * @param seed the random seed
     * @param pool other inputs to splice from
     */
    public Mutator(long seed, List<byte[]> pool) {
        this.random = new Random(seed);
        this.pool = pool;
    }

    /** @return the random source (for the harness' own choices) */
    public Random random() {
        return random;
    }

    /**
     * @param input a GPX document
     * @return a mutated copy (1 to 4 mutations)
     */
    public byte[] mutateGpx(byte[] input) {
        byte[] b = input;
        int rounds = 1 + random.nextInt(4);
        for (int r = 0; r < rounds; r++) {
            b = switch (random.nextInt(10)) {
                case 0, 1 -> replaceNumber(b);
                case 2 -> duplicateOrDropElement(b, "<trkpt");
                case 3 -> jumpYear(b);
                case 4 -> insertText(b);
                default -> mutateBytes(b);
            };
        }
        return b;
    }

    /**
     * @param input a FIT file
     * @return a mutated copy, its header and CRCs fixed up half of the time
     */
    public byte[] mutateFit(byte[] input) {
        byte[] b = input;
        int rounds = 1 + random.nextInt(4);
        for (int r = 0; r < rounds; r++) {
            b = switch (random.nextInt(6)) {
                case 0 -> overwriteInt(b);
                default -> mutateBytes(b);
            };
        }
        if (random.nextBoolean()) {
            b = fixFit(b);
        }
        return b;
    }

    /** Generic byte mutations: flips, sets, inserts, deletes, duplications, truncation, splices. */
    byte[] mutateBytes(byte[] b) {
        int n = b.length;
        if (n == 0) {
            return new byte[] {(byte) random.nextInt(256)};
        }
        switch (random.nextInt(9)) {
            case 0 -> {
                byte[] c = b.clone();
                int i = random.nextInt(n);
                c[i] ^= (byte) (1 << random.nextInt(8));
                return c;
            }
            case 1 -> {
                byte[] c = b.clone();
                int k = 1 + random.nextInt(8);
                for (int j = 0; j < k; j++) {
                    c[random.nextInt(n)] = (byte) random.nextInt(256);
                }
                return c;
            }
            case 2 -> {
                // truncate
                return Arrays.copyOf(b, random.nextInt(n));
            }
            case 3 -> {
                // duplicate a chunk, possibly many times
                int from = random.nextInt(n);
                int len = 1 + random.nextInt(Math.min(n - from, 4096));
                int times = random.nextInt(8) == 0 ? 1 + random.nextInt(64) : 1;
                int at = random.nextInt(n + 1);
                ByteArrayOutputStream out = new ByteArrayOutputStream(n + len * times);
                out.write(b, 0, at);
                for (int t = 0; t < times; t++) {
                    out.write(b, from, len);
                }
                out.write(b, at, n - at);
                return out.toByteArray();
            }
            case 4 -> {
                // delete a chunk
                int from = random.nextInt(n);
                int len = 1 + random.nextInt(Math.min(n - from, 1024));
                byte[] c = new byte[n - len];
                System.arraycopy(b, 0, c, 0, from);
                System.arraycopy(b, from + len, c, from, n - from - len);
                return c;
            }
            case 5 -> {
                // insert random bytes
                int at = random.nextInt(n + 1);
                byte[] ins = new byte[1 + random.nextInt(16)];
                random.nextBytes(ins);
                return insert(b, at, ins);
            }
            case 6 -> {
                // splice with another input
                byte[] other = pool.get(random.nextInt(pool.size()));
                if (other.length == 0) {
                    return b;
                }
                int cut = random.nextInt(n);
                int from = random.nextInt(other.length);
                int len = Math.min(other.length - from, 1 + random.nextInt(8192));
                ByteArrayOutputStream out = new ByteArrayOutputStream(cut + len);
                out.write(b, 0, cut);
                out.write(other, from, len);
                if (random.nextBoolean()) {
                    out.write(b, cut, n - cut);
                }
                return out.toByteArray();
            }
            case 7 -> {
                // swap two bytes ranges
                byte[] c = b.clone();
                int len = 1 + random.nextInt(Math.min(n, 64));
                int x = random.nextInt(n - len + 1);
                int y = random.nextInt(n - len + 1);
                byte[] tmp = Arrays.copyOfRange(c, x, x + len);
                System.arraycopy(c, y, c, x, len);
                System.arraycopy(tmp, 0, c, y, len);
                return c;
            }
            default -> {
                return overwriteInt(b);
            }
        }
    }

    private byte[] overwriteInt(byte[] b) {
        if (b.length < 4) {
            return mutateBytesSafe(b);
        }
        byte[] c = b.clone();
        int v = INTERESTING_INTS[random.nextInt(INTERESTING_INTS.length)];
        int width = 1 << random.nextInt(3); // 1, 2 or 4 bytes
        int at = random.nextInt(c.length - width + 1);
        boolean little = random.nextBoolean();
        for (int k = 0; k < width; k++) {
            int shift = 8 * (little ? k : width - 1 - k);
            c[at + k] = (byte) (v >>> shift);
        }
        return c;
    }

    private byte[] mutateBytesSafe(byte[] b) {
        byte[] c = Arrays.copyOf(b, b.length + 1);
        c[b.length] = (byte) random.nextInt(256);
        return c;
    }

    private byte[] replaceNumber(byte[] b) {
        String s = new String(b, StandardCharsets.ISO_8859_1);
        int n = s.length();
        if (n == 0) {
            return b;
        }
        // find a digit at or after a random place, then the whole number around it
        int start = random.nextInt(n);
        int i = start;
        while (i < n && !Character.isDigit(s.charAt(i))) {
            i++;
        }
        if (i == n) {
            return mutateBytes(b);
        }
        int from = i;
        while (from > 0 && "0123456789.-+eE".indexOf(s.charAt(from - 1)) >= 0) {
            from--;
        }
        int to = i;
        while (to < n && "0123456789.-+eE".indexOf(s.charAt(to)) >= 0) {
            to++;
        }
        String value = HOSTILE_NUMBERS[random.nextInt(HOSTILE_NUMBERS.length)];
        if (random.nextInt(4) == 0) {
            value = Double.toString((random.nextDouble() - 0.5) * Math.pow(10, random.nextInt(12)));
        }
        return (s.substring(0, from) + value + s.substring(to)).getBytes(StandardCharsets.ISO_8859_1);
    }

    private byte[] duplicateOrDropElement(byte[] b, String tag) {
        String s = new String(b, StandardCharsets.ISO_8859_1);
        int count = 0;
        for (int i = s.indexOf(tag); i >= 0; i = s.indexOf(tag, i + 1)) {
            count++;
        }
        if (count == 0) {
            return mutateBytes(b);
        }
        int pick = random.nextInt(count);
        int at = -1;
        for (int i = 0; i <= pick; i++) {
            at = s.indexOf(tag, at + 1);
        }
        int next = s.indexOf(tag, at + 1);
        int end = next < 0 ? Math.min(s.length(), at + 200) : next;
        String element = s.substring(at, end);
        if (random.nextBoolean()) {
            int times = random.nextInt(4) == 0 ? 2 + random.nextInt(200) : 1;
            return (s.substring(0, end) + element.repeat(times) + s.substring(end))
                    .getBytes(StandardCharsets.ISO_8859_1);
        }
        return (s.substring(0, at) + s.substring(end)).getBytes(StandardCharsets.ISO_8859_1);
    }

    private byte[] jumpYear(byte[] b) {
        String s = new String(b, StandardCharsets.ISO_8859_1);
        int at = s.indexOf("<time>", random.nextInt(Math.max(1, s.length())));
        if (at < 0) {
            at = s.indexOf("<time>");
        }
        if (at < 0 || at + 10 > s.length()) {
            return mutateBytes(b);
        }
        String year = String.format(java.util.Locale.ROOT, "%04d", random.nextInt(10_000));
        return (s.substring(0, at + 6) + year + s.substring(at + 10)).getBytes(StandardCharsets.ISO_8859_1);
    }

    private byte[] insertText(byte[] b) {
        String t = HOSTILE_TEXT[random.nextInt(HOSTILE_TEXT.length)];
        return insert(b, random.nextInt(b.length + 1), t.getBytes(StandardCharsets.UTF_8));
    }

    private static byte[] insert(byte[] b, int at, byte[] ins) {
        byte[] c = new byte[b.length + ins.length];
        System.arraycopy(b, 0, c, 0, at);
        System.arraycopy(ins, 0, c, at, ins.length);
        System.arraycopy(b, at, c, at + ins.length, b.length - at);
        return c;
    }

    /** Rewrites a FIT header's data size and the header and file CRCs so the file passes the checks. */
    static byte[] fixFit(byte[] b) {
        if (b.length < 14) {
            return b;
        }
        int headerSize = b[0] & 0xFF;
        if (headerSize != 12 && headerSize != 14) {
            return b;
        }
        if (b.length < headerSize + 2) {
            return b;
        }
        byte[] c = b.clone();
        int dataSize = c.length - headerSize - 2;
        c[4] = (byte) dataSize;
        c[5] = (byte) (dataSize >>> 8);
        c[6] = (byte) (dataSize >>> 16);
        c[7] = (byte) (dataSize >>> 24);
        if (headerSize == 14) {
            int hc = crc(c, 0, 12);
            c[12] = (byte) hc;
            c[13] = (byte) (hc >>> 8);
        }
        int fc = crc(c, 0, c.length - 2);
        c[c.length - 2] = (byte) fc;
        c[c.length - 1] = (byte) (fc >>> 8);
        return c;
    }

    private static final int[] CRC_TABLE = {
        0x0000, 0xCC01, 0xD801, 0x1400, 0xF001, 0x3C00, 0x2800, 0xE401,
        0xA001, 0x6C00, 0x7800, 0xB401, 0x5000, 0x9C01, 0x8801, 0x4400
    };

    /** The FIT CRC-16 of {@code b[from, to)}. */
    static int crc(byte[] b, int from, int to) {
        int crc = 0;
        for (int i = from; i < to; i++) {
            int x = b[i] & 0xFF;
            int tmp = CRC_TABLE[crc & 0xF];
            crc = (crc >>> 4) & 0x0FFF;
            crc = crc ^ tmp ^ CRC_TABLE[x & 0xF];
            tmp = CRC_TABLE[crc & 0xF];
            crc = (crc >>> 4) & 0x0FFF;
            crc = crc ^ tmp ^ CRC_TABLE[(x >>> 4) & 0xF];
        }
        return crc;
    }
}
