/**
 * Smoothing (triangular kernel over distance or time) and total elevation gain.
 *
 * <pre>{@code
 * SmoothService smooth = new SmoothService();
 * smooth.smoothEle(path, 150.0);               // in place, O(n)
 * ElevationGain g = smooth.getElevationGain(path, GainPreset.DEM);
 * double up = g.ascentM();
 * }</pre>
 */
package io.github.glandais.gpx.elevation;
