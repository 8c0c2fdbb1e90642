package io.github.glandais.gpx.elevation.fix;

import static io.github.glandais.gpx.elevation.fix.TestTiles.lat;
import static io.github.glandais.gpx.elevation.fix.TestTiles.lon;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.LocalTileServer.Fault;
import io.github.glandais.gpx.testsupport.TerrariumFixtures;
import io.github.glandais.gpx.testsupport.TerrariumFixtures.Surface;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The tile budget of a document: distinct-tile cap before any fetch, waypoints batched, deadline. */
class ElevationTileBudgetTest {

    private static final double I0 = TerrariumFixtures.X0 * 512.0;
    private static final double J0 = TerrariumFixtures.Y0 * 512.0;
    private static final ElevationFixOptions RAW =
            ElevationFixOptions.defaults().withSmooth(false);

    private LocalTileServer server;

    @TempDir
    Path cache;

    @BeforeEach
    void start() {
        server = TestTiles.serverWithFixtures();
    }

    @AfterEach
    void stop() {
        server.close();
    }

    private GPXElevationFixer fixer(ElevationFixOptions options) {
        return new GPXElevationFixer(TestTiles.config(server, Surface.PLANE, cache), options);
    }

    /** A path inside tile (X0, Y0) only. */
    private static GPXPath inFirstTile() {
        GPXPath path = new GPXPath("one tile", PathType.TRACK);
        for (int k = 0; k < 5; k++) {
            path.addPoint(lat(J0 + 100 + 50 * k), lon(I0 + 100 + 60 * k));
        }
        path.computeArrays();
        return path;
    }

    /** Waypoints in the three other fixture tiles. */
    private static List<GPXWaypoint> waypointsElsewhere() {
        return List.of(
                new GPXWaypoint("east", lat(J0 + 200), lon(I0 + 700)),
                new GPXWaypoint("south", lat(J0 + 700), lon(I0 + 200)),
                new GPXWaypoint("south-east", lat(J0 + 800), lon(I0 + 800)));
    }

    @Test
    void aDocumentPastTheTileCapFailsInOneLineBeforeAnyFetch() {
        GPX gpx = new GPX("doc", new ArrayList<>(List.of(inFirstTile())), new ArrayList<>(waypointsElsewhere()));
        LimitExceededException e =
                assertThrows(LimitExceededException.class, () -> fixer(RAW.withMaxTilesPerDocument(3))
                        .fixElevation(gpx));
        assertEquals(
                "elevation fix of document 'doc': the points need more than 3 distinct terrain tiles at zoom 12,"
                        + " the limit per document (ElevationFixOptions.maxTilesPerDocument, --max-tiles);"
                        + " nothing was fetched",
                e.getMessage());
        assertEquals("tiles", e.getUnit());
        assertEquals(3, e.getLimit());
        assertEquals(0, server.totalRequests());
        assertTrue(Double.isNaN(gpx.getWaypoints().get(0).eleM()), "waypoints unchanged");
    }

    @Test
    void aPathAloneIsItsOwnDocument() {
        GPXPath path = new GPXPath("corner", PathType.TRACK);
        // on the common corner of the four tiles: one lookup reads all four
        path.addPoint(lat(J0 + 512), lon(I0 + 512.2));
        path.addPoint(lat(J0 + 100), lon(I0 + 100));
        path.computeArrays();
        LimitExceededException e =
                assertThrows(LimitExceededException.class, () -> fixer(RAW.withMaxTilesPerDocument(2))
                        .fixElevation(path));
        assertTrue(
                e.getMessage().startsWith("elevation fix of path 'corner': the points need more than 2"),
                e.getMessage());
        assertEquals(0, server.totalRequests());
        fixer(RAW.withMaxTilesPerDocument(4)).fixElevation(path);
        assertEquals(4, server.totalRequests());
    }

    @Test
    void waypointsAreFixedInTheBatchedPassTheirTilesFetchedTogether() {
        server.setDelay(Duration.ofMillis(300));
        List<GPXWaypoint> waypoints = waypointsElsewhere();
        GPX gpx = new GPX("doc", new ArrayList<>(List.of(inFirstTile())), new ArrayList<>(waypoints));
        fixer(RAW.withMaxTilesPerDocument(4)).fixElevation(gpx);
        assertEquals(4, server.totalRequests());
        server.requestCounts().values().forEach(c -> assertEquals(1, c));
        // the three waypoint tiles were requested at once, not one by one
        assertTrue(server.maxConcurrentRequests() >= 2, "concurrent: " + server.maxConcurrentRequests());
        double[][] px = {{I0 + 700, J0 + 200}, {I0 + 200, J0 + 700}, {I0 + 800, J0 + 800}};
        for (int k = 0; k < 3; k++) {
            GPXWaypoint w = gpx.getWaypoints().get(k);
            assertEquals(waypoints.get(k).name(), w.name());
            assertEquals(TestTiles.bilinear(Surface.PLANE, px[k][0], px[k][1]), w.eleM(), 0.02);
        }
        double[] ele = gpx.getPaths().get(0).rawColumn(PropertyKeys.ele);
        assertEquals(TestTiles.bilinear(Surface.PLANE, I0 + 100, J0 + 100), ele[0], 0.02);
    }

    @Test
    void theDocumentDeadlineBoundsADrippingServer() {
        server.setDefaultFault(Fault.drip(Duration.ofMillis(200)));
        GPX gpx = new GPX("doc", new ArrayList<>(List.of(inFirstTile())), new ArrayList<>(waypointsElsewhere()));
        MapterhornConfig config = TestTiles.config(server, Surface.PLANE, cache)
                .withTileUrlTemplate(server.url("/drip/{z}/{x}/{y}.webp"))
                .withReadTimeout(Duration.ofSeconds(60));
        GPXElevationFixer fixer = new GPXElevationFixer(config, RAW.withDocumentDeadline(Duration.ofMillis(1500)));
        long t0 = System.nanoTime();
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> fixer.fixElevation(gpx));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertTrue(
                e.getMessage().contains("the deadline of 1500 ms for the elevation fix of document 'doc' passed"),
                e.getMessage());
        assertTrue(ms < 6_000, "took " + ms + " ms");
        assertTrue(Double.isNaN(gpx.getWaypoints().get(0).eleM()), "waypoints unchanged");
    }
}
