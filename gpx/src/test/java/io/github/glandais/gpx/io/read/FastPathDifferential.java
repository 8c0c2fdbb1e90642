package io.github.glandais.gpx.io.read;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.data.ReadLimits;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.Objects;

/**
 * The outcome of one read, as text: every property of the document (metadata, links, waypoints,
 * every value of every point, bit for bit, and its segment), the warnings, the skipped and truncated
 * counts, or the exception's class and message (which holds the line and column). Two reads of the
 * same bytes, fast path on and off, must give the same text.
 */
public final class FastPathDifferential {

    private FastPathDifferential() {}

    /**
     * @param reader the reader (strict or lenient, fast path on or off)
     * @param bytes the document
     * @return the outcome of reading it from a stream
     */
    public static String outcome(GPXFileReader reader, byte[] bytes) {
        try {
            return describe(reader.readDetailed(new ByteArrayInputStream(bytes), "f.gpx"));
        } catch (IOException | RuntimeException e) {
            return "throws " + e.getClass().getName() + ": " + e.getMessage();
        } catch (StackOverflowError e) {
            return "throws " + e.getClass().getName();
        }
    }

    /**
     * @param bytes a document
     * @param limits the bounds of the read
     * @return whether the fast path reads it without handing it to the full parser
     */
    public static boolean fast(byte[] bytes, ReadLimits limits) {
        return FastGpxScanner.scan(bytes, bytes.length, limits) != null;
    }

    /**
     * @param bytes a document
     * @param limits the bounds
     * @return {@code null} when the four reads (strict, lenient; fast path on, off) agree, else the
     *     first difference
     */
    public static String difference(byte[] bytes, ReadLimits limits) {
        for (boolean lenient : new boolean[] {false, true}) {
            GPXFileReader base = (lenient ? GPXFileReader.lenient() : new GPXFileReader()).withReadLimits(limits);
            String full = outcome(base.withFastPath(false), bytes);
            String fast = outcome(base.withFastPath(true), bytes);
            if (!full.equals(fast)) {
                return (lenient ? "lenient" : "strict") + ":\nfull parser: " + abbreviate(full) + "\nfast path:   "
                        + abbreviate(fast) + "\nfirst difference at " + firstDifference(full, fast);
            }
        }
        return null;
    }

    private static String firstDifference(String a, String b) {
        int i = 0;
        while (i < a.length() && i < b.length() && a.charAt(i) == b.charAt(i)) {
            i++;
        }
        int from = Math.max(0, i - 80);
        return i + ": ..." + a.substring(from, Math.min(a.length(), i + 80)) + " | "
                + b.substring(Math.min(from, b.length()), Math.min(b.length(), i + 80));
    }

    private static String abbreviate(String s) {
        return s.length() <= 300 ? s : s.substring(0, 300) + "... (" + s.length() + " chars)";
    }

    /**
     * @param r a result
     * @return all of it as text
     */
    public static String describe(GPXReadResult r) {
        StringBuilder sb = new StringBuilder();
        GPX g = r.gpx();
        sb.append("skipped=").append(r.skippedPoints()).append(" truncated=").append(r.truncated());
        sb.append("\nwarnings=").append(r.warnings());
        sb.append("\nname=").append(g.getName()).append(" creator=").append(g.getCreator());
        sb.append(" desc=").append(g.getDescription()).append(" author=").append(g.getAuthor());
        sb.append(" time=").append(g.getTime()).append(" keywords=").append(g.getKeywords());
        sb.append("\nlinks=").append(g.getLinks());
        sb.append("\nwaypoints=").append(g.getWaypoints());
        for (GPXPath p : g.getPaths()) {
            sb.append("\npath ").append(p.getType()).append(' ').append(p.getName());
            sb.append(" activity=").append(p.getActivityType()).append(" size=").append(p.size());
            sb.append(" segments=").append(p.getSegmentCount());
            for (PropertyKeys k : PropertyKeys.values()) {
                sb.append(' ').append(k).append(p.isDerived(k) ? "(derived)" : "");
            }
            long hash = 17;
            for (int i = 0; i < p.size(); i++) {
                hash = hash * 31 + p.getSegment(i);
                for (PropertyKeys k : PropertyKeys.values()) {
                    hash = hash * 31 + Double.doubleToRawLongBits(p.get(k, i));
                }
                if (i < 3 || i == p.size() - 1) {
                    sb.append("\n  ").append(i).append(": seg ").append(p.getSegment(i));
                    for (PropertyKeys k : PropertyKeys.values()) {
                        sb.append(' ').append(k).append('=').append(p.get(k, i));
                    }
                }
            }
            sb.append("\n  hash of every value ").append(Objects.hash(hash));
        }
        return sb.toString();
    }
}
