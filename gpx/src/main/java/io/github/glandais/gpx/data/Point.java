package io.github.glandais.gpx.data;

import java.time.Instant;
import java.util.Arrays;
import java.util.Optional;

/**
 * One point of a path, detached from it: a fixed array of {@link PropertyKeys#COUNT} primitive
 * values plus the index of the track segment it belongs to.
 *
 * <p>A {@code Point} is a mutable working copy ({@link GPXPath#getPoint(int)} returns a new one);
 * changing it does not change the path until it is written back with {@link GPXPath#setPoint(int,
 * Point)} or {@link GPXPath#addPoint(Point)}. Missing values are {@link Double#NaN}.
 */
public final class Point {

    private final double[] values;
    private int segment;

    /** A point with every value missing. */
    public Point() {
        values = new double[PropertyKeys.COUNT];
        Arrays.fill(values, Double.NaN);
    }

    /**
     * A point at a position, everything else missing.
     *
     * @param latDeg latitude, degrees, in [-90, 90]
     * @param lonDeg longitude, degrees, in [-180, 180]
     */
    public Point(double latDeg, double lonDeg) {
        this();
        values[PropertyKeys.lat.ordinal()] = latDeg;
        values[PropertyKeys.lon.ordinal()] = lonDeg;
    }

    private Point(double[] values, int segment) {
        this.values = values;
        this.segment = segment;
    }

    /** @return an independent copy of this point */
    public Point copy() {
        return new Point(values.clone(), segment);
    }

    /**
     * Linear interpolation of every property between two points; a property missing at either end is
     * missing in the result. The segment is {@code a}'s.
     *
     * @param a the point at {@code coef = 0}
     * @param b the point at {@code coef = 1}
     * @param coef the fraction of the way from {@code a} to {@code b}, usually in [0, 1]
     * @return a new point
     */
    public static Point interpolate(Point a, Point b, double coef) {
        double[] v = new double[PropertyKeys.COUNT];
        for (int k = 0; k < v.length; k++) {
            v[k] = a.values[k] + (b.values[k] - a.values[k]) * coef;
        }
        int bearing = PropertyKeys.bearing.ordinal();
        v[bearing] = coef < 1 ? a.values[bearing] : b.values[bearing];
        return new Point(v, a.segment);
    }

    /**
     * @param key the property
     * @return its value, {@code NaN} when missing
     */
    public double get(PropertyKeys key) {
        return values[key.ordinal()];
    }

    /**
     * @param key the property
     * @param value the new value, {@code NaN} to clear it
     */
    public void set(PropertyKeys key, double value) {
        values[key.ordinal()] = value;
    }

    /** @return whether {@code key} has a value (is not NaN) */
    public boolean has(PropertyKeys key) {
        return !Double.isNaN(values[key.ordinal()]);
    }

    /** @return the index of the track segment (0 for the first) */
    public int getSegment() {
        return segment;
    }

    /** @param segment the index of the track segment, {@code >= 0} */
    public void setSegment(int segment) {
        this.segment = segment;
    }

    /** @return latitude in degrees */
    public double getLatDeg() {
        return values[PropertyKeys.lat.ordinal()];
    }

    /** @return longitude in degrees */
    public double getLonDeg() {
        return values[PropertyKeys.lon.ordinal()];
    }

    /** @return latitude in radians */
    public double getLatRad() {
        return Math.toRadians(getLatDeg());
    }

    /** @return longitude in radians */
    public double getLonRad() {
        return Math.toRadians(getLonDeg());
    }

    /** @return elevation in metres, NaN when missing */
    public double getEle() {
        return get(PropertyKeys.ele);
    }

    /** @param eleM elevation in metres */
    public void setEle(double eleM) {
        set(PropertyKeys.ele, eleM);
    }

    /** @return distance from the start of the path, metres */
    public double getDist() {
        return get(PropertyKeys.dist);
    }

    /** @param distM distance from the start of the path, metres */
    public void setDist(double distM) {
        set(PropertyKeys.dist, distM);
    }

    /** @return speed in m/s, NaN when missing */
    public double getSpeed() {
        return get(PropertyKeys.speed);
    }

    /** @param speedMs speed in m/s */
    public void setSpeed(double speedMs) {
        set(PropertyKeys.speed, speedMs);
    }

    /** @return maximum safe speed in m/s, NaN when not computed */
    public double getSpeedMax() {
        return get(PropertyKeys.speedMax);
    }

    /** @param speedMaxMs maximum safe speed in m/s */
    public void setSpeedMax(double speedMaxMs) {
        set(PropertyKeys.speedMax, speedMaxMs);
    }

    /** @return grade as a ratio (0.05 = 5 %), NaN when not computed */
    public double getGrade() {
        return get(PropertyKeys.grade);
    }

    /** @param grade grade as a ratio */
    public void setGrade(double grade) {
        set(PropertyKeys.grade, grade);
    }

    /** @return bearing in radians clockwise from north */
    public double getBearing() {
        return get(PropertyKeys.bearing);
    }

    /** @param bearingRad bearing in radians clockwise from north */
    public void setBearing(double bearingRad) {
        set(PropertyKeys.bearing, bearingRad);
    }

    /** @return power in watts, NaN when missing */
    public double getPower() {
        return get(PropertyKeys.power);
    }

    /** @param powerW power in watts */
    public void setPower(double powerW) {
        set(PropertyKeys.power, powerW);
    }

    /** @return heart rate in bpm, NaN when missing */
    public double getHeartRate() {
        return get(PropertyKeys.heartRate);
    }

    /** @param hrBpm heart rate in bpm */
    public void setHeartRate(double hrBpm) {
        set(PropertyKeys.heartRate, hrBpm);
    }

    /** @return epoch seconds (fractional), NaN when untimed */
    public double getEpochSeconds() {
        return get(PropertyKeys.time);
    }

    /** @param epochSeconds epoch seconds (fractional), NaN for untimed */
    public void setEpochSeconds(double epochSeconds) {
        set(PropertyKeys.time, epochSeconds);
    }

    /** @return the time of the point, empty when untimed */
    public Optional<Instant> getInstant() {
        double t = getEpochSeconds();
        return Double.isNaN(t) ? Optional.empty() : Optional.of(GPXPath.toInstant(t));
    }

    /**
     * Sets the time and the elapsed seconds of the point.
     *
     * @param start the start of the path (elapsed = 0)
     * @param instant the time of this point
     */
    public void setInstant(Instant start, Instant instant) {
        double t = GPXPath.toEpochSeconds(instant);
        set(PropertyKeys.time, t);
        set(PropertyKeys.elapsed, t - GPXPath.toEpochSeconds(start));
    }

    /** @return seconds since the first timed point of the path, NaN when untimed */
    public double getElapsedSeconds() {
        return get(PropertyKeys.elapsed);
    }

    /** Package access for {@link GPXPath}: the live value array. */
    double[] values() {
        return values;
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder("Point{");
        boolean first = true;
        for (PropertyKeys k : PropertyKeys.all()) {
            double v = values[k.ordinal()];
            if (!Double.isNaN(v)) {
                if (!first) {
                    sb.append(", ");
                }
                sb.append(k.name()).append('=').append(v);
                first = false;
            }
        }
        return sb.append(", segment=").append(segment).append('}').toString();
    }
}
