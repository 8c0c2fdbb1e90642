package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.ElevationGain;
import io.github.glandais.gpx.elevation.GainPreset;
import io.github.glandais.gpx.elevation.SmoothService;
import java.util.Map;

/** The elevation figures of {@code info}. */
final class Elevations {

    private static final SmoothService SMOOTH = new SmoothService();

    private Elevations() {}

    /**
     * Adds ascentM/descentM (the original library's figure: sum of the deltas of the profile smoothed
     * over 150 m), ascentHysteresisM/descentHysteresisM ({@link GainPreset#DEFAULT}), minEleM and
     * maxEleM; {@code null} values when the path has no elevation.
     */
    static void describe(GPXPath path, Map<String, Object> p) {
        boolean hasEle = path.has(PropertyKeys.ele);
        ElevationGain original = hasEle ? SMOOTH.getTotalElevation(path) : null;
        ElevationGain hysteresis = hasEle ? SMOOTH.getElevationGain(path, GainPreset.DEFAULT) : null;
        p.put("ascentM", original == null ? null : InfoCommand.round1(original.ascentM()));
        p.put("descentM", original == null ? null : InfoCommand.round1(original.descentM()));
        p.put("ascentHysteresisM", hysteresis == null ? null : InfoCommand.round1(hysteresis.ascentM()));
        p.put("descentHysteresisM", hysteresis == null ? null : InfoCommand.round1(hysteresis.descentM()));
        double min = Double.NaN;
        double max = Double.NaN;
        for (int i = 0; i < path.size(); i++) {
            double e = path.get(PropertyKeys.ele, i);
            if (!Double.isNaN(e)) {
                min = Double.isNaN(min) ? e : Math.min(min, e);
                max = Double.isNaN(max) ? e : Math.max(max, e);
            }
        }
        p.put("minEleM", InfoCommand.round1(min));
        p.put("maxEleM", InfoCommand.round1(max));
    }
}
