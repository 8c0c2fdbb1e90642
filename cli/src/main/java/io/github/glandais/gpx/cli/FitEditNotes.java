package io.github.glandais.gpx.cli;

import java.util.Locale;

/** The lines the commands print about FIT sources they cannot or do not rebuild. */
final class FitEditNotes {

    private FitEditNotes() {}

    /**
     * @param n a count
     * @return it with a space between thousands ({@code 2 263})
     */
    static String count(long n) {
        return String.format(Locale.ROOT, "%,d", n).replace(',', ' ');
    }

    /**
     * @param records how many records the FIT source holds
     * @return why it cannot become GPX
     */
    static String positionless(int records) {
        return count(records) + " record" + (records == 1 ? "" : "s") + ", none with a position: GPX needs positions";
    }
}
