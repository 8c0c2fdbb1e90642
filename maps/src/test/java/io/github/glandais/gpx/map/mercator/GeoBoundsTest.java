package io.github.glandais.gpx.map.mercator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PathType;
import java.util.List;
import org.junit.jupiter.api.Test;

class GeoBoundsTest {

    static GPX gpx(double[][] latLons, GPXWaypoint... waypoints) {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        for (double[] ll : latLons) {
            path.addPoint(ll[0], ll[1]);
        }
        path.computeArrays();
        return new GPX("g", List.of(path), List.of(waypoints));
    }

    @Test
    void holdsPointsAndWaypoints() {
        GeoBounds b =
                GeoBounds.of(gpx(new double[][] {{44.1, 5.2}, {44.2, 5.3}}, new GPXWaypoint("Sault", 44.09, 5.41)));
        assertEquals(44.09, b.southDeg(), 1e-12);
        assertEquals(44.2, b.northDeg(), 1e-12);
        assertEquals(5.2, b.westDeg(), 1e-12);
        assertEquals(5.41, b.eastDeg(), 1e-12);
        assertFalse(b.crossesAntimeridian());
        assertEquals(5.305, b.centerLonDeg(), 1e-12);
    }

    @Test
    void aRideAcrossTheAntimeridianGetsANarrowBoxAcrossIt() {
        // Taveuni, Fiji: the 180th meridian runs across the island
        GeoBounds b = GeoBounds.of(gpx(new double[][] {{-16.80, 179.95}, {-16.82, -179.97}, {-16.85, 179.90}}));
        assertTrue(b.crossesAntimeridian());
        assertEquals(179.90, b.westDeg(), 1e-9);
        assertEquals(180.03, b.eastDeg(), 1e-9);
        assertEquals(0.13, b.lonSpanDeg(), 1e-9);
        assertEquals(179.965, b.centerLonDeg(), 1e-9);
    }

    @Test
    void onePointIsAnEmptyBox() {
        GeoBounds b = GeoBounds.of(gpx(new double[][] {{10, 20}}));
        assertEquals(0, b.lonSpanDeg(), 0);
        assertEquals(10, b.southDeg(), 0);
        assertEquals(10, b.northDeg(), 0);
    }

    @Test
    void nothingToFrameIsAClearError() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> GeoBounds.of(new GPX()));
        assertTrue(e.getMessage().contains("no point"), e.getMessage());
        GPX emptyPath = new GPX("g", List.of(new GPXPath("empty", PathType.TRACK)), List.of());
        assertThrows(IllegalArgumentException.class, () -> GeoBounds.of(emptyPath));
    }

    @Test
    void invalidBoxesAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> new GeoBounds(10, 5, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new GeoBounds(0, 1, 180, 181));
        assertThrows(IllegalArgumentException.class, () -> new GeoBounds(0, 1, 10, 5));
        assertThrows(IllegalArgumentException.class, () -> new GeoBounds(0, Double.NaN, 10, 5));
    }
}
