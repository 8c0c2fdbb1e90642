package io.github.glandais.gpx.elevation.fix;

import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TerrariumFixtures.Surface;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/** Helpers shared by the elevation-fix tests: pixel ↔ degrees, configs on a local server. */
final class TestTiles {

    static final double W = TerrariumFixtures.WORLD_PX;

    private TestTiles() {}

    /** Longitude of a global pixel x coordinate at zoom 12, 512 px (independent inverse Mercator). */
    static double lon(double px) {
        return px / W * 360.0 - 180.0;
    }

    /** Latitude of a global pixel y coordinate at zoom 12, 512 px. */
    static double lat(double py) {
        return Math.toDegrees(Math.atan(Math.sinh(Math.PI * (1 - 2 * py / W))));
    }

    /** Serves every fixture surface under /<surface>/... */
    static LocalTileServer serverWithFixtures() {
        LocalTileServer server = LocalTileServer.start();
        for (Surface s : Surface.values()) {
            server.serveResources("/" + s.dir(), TerrariumFixtures.RESOURCE_ROOT + "/" + s.dir());
        }
        return server;
    }

    static MapterhornConfig config(LocalTileServer server, Surface s, Path cache) {
        return MapterhornConfig.defaults()
                .withTileUrlTemplate(server.url(s.pathTemplate()))
                .withCacheRoot(cache)
                .withConnectTimeout(Duration.ofSeconds(2))
                .withReadTimeout(Duration.ofSeconds(5))
                .withUserAgent("gpx2web-test/1.0");
    }

    /** Bilinear of the surface's pixel centres at a global pixel position (interior points). */
    static double bilinear(Surface s, double px, double py) {
        double fx = px - 0.5;
        double fy = py - 0.5;
        long i0 = (long) Math.floor(fx);
        long j0 = (long) Math.floor(fy);
        double wx = fx - i0;
        double wy = fy - j0;
        double top = s.pixelM(i0, j0) * (1 - wx) + s.pixelM(i0 + 1, j0) * wx;
        double bottom = s.pixelM(i0, j0 + 1) * (1 - wx) + s.pixelM(i0 + 1, j0 + 1) * wx;
        return top * (1 - wy) + bottom * wy;
    }

    /** @return every regular file under the folder (relative paths), empty when it does not exist */
    static List<String> files(Path dir) {
        if (!Files.exists(dir)) {
            return List.of();
        }
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(Files::isRegularFile)
                    .map(p -> dir.relativize(p).toString())
                    .sorted()
                    .collect(Collectors.toList());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
