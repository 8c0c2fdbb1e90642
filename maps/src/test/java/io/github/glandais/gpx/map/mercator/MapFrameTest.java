package io.github.glandais.gpx.map.mercator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class MapFrameTest {

    @Test
    void projectsRelativeToTheTopLeftCorner() {
        MapFrame f = new MapFrame(11, 1054L * 256, 743L * 256, 512, 512);
        assertEquals(0.0277 * 256, f.xPx(5.2783), 0.01 * 256);
        assertEquals(0.3159 * 256, f.yPx(44.1739), 0.01 * 256);
        assertEquals(5.2783, f.lonDeg(f.xPx(5.2783)), 1e-9);
        assertEquals(44.1739, f.latDeg(f.yPx(44.1739)), 1e-9);
    }

    @Test
    void pointsOnBothSidesOfTheAntimeridianLandSideBySide() {
        // centred on 180° at zoom 8: the left edge is west of the meridian, the right edge east
        double world = WebMercator.worldSizePx(8);
        MapFrame f = MapFrame.centeredOn(8, world, world / 2, 400, 300);
        double west = f.xPx(179.5);
        double east = f.xPx(-179.5);
        assertEquals(200, (west + east) / 2, 1e-6);
        assertEquals(2 * 0.5 / 360 * world, east - west, 1e-6);
        assertEquals(-180, f.centerLonDeg(), 1e-9);
        // the same meridian written as 180.5 or -179.5 projects to the same pixel
        assertEquals(east, f.xPx(180.5), 1e-6);
    }

    @Test
    void centredFramesAreOnWholePixels() {
        MapFrame f = MapFrame.centeredOn(3, 1000.4, 700.6, 101, 100);
        assertEquals(950, f.leftPx());
        assertEquals(651, f.topPx());
    }

    @Test
    void invalidFramesAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> new MapFrame(3, 0, 0, 0, 10));
        assertThrows(IllegalArgumentException.class, () -> new MapFrame(30, 0, 0, 10, 10));
    }
}
