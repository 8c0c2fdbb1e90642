package io.github.glandais.gpx.io.fit;

import java.util.List;
import java.util.Objects;

/**
 * What {@link FitFileWriter} changed or could not keep while writing one path, said out loud:
 * record times moved to keep them ascending, times filled in or replaced (an untimed course, a
 * path whose times say it is untimed), stops taken out of a course's times, waypoints too far from
 * the route to be course points. The writer never moves, holds or interpolates a position and never
 * drops a point: an invalid position is an error, every point is a record.
 *
 * @param type the type written
 * @param records the records written (one per point)
 * @param movedTimes record times changed to keep them ascending, {@code >= 0}
 * @param largestTimeShiftS the largest of those changes, seconds, {@code >= 0}
 * @param warnings one sentence per kind of change, in the order the writer made them; empty when
 *     the file holds the path as it was (never null)
 */
public record FitWriteResult(
        FitFileType type, int records, int movedTimes, long largestTimeShiftS, List<String> warnings) {

    /** Validates and copies the warnings. */
    public FitWriteResult {
        Objects.requireNonNull(type, "type");
        if (records < 0 || movedTimes < 0 || movedTimes > records || largestTimeShiftS < 0) {
            throw new IllegalArgumentException(
                    "moved times " + movedTimes + " of " + records + ", largest " + largestTimeShiftS + " s");
        }
        warnings = List.copyOf(warnings);
    }
}
