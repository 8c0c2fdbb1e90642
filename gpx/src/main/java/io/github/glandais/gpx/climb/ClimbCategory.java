package io.github.glandais.gpx.climb;

/**
 * Strava-style climb category, from the climb's score {@code length m × grade %} (see {@link
 * CategoryThresholds}).
 */
public enum ClimbCategory {
    /** Below the category 4 threshold. */
    UNCATEGORIZED("NC"),
    /** Category 4. */
    CAT_4("Cat 4"),
    /** Category 3. */
    CAT_3("Cat 3"),
    /** Category 2. */
    CAT_2("Cat 2"),
    /** Category 1. */
    CAT_1("Cat 1"),
    /** Hors catégorie. */
    HC("HC");

    private final String label;

    ClimbCategory(String label) {
        this.label = label;
    }

    /** @return the label as Strava prints it: "NC" (not categorised), "Cat 4", "Cat 3", "Cat 2", "Cat 1" or "HC" */
    public String label() {
        return label;
    }
}
