package io.github.glandais.gpx.map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.map.mercator.Framing;
import io.github.glandais.gpx.map.mercator.MapFrame;
import io.github.glandais.gpx.map.testsupport.LocalTileServer;
import io.github.glandais.gpx.map.testsupport.SyntheticTerrain;
import io.github.glandais.gpx.map.tile.TileServerConfig;
import io.github.glandais.gpx.testsupport.TestData;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The three pictures of real rides from the corpus, over a local server of generated tiles (grid
 * tiles for the map, a closed-form terrain served as Terrarium tiles through the elevation fixer's
 * {@link MapterhornTileSource} for the elevation map). The pictures are written to {@code
 * target/renders/} to be looked at; the checks are that they are complete and that every track
 * point lies inside the picture.
 */
class CorpusRendersTest {

    @TempDir
    Path cache;

    static final Path OUT = Path.of("target/renders");

    static void assertTracksInside(GPX gpx, MapFrame f) {
        for (GPXPath p : gpx.getPaths()) {
            for (int i = 0; i < p.size(); i++) {
                double x = f.xPx(p.get(PropertyKeys.lon, i));
                double y = f.yPx(p.get(PropertyKeys.lat, i));
                assertTrue(
                        x >= 0 && x < f.widthPx() && y >= 0 && y < f.heightPx(), "point " + i + " at " + x + "," + y);
            }
        }
    }

    void renderAll(String corpusFile, String name, SyntheticTerrain.Surface terrain, int expectedPaths)
            throws IOException {
        GPX gpx = new GPXFileReader().read(TestData.file(corpusFile));
        assertEquals(expectedPaths, gpx.getPaths().size());
        Files.createDirectories(OUT);
        try (LocalTileServer tiles = LocalTileServer.grid();
                LocalTileServer terrainTiles =
                        new LocalTileServer((z, x, y) -> SyntheticTerrain.terrarium(terrain, 512, z, x, y))) {
            TileServerConfig cfg = TileServerConfig.openStreetMap()
                    .withUrlTemplate(tiles.template(), List.of())
                    .withCacheDir(cache);
            MapImage map = new TileMapProducer(cfg).produce(gpx, Framing.fitWithin(1024));
            assertTrue(map.isComplete(), map.failedTiles().toString());
            assertTracksInside(gpx, map.frame());
            map.writePng(OUT.resolve(name + "-map.png"));

            MapterhornConfig mc = MapterhornConfig.defaults()
                    .withTileUrlTemplate(terrainTiles.template())
                    .withCacheRoot(cache);
            MapImage elevation =
                    new ElevationMapProducer(new MapterhornTileSource(mc)).produce(gpx, Framing.fitWithin(1024));
            assertTrue(elevation.isComplete(), elevation.failedTiles().toString());
            assertTracksInside(gpx, elevation.frame());
            elevation.writePng(OUT.resolve(name + "-elevation-map.png"));

            BufferedImage profile = new ElevationProfileProducer().produce(gpx);
            Png.write(profile, OUT.resolve(name + "-profile.png"));
        }
    }

    @Test
    void ventoux() throws IOException {
        renderAll("gpx/climbs/gpx2web_ventoux.gpx", "ventoux", SyntheticTerrain::ventoux, 2);
    }

    @Test
    void bwr() throws IOException {
        renderAll("gpx/big/derived_bwr_San_Diego_Waffle_Ride_from-fit.gpx", "bwr", SyntheticTerrain::coastalHills, 1);
    }

    @Test
    void ventouxHasItsClimbOnTheProfile() throws IOException {
        GPX gpx = new GPXFileReader().read(TestData.file("gpx/climbs/gpx2web_ventoux.gpx"));
        assertFalse(new ClimbDetector().getClimbs(gpx.getPaths().get(0)).isEmpty());
    }
}
