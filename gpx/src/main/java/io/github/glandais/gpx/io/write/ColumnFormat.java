package io.github.glandais.gpx.io.write;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.ArrayList;
import java.util.List;

/** How the JSON and CSV exports print each property: decimals, and ISO-8601 for time. */
final class ColumnFormat {

    private ColumnFormat() {}

    /** @return the decimals kept for a property (trailing zeros are dropped) */
    static int decimals(PropertyKeys key) {
        switch (key) {
            case lat:
            case lon:
                return 7;
            case grade:
            case bearing:
                return 5;
            case elapsed:
            case speed:
            case speedMax:
                return 3;
            case ele:
            case dist:
            case temperature:
                return 2;
            default:
                return 1;
        }
    }

    /**
     * @param key a property
     * @param value a value, not NaN
     * @return its text: ISO-8601 UTC for time, a plain decimal otherwise ({@code Locale.ROOT})
     */
    static String format(PropertyKeys key, double value) {
        if (!Double.isFinite(value)) {
            return value > 0 ? "Infinity" : value < 0 ? "-Infinity" : "NaN";
        }
        return key == PropertyKeys.time ? Formats.time(value) : Formats.decimal(value, decimals(key), true);
    }

    /** @return the properties present in at least one of the paths, in {@link PropertyKeys} order */
    static List<PropertyKeys> present(List<GPXPath> paths) {
        List<PropertyKeys> keys = new ArrayList<>();
        for (PropertyKeys k : PropertyKeys.values()) {
            for (GPXPath p : paths) {
                if (k == PropertyKeys.lat || k == PropertyKeys.lon || p.has(k)) {
                    keys.add(k);
                    break;
                }
            }
        }
        return keys;
    }
}
