package io.github.glandais.gpx.map.mercator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class FramingTest {

    /** Around the Mont Ventoux: about 0.4° × 0.2°. */
    static final GeoBounds VENTOUX = new GeoBounds(44.09, 44.21, 5.10, 5.45);

    static void assertInside(MapFrame f, GeoBounds b, int marginPx) {
        double left = f.xPx(b.westDeg());
        double right = f.xPx(b.eastDeg());
        double top = f.yPx(b.northDeg());
        double bottom = f.yPx(b.southDeg());
        assertTrue(
                left >= marginPx - 1 && right <= f.widthPx() - marginPx + 1, "x " + left + ".." + right + " in " + f);
        assertTrue(
                top >= marginPx - 1 && bottom <= f.heightPx() - marginPx + 1, "y " + top + ".." + bottom + " in " + f);
    }

    @Test
    void fitWithinPicksTheLargestZoomThatFits() {
        MapFrame f = Framing.fitWithin(1024).frame(VENTOUX, 0, 19);
        // 0.35° at zoom z is 0.35/360·256·2^z px: 1020 px at z12 (too wide with margins), 510 at z11
        assertEquals(11, f.zoom());
        assertTrue(f.widthPx() <= 1024 && f.heightPx() <= 1024);
        assertInside(f, VENTOUX, 24);
        double contentWidth = 0.35 / 360 * 256 * 2048;
        assertEquals(Math.ceil(contentWidth) + 48, f.widthPx(), 1);
        // one zoom more would not fit
        double widthAt12 = 2 * contentWidth;
        assertTrue(widthAt12 + 48 > 1024);
    }

    @Test
    void fitIntoHasTheExactSizeAndCentresTheContent() {
        MapFrame f = Framing.fitInto(800, 600).frame(VENTOUX, 0, 19);
        assertEquals(800, f.widthPx());
        assertEquals(600, f.heightPx());
        assertEquals(11, f.zoom());
        assertInside(f, VENTOUX, 24);
        double left = f.xPx(VENTOUX.westDeg());
        double right = f.xPx(VENTOUX.eastDeg());
        assertEquals(800 - right, left, 1.0);
    }

    @Test
    void atZoomSizesTheImageToTheContent() {
        MapFrame f = Framing.atZoom(10, 4096).frame(VENTOUX, 0, 19);
        assertEquals(10, f.zoom());
        assertEquals(Math.ceil(0.35 / 360 * 256 * 1024) + 48, f.widthPx(), 1);
        // the minimum automatic size applies to the small height
        assertEquals(Framing.MIN_AUTO_SIZE_PX, f.heightPx());
        assertInside(f, VENTOUX, 24);
    }

    @Test
    void atZoomIntoCropsLargeContentAroundItsCentre() {
        MapFrame f = Framing.atZoomInto(14, 300, 200).frame(VENTOUX, 0, 19);
        assertEquals(14, f.zoom());
        assertEquals(300, f.widthPx());
        assertEquals((VENTOUX.westDeg() + VENTOUX.eastDeg()) / 2, f.centerLonDeg(), 1e-3);
    }

    @Test
    void aSinglePointGetsTheMaximumZoom() {
        GeoBounds point = new GeoBounds(44.1739, 44.1739, 5.2783, 5.2783);
        MapFrame f = Framing.fitWithin(1024).frame(point, 0, 17);
        assertEquals(17, f.zoom());
        assertEquals(256, f.widthPx());
        assertEquals(256, f.heightPx());
        assertEquals(128, f.xPx(5.2783), 1);
        assertEquals(128, f.yPx(44.1739), 1);
    }

    @Test
    void aHugeAreaGetsTheMinimumZoom() {
        GeoBounds world = new GeoBounds(-80, 80, -180, 180);
        MapFrame f = Framing.fitInto(200, 100).frame(world, 0, 19);
        assertEquals(0, f.zoom());
        MapFrame g = Framing.fitWithin(300).frame(world, 2, 19);
        assertEquals(2, g.zoom());
        assertEquals(300, g.widthPx());
    }

    @Test
    void aFixedZoomIsClampedIntoTheServersRange() {
        assertEquals(19, Framing.atZoom(22, 1024).frame(VENTOUX, 0, 19).zoom());
        assertEquals(3, Framing.atZoomInto(1, 500, 500).frame(VENTOUX, 3, 19).zoom());
    }

    @Test
    void framingAcrossTheAntimeridian() {
        GeoBounds fiji = new GeoBounds(-16.85, -16.80, 179.90, 180.03);
        MapFrame f = Framing.fitWithin(1024).frame(fiji, 0, 19);
        assertInside(f, fiji, 24);
        // a longitude east of the meridian, written either way, lies right of one west of it
        assertTrue(f.xPx(-179.97) > f.xPx(179.95));
        assertEquals(f.xPx(-179.97), f.xPx(180.03), 1e-6);
    }

    @Test
    void badSizesAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> Framing.fitWithin(0));
        assertThrows(IllegalArgumentException.class, () -> Framing.fitInto(100, 20_000));
        assertThrows(IllegalArgumentException.class, () -> new Framing.FitWithin(100, 100, 50));
        assertThrows(
                IllegalArgumentException.class, () -> Framing.fitWithin(100).frame(VENTOUX, 5, 4));
    }
}
