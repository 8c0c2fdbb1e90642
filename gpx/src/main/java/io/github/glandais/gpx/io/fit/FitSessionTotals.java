package io.github.glandais.gpx.io.fit;

/**
 * The totals a device wrote in a FIT {@code session} message, in model units ({@code NaN} where the
 * device left the field out). Read by {@link FitFileReader} into {@link FitSource#deviceSession()}
 * so that a rewrite can be compared with what the device computed.
 *
 * @param timerS total timer time (the time the timer ran, pauses excluded), seconds
 * @param elapsedS total elapsed time, seconds
 * @param distanceM total distance, metres
 * @param ascentM total ascent, metres
 * @param descentM total descent, metres
 * @param maxSpeedMs maximum speed ({@code enhanced_max_speed} preferred), m/s
 * @param avgCadenceRpm average cadence, rpm
 * @param avgPowerW average power, W
 * @param avgHeartRateBpm average heart rate, bpm
 * @param caloriesKcal total calories, kcal
 * @param maxPowerW maximum power, W
 * @param normalizedPowerW normalized power, W
 * @param thresholdPowerW the threshold power (FTP) the device used, W
 * @param intensityFactor intensity factor (normalized power over threshold power)
 * @param trainingStressScore training stress score
 */
public record FitSessionTotals(
        double timerS,
        double elapsedS,
        double distanceM,
        double ascentM,
        double descentM,
        double maxSpeedMs,
        double avgCadenceRpm,
        double avgPowerW,
        double avgHeartRateBpm,
        double caloriesKcal,
        double maxPowerW,
        double normalizedPowerW,
        double thresholdPowerW,
        double intensityFactor,
        double trainingStressScore) {

    /**
     * Totals without the power summary (max, normalized, threshold power, IF, TSS all {@code NaN}).
     *
     * @param timerS total timer time, seconds
     * @param elapsedS total elapsed time, seconds
     * @param distanceM total distance, metres
     * @param ascentM total ascent, metres
     * @param descentM total descent, metres
     * @param maxSpeedMs maximum speed, m/s
     * @param avgCadenceRpm average cadence, rpm
     * @param avgPowerW average power, W
     * @param avgHeartRateBpm average heart rate, bpm
     * @param caloriesKcal total calories, kcal
     */
    public FitSessionTotals(
            double timerS,
            double elapsedS,
            double distanceM,
            double ascentM,
            double descentM,
            double maxSpeedMs,
            double avgCadenceRpm,
            double avgPowerW,
            double avgHeartRateBpm,
            double caloriesKcal) {
        this(
                timerS,
                elapsedS,
                distanceM,
                ascentM,
                descentM,
                maxSpeedMs,
                avgCadenceRpm,
                avgPowerW,
                avgHeartRateBpm,
                caloriesKcal,
                Double.NaN,
                Double.NaN,
                Double.NaN,
                Double.NaN,
                Double.NaN);
    }
}
