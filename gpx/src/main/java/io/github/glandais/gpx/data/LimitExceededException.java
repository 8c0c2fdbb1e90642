package io.github.glandais.gpx.data;

import java.util.Locale;

/**
 * An algorithm refused to create more points (or cover more time) than its {@link Limits} allow,
 * or an operation refused to need more of a bounded resource (terrain tiles, image pixels) than its
 * options allow.
 * It is an {@link IllegalArgumentException}: the input is not a ride the library is configured
 * for. The message names the path, the operation, the size asked for and the limit, e.g. {@code
 * path 'pole to pole': resampling every 10.0 m would create 200 158 431 points, more than the
 * limit of 1 000 000 (Limits.maxPoints)}.
 */
public final class LimitExceededException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    /** The path's name, may be {@code null}. */
    private final String pathName;

    /** What was asked for, in {@link #unit}. */
    private final double requested;

    /** The limit, in {@link #unit}. */
    private final double limit;

    /** {@code "points"} or {@code "seconds"}. */
    private final String unit;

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

    /** @return {@code "points"}, {@code "seconds"}, or what the limit counts ({@code "tiles"}, {@code "pixels"}) */
    public String getUnit() {
        return unit;
    }
}
