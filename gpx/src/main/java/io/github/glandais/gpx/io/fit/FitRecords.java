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

    private int size;
    /** Raw FIT timestamps: seconds since 1989-12-31T00:00:00Z, or system time when below 0x10000000. */
    long[] fitTime = new long[256];
    /** Latitude, semicircles. */
    int[] latSc = new int[256];
    /** Longitude, semicircles. */
    int[] lonSc = new int[256];
    /** Altitude, metres (enhanced_altitude preferred). */
    double[] eleM = new double[256];
    /** Speed, m/s (enhanced_speed preferred). */
    double[] speedMs = new double[256];
    /** Distance from the file, metres (kept for checks; the model recomputes it). */
    double[] distM = new double[256];
    /** Heart rate, bpm (after the HR merge). */
    double[] hrBpm = new double[256];
    /** Cadence, rpm. */
    double[] cadenceRpm = new double[256];
    /** Power, W. */
    double[] powerW = new double[256];
    /** Temperature, °C. */
    double[] temperatureC = new double[256];
    /** Segment index: incremented at each timer start that follows a timer stop. */
    int[] segment = new int[256];

    /** @return the number of records */
    int size() {
        return size;
    }

    /** Appends an empty record and returns its index. */
    int add() {
        if (size == fitTime.length) {
            int n = size + (size >> 1);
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
