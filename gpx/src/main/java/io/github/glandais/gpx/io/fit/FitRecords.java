package io.github.glandais.gpx.io.fit;

import java.util.Arrays;

/**
 * The {@code record} messages of one decoded FIT file, column by column, in file order and in the
 * units of the model (no SDK types). Missing values: {@link #NO_TIME} for times, {@link
 * #NO_POSITION} for positions, {@code NaN} for the rest. Package-private: the reader turns it into
 * {@link io.github.glandais.gpx.data.GPXPath}s; tests compare it with published decodes.
 */
final class FitRecords {

    /** Marker of a record without timestamp. */
    static final long NO_TIME = Long.MIN_VALUE;

    /** Marker of a record without position (FIT's own invalid sint32). */
    static final int NO_POSITION = 0x7FFFFFFF;

    /** The smallest capacity of the columns. */
    static final int MIN_CAPACITY = 64;

    private int size;
    /** Raw FIT timestamps: seconds since 1989-12-31T00:00:00Z, or system time when below 0x10000000. */
    long[] fitTime;
    /** Latitude, semicircles. */
    int[] latSc;
    /** Longitude, semicircles. */
    int[] lonSc;
    /** Altitude, metres (enhanced_altitude preferred). */
    double[] eleM;
    /** Speed, m/s (enhanced_speed preferred). */
    double[] speedMs;
    /** Distance from the file, metres (kept for checks; the model recomputes it). */
    double[] distM;
    /** Heart rate, bpm (after the HR merge). */
    double[] hrBpm;
    /** Cadence, rpm. */
    double[] cadenceRpm;
    /** Power, W. */
    double[] powerW;
    /** Temperature, °C. */
    double[] temperatureC;
    /**
     * Segment index, set by {@link FitDecodedFile} (its {@code segmentOfNextRecord}, the one place
     * that assigns it): incremented at each timer start that follows a timer stop.
     */
    int[] segment;

    /** The most records the columns ever hold: what the read limits allow. */
    private final int maxRecords;

    /**
     * @param capacity the records expected (the columns grow by half beyond it); at least {@link
     *     #MIN_CAPACITY} and at most {@code maxRecords} are allocated
     * @param maxRecords the most records the columns will hold (the caller refuses more before
     *     {@link #add()}): they never grow past it
     */
    FitRecords(int capacity, int maxRecords) {
        this.maxRecords = Math.max(1, maxRecords);
        int n = Math.min(this.maxRecords, Math.max(MIN_CAPACITY, capacity));
        fitTime = new long[n];
        latSc = new int[n];
        lonSc = new int[n];
        eleM = new double[n];
        speedMs = new double[n];
        distM = new double[n];
        hrBpm = new double[n];
        cadenceRpm = new double[n];
        powerW = new double[n];
        temperatureC = new double[n];
        segment = new int[n];
    }

    /**
     * The capacity to start with for a part of {@code partBytes} bytes: one record per {@link
     * #BYTES_PER_RECORD} bytes, never more than {@code remaining} (what the read limits still allow).
     * A ride of the usual 1 s records (32 to 50 bytes each, definitions and other messages
     * included) then needs no growth, or one at its end; a file of other messages reserves at most
     * 2.4 bytes of columns per byte of input, which the input itself already holds in memory.
     *
     * @param partBytes the size of the part
     * @param remaining the records the limits still allow
     * @return the capacity
     */
    static int capacityFor(long partBytes, long remaining) {
        long estimate = partBytes / BYTES_PER_RECORD + 1;
        return (int) Math.max(1, Math.min(estimate, Math.min(remaining, Integer.MAX_VALUE - 16)));
    }

    /**
     * Bytes per record of the initial estimate: the BWR ride has 48 bytes of file per record, the
     * activities {@link FitFileWriter} writes about 34.
     */
    static final int BYTES_PER_RECORD = 32;

    /** @return the number of records */
    int size() {
        return size;
    }

    /** Appends an empty record and returns its index. */
    int add() {
        if (size == fitTime.length) {
            if (size >= maxRecords) {
                throw new IllegalStateException("more than " + maxRecords + " records: the caller checks the limit");
            }
            int n = (int) Math.min(maxRecords, size + (long) (size >> 1) + 1);
            fitTime = Arrays.copyOf(fitTime, n);
            latSc = Arrays.copyOf(latSc, n);
            lonSc = Arrays.copyOf(lonSc, n);
            eleM = Arrays.copyOf(eleM, n);
            speedMs = Arrays.copyOf(speedMs, n);
            distM = Arrays.copyOf(distM, n);
            hrBpm = Arrays.copyOf(hrBpm, n);
            cadenceRpm = Arrays.copyOf(cadenceRpm, n);
            powerW = Arrays.copyOf(powerW, n);
            temperatureC = Arrays.copyOf(temperatureC, n);
            segment = Arrays.copyOf(segment, n);
        }
        int i = size++;
        fitTime[i] = NO_TIME;
        latSc[i] = NO_POSITION;
        lonSc[i] = NO_POSITION;
        eleM[i] = Double.NaN;
        speedMs[i] = Double.NaN;
        distM[i] = Double.NaN;
        hrBpm[i] = Double.NaN;
        cadenceRpm[i] = Double.NaN;
        powerW[i] = Double.NaN;
        temperatureC[i] = Double.NaN;
        segment[i] = 0;
        return i;
    }

    /** @return whether record {@code i} has a position inside [-90, 90] × [-180, 180] */
    boolean hasPosition(int i) {
        return validPosition(latSc[i], lonSc[i]);
    }

    /** @return whether a position in semicircles is valid and inside [-90, 90] × [-180, 180] */
    static boolean validPosition(int latSc, int lonSc) {
        if (latSc == NO_POSITION || lonSc == NO_POSITION) {
            return false;
        }
        double lat = FitUnits.semicirclesToDeg(latSc);
        double lon = FitUnits.semicirclesToDeg(lonSc);
        return lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180;
    }
}
