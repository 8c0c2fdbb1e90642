package io.github.glandais.gpx.filter;

import io.github.glandais.gpx.util.Checks;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * What {@link GpsSpikeFilter} found in one path. Indexes count from 0 and are those of the path as it
 * was examined (before anything was dropped).
 *
 * @param pathName the path's name, may be {@code null}
 * @param pointCount how many points the path had when examined
 * @param spikes points reached and left at an impossible speed (or, untimed, out-and-back jumps far
 *     off the line of close neighbours), alone or in displaced blocks of consecutive points, and first
 *     or last points far off the rest of the path; the amount is how far the first one lies from the
 *     previous (for a first point: the next) good point, metres
 * @param missingPositions points at exactly (0, 0) in a path that is elsewhere; the amount is how far
 *     the first one lies from the previous good point, metres ({@code NaN} when it has none)
 * @param timeGlitches timed points whose time jumps by more than the limit away from the rest of the
 *     path; the amount is the first jump, seconds (negative backwards)
 * @param jumps position jumps at an impossible speed that do not come back (kept: either side may be
 *     the right one; a path of up to five points reports its impossible legs here); the amount is the
 *     first jump, metres
 * @param dropped whether the spikes and missing positions were removed and the glitched times cleared
 */
public record SpikeReport(
        String pathName,
        int pointCount,
        SpikeReport.Finding spikes,
        SpikeReport.Finding missingPositions,
        SpikeReport.Finding timeGlitches,
        SpikeReport.Finding jumps,
        boolean dropped) {

    /**
     * One kind of glitch.
     *
     * @param count how many points, {@code >= 0}
     * @param firstIndex the index of the first one, {@code -1} when none
     * @param firstAmount the first one's size (metres or seconds, see {@link SpikeReport}), {@code
     *     NaN} when none
     */
    public record Finding(int count, int firstIndex, double firstAmount) {

        /** Nothing found. */
        public static final Finding NONE = new Finding(0, -1, Double.NaN);

        /** Validates. */
        public Finding {
            if (count < 0 || (count == 0) != (firstIndex < 0)) {
                throw new IllegalArgumentException(
                        "a finding needs count >= 0 and a first index exactly when count > 0, got count=" + count
                                + ", firstIndex=" + firstIndex);
            }
        }

        /** @return whether at least one point was found */
        public boolean found() {
            return count > 0;
        }
    }

    /** Validates. */
    public SpikeReport {
        Checks.atLeast("pointCount", pointCount, 0);
        java.util.Objects.requireNonNull(spikes, "spikes");
        java.util.Objects.requireNonNull(missingPositions, "missingPositions");
        java.util.Objects.requireNonNull(timeGlitches, "timeGlitches");
        java.util.Objects.requireNonNull(jumps, "jumps");
    }

    /** @return whether nothing was found */
    public boolean isClean() {
        return !spikes.found() && !missingPositions.found() && !timeGlitches.found() && !jumps.found();
    }

    /** @return the points removed ({@code spikes + missingPositions} when dropped, else 0) */
    public int droppedPoints() {
        return dropped ? spikes.count() + missingPositions.count() : 0;
    }

    /** @return the points a drop removes (spikes and missing positions), whether or not dropped */
    public int spikeCount() {
        return spikes.count() + missingPositions.count();
    }

    /**
     * One line per finding, in English, with counts, first index and size, e.g. {@code "1 GPS spike
     * (first at point 5210, 4953.1 km off the track), dropped"}.
     *
     * @return the lines, empty when clean
     */
    public List<String> describe() {
        List<String> lines = new ArrayList<>(4);
        String fate = dropped ? "dropped" : "kept";
        if (spikes.found()) {
            lines.add(String.format(
                    Locale.ROOT,
                    "%d GPS spike%s (first at point %d, %s off the track), %s",
                    spikes.count(),
                    spikes.count() == 1 ? "" : "s",
                    spikes.firstIndex(),
                    distance(spikes.firstAmount()),
                    fate));
        }
        if (missingPositions.found()) {
            lines.add(String.format(
                    Locale.ROOT,
                    "%d position%s at exactly (0, 0) treated as missing (first at point %d%s), %s",
                    missingPositions.count(),
                    missingPositions.count() == 1 ? "" : "s",
                    missingPositions.firstIndex(),
                    Double.isNaN(missingPositions.firstAmount())
                            ? ""
                            : ", " + distance(missingPositions.firstAmount()) + " off the track",
                    fate));
        }
        if (timeGlitches.found()) {
            lines.add(String.format(
                    Locale.ROOT,
                    "%d time glitch%s: the time jumps %s %s (first at point %d), %s",
                    timeGlitches.count(),
                    timeGlitches.count() == 1 ? "" : "es",
                    duration(Math.abs(timeGlitches.firstAmount())),
                    timeGlitches.firstAmount() < 0 ? "backwards" : "forwards",
                    timeGlitches.firstIndex(),
                    dropped ? "those times treated as missing" : "kept"));
        }
        if (jumps.found()) {
            lines.add(String.format(
                    Locale.ROOT,
                    "%d position jump%s at an impossible speed without return (first at point %d, %s), kept",
                    jumps.count(),
                    jumps.count() == 1 ? "" : "s",
                    jumps.firstIndex(),
                    distance(jumps.firstAmount())));
        }
        return lines;
    }

    private static String distance(double m) {
        return m >= 1000 ? String.format(Locale.ROOT, "%.1f km", m / 1000) : String.format(Locale.ROOT, "%.0f m", m);
    }

    private static String duration(double s) {
        double days = s / 86_400;
        if (days >= 365.25) {
            return String.format(Locale.ROOT, "%.1f years", days / 365.25);
        }
        return String.format(Locale.ROOT, "%.1f days", days);
    }
}
