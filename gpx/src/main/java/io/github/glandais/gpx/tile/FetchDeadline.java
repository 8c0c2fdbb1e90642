package io.github.glandais.gpx.tile;

import io.github.glandais.gpx.util.Checks;
import java.time.Duration;
import java.util.Objects;

/**
 * A deadline for getting a set of tiles (a map, a document's elevation fix): started once, then
 * checked by every wait. Each tile has its own timeout too; this bounds the whole, so a server that
 * drips bytes slowly enough to pass each tile's timeout still cannot hold a map or a file for long.
 *
 * @param what what the deadline is for, for messages ("the map", "the elevation fix of 'ride.gpx'")
 * @param budget the time allowed, positive
 * @param startNanos {@link System#nanoTime()} when it started
 */
public record FetchDeadline(String what, Duration budget, long startNanos) {

    /** Validates the parts. */
    public FetchDeadline {
        Objects.requireNonNull(what, "what");
        Checks.positive("budget", budget);
    }

    /**
     * @param what what the deadline is for
     * @param budget the time allowed, positive
     * @return a deadline starting now
     */
    public static FetchDeadline start(String what, Duration budget) {
        return new FetchDeadline(what, budget, System.nanoTime());
    }

    /** @return nanoseconds left, {@code <= 0} once passed */
    public long remainingNanos() {
        long budgetNanos = budget.toNanos();
        return budgetNanos - (System.nanoTime() - startNanos);
    }

    /** @return whether the deadline has passed */
    public boolean passed() {
        return remainingNanos() <= 0;
    }

    /** @return e.g. {@code "the deadline of 60 s for the map passed"} */
    public String describe() {
        return "the deadline of " + seconds(budget) + " for " + what + " passed";
    }

    private static String seconds(Duration d) {
        long ms = d.toMillis();
        return ms % 1000 == 0 ? (ms / 1000) + " s" : ms + " ms";
    }
}
