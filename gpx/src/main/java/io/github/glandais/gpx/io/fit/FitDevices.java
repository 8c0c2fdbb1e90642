package io.github.glandais.gpx.io.fit;

import com.garmin.fit.GarminProduct;
import com.garmin.fit.Manufacturer;
import java.util.Locale;

/** Human names of the devices a FIT {@code file_id} names, for a GPX {@code creator}. */
final class FitDevices {

    private FitDevices() {}

    /**
     * The device's name: its {@code product_name} when the file gives one (prefixed by the
     * manufacturer unless it already names it), else the manufacturer and, for Garmin, the product
     * ({@code "Garmin Edge 1000"}), else the manufacturer alone ({@code "Wahoo Fitness"}); the
     * manufacturer {@code development} without a product name gives nothing.
     *
     * @param manufacturer {@code file_id.manufacturer}, may be {@code null}
     * @param product {@code file_id.product}, may be {@code null}
     * @param productName {@code file_id.product_name}, may be {@code null}
     * @return the name, {@code null} when the file names no device
     */
    static String creatorName(Integer manufacturer, Integer product, String productName) {
        String maker = null;
        if (manufacturer != null && manufacturer != Manufacturer.DEVELOPMENT) {
            String m = Manufacturer.getStringFromValue(manufacturer);
            maker = m == null || m.isEmpty() ? null : words(m);
        }
        if (productName != null && !productName.isBlank()) {
            String p = productName.trim();
            if (maker == null || p.toLowerCase(Locale.ROOT).startsWith(maker.toLowerCase(Locale.ROOT))) {
                return p;
            }
            return maker + " " + p;
        }
        if (maker == null) {
            return null;
        }
        if (product != null && manufacturer == Manufacturer.GARMIN) {
            String p = GarminProduct.getStringFromValue(product);
            if (p != null && !p.isEmpty()) {
                return maker + " " + words(p);
            }
        }
        return maker;
    }

    /** {@code "EDGE1000"} → {@code "Edge 1000"}, {@code "WAHOO_FITNESS"} → {@code "Wahoo Fitness"}. */
    static String words(String constant) {
        StringBuilder out = new StringBuilder(constant.length() + 4);
        boolean wordStart = true;
        char prev = 0;
        for (int i = 0; i < constant.length(); i++) {
            char c = constant.charAt(i);
            if (c == '_') {
                out.append(' ');
                wordStart = true;
                prev = c;
                continue;
            }
            if (i > 0 && prev != '_' && Character.isDigit(c) != Character.isDigit(prev)) {
                out.append(' ');
                wordStart = true;
            }
            out.append(wordStart ? Character.toUpperCase(c) : Character.toLowerCase(c));
            wordStart = false;
            prev = c;
        }
        return out.toString();
    }
}
