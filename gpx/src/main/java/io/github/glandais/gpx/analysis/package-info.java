/**
 * Whole-path geometry: self-crossing ({@link io.github.glandais.gpx.analysis.GPXPathAnalysis#isCrossing})
 * and the wind direction that blows most against the rider ({@link
 * io.github.glandais.gpx.analysis.GPXPathAnalysis#getHeadwind}).
 *
 * <pre>{@code
 * Headwind h = new GPXPathAnalysis().getHeadwind(path);
 * double windFromDeg = h.directionDeg(); // e.g. for WindProviderConstant
 * }</pre>
 */
package io.github.glandais.gpx.analysis;
