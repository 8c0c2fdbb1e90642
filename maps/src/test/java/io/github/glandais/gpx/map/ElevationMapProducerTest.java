package io.github.glandais.gpx.map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import io.github.glandais.gpx.map.mercator.Framing;
import io.github.glandais.gpx.map.mercator.MapFrame;
import io.github.glandais.gpx.map.mercator.WebMercator;
import io.github.glandais.gpx.map.terrain.ElevationColorRamp;
import io.github.glandais.gpx.map.terrain.HornHillshade;
import io.github.glandais.gpx.map.terrain.TerrainTileSource;
import io.github.glandais.gpx.map.testsupport.GoldenImages;
import io.github.glandais.gpx.map.testsupport.LocalTileServer;
import io.github.glandais.gpx.map.testsupport.SyntheticTerrain;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ElevationMapProducerTest {

    static final int BACKGROUND = TileMapProducer.BACKGROUND.getRGB() & 0xFFFFFF;

    static int rgb(MapImage m, int x, int y) {
        return m.image().getRGB(x, y) & 0xFFFFFF;
    }

    static void assertRgbClose(int expected, int actual, int tolerance, String what) {
        for (int shift = 0; shift <= 16; shift += 8) {
            int e = (expected >> shift) & 0xFF;
            int a = (actual >> shift) & 0xFF;
            assertTrue(
                    Math.abs(e - a) <= tolerance, String.format("%s: expected %06x, got %06x", what, expected, actual));
        }
    }

    static GPX climb(boolean withEle) {
        GPXPath path = new GPXPath("climb", PathType.TRACK);
        int n = 41;
        for (int i = 0; i < n; i++) {
            int k = path.addPoint(44.12 + 0.05 * i / (n - 1), 5.18 + 0.10 * i / (n - 1));
            if (withEle) {
                path.set(PropertyKeys.ele, k, 300 + 1600.0 * i / (n - 1));
            }
        }
        path.computeArrays();
        return new GPX("climb", List.of(path), List.of(new GPXWaypoint("Bédoin", 44.125, 5.18)));
    }

    @Test
    void aPlaneIsTintedByItsRelativeElevationUnderAConstantShade() {
        // ele rises 2000 m per degree eastwards: about 140 m at the west edge of the view, 960 m east
        SyntheticTerrain.Surface plane = (lat, lon) -> 100 + 2000 * (lon - 4.9);
        ElevationMapProducer producer = new ElevationMapProducer(SyntheticTerrain.source(plane, 512), 512, 12, "", 2);
        MapFrame frame = new MapFrame(11, 1052L * 256, 742L * 256, 600, 300);
        MapImage map = producer.render(new GPX(), frame);
        assertTrue(map.isComplete());
        double lo = plane.eleM(0, frame.lonDeg(0.5));
        double hi = plane.eleM(0, frame.lonDeg(599.5));
        // constant gradient: the Horn shade is the same everywhere
        double dzdx = 2000 * 360 / WebMercator.worldSizePx(11);
        for (int y : new int[] {50, 150, 250}) {
            double cell = WebMercator.metresPerPx(frame.latDeg(y + 0.5), 11);
            double[] grid = new double[9];
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) {
                    grid[r * 3 + c] = dzdx * c;
                }
            }
            double shade = HornHillshade.northWest().shade(grid, 1, 1, new double[] {cell})[0];
            for (int x : new int[] {20, 170, 300, 450, 580}) {
                if (x < 220 && y > 180) {
                    continue; // the legend
                }
                double e = plane.eleM(0, frame.lonDeg(x + 0.5));
                int expected =
                        ElevationColorRamp.scale(ElevationColorRamp.ground((e - lo) / (hi - lo)), 0.3 + 0.85 * shade);
                assertRgbClose(expected, rgb(map, x, y), 3, "pixel " + x + "," + y);
            }
        }
    }

    @Test
    void terrainPixelsLineUpWithTheMercatorFrame() {
        // a cliff on the meridian 5.25° E: 200 m west of it, 1200 m east
        SyntheticTerrain.Surface cliff = (lat, lon) -> lon < 5.25 ? 200 : 1200;
        ElevationMapProducer producer = new ElevationMapProducer(SyntheticTerrain.source(cliff, 512), 512, 12, "", 2);
        MapImage map = producer.produce(climb(true), Framing.fitInto(500, 400));
        MapFrame f = map.frame();
        double edge = f.xPx(5.25);
        int y = 30;
        int west = rgb(map, (int) edge - 3, y);
        int east = rgb(map, (int) edge + 3, y);
        // far from the cliff, flat ground: lowest and highest colours under the flat shade
        double flat = Math.cos(Math.toRadians(45));
        assertRgbClose(ElevationColorRamp.scale(ElevationColorRamp.ground(0), 0.3 + 0.85 * flat), west, 2, "west");
        assertRgbClose(ElevationColorRamp.scale(ElevationColorRamp.ground(1), 0.3 + 0.85 * flat), east, 2, "east");
        // the cliff shows within a pixel of the projected meridian (shaded, so neither colour)
        assertFalse(rgb(map, (int) edge, y) == west || rgb(map, (int) edge, y) == east);
        assertEquals(west, rgb(map, (int) edge - 2, y));
    }

    @Test
    void terrainTilesAreReadAtTheZoomMatchingTheMapPixels() {
        Set<String> asked = ConcurrentHashMap.newKeySet();
        TerrainTileSource source = (z, x, y) -> {
            asked.add(z + "/" + x + "/" + y);
            return SyntheticTerrain.tile((lat, lon) -> 500, 512, z, x, y);
        };
        ElevationMapProducer producer = new ElevationMapProducer(source, 512, 12, "", 2);
        // map zoom 11 with 256 px tiles: 512 px terrain tiles of zoom 10, 1 : 1 pixels
        producer.render(new GPX(), new MapFrame(11, 1054L * 256 + 20, 743L * 256 + 20, 200, 200));
        assertEquals(Set.of("10/527/371"), asked);
        asked.clear();
        // beyond the terrain's zoom the map is interpolated from zoom-12 tiles
        producer.render(new GPX(), new MapFrame(15, 16_868L * 256 + 20, 11_890L * 256 + 20, 100, 100));
        assertEquals(Set.of("12/2108/1486"), asked);
        assertEquals(15, producer.maxZoom());
    }

    @Test
    void aFailingTerrainTileLeavesAReportedGap() {
        TerrainTileSource source = (z, x, y) -> {
            if (x == 527) {
                throw new UncheckedIOException(new IOException("HTTP 500 for tile " + z + "/" + x + "/" + y));
            }
            return SyntheticTerrain.tile((lat, lon) -> 800, 512, z, x, y);
        };
        ElevationMapProducer producer = new ElevationMapProducer(source, 512, 12, "", 2);
        // columns 526 and 527 of zoom 10 (512 px) = map pixels 1052..1055 × 256 at zoom 11
        MapFrame frame = new MapFrame(11, 1053L * 256, 743L * 256, 512, 200);
        MapImage map = producer.render(new GPX(), frame);
        assertEquals(1, map.failedTiles().size(), map.failedTiles().toString());
        FailedTile t = map.failedTiles().get(0);
        assertEquals(List.of(10, 527, 371), List.of(t.zoom(), t.x(), t.y()));
        assertTrue(t.reason().contains("HTTP 500"));
        assertEquals(BACKGROUND, rgb(map, 400, 100));
        assertTrue(rgb(map, 100, 100) != BACKGROUND);
    }

    @Test
    void theTrackIsColouredByItsRelativeElevation() {
        SyntheticTerrain.Surface flat = (lat, lon) -> 300;
        ElevationMapProducer producer = new ElevationMapProducer(SyntheticTerrain.source(flat, 512), 512, 12, "", 2);
        GPX gpx = climb(true);
        MapImage map = producer.produce(gpx, Framing.fitWithin(800));
        GPXPath path = gpx.getPaths().get(0);
        for (int i : new int[] {10, 20, 30}) {
            double x = map.frame().xPx(path.get(PropertyKeys.lon, i));
            double y = map.frame().yPx(path.get(PropertyKeys.lat, i));
            double t = i / 40.0;
            // segments take the mean of their ends: within half a segment of t
            int lower = ElevationColorRamp.track(t - 1 / 80.0);
            int upper = ElevationColorRamp.track(t + 1 / 80.0);
            int actual = rgb(map, (int) x, (int) y);
            int tol = Math.max(Math.abs(((lower >> 16) & 0xFF) - ((upper >> 16) & 0xFF)), 2) + 2;
            assertRgbClose(ElevationColorRamp.track(t), actual, tol, "point " + i);
        }
    }

    @Test
    void pointsWithoutElevationTakeTheTerrains() {
        // terrain rising north-eastwards; the track has no ele: its colours still run blue to red
        SyntheticTerrain.Surface slope = (lat, lon) -> 100 + 10_000 * (lat - 44.1) + 5000 * (lon - 5.1);
        ElevationMapProducer producer = new ElevationMapProducer(SyntheticTerrain.source(slope, 512), 512, 12, "", 2);
        GPX gpx = climb(false);
        MapImage map = producer.produce(gpx, Framing.fitWithin(800));
        GPXPath path = gpx.getPaths().get(0);
        int low = rgb(map, (int) map.frame().xPx(path.get(PropertyKeys.lon, 12)), (int)
                map.frame().yPx(path.get(PropertyKeys.lat, 12)));
        int high = rgb(map, (int) map.frame().xPx(path.get(PropertyKeys.lon, 35)), (int)
                map.frame().yPx(path.get(PropertyKeys.lat, 35)));
        assertRgbClose(ElevationColorRamp.track(12 / 40.0), low, 12, "low");
        assertRgbClose(ElevationColorRamp.track(35 / 40.0), high, 12, "high");
    }

    @Test
    void theElevationFixersMapterhornClientGivesTheSameMap(@TempDir Path cache) {
        SyntheticTerrain.Surface terrain = SyntheticTerrain::ventoux;
        GPX gpx = climb(true);
        MapImage direct = new ElevationMapProducer(
                        SyntheticTerrain.source(terrain, 512), 512, 12, ElevationMapProducer.MAPTERHORN_ATTRIBUTION, 2)
                .produce(gpx, Framing.fitInto(400, 300));
        try (LocalTileServer server =
                new LocalTileServer((z, x, y) -> SyntheticTerrain.terrarium(terrain, 512, z, x, y))) {
            MapterhornTileSource source = new MapterhornTileSource(MapterhornConfig.defaults()
                    .withTileUrlTemplate(server.template())
                    .withCacheRoot(cache));
            ElevationMapProducer producer = new ElevationMapProducer(source);
            assertEquals(15, producer.maxZoom());
            MapImage viaMapterhorn = producer.produce(gpx, Framing.fitInto(400, 300));
            assertTrue(viaMapterhorn.isComplete(), viaMapterhorn.failedTiles().toString());
            assertEquals(direct.frame(), viaMapterhorn.frame());
            // Terrarium keeps 1/256 m: the pictures agree to rounding
            for (int y = 0; y < 300; y += 3) {
                for (int x = 0; x < 400; x += 3) {
                    assertRgbClose(rgb(direct, x, y), rgb(viaMapterhorn, x, y), 2, "pixel " + x + "," + y);
                }
            }
            int fetched = server.totalRequests();
            assertTrue(fetched > 0);
            // the fixer's disk cache serves the next map offline
            MapterhornTileSource offline = new MapterhornTileSource(MapterhornConfig.defaults()
                    .withTileUrlTemplate(server.template())
                    .withCacheRoot(cache)
                    .withOffline(true));
            assertTrue(new ElevationMapProducer(offline)
                    .produce(gpx, Framing.fitInto(400, 300))
                    .isComplete());
            assertEquals(fetched, server.totalRequests());
        }
    }

    @Test
    void nothingToDrawIsAClearError() {
        ElevationMapProducer producer =
                new ElevationMapProducer(SyntheticTerrain.source((a, b) -> 0, 512), 512, 12, "", 1);
        assertThrows(IllegalArgumentException.class, () -> producer.produce(new GPX(), Framing.fitWithin(500)));
    }

    @Test
    void misuseIsRefused() {
        TerrainTileSource s = SyntheticTerrain.source((a, b) -> 0, 512);
        assertThrows(IllegalArgumentException.class, () -> new ElevationMapProducer(s, 500, 12, "", 1));
        assertThrows(IllegalArgumentException.class, () -> new ElevationMapProducer(s, 512, 30, "", 1));
        assertThrows(IllegalArgumentException.class, () -> new ElevationMapProducer(s, 512, 12, "", 0));
    }

    @Test
    void goldenElevationMap() throws IOException {
        ElevationMapProducer producer = new ElevationMapProducer(
                SyntheticTerrain.source(SyntheticTerrain::ventoux, 512),
                512,
                12,
                ElevationMapProducer.MAPTERHORN_ATTRIBUTION,
                2);
        MapImage map = producer.produce(climb(true), Framing.fitInto(480, 360));
        assertTrue(map.isComplete());
        GoldenImages.assertMatches("elevation-map.png", map.image());
    }
}
