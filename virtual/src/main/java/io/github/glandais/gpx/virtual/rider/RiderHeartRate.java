package io.github.glandais.gpx.virtual.rider;

import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRModelFormatException;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.hr.PersonalHRModel;
import io.github.glandais.gpx.virtual.HeartRateModel;
import java.util.Objects;
import java.util.Optional;

/**
 * The heart-rate step of a rider: the personal model of the profile ({@link
 * RiderProfile#heartRateModel()}, a {@link PersonalHRModel} from {@code gpx2web hr calibrate}) when
 * it has one, else the population model shifted by the profile's {@link RiderProfile#hrOffsetBpm()}.
 * Stateless.
 */
public final class RiderHeartRate {

    private RiderHeartRate() {}

    /**
     * @param profile a rider profile
     * @param sourceName how to name the profile in error messages (its file)
     * @return its personal heart-rate model, empty when it has none
     * @throws HRModelFormatException if the profile's heart-rate model is not a valid personal model
     */
    public static Optional<PersonalHRModel> personalModel(RiderProfile profile, String sourceName)
            throws HRModelFormatException {
        Objects.requireNonNull(profile, "profile");
        if (profile.heartRateModel() == null) {
            return Optional.empty();
        }
        return Optional.of(PersonalHRModel.fromJsonNode(profile.heartRateModel(), sourceName + ": heartRateModel"));
    }

    /**
     * @param profile a rider profile
     * @param sourceName how to name the profile in error messages
     * @param population the population model used when the profile has no personal model
     * @return the heart-rate step: the personal model, else {@code population} plus the profile's
     *     offset ({@link HRSimulator#withOffset})
     * @throws HRModelFormatException if the profile's heart-rate model is not a valid personal model
     */
    public static HeartRateModel of(RiderProfile profile, String sourceName, HRModel population)
            throws HRModelFormatException {
        Optional<PersonalHRModel> personal = personalModel(profile, sourceName);
        if (personal.isPresent()) {
            return personal.get()::simulateHeartRate;
        }
        return HRSimulator.withOffset(population, profile.hrOffsetBpm())::simulateHeartRate;
    }
}
