package io.github.glandais.gpx.moduletest;

import io.github.glandais.gpx.climb.Climb;
import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.Locale;

public class FirstRide {
    public static void main(String[] args) throws IOException {
        // read any GPX or FIT file (strict; GPXFileReader.lenient() skips bad points and counts them)
        GPX gpx = TrackFiles.read(Path.of("samples/col-de-l-exemple.gpx"));
        GPXPath route = gpx.getPaths().get(0);

        // climbs, as the original computes them: 10 m resampling, 150 m smoothing
        GPXPath profile = route.copy();
        new GPXPerDistance().computeOnePointPerDistance(profile, 10.0);
        new SmoothService().smoothEle(profile, 150.0);
        for (Climb c : new ClimbDetector().getClimbs(profile)) {
            System.out.printf(
                    Locale.ROOT,
                    "%.1f km at %.1f %% (%s)%n",
                    c.lengthM() / 1000,
                    c.gradePct(),
                    c.category().label());
        }

        // a virtual ride: elevation from Mapterhorn tiles (network), the shipped heart-rate model, default rider
        GPXEnhancer enhancer = GPXEnhancer.withDefaults(MapterhornConfig.defaults());
        enhancer.virtualize(gpx, Instant.parse("2026-07-14T08:00:00Z"), Course::getDefault, false);
        new GPXFileWriter().write(gpx, Path.of("ride.gpx"));
        new FitFileWriter().writeActivity(gpx.getPaths().get(0), Path.of("ride.fit"));
    }
}
