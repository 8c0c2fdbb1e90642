/**
 * Heart-rate simulation: features ({@link io.github.glandais.gpx.hr.Field}, {@link
 * io.github.glandais.gpx.hr.DataPoint}), linear models fitted by OLS with Smile on real rides with
 * power and heart rate ({@link io.github.glandais.gpx.hr.HRModelTrainer}, {@link
 * io.github.glandais.gpx.hr.HRTraining}), stored as readable JSON ({@link
 * io.github.glandais.gpx.hr.HRModel}), measured free-running on unseen rides ({@link
 * io.github.glandais.gpx.hr.HREvaluator}), and the free-running simulation of a heart rate from a
 * path's power ({@link io.github.glandais.gpx.hr.HRSimulator}); a rider's own first-order model
 * ({@link io.github.glandais.gpx.hr.PersonalHRModel}, fitted by {@link
 * io.github.glandais.gpx.hr.PersonalHRCalibrator} without Smile, measured by {@link
 * io.github.glandais.gpx.hr.PersonalHREvaluation}).
 *
 * <pre>{@code
 * // simulate with the shipped model (no Smile needed at run time: a linear model is a dot product)
 * HRSimulator.withDefaultModel().simulateHeartRate(path);   // timed path with power
 *
 * // train the specification's model on your own rides and use it
 * HRSimulator mine = new HRSimulator();
 * mine.train(List.of(ride1, ride2));                         // rides with heart rate and power
 * mine.simulateHeartRate(path);
 *
 * // measure a model free-running (only the first heart rate given) on rides it has not seen
 * HREvaluator.Summary s = new HREvaluator().evaluate(HRModel.defaultModel(), rides);
 *
 * // a rider's own model, calibrated on the first 20 minutes of a recorded ride
 * PersonalHRModel own = new PersonalHRCalibrator().calibrate(ride, "ride.fit", 20 * 60);
 * own.simulateHeartRate(path);
 * }</pre>
 *
 * <p>Units: heart rates in bpm (clamped to [60, 220]), powers in W, times in elapsed seconds.
 */
package io.github.glandais.gpx.hr;
