package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;

/**
 * The heart-rate step of {@link GPXEnhancer}: simulates {@link
 * io.github.glandais.gpx.data.PropertyKeys#heartRate} on a timed path from its power. The {@code hr}
 * module's {@code HRSimulator} fits it: {@code HRSimulator.withDefaultModel()::simulateHeartRate}.
 * Implementations must be thread-safe.
 */
@FunctionalInterface
public interface HeartRateModel {

    /**
     * @param path a timed path with power, modified in place
     */
    void simulate(GPXPath path);

    /**
     * No heart rate: the step leaves the path as it is (the ride has no heart rate). For an explicit
     * "no heart rate" choice such as the CLI's {@code --no-hr}; not a default.
     *
     * @return a model that does nothing
     */
    static HeartRateModel none() {
        return path -> {};
    }
}
