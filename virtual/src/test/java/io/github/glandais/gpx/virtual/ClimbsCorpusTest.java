package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * The pipeline on the real climbs of the corpus (file elevations, smoothed 150 m): the ride time
 * must match the time of an ideal rider always at the steady speed of each 10 m piece's grade
 * (solved independently), within 3 % (the simulation also accelerates from 2 km/h, brakes for the
 * hairpins and stops at 2 m/s).
 */
class ClimbsCorpusTest {

    private static final Instant START = Instant.parse("2025-07-14T08:00:00Z");
    private static final double K = 0.7 * 0.5 * 1.225 / 2;

    @Test
    void everyClimbTakesTheSteadyStateTime() throws IOException {
        List<Path> files = TestData.files("gpx/climbs", "gpx");
        assumeFalse(files.isEmpty(), "corpus climbs not found: test skipped");
        GPXEnhancer enhancer = new GPXEnhancer(ElevationStep.smoothFileElevations(), HeartRateModel.none());
        for (Path file : files) {
            GPX gpx = new GPXFileReader().read(file);
            GPXPath path = gpx.getPaths().get(0);
            // the ideal time on the same 10 m / 150 m-smoothed profile
            GPXPath profile = path.copy();
            new GPXPerDistance().computeOnePointPerDistance(profile, 10);
            ElevationStep.smoothFileElevations().fixElevation(profile);
            double ideal = 0;
            for (int i = 0; i < profile.size() - 1; i++) {
                double d = profile.get(PropertyKeys.dist, i + 1) - profile.get(PropertyKeys.dist, i);
                double g = profile.get(PropertyKeys.grade, i);
                ideal += d / TestPaths.steadySpeed(280, 0.976, 80, 0.004, g, K);
            }
            enhancer.virtualize(Course.getDefault(path, START), false);
            RideSummary s = RideSummary.of(path);
            System.out.printf(
                    Locale.ROOT,
                    "%s: %.1f km, %.0f s (ideal %.0f s), %.1f km/h, max %.1f km/h, %.0f W%n",
                    file.getFileName(),
                    s.distanceM() / 1000,
                    s.totalTimeS(),
                    ideal,
                    s.avgSpeedMs() * 3.6,
                    s.maxSpeedMs() * 3.6,
                    s.avgPowerW());
            assertEquals(ideal, s.totalTimeS(), 0.03 * ideal, file.getFileName().toString());
            assertTrue(s.maxSpeedMs() <= 100 / 3.6 + 1e-9);
            for (int i = 0; i < path.size(); i++) {
                assertFalse(Double.isNaN(path.get(PropertyKeys.speed, i)), "speed at " + i);
                assertFalse(Double.isNaN(path.get(PropertyKeys.power, i)), "power at " + i);
            }
        }
    }
}
