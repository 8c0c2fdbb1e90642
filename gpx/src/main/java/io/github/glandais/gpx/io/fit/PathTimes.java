package io.github.glandais.gpx.io.fit;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.time.Instant;
import java.util.Objects;

/**
 * What a path's times say, as {@link FitFileWriter} sees them (whole seconds): whether they can be
 * kept, or say the path is untimed. Times are <i>untimed by evidence</i> when they are all one
 * instant (a route whose {@code <rtept>} times are the waypoints' creation time) or when they step
 * back by more than {@link #TOLERATED_STEP_BACK_S} once the clock glitches FIT writing repairs are
 * repaired (a lone point years ahead, a run of points more than an hour ahead that the clock comes
 * back from; see {@link FitFileWriter}).
 *
 * @param points the path's points, {@code >= 0}
 * @param timedPoints the points with a time, in [0, points]
 * @param first the first point's time, {@code null} when it has none
 * @param last the last point's time, {@code null} when it has none
 * @param earliest the earliest time, {@code null} when no point is timed
 * @param latest the latest time, {@code null} when no point is timed
 * @param stepBackS the largest step back, seconds (how far one time lies before the time kept
 *     before it), {@code 0} when the times ascend
 * @param spanS last minus first time once made ascending, seconds (what a FIT file's elapsed time
 *     would be), {@code 0} with fewer than two timed points
 * @param movedTimes how many times FIT writing moves to keep them ascending, in [0, timedPoints]
 */
public record PathTimes(
        int points,
        int timedPoints,
        Instant first,
        Instant last,
        Instant earliest,
        Instant latest,
        long stepBackS,
        long spanS,
        int movedTimes) {

    /**
     * A step back of at most this, seconds, is clock jitter (a receiver correcting its clock): the
     * times are kept and only moved forward.
     */
    public static final long TOLERATED_STEP_BACK_S = 10;

    /** Validates the counts. */
    public PathTimes {
        if (points < 0 || timedPoints < 0 || timedPoints > points) {
            throw new IllegalArgumentException("timed points " + timedPoints + " of " + points);
        }
        if (movedTimes < 0 || movedTimes > timedPoints) {
            throw new IllegalArgumentException("moved times " + movedTimes + " of " + timedPoints);
        }
        if (stepBackS < 0 || spanS < 0) {
            throw new IllegalArgumentException("negative step back or span: " + stepBackS + ", " + spanS);
        }
    }

    /**
     * @param path the path
     * @return what its times say
     */
    public static PathTimes of(GPXPath path) {
        Objects.requireNonNull(path, "path");
        int n = path.size();
        double[] time = path.values(PropertyKeys.time);
        long[] fit = new long[n];
        int timed = 0;
        double min = Double.POSITIVE_INFINITY;
        double max = Double.NEGATIVE_INFINITY;
        int firstTimed = -1;
        int lastTimed = -1;
        for (int i = 0; i < n; i++) {
            if (Double.isNaN(time[i])) {
                fit[i] = FitRecords.NO_TIME;
                continue;
            }
            timed++;
            min = Math.min(min, time[i]);
            max = Math.max(max, time[i]);
            if (firstTimed < 0) {
                firstTimed = i;
            }
            lastTimed = i;
            fit[i] = Math.round(time[i]); // seconds from any epoch: only differences matter here
        }
        long[] stats = new long[2];
        int moved = FitFileWriter.makeAscending(fit, stats);
        long span = timed < 2 ? 0 : Math.max(0, fit[lastTimed] - fit[firstTimed]);
        return new PathTimes(
                n,
                timed,
                n > 0 && !Double.isNaN(time[0]) ? GPXPath.toInstant(time[0]) : null,
                n > 0 && !Double.isNaN(time[n - 1]) ? GPXPath.toInstant(time[n - 1]) : null,
                timed == 0 ? null : GPXPath.toInstant(min),
                timed == 0 ? null : GPXPath.toInstant(max),
                stats[1],
                span,
                moved);
    }

    /** @return whether every point (at least one) has a time */
    public boolean allTimed() {
        return points > 0 && timedPoints == points;
    }

    /** @return whether at least two points are timed and all their times are one instant */
    public boolean oneInstant() {
        return timedPoints >= 2 && earliest.equals(latest);
    }

    /** @return whether the times step back by more than {@link #TOLERATED_STEP_BACK_S} */
    public boolean disordered() {
        return stepBackS > TOLERATED_STEP_BACK_S;
    }

    /** @return whether the times say the path is untimed: {@link #oneInstant()} or {@link #disordered()} */
    public boolean saysUntimed() {
        return oneInstant() || disordered();
    }

    /**
     * @return the times in words, for a message: {@code "all at 2001-06-02T00:18:15Z"}, or {@code
     *     "from F to L (earliest E, latest X, a step back of 12 min 0 s)"}
     */
    public String describe() {
        if (timedPoints == 0) {
            return "no time";
        }
        if (oneInstant()) {
            return "all at " + earliest;
        }
        StringBuilder s = new StringBuilder("from ")
                .append(first == null ? "no time" : first.toString())
                .append(" to ")
                .append(last == null ? "no time" : last.toString())
                .append(" (earliest ")
                .append(earliest)
                .append(", latest ")
                .append(latest);
        if (stepBackS > 0) {
            s.append(", a step back of ").append(duration(stepBackS));
        }
        return s.append(')').toString();
    }

    /**
     * @param seconds a duration, seconds, {@code >= 0}
     * @return it in words: {@code "12 min 0 s"}, {@code "3 h 2 min"}, {@code "730 d 4 h"}, {@code "5 s"}
     */
    public static String duration(long seconds) {
        if (seconds < 60) {
            return seconds + " s";
        }
        if (seconds < 3600) {
            return seconds / 60 + " min " + seconds % 60 + " s";
        }
        if (seconds < 86_400) {
            return seconds / 3600 + " h " + seconds % 3600 / 60 + " min";
        }
        return seconds / 86_400 + " d " + seconds % 86_400 / 3600 + " h";
    }
}
