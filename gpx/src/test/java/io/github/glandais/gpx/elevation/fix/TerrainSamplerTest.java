package io.github.glandais.gpx.elevation.fix;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The interpolation alone, on in-memory 4 px tiles at zoom 2 (a 16 × 16 pixel world). */
class TerrainSamplerTest {

    /** Elevation of global pixel (i, j): 10·i + j. */
    private static final class Grid extends TerrainSampler {
        final List<String> calls = new ArrayList<>();

        Grid() {
            super(2, 4);
        }

        @Override
        float[] tile(int tx, int ty) {
            calls.add(tx + "/" + ty);
            float[] t = new float[16];
            for (int r = 0; r < 4; r++) {
                for (int c = 0; c < 4; c++) {
                    t[r * 4 + c] = 10 * (tx * 4 + c) + (ty * 4 + r);
                }
            }
            return t;
        }

        double at(double px, double py) {
            double lon = px / 16 * 360 - 180;
            double lat = Math.toDegrees(Math.atan(Math.sinh(Math.PI * (1 - 2 * py / 16))));
            return elevationM(lat, lon);
        }
    }

    @Test
    void pixelCentresCarryTheValues() {
        Grid g = new Grid();
        assertEquals(10 * 5 + 6, g.at(5.5, 6.5), 1e-9);
        assertEquals(10 * 5.25 + 6.75, g.at(5.75, 7.25), 1e-9, "bilinear between centres");
    }

    @Test
    void interiorLookupReadsOneTile() {
        Grid g = new Grid();
        g.at(5.7, 6.2);
        assertEquals(List.of("1/1"), g.calls);
    }

    @Test
    void aCornerReadsTheFourTiles() {
        Grid g = new Grid();
        assertEquals(10 * 3.5 + 3.5, g.at(4, 4), 1e-9);
        assertEquals(List.of("0/0", "1/0", "0/1", "1/1"), g.calls);
    }

    @Test
    void wrapsColumnsClampsRows() {
        Grid g = new Grid();
        // between the centre of column 15 (x = 15.5) and of column 0 (x = 16.5 ≡ 0.5)
        assertEquals(10 * (15 + (0 - 15) * 0.5) + 8, g.at(16.0 - 1e-12, 8.5), 1e-6);
        assertEquals(10 * (15 + (0 - 15) * 0.25) + 8, g.at(15.75, 8.5), 1e-6);
        assertEquals(10 * 3 + 0, g.elevationM(90, 3.5 / 16 * 360 - 180), 1e-6, "north: first row");
        assertEquals(10 * 3 + 15, g.elevationM(-90, 3.5 / 16 * 360 - 180), 1e-6, "south: last row");
    }

    @Test
    void rejectsBadCoordinates() {
        Grid g = new Grid();
        assertThrows(IllegalArgumentException.class, () -> g.elevationM(Double.NaN, 0));
        assertThrows(IllegalArgumentException.class, () -> g.elevationM(100, 0));
        assertThrows(IllegalArgumentException.class, () -> g.elevationM(0, Double.NEGATIVE_INFINITY));
        assertEquals(List.of(), g.calls);
    }
}
