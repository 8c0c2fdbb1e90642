/**
 * Heart-rate simulation: features ({@code DataPoint}, {@code Field}), an OLS model trained on real
 * rides with power and heart rate ({@code HRSimulator.train}), and the simulation of a heart rate
 * from a path's power ({@code HRSimulator.simulateHeartRate}).
 */
package io.github.glandais.gpx.hr;
