package io.github.glandais.gpx.moduletest;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.ElevationStep;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;

public class FirstRideOffline {
    public static void main(String[] args) throws IOException {
        GPX gpx = TrackFiles.read(Path.of(args.length > 0 ? args[0] : "samples/col-de-l-exemple.gpx"));
        Path out = Path.of(args.length > 1 ? args[1] : ".");

        // offline: the file's own elevations, smoothed over 150 m, instead of terrain tiles
        GPXEnhancer enhancer = new GPXEnhancer(
                ElevationStep.smoothFileElevations(), HRSimulator.withDefaultModel()::simulateHeartRate);
        enhancer.virtualize(gpx, Instant.parse("2026-07-14T08:00:00Z"), Course::getDefault, false);
        new GPXFileWriter().write(gpx, out.resolve("ride.gpx"));
        new FitFileWriter().writeActivity(gpx.getPaths().get(0), out.resolve("ride.fit"));
    }
}
