package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.climb.Climb;
import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.GpxSchemas;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The README's library example, run as written, against a local tile server instead of Mapterhorn. */
class ReadmeExampleTest {

    @Test
    void libraryExampleOfTheReadme(@TempDir Path dir) throws IOException {
        Path routeFile = planeRoute(dir, "route.gpx");
        try (LocalTileServer server = LocalTileServer.start()) {
            server.serveResources("/plane", TerrariumFixtures.RESOURCE_ROOT + "/plane");
            MapterhornConfig tiles = MapterhornConfig.defaults()
                    .withTileUrlTemplate(server.url(TerrariumFixtures.Surface.PLANE.pathTemplate()))
                    .withCacheRoot(dir.resolve("cache"));
            List<String> printed = new ArrayList<>();

            // --- the README example, with `tiles` for MapterhornConfig.defaults() ---
            GPX gpx = TrackFiles.read(routeFile);
            GPXPath route = gpx.getPaths().get(0);

            GPXPath profile = route.copy();
            new GPXPerDistance().computeOnePointPerDistance(profile, 10.0);
            new SmoothService().smoothEle(profile, 150.0);
            for (Climb c : new ClimbDetector().getClimbs(profile)) {
                printed.add(String.format(
                        Locale.ROOT,
                        "%.1f km at %.1f %% (%s)",
                        c.lengthM() / 1000,
                        c.gradePct(),
                        c.category().label()));
            }

            GPXEnhancer enhancer = GPXEnhancer.withDefaults(tiles);
            enhancer.virtualize(gpx, Instant.parse("2026-07-14T08:00:00Z"), Course::getDefault, false);
            new GPXFileWriter().write(gpx, dir.resolve("ride.gpx"));
            new FitFileWriter().writeActivity(gpx.getPaths().get(0), dir.resolve("ride.fit"));
            // --- end of the example ---

            assertTrue(printed.isEmpty(), "the file's flat profile has no climb: " + printed);
            assertTrue(server.totalRequests() > 0, "elevations come from the tiles");
        }
        assertEquals(null, GpxSchemas.validationError(java.nio.file.Files.readAllBytes(dir.resolve("ride.gpx"))));
        GPXPath ride = TrackFiles.read(dir.resolve("ride.fit")).getPaths().get(0);
        assertEquals(Instant.parse("2026-07-14T08:00:00Z"), ride.getStartTime().orElseThrow());
        assertTrue(ride.has(PropertyKeys.heartRate) && ride.has(PropertyKeys.power), "HR and power simulated");
        assertTrue(ride.get(PropertyKeys.ele, 0) > 900, "terrain elevation, not the file's 0 m");
    }

    /** A 9 km route due east over the analytic plane tiles, its elevations wrongly 0 m in the file. */
    static Path planeRoute(Path dir, String fileName) throws IOException {
        double n = 1 << TerrariumFixtures.ZOOM;
        double y = TerrariumFixtures.Y0 + 0.8;
        double lat = Math.toDegrees(Math.atan(Math.sinh(Math.PI * (1 - 2 * y / n))));
        GPXPath route = new GPXPath("plane", PathType.ROUTE);
        for (int k = 0; k <= 90; k++) {
            double x = TerrariumFixtures.X0 + 0.3 + 1.4 * k / 90;
            int i = route.addPoint(lat, x / n * 360 - 180);
            route.set(PropertyKeys.ele, i, 0.0);
        }
        route.computeArrays();
        Path file = dir.resolve(fileName);
        new GPXFileWriter().write(new GPX("plane", List.of(route), List.of()), file);
        return file;
    }
}
