package io.github.glandais.gpx.io.fit;

/** The kind of FIT file {@link FitFileWriter} writes. */
public enum FitFileType {
    /**
     * A course (FIT file type 6) to follow on a device: file id, course (name, sport), lap, timer
     * start event, records, timer stop event. Times are optional.
     */
    COURSE,
    /**
     * A recorded activity (FIT file type 4) as Garmin Connect and Strava import it: file id, device
     * info, timer events, records, lap, session, activity. Every point needs a time.
     */
    ACTIVITY
}
