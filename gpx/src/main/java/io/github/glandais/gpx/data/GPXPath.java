package io.github.glandais.gpx.data;

import io.github.glandais.gpx.util.Checks;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * A track or route: an ordered list of points stored column by column, one primitive {@code
 * double[]} per {@link PropertyKeys} (allocated on first use) and one {@code int[]} of segment
 * indexes. No per-point objects or maps are kept, so a million-point path costs about {@code 8 bytes
 * × used columns} per point.
 *
 * <p>Missing values are {@link Double#NaN}. {@link #computeArrays()} fills the derived columns
 * ({@link PropertyKeys#dist}, {@link PropertyKeys#elapsed}, {@link PropertyKeys#grade}, {@link
 * PropertyKeys#bearing}, and {@link PropertyKeys#speed} where it is missing and times exist); the
 * readers call it, and so does every algorithm that changes the geometry.
 *
 * <p>Each column also says whether it is <b>derived</b> ({@link #isDerived(PropertyKeys)}): all its
 * values were computed by {@link #computeArrays()} (or resampled from such values), none was read
 * from a file or set by code. Writers use it to write only what the source said: a recorded GPX
 * without speed gets a speed column from its times, which {@code GPXFileWriter} leaves out unless
 * asked. Setting values ({@link #set}, {@link #setValues}, {@link #setPoint}) makes a column not
 * derived; {@link #replaceValues(PropertyKeys, double[])} (an in-place transformation such as smoothing)
 * keeps the flag.
 *
 * <p>Not thread-safe for concurrent modification; concurrent reads are safe: no reading method
 * writes (a derived column that was never computed is computed for the caller only, see {@link
 * #derivedValues(PropertyKeys)}), and no method hands out the live storage ({@link
 * #rawColumn(PropertyKeys)} returns a copy), so a reader cannot change a path shared with others.
 */
public final class GPXPath {

    private static final int INITIAL_CAPACITY = 16;

    private String name;
    private final PathType type;
    private String activityType;
    private int size;
    private double[][] columns = new double[PropertyKeys.COUNT][];
    private int[] segments = new int[0];
    private int modCount;
    /** Bit k set: column k is derived (see {@link #isDerived(PropertyKeys)}). */
    private long derived;

    private volatile AverageIndex[] averageIndexes = new AverageIndex[PropertyKeys.COUNT];

    /**
     * An empty path.
     *
     * @param name its name, may be {@code null}
     * @param type track or route
     */
    public GPXPath(String name, PathType type) {
        this.name = name;
        this.type = Objects.requireNonNull(type, "type");
        ensureColumn(PropertyKeys.lat);
        ensureColumn(PropertyKeys.lon);
    }

    /**
     * A path made of copies of points.
     *
     * @param name its name, may be {@code null}
     * @param type track or route
     * @param points the points, in order
     * @return the path, with {@link #computeArrays()} applied
     */
    public static GPXPath of(String name, PathType type, List<Point> points) {
        GPXPath path = new GPXPath(name, type);
        for (Point p : points) {
            path.addPoint(p);
        }
        path.computeArrays();
        return path;
    }

    /** @return the name, or {@code null} */
    public String getName() {
        return name;
    }

    /** @param name the new name, may be {@code null} */
    public void setName(String name) {
        this.name = name;
    }

    /** @return track or route */
    public PathType getType() {
        return type;
    }

    /** @return the free-text activity type of the track ({@code <trk><type>}, e.g. "Cycling"), or {@code null} */
    public String getActivityType() {
        return activityType;
    }

    /** @param activityType the activity type, may be {@code null} */
    public void setActivityType(String activityType) {
        this.activityType = activityType;
    }

    /** @return the number of points */
    public int size() {
        return size;
    }

    /** @return whether the path has no point */
    public boolean isEmpty() {
        return size == 0;
    }

    /**
     * Appends a point at a position, every other value missing, in the current last segment.
     *
     * @param latDeg latitude, degrees
     * @param lonDeg longitude, degrees
     * @return the index of the new point
     */
    public int addPoint(double latDeg, double lonDeg) {
        int i = size;
        grow(size + 1);
        size++;
        for (double[] c : columns) {
            if (c != null) {
                c[i] = Double.NaN;
            }
        }
        columns[PropertyKeys.lat.ordinal()][i] = latDeg;
        columns[PropertyKeys.lon.ordinal()][i] = lonDeg;
        segments[i] = i == 0 ? 0 : segments[i - 1];
        modCount++;
        return i;
    }

    /**
     * Appends a copy of a point (all its values and its segment).
     *
     * @param p the point
     * @return the index of the new point
     */
    public int addPoint(Point p) {
        int i = addPoint(p.getLatDeg(), p.getLonDeg());
        setPoint(i, p);
        return i;
    }

    /**
     * @param key a property
     * @param i a point index in [0, size)
     * @return the value, {@code NaN} when missing
     */
    public double get(PropertyKeys key, int i) {
        Objects.checkIndex(i, size);
        double[] c = columns[key.ordinal()];
        return c == null ? Double.NaN : c[i];
    }

    /**
     * @param key a property
     * @param i a point index in [0, size)
     * @param value the value, {@code NaN} to clear it
     */
    public void set(PropertyKeys key, int i, double value) {
        Objects.checkIndex(i, size);
        double[] c = columns[key.ordinal()];
        if (c == null) {
            if (Double.isNaN(value)) {
                return;
            }
            c = ensureColumn(key);
        }
        c[i] = value;
        if (!Double.isNaN(value)) {
            derived &= ~bit(key);
        }
        modCount++;
    }

    /** @return whether at least one point has a value for {@code key} */
    public boolean has(PropertyKeys key) {
        double[] c = columns[key.ordinal()];
        if (c == null) {
            return false;
        }
        for (int i = 0; i < size; i++) {
            if (!Double.isNaN(c[i])) {
                return true;
            }
        }
        return false;
    }

    /** @return how many points have a value for {@code key} */
    public int count(PropertyKeys key) {
        double[] c = columns[key.ordinal()];
        int n = 0;
        if (c != null) {
            for (int i = 0; i < size; i++) {
                if (!Double.isNaN(c[i])) {
                    n++;
                }
            }
        }
        return n;
    }

    /**
     * @param key a property
     * @return a new array of {@link #size()} values, NaN where missing
     */
    public double[] values(PropertyKeys key) {
        double[] c = columns[key.ordinal()];
        if (c == null) {
            double[] r = new double[size];
            Arrays.fill(r, Double.NaN);
            return r;
        }
        return Arrays.copyOf(c, size);
    }

    /**
     * Replaces a whole column.
     *
     * @param key a property
     * @param values exactly {@link #size()} values (copied), NaN where missing
     */
    public void setValues(PropertyKeys key, double[] values) {
        if (values.length != size) {
            throw new IllegalArgumentException(
                    "setValues(" + key + "): expected " + size + " values, got " + values.length);
        }
        double[] c = ensureColumn(key);
        System.arraycopy(values, 0, c, 0, size);
        derived &= ~bit(key);
        modCount++;
    }

    /**
     * Replaces a whole column by a transformation of itself (smoothing, cleaning): as {@link
     * #setValues(PropertyKeys, double[])}, but the column keeps its {@linkplain
     * #isDerived(PropertyKeys) derived} flag.
     *
     * @param key a property
     * @param values exactly {@link #size()} values (copied), NaN where missing
     */
    public void replaceValues(PropertyKeys key, double[] values) {
        boolean wasDerived = isDerived(key);
        setValues(key, values);
        if (wasDerived) {
            derived |= bit(key);
        }
    }

    /** Removes every value of {@code key} (lat and lon cannot be removed). */
    public void clear(PropertyKeys key) {
        if (key == PropertyKeys.lat || key == PropertyKeys.lon) {
            throw new IllegalArgumentException("lat and lon cannot be cleared");
        }
        columns[key.ordinal()] = null;
        derived &= ~bit(key);
        modCount++;
    }

    /**
     * @param key a property
     * @return whether every value of the column was computed by this library from the other columns
     *     ({@link #computeArrays()}: distance, elapsed time, grade, bearing, and the speed from the
     *     times when the path had none), so that a writer may leave it out; {@code false} for a column
     *     read from a file or set by code, and for an absent one
     */
    public boolean isDerived(PropertyKeys key) {
        return (derived & bit(key)) != 0;
    }

    /**
     * Marks a column as derived or not (for algorithms that rebuild columns: a column resampled from
     * a derived one stays derived).
     *
     * @param key a property other than lat and lon
     * @param isDerived whether every value of the column is computed
     */
    public void setDerived(PropertyKeys key, boolean isDerived) {
        if (key == PropertyKeys.lat || key == PropertyKeys.lon) {
            throw new IllegalArgumentException("lat and lon are never derived");
        }
        if (isDerived) {
            derived |= bit(key);
        } else {
            derived &= ~bit(key);
        }
    }

    private static long bit(PropertyKeys key) {
        return 1L << key.ordinal();
    }

    /**
     * A column for reading in hot loops: a copy of its {@link #size()} values, or {@code null} when
     * the column was never allocated (no point ever had a value for {@code key}). Writing into the
     * copy does not change the path; use {@link #setValues(PropertyKeys, double[])}.
     *
     * @param key a property
     * @return a new array of {@code size()} values, or {@code null}
     */
    public double[] rawColumn(PropertyKeys key) {
        double[] c = columns[key.ordinal()];
        return c == null ? null : Arrays.copyOf(c, size);
    }

    /** @return whether the column of {@code key} is allocated (it may still hold only NaN) */
    public boolean hasColumn(PropertyKeys key) {
        return columns[key.ordinal()] != null;
    }

    /** The live storage of a column, for this package's readers only (never written through). */
    double[] column(PropertyKeys key) {
        return columns[key.ordinal()];
    }

    /**
     * The values of a property, for reading: a copy of the stored column when it exists; otherwise,
     * for a derived property ({@link PropertyKeys#dist}, {@link PropertyKeys#elapsed}, {@link
     * PropertyKeys#grade}, {@link PropertyKeys#bearing}, {@link PropertyKeys#speed}), the values
     * {@link #computeArrays()} would give, computed for the caller only: the path is not modified.
     *
     * @param key a property
     * @return a new array of {@link #size()} values, NaN where missing
     */
    public double[] derivedValues(PropertyKeys key) {
        double[] c = columns[key.ordinal()];
        if (c != null) {
            return Arrays.copyOf(c, size);
        }
        if (key == PropertyKeys.dist
                || key == PropertyKeys.elapsed
                || key == PropertyKeys.grade
                || key == PropertyKeys.bearing
                || key == PropertyKeys.speed) {
            GPXPath scratch = copy();
            scratch.computeArrays();
            return scratch.values(key);
        }
        return values(key);
    }

    /**
     * @param i a point index
     * @return the segment index of point {@code i} (0 for the first segment)
     */
    public int getSegment(int i) {
        Objects.checkIndex(i, size);
        return segments[i];
    }

    /**
     * @param i a point index
     * @param segment the segment index, {@code >= 0}
     */
    public void setSegment(int i, int segment) {
        Objects.checkIndex(i, size);
        Checks.atLeast("segment", segment, 0);
        segments[i] = segment;
    }

    /** @return the number of distinct segments (0 for an empty path) */
    public int getSegmentCount() {
        int n = 0;
        for (int i = 0; i < size; i++) {
            if (i == 0 || segments[i] != segments[i - 1]) {
                n++;
            }
        }
        return n;
    }

    /**
     * @param i a point index
     * @return a new, independent copy of point {@code i}
     */
    public Point getPoint(int i) {
        Objects.checkIndex(i, size);
        Point p = new Point();
        double[] v = p.values();
        for (int k = 0; k < v.length; k++) {
            double[] c = columns[k];
            if (c != null) {
                v[k] = c[i];
            }
        }
        p.setSegment(segments[i]);
        return p;
    }

    /**
     * Overwrites point {@code i} with all the values and the segment of {@code p}.
     *
     * @param i a point index
     * @param p the values
     */
    public void setPoint(int i, Point p) {
        Objects.checkIndex(i, size);
        double[] v = p.values();
        for (int k = 0; k < v.length; k++) {
            double[] c = columns[k];
            if (c == null && !Double.isNaN(v[k])) {
                c = ensureColumn(PropertyKeys.all()[k]);
            }
            if (c != null) {
                c[i] = v[k];
            }
            if (!Double.isNaN(v[k])) {
                derived &= ~(1L << k);
            }
        }
        segments[i] = p.getSegment();
        modCount++;
    }

    /** @return copies of all the points, in order */
    public List<Point> getPoints() {
        List<Point> points = new ArrayList<>(size);
        for (int i = 0; i < size; i++) {
            points.add(getPoint(i));
        }
        return points;
    }

    /**
     * Replaces every point (copies them) and recomputes the derived columns.
     *
     * @param points the new points
     */
    public void setPoints(List<Point> points) {
        size = 0;
        columns = new double[PropertyKeys.COUNT][];
        segments = new int[0];
        derived = 0;
        ensureColumn(PropertyKeys.lat);
        ensureColumn(PropertyKeys.lon);
        for (Point p : points) {
            addPoint(p);
        }
        computeArrays();
    }

    /**
     * Keeps only the points whose index is {@code true} in {@code keep}.
     *
     * @param keep one flag per point
     */
    public void retain(boolean[] keep) {
        if (keep.length != size) {
            throw new IllegalArgumentException("retain: expected " + size + " flags, got " + keep.length);
        }
        int j = 0;
        for (int i = 0; i < size; i++) {
            if (keep[i]) {
                for (double[] c : columns) {
                    if (c != null) {
                        c[j] = c[i];
                    }
                }
                segments[j] = segments[i];
                j++;
            }
        }
        size = j;
        modCount++;
        computeArrays();
    }

    /**
     * Reserves room for at least {@code points} points in every column, allocated now or later, so
     * that a reader that can estimate how many points come (from the length of its input) grows the
     * columns once instead of by half their size each time they fill up; {@link #trimToSize()}
     * releases what was not used. Nothing changes when the path already has that room.
     *
     * @param points how many points to make room for, {@code >= 0}
     * @throws IllegalArgumentException when {@code points} is negative
     */
    public void ensureCapacity(int points) {
        Checks.atLeast("points", points, 0);
        if (points <= segments.length) {
            return;
        }
        for (int k = 0; k < columns.length; k++) {
            double[] c = columns[k];
            if (c != null) {
                double[] g = Arrays.copyOf(c, points);
                Arrays.fill(g, c.length, points, Double.NaN);
                columns[k] = g;
            }
        }
        segments = Arrays.copyOf(segments, points);
    }

    /**
     * Releases the spare capacity of the columns (a path grows by half its size when it fills up, so
     * up to a third of a large path read point by point is spare). The readers call it on every path
     * they return.
     */
    public void trimToSize() {
        int capacity = Math.max(size, 1);
        if (segments.length == capacity) {
            return;
        }
        for (int k = 0; k < columns.length; k++) {
            if (columns[k] != null) {
                columns[k] = Arrays.copyOf(columns[k], capacity);
            }
        }
        segments = Arrays.copyOf(segments, capacity);
    }

    /**
     * Replaces every column and the segment indexes at once by new ones of another size, taking the
     * arrays over without copying them (the caller must not use them afterwards): the resamplers
     * build the new columns beside the old ones, and this keeps the peak at old plus new instead of
     * growing the old columns first. A column that stays keeps its {@linkplain #isDerived derived}
     * flag; the derived columns are not recomputed (call {@link #computeArrays()}).
     *
     * @param newSize the new number of points, {@code >= 0}
     * @param newColumns per {@link PropertyKeys#ordinal()}, {@code newSize} values (NaN where
     *     missing), or {@code null} to drop that column; lat and lon must be present
     * @param newSegments the segment index of every point, {@code newSize} values
     * @throws IllegalArgumentException when an array has another length, or lat or lon is missing
     */
    public void replaceAll(int newSize, double[][] newColumns, int[] newSegments) {
        if (newSize < 0 || newColumns.length != PropertyKeys.COUNT || newSegments.length != newSize) {
            throw new IllegalArgumentException("replaceAll: " + newSize + " points, " + newColumns.length + " columns, "
                    + newSegments.length + " segment indexes");
        }
        if (newColumns[PropertyKeys.lat.ordinal()] == null || newColumns[PropertyKeys.lon.ordinal()] == null) {
            throw new IllegalArgumentException("replaceAll: lat and lon must be present");
        }
        for (double[] c : newColumns) {
            if (c != null && c.length != newSize) {
                throw new IllegalArgumentException(
                        "replaceAll: a column of " + c.length + " values, expected " + newSize);
            }
        }
        int capacity = Math.max(newSize, 1);
        for (int k = 0; k < columns.length; k++) {
            double[] c = newColumns[k];
            if (c == null) {
                columns[k] = null;
                derived &= ~(1L << k);
            } else {
                columns[k] = c.length == capacity ? c : Arrays.copyOf(c, capacity);
            }
        }
        segments = newSegments.length == capacity ? newSegments : Arrays.copyOf(newSegments, capacity);
        size = newSize;
        modCount++;
    }

    /** @return a deep copy */
    public GPXPath copy() {
        GPXPath c = new GPXPath(name, type);
        c.activityType = activityType;
        c.size = size;
        c.derived = derived;
        for (int k = 0; k < columns.length; k++) {
            c.columns[k] = columns[k] == null ? null : Arrays.copyOf(columns[k], Math.max(size, 1));
        }
        c.segments = Arrays.copyOf(segments, Math.max(size, 1));
        return c;
    }

    /**
     * Computes the derived columns: cumulative <b>travel</b> distance on the sphere ({@link
     * Geo#distanceM}), elapsed seconds since the first timed point, and per point the grade and
     * bearing towards the next point of its segment with a larger distance (the last points of a
     * segment copy the previous value of the segment; a segment of one point gets grade 0 and bearing
     * 0). Speed is filled from times, by the same rule, only where it is missing; a speed column the
     * path did not have is then {@linkplain #isDerived(PropertyKeys) derived}, as are distance,
     * elapsed time, grade and bearing. Zero-length steps never divide by zero.
     *
     * <p>Travel distance (DESIGN §3 "Reading GPX"): the distance sums inside segments; the straight
     * line from one segment's last point to the next segment's first point is a <em>gap</em>, not
     * distance, so {@link PropertyKeys#dist} is unchanged across it (the first point of a segment has
     * the distance of the last point of the previous one). See {@link #getGapCount()} and {@link
     * #getGapDistanceM()}.
     */
    public void computeArrays() {
        int n = size;
        double[] lat = columns[PropertyKeys.lat.ordinal()];
        double[] lon = columns[PropertyKeys.lon.ordinal()];
        double[] dist = ensureColumn(PropertyKeys.dist);
        double[] grade = ensureColumn(PropertyKeys.grade);
        double[] bearing = ensureColumn(PropertyKeys.bearing);
        double[] ele = columns[PropertyKeys.ele.ordinal()];
        double[] time = columns[PropertyKeys.time.ordinal()];
        if (time != null) {
            double[] elapsed = ensureColumn(PropertyKeys.elapsed);
            double t0 = Double.NaN;
            for (int i = 0; i < n; i++) {
                if (!Double.isNaN(time[i])) {
                    t0 = time[i];
                    break;
                }
            }
            for (int i = 0; i < n; i++) {
                elapsed[i] = time[i] - t0;
            }
        }
        boolean speedIsNew = time != null && (isDerived(PropertyKeys.speed) || !has(PropertyKeys.speed));
        double[] speed = time == null ? null : ensureColumn(PropertyKeys.speed);
        double d = 0;
        for (int a = 0; a < n; ) {
            int b = segmentEnd(a);
            d = fillSegment(a, b, d, lat, lon, ele, time, dist, grade, bearing, speed);
            a = b;
        }
        derived |= bit(PropertyKeys.dist) | bit(PropertyKeys.grade) | bit(PropertyKeys.bearing);
        if (time != null) {
            derived |= bit(PropertyKeys.elapsed);
        }
        if (speedIsNew) {
            derived |= bit(PropertyKeys.speed);
        }
        modCount++;
    }

    /** The end (exclusive) of the segment run starting at point {@code a}. */
    private int segmentEnd(int a) {
        int b = a + 1;
        while (b < size && segments[b] == segments[a]) {
            b++;
        }
        return b;
    }

    /**
     * The derived columns of the points a..b-1 (one segment) in one forward pass, the travel distance
     * starting at {@code d0}: each point's sine and cosine of latitude are computed once and serve
     * both its legs. A point waits until the first later point with a larger distance (its "next")
     * and then gets its grade ({@link #fillGrades}'s rule), bearing and missing speed towards it;
     * the points with no farther point copy the last computed values. Bit for bit the values of
     * {@link Geo#distanceM(double, double, double, double)} and {@link Geo#bearingRad(double, double,
     * double, double)} (the same operations in the same order).
     *
     * @return the distance at the segment's last point
     */
    private static double fillSegment(
            int a,
            int b,
            double d0,
            double[] lat,
            double[] lon,
            double[] ele,
            double[] time,
            double[] dist,
            double[] grade,
            double[] bearing,
            double[] speed) {
        double d = d0;
        dist[a] = d;
        double latR = Math.toRadians(lat[a]);
        double cosLat = Math.cos(latR);
        double sinLat = Math.sin(latR);
        int pending = a; // the first point still waiting for its next
        for (int i = a + 1; i < b; i++) {
            double latPrevR = latR;
            double cosPrev = cosLat;
            double sinPrev = sinLat;
            latR = Math.toRadians(lat[i]);
            cosLat = Math.cos(latR);
            sinLat = Math.sin(latR);
            double dLon = Math.toRadians(lon[i] - lon[i - 1]);
            d += Geo.distanceM(latPrevR, cosPrev, latR, cosLat, dLon);
            dist[i] = d;
            if (!(dist[i] > dist[i - 1])) {
                continue;
            }
            // point i is the next of every waiting point pending..i-1
            for (int k = pending; k < i; k++) {
                double run = dist[i] - dist[k];
                grade[k] = ele == null ? Double.NaN : (ele[i] - ele[k]) / run;
                if (k == i - 1) {
                    bearing[k] = Geo.bearingRad(sinPrev, cosPrev, sinLat, cosLat, dLon);
                } else {
                    double latK = Math.toRadians(lat[k]);
                    bearing[k] = Geo.bearingRad(
                            Math.sin(latK), Math.cos(latK), sinLat, cosLat, Math.toRadians(lon[i] - lon[k]));
                }
                if (speed != null && Double.isNaN(speed[k])) {
                    double dt = time[i] - time[k];
                    if (dt > 0) {
                        speed[k] = run / dt;
                    }
                }
            }
            pending = i;
        }
        // points with no further point farther away: copy the last computed values (the rule of
        // fillGrades, written on the distances as stored, so that a NaN position behaves the same)
        int lastComputed = -1;
        for (int i = a; i < b; i++) {
            if (i < b - 1 && dist[b - 1] > dist[i]) {
                lastComputed = i;
            } else if (lastComputed >= 0) {
                grade[i] = grade[lastComputed];
                bearing[i] = bearing[lastComputed];
                if (speed != null && Double.isNaN(speed[i]) && i > a) {
                    speed[i] = speed[i - 1];
                }
            } else {
                grade[i] = ele == null ? Double.NaN : 0.0;
                bearing[i] = 0.0;
            }
        }
        return d;
    }

    /**
     * @param i a point index
     * @return whether point {@code i} starts a segment after the first one: between point {@code i −
     *     1} and point {@code i} lies a gap, which is not travel distance
     */
    public boolean isSegmentStart(int i) {
        Objects.checkIndex(i, size);
        return i > 0 && segments[i] != segments[i - 1];
    }

    /** @return the number of gaps: the segment breaks between consecutive points (0 for one segment) */
    public int getGapCount() {
        int n = 0;
        for (int i = 1; i < size; i++) {
            if (segments[i] != segments[i - 1]) {
                n++;
            }
        }
        return n;
    }

    /**
     * @return the sum of the gaps' straight-line (great-circle) lengths, metres: what the travel
     *     distance leaves out; 0 without gaps
     */
    public double getGapDistanceM() {
        double[] lat = columns[PropertyKeys.lat.ordinal()];
        double[] lon = columns[PropertyKeys.lon.ordinal()];
        double d = 0;
        for (int i = 1; i < size; i++) {
            if (segments[i] != segments[i - 1]) {
                d += Geo.distanceM(lat[i - 1], lon[i - 1], lat[i], lon[i]);
            }
        }
        return d;
    }

    /**
     * Recomputes only the grade column after an elevation change, with the rule of {@link
     * #computeArrays()}; the distances are not recomputed (they are computed first if absent).
     */
    public void updateGrades() {
        double[] dist = columns[PropertyKeys.dist.ordinal()];
        if (dist == null) {
            computeArrays();
            return;
        }
        double[] ele = columns[PropertyKeys.ele.ordinal()];
        double[] grade = ensureColumn(PropertyKeys.grade);
        for (int a = 0; a < size; ) {
            int b = segmentEnd(a);
            fillGrades(a, b, dist, ele, grade);
            a = b;
        }
        modCount++;
    }

    /**
     * The grade rule, the one place it is written, on the points a..b-1 (one segment): towards the
     * next point with a larger distance; the points with no farther point copy the last computed
     * grade; a segment without any farther point gets 0 (NaN without elevations).
     */
    private static void fillGrades(int a, int b, double[] dist, double[] ele, double[] grade) {
        int next = -1;
        for (int i = b - 2; i >= a; i--) {
            if (dist[i + 1] > dist[i]) {
                next = i + 1;
            }
            if (next >= 0) {
                grade[i] = ele == null ? Double.NaN : (ele[next] - ele[i]) / (dist[next] - dist[i]);
            }
        }
        int lastComputed = -1;
        for (int i = a; i < b; i++) {
            if (i < b - 1 && dist[b - 1] > dist[i]) {
                lastComputed = i;
            } else if (lastComputed >= 0) {
                grade[i] = grade[lastComputed];
            } else {
                grade[i] = ele == null ? Double.NaN : 0.0;
            }
        }
    }

    /**
     * @return the total travel distance in metres (the last point's {@link PropertyKeys#dist}: the
     *     gaps between segments are not counted, see {@link #computeArrays()}), 0 if empty
     */
    public double getTotalDistanceM() {
        if (size == 0) {
            return 0;
        }
        double[] dist = columns[PropertyKeys.dist.ordinal()];
        if (dist == null) {
            // a read: sum the distances without storing them
            double[] lat = columns[PropertyKeys.lat.ordinal()];
            double[] lon = columns[PropertyKeys.lon.ordinal()];
            double d = 0;
            for (int i = 1; i < size; i++) {
                if (segments[i] == segments[i - 1]) {
                    d += Geo.distanceM(lat[i - 1], lon[i - 1], lat[i], lon[i]);
                }
            }
            return d;
        }
        return dist[size - 1];
    }

    /** @return the time of the first timed point, empty when untimed */
    public Optional<Instant> getStartTime() {
        double[] time = columns[PropertyKeys.time.ordinal()];
        if (time != null) {
            for (int i = 0; i < size; i++) {
                if (!Double.isNaN(time[i])) {
                    return Optional.of(toInstant(time[i]));
                }
            }
        }
        return Optional.empty();
    }

    /** @return the time of the last timed point, empty when untimed */
    public Optional<Instant> getEndTime() {
        double[] time = columns[PropertyKeys.time.ordinal()];
        if (time != null) {
            for (int i = size - 1; i >= 0; i--) {
                if (!Double.isNaN(time[i])) {
                    return Optional.of(toInstant(time[i]));
                }
            }
        }
        return Optional.empty();
    }

    /**
     * Time-weighted average of a property over an interval of elapsed seconds: the integral of the
     * piecewise-linear interpolation of {@code key} (points where it or the elapsed time is missing
     * are skipped) divided by the interval's length. The bounds may come in either order and are
     * clamped to the first and last sample; an empty interval gives the interpolated value there. The
     * first call after a change builds a prefix-integral index in O(n); every further call costs
     * O(log n).
     *
     * @param fromS one bound, elapsed seconds
     * @param toS the other bound, elapsed seconds
     * @param key the property to average
     * @return the average, {@code NaN} when the path has no sample of {@code key} with a time
     */
    public double getAverage(double fromS, double toS, PropertyKeys key) {
        AverageIndex index = averageIndex(key);
        return index.average(Math.min(fromS, toS), Math.max(fromS, toS));
    }

    private AverageIndex averageIndex(PropertyKeys key) {
        AverageIndex[] indexes = averageIndexes;
        AverageIndex index = indexes[key.ordinal()];
        int stamp = modCount;
        if (index == null || index.stamp != stamp) {
            index = AverageIndex.build(columns[PropertyKeys.elapsed.ordinal()], columns[key.ordinal()], size, stamp);
            AverageIndex[] copy = indexes.clone();
            copy[key.ordinal()] = index;
            averageIndexes = copy;
        }
        return index;
    }

    /** Prefix integrals of one property over elapsed time (immutable). */
    private static final class AverageIndex {
        final int stamp;
        final double[] t;
        final double[] v;
        final double[] integral;

        private AverageIndex(int stamp, double[] t, double[] v, double[] integral) {
            this.stamp = stamp;
            this.t = t;
            this.v = v;
            this.integral = integral;
        }

        static AverageIndex build(double[] elapsed, double[] values, int n, int stamp) {
            if (elapsed == null || values == null) {
                return new AverageIndex(stamp, new double[0], new double[0], new double[0]);
            }
            PathSeries series = PathSeries.keep(elapsed, values, n);
            double[] t = series.positions();
            double[] v = series.values();
            int m = t.length;
            double[] integral = new double[m];
            for (int i = 1; i < m; i++) {
                integral[i] = integral[i - 1] + (t[i] - t[i - 1]) * (v[i] + v[i - 1]) / 2;
            }
            return new AverageIndex(stamp, t, v, integral);
        }

        /** Index of the last sample with t <= x (x within [t0, tN]). */
        private int floor(double x) {
            int lo = 0;
            int hi = t.length - 1;
            while (lo < hi) {
                int mid = (lo + hi + 1) >>> 1;
                if (t[mid] <= x) {
                    lo = mid;
                } else {
                    hi = mid - 1;
                }
            }
            return lo;
        }

        private double valueAt(int i, double x) {
            if (i >= t.length - 1 || t[i + 1] == t[i]) {
                return v[i];
            }
            return v[i] + (v[i + 1] - v[i]) * (x - t[i]) / (t[i + 1] - t[i]);
        }

        private double integralTo(double x) {
            int i = floor(x);
            return integral[i] + (x - t[i]) * (v[i] + valueAt(i, x)) / 2;
        }

        double average(double a, double b) {
            int m = t.length;
            if (m == 0) {
                return Double.NaN;
            }
            double lo = Math.max(t[0], Math.min(a, t[m - 1]));
            double hi = Math.max(t[0], Math.min(b, t[m - 1]));
            if (hi - lo <= 0) {
                return valueAt(floor(lo), lo);
            }
            return (integralTo(hi) - integralTo(lo)) / (hi - lo);
        }
    }

    /**
     * @param epochSeconds seconds since the epoch, fractional
     * @return the instant, rounded to the nanosecond
     */
    public static Instant toInstant(double epochSeconds) {
        long s = (long) Math.floor(epochSeconds);
        long nanos = Math.round((epochSeconds - s) * 1e9);
        if (nanos >= 1_000_000_000L) {
            s++;
            nanos -= 1_000_000_000L;
        }
        return Instant.ofEpochSecond(s, nanos);
    }

    /**
     * @param instant an instant
     * @return seconds since the epoch, fractional (microsecond precision for present-day dates)
     */
    public static double toEpochSeconds(Instant instant) {
        return instant.getEpochSecond() + instant.getNano() / 1e9;
    }

    private double[] ensureColumn(PropertyKeys key) {
        double[] c = columns[key.ordinal()];
        int capacity = Math.max(segments.length, INITIAL_CAPACITY);
        if (c == null) {
            c = new double[capacity];
            Arrays.fill(c, Double.NaN);
            columns[key.ordinal()] = c;
        }
        return c;
    }

    private void grow(int minCapacity) {
        if (minCapacity <= segments.length) {
            return;
        }
        int capacity = Math.max(INITIAL_CAPACITY, Math.max(minCapacity, segments.length + (segments.length >> 1)));
        for (int k = 0; k < columns.length; k++) {
            double[] c = columns[k];
            if (c != null && c.length < capacity) {
                double[] g = Arrays.copyOf(c, capacity);
                Arrays.fill(g, c.length, capacity, Double.NaN);
                columns[k] = g;
            }
        }
        segments = Arrays.copyOf(segments, capacity);
    }

    @Override
    public String toString() {
        return "GPXPath{name=" + name + ", type=" + type + ", points=" + size + '}';
    }
}
