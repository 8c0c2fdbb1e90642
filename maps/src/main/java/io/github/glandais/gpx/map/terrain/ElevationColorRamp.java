package io.github.glandais.gpx.map.terrain;

/**
 * Colour ramps of the elevation map: a hypsometric tint for the ground (green lowlands, yellow
 * hills, brown mountains, white summits, relative to the map's elevation range), a water colour for
 * ground at or below sea level, and a vivid blue → magenta → red ramp for the track's relative
 * elevation, readable over the tint.
 */
public final class ElevationColorRamp {

    /** Ground at or below 0 m. */
    public static final int WATER_RGB = 0xA9CBE6;

    private static final double[] GROUND_STOPS = {0.0, 0.2, 0.45, 0.7, 0.88, 1.0};
    private static final int[] GROUND_RGB = {0x5E9A5A, 0x9DC27A, 0xE6DC9A, 0xC79A66, 0xA88A7C, 0xF4F2F0};

    private static final double[] TRACK_STOPS = {0.0, 0.5, 1.0};
    private static final int[] TRACK_RGB = {0x1F4FD6, 0xA8209E, 0xE3141B};

    private ElevationColorRamp() {}

    /**
     * @param t relative elevation, 0 = lowest, 1 = highest (clamped)
     * @return the ground tint, 0xRRGGBB
     */
    public static int ground(double t) {
        return interpolate(GROUND_STOPS, GROUND_RGB, t);
    }

    /**
     * @param t relative elevation of the track, 0 = lowest point, 1 = highest (clamped)
     * @return the track colour, 0xRRGGBB
     */
    public static int track(double t) {
        return interpolate(TRACK_STOPS, TRACK_RGB, t);
    }

    /**
     * Darkens or lightens a colour by an illumination.
     *
     * @param rgb the colour, 0xRRGGBB
     * @param factor the multiplier, {@code >= 0} (channels are clamped to 255)
     * @return the shaded colour, 0xRRGGBB
     */
    public static int scale(int rgb, double factor) {
        int r = (int) Math.min(255, Math.round(((rgb >> 16) & 0xFF) * factor));
        int g = (int) Math.min(255, Math.round(((rgb >> 8) & 0xFF) * factor));
        int b = (int) Math.min(255, Math.round((rgb & 0xFF) * factor));
        return (r << 16) | (g << 8) | b;
    }

    private static int interpolate(double[] stops, int[] colors, double t) {
        double v = Double.isNaN(t) ? 0 : Math.max(0, Math.min(1, t));
        int k = 0;
        while (k < stops.length - 2 && v > stops[k + 1]) {
            k++;
        }
        double f = (v - stops[k]) / (stops[k + 1] - stops[k]);
        int c0 = colors[k];
        int c1 = colors[k + 1];
        int r = (int) Math.round(((c0 >> 16) & 0xFF) + f * (((c1 >> 16) & 0xFF) - ((c0 >> 16) & 0xFF)));
        int g = (int) Math.round(((c0 >> 8) & 0xFF) + f * (((c1 >> 8) & 0xFF) - ((c0 >> 8) & 0xFF)));
        int b = (int) Math.round((c0 & 0xFF) + f * ((c1 & 0xFF) - (c0 & 0xFF)));
        return (r << 16) | (g << 8) | b;
    }
}
