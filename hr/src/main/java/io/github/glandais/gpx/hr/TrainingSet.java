package io.github.glandais.gpx.hr;

import java.util.List;
import java.util.Objects;

/**
 * What a model was trained on, as stored in the model file.
 *
 * @param fitter how it was fitted, e.g. {@code "smile-core 2.6.0 OLS (QR)"}
 * @param sampleStepS the sampling step of the training data, seconds
 * @param samples the total number of training samples
 * @param rides the rides, in training order
 */
public record TrainingSet(String fitter, double sampleStepS, int samples, List<Ride> rides) {

    /** @throws IllegalArgumentException if a count is negative or the step is not positive */
    public TrainingSet {
        Objects.requireNonNull(fitter, "fitter");
        rides = List.copyOf(rides);
        if (!(sampleStepS > 0)) {
            throw new IllegalArgumentException("sampleStepS must be > 0, got " + sampleStepS);
        }
        if (samples < 0) {
            throw new IllegalArgumentException("samples must be >= 0, got " + samples);
        }
    }

    /**
     * One training ride.
     *
     * @param file the file name (no directory), or a label for rides not read from a file
     * @param track the track name inside the file, may be {@code null}
     * @param samples its number of training samples
     * @param durationS its elapsed duration, seconds
     */
    public record Ride(String file, String track, int samples, double durationS) {
        /** @throws IllegalArgumentException if {@code samples < 0} */
        public Ride {
            Objects.requireNonNull(file, "file");
            if (samples < 0) {
                throw new IllegalArgumentException("samples must be >= 0, got " + samples);
            }
        }
    }
}
