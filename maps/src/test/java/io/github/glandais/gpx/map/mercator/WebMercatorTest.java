package io.github.glandais.gpx.map.mercator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Random;
import org.junit.jupiter.api.Test;

class WebMercatorTest {

    @Test
    void montVentouxSummitIsTile1054_743AtZoom11() {
        assertEquals(1054, WebMercator.tileX(5.2783, 11));
        assertEquals(743, WebMercator.tileY(44.1739, 11));
        // and the pixel inside the tile: x = 1054.0277 tiles, y = 743.3159 tiles
        assertEquals(1054.0277 * 256, WebMercator.lonToX(5.2783, 11), 0.01 * 256);
        assertEquals(743.3159 * 256, WebMercator.latToY(44.1739, 11), 0.01 * 256);
    }

    @Test
    void originIsTheCentreOfTheWorld() {
        for (int z = 0; z <= 18; z++) {
            double half = WebMercator.worldSizePx(z) / 2;
            assertEquals(half, WebMercator.lonToX(0, z), 1e-9);
            assertEquals(half, WebMercator.latToY(0, z), 1e-6);
        }
        assertEquals(0, WebMercator.lonToX(-180, 3), 1e-9);
        assertEquals(2048, WebMercator.lonToX(180, 3), 1e-9);
    }

    @Test
    void latitudeIsClampedAtTheSquareWorldsEdge() {
        assertEquals(85.0511287798, WebMercator.MAX_LAT_DEG, 1e-9);
        assertEquals(0, WebMercator.latToY(WebMercator.MAX_LAT_DEG, 5), 1e-6);
        assertEquals(0, WebMercator.latToY(89.9, 5), 1e-6);
        assertEquals(0, WebMercator.latToY(90, 5), 1e-6);
        assertEquals(WebMercator.worldSizePx(5), WebMercator.latToY(-90, 5), 1e-6);
        assertEquals(0, WebMercator.tileY(90, 4));
        assertEquals(15, WebMercator.tileY(-90, 4));
        assertEquals(WebMercator.MAX_LAT_DEG, WebMercator.yToLat(-100, 5), 1e-9);
        assertEquals(-WebMercator.MAX_LAT_DEG, WebMercator.yToLat(1e9, 5), 1e-9);
    }

    @Test
    void yIsTheMercatorFormula() {
        // y = (1 - ln(tan(lat) + sec(lat)) / pi) / 2 * size, written here with asinh(tan(lat))
        double lat = Math.toRadians(60);
        double expected = (1 - Math.log(Math.tan(lat) + 1 / Math.cos(lat)) / Math.PI) / 2 * 256 * 1024;
        assertEquals(expected, WebMercator.latToY(60, 10), 1e-6);
        double gd = Math.log(Math.tan(Math.PI / 4 + lat / 2));
        assertEquals((1 - gd / Math.PI) / 2 * 256 * 1024, WebMercator.latToY(60, 10), 1e-6);
    }

    @Test
    void pixelRoundTrips() {
        Random random = new Random(42);
        for (int i = 0; i < 10_000; i++) {
            double lat = (random.nextDouble() * 2 - 1) * WebMercator.MAX_LAT_DEG;
            double lon = random.nextDouble() * 360 - 180;
            int z = random.nextInt(WebMercator.MAX_ZOOM + 1);
            assertEquals(lat, WebMercator.yToLat(WebMercator.latToY(lat, z), z), 1e-9);
            assertEquals(lon, WebMercator.xToLon(WebMercator.lonToX(lon, z), z), 1e-9);
            double x = random.nextDouble() * WebMercator.worldSizePx(z);
            double y = random.nextDouble() * WebMercator.worldSizePx(z);
            assertEquals(x, WebMercator.lonToX(WebMercator.xToLon(x, z), z), 1e-6 * Math.max(1, x * 1e-9));
            assertEquals(y, WebMercator.latToY(WebMercator.yToLat(y, z), z), Math.max(1e-6, y * 1e-9));
        }
    }

    @Test
    void tileColumnsWrapAroundTheAntimeridian() {
        assertEquals(0, WebMercator.tileX(180, 3));
        assertEquals(7, WebMercator.tileX(-180.0001, 3));
        assertEquals(7, WebMercator.tileX(179.9, 3));
        assertEquals(0, WebMercator.tileX(-179.9, 3));
        assertEquals(0, WebMercator.wrapTileX(8, 3));
        assertEquals(7, WebMercator.wrapTileX(-1, 3));
        assertEquals(-180, WebMercator.normalizeLonDeg(180), 0);
        assertEquals(-170, WebMercator.normalizeLonDeg(190), 1e-12);
        assertEquals(170, WebMercator.normalizeLonDeg(-190), 1e-12);
        assertEquals(5, WebMercator.normalizeLonDeg(725), 1e-12);
    }

    @Test
    void groundResolutionAtTheEquator() {
        // 2πR / 256 at zoom 0
        assertEquals(156_543.034, WebMercator.metresPerPx(0, 0), 1e-3);
        assertEquals(156_543.034 / 2 * Math.cos(Math.toRadians(60)), WebMercator.metresPerPx(60, 1), 1e-3);
    }

    @Test
    void zoomOutOfRangeIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> WebMercator.worldSizePx(-1));
        assertThrows(IllegalArgumentException.class, () -> WebMercator.worldSizePx(25));
        assertThrows(IllegalArgumentException.class, () -> WebMercator.latToY(Double.NaN, 3));
    }
}
