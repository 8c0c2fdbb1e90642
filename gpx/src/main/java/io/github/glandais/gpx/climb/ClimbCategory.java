package io.github.glandais.gpx.climb;

/**
 * Strava-style climb category, from the climb's score {@code length m × grade %} (see {@link
 * CategoryThresholds}).
 */
public enum ClimbCategory {
    /** Below the category 4 threshold. */
    UNCATEGORIZED("NC"),
    /** Category 4. */
    CAT_4("4"),
    /** Category 3. */
    CAT_3("3"),
    /** Category 2. */
    CAT_2("2"),
    /** Category 1. */
    CAT_1("1"),
    /** Hors catégorie. */
    HC("HC");

    private final String label;

    ClimbCategory(String label) {
        this.label = label;
    }

    /** @return the short label: "NC", "4", "3", "2", "1" or "HC" */
    public String label() {
        return label;
    }
}
