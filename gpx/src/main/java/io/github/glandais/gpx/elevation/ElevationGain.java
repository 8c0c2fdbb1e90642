package io.github.glandais.gpx.elevation;

/**
 * Total elevation gain and loss of a profile.
 *
 * @param ascentM the sum of the counted rises, metres, {@code >= 0}
 * @param descentM the sum of the counted drops, metres, {@code >= 0} (a positive number)
 */
public record ElevationGain(double ascentM, double descentM) {

    /** No gain, no loss. */
    public static final ElevationGain ZERO = new ElevationGain(0, 0);

    /**
     * @throws IllegalArgumentException if a value is NaN, infinite or negative
     */
    public ElevationGain {
        if (!(ascentM >= 0) || Double.isInfinite(ascentM)) {
            throw new IllegalArgumentException("ascentM must be finite and >= 0, got " + ascentM);
        }
        if (!(descentM >= 0) || Double.isInfinite(descentM)) {
            throw new IllegalArgumentException("descentM must be finite and >= 0, got " + descentM);
        }
    }
}
