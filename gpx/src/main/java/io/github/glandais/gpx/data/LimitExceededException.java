package io.github.glandais.gpx.data;

import java.util.Locale;

/**
 * An algorithm refused to create more points (or cover more time) than its {@link Limits} allow,
 * or a reader refused a document past one of its {@link ReadLimits}. It is an {@link
 * IllegalArgumentException}: the input is not a ride the library is configured for. The message
 * names the path, the operation, the size asked for and the limit, e.g. {@code path 'pole to pole':
 * resampling every 10.0 m would create 200 158 431 points, more than the limit of 1 000 000
 * (Limits.maxPoints)}; for a read limit it names the source, what was counted, the limit and where
 * the reader stopped, e.g. {@code big.gpx: 10 001 paths in one document, more than the limit of 10
 * 000 (ReadLimits.maxPathsPerDocument), at line 20 002, column 6}; an operation that would need more
 * of a bounded resource (terrain tiles, image pixels) than its options allow gives its own
 * message.
 */
public final class LimitExceededException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    /** The path's name, may be {@code null}. */
    private final String pathName;

    /** What was asked for, in {@link #unit}. */
    private final double requested;

    /** The limit, in {@link #unit}. */
    private final double limit;

    /** {@code "points"} or {@code "seconds"}, or what a reader counted. */
    private final String unit;

    /** The source (file) a reader refused, {@code null} for an algorithm's limit. */
    private final String source;

    /** The limit's name, e.g. {@code "ReadLimits.maxCommentBytes"}. */
    private final String limitName;

    /** Where a reader stopped ({@code "line 3, column 5"}, {@code "byte 1 024, record 7"}), may be {@code null}. */
    private final String where;

    /**
     * @param operation what would have created the points
     * @param pathName the path's name, may be {@code null}
     * @param unit {@code "points"} or {@code "seconds"}
     * @param requested the size asked for
     * @param limit the limit
     */
    public LimitExceededException(String operation, String pathName, String unit, double requested, double limit) {
        super(message(operation, pathName, unit, requested, limit));
        this.pathName = pathName;
        this.requested = requested;
        this.limit = limit;
        this.unit = unit;
        this.source = null;
        this.limitName = "points".equals(unit) ? "Limits.maxPoints" : "Limits.maxDurationS";
        this.where = null;
    }

    private LimitExceededException(
            String source, String unit, long count, boolean atLeast, long limit, String limitName, String where) {
        super((source == null ? "(input)" : source) + ": " + (atLeast ? "at least " : "") + amount(count) + " " + unit
                + ", more than the limit of " + amount(limit) + " (" + limitName + ")"
                + (where == null ? "" : ", at " + where));
        this.pathName = null;
        this.requested = count;
        this.limit = limit;
        this.unit = unit;
        this.source = source;
        this.limitName = limitName;
        this.where = where;
    }

    /**
     * A reader's refusal of a document past one of its {@link ReadLimits}.
     *
     * @param source the source's name (a file name), may be {@code null}
     * @param unit what was counted, e.g. {@code "paths in one document"}, {@code "bytes in one
     *     comment"}
     * @param count how many were seen when the reader stopped (at least the limit plus one)
     * @param atLeast whether there may be more than {@code count} (the reader stopped counting)
     * @param limit the limit
     * @param limitName the limit's name, e.g. {@code "ReadLimits.maxPathsPerDocument"}
     * @param where where the reader stopped: {@code "line L, column C"} for XML, {@code "byte B"}
     *     (and the record index) for FIT; may be {@code null}
     * @return the exception, to throw
     */
    public static LimitExceededException ofRead(
            String source, String unit, long count, boolean atLeast, long limit, String limitName, String where) {
        return new LimitExceededException(source, unit, count, atLeast, limit, limitName, where);
    }

    /**
     * A limit other than {@link Limits}' (tiles of an elevation fix, pixels of a map): the message is
     * given whole and must name what was asked for, how many and the limit (and the option that sets
     * it).
     *
     * @param message the one-line message, e.g. {@code "elevation fix of 'ride.gpx': the points need
     *     3 007 distinct terrain tiles, more than the limit of 1 200 (ElevationFixOptions.maxTilesPerDocument)"}
     * @param unit what is counted ({@code "tiles"}, {@code "pixels"}…)
     * @param requested how many were asked for
     * @param limit the limit
     */
    public LimitExceededException(String message, String unit, double requested, double limit) {
        super(message);
        this.pathName = null;
        this.requested = requested;
        this.limit = limit;
        this.unit = unit;
        this.source = null;
        this.limitName = null;
        this.where = null;
    }

    /**
     * @param v a count
     * @return it with spaces as thousands separators ({@code 1 200}), as the messages write it
     */
    public static String amountOf(double v) {
        return amount(v);
    }

    private static String message(String operation, String pathName, String unit, double requested, double limit) {
        String what = "points".equals(unit) ? "would create " : "would cover ";
        String field = "points".equals(unit) ? "Limits.maxPoints" : "Limits.maxDurationS";
        return "path " + (pathName == null ? "(unnamed)" : "'" + pathName + "'") + ": " + operation + " " + what
                + amount(requested) + " " + unit + ", more than the limit of " + amount(limit) + " (" + field + ")";
    }

    private static String amount(double v) {
        if (Double.isNaN(v) || Double.isInfinite(v) || Math.abs(v) >= 1e15) {
            return String.format(Locale.ROOT, "%.3g", v);
        }
        return String.format(Locale.ROOT, "%,d", Math.round(v)).replace(',', ' ');
    }

    /** @return the path's name, may be {@code null} */
    public String getPathName() {
        return pathName;
    }

    /** @return what the operation would have created, in {@link #getUnit()} */
    public double getRequested() {
        return requested;
    }

    /** @return the limit, in {@link #getUnit()} */
    public double getLimit() {
        return limit;
    }

    /** @return {@code "points"}, {@code "seconds"}, or what the limit counts ({@code "tiles"}, {@code "pixels"}, what a reader counted) */
    public String getUnit() {
        return unit;
    }

    /** @return the source a reader refused, {@code null} for an algorithm's limit */
    public String getSource() {
        return source;
    }

    /** @return the limit's name, e.g. {@code "Limits.maxPoints"} or {@code "ReadLimits.maxCommentBytes"}; {@code null} for the tile and pixel budgets (their message names the option) */
    public String getLimitName() {
        return limitName;
    }

    /** @return where a reader stopped ({@code "line 3, column 5"}, {@code "byte 1 024, record 7"}), may be {@code null} */
    public String getWhere() {
        return where;
    }
}
