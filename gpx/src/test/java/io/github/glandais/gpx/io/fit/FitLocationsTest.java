package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.testsupport.FitValidator;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class FitLocationsTest {

    @Test
    void aLocationsFileReadsAsWaypoints(@TempDir Path dir) throws IOException {
        Path file = FitLocationsFixture.write(dir.resolve("Locations.fit"), FitLocationsFixture.PLACES);
        assertNull(FitValidator.validationError(Files.readAllBytes(file)), "the fixture is a valid FIT file");
        for (FitFileReader reader : new FitFileReader[] {new FitFileReader(), FitFileReader.lenient()}) {
            FitReadResult r = reader.readDetailed(file);
            GPX gpx = r.gpx();
            assertEquals(0, gpx.getPaths().size());
            assertEquals(3, gpx.getWaypoints().size());
            GPXWaypoint galibier = gpx.getWaypoints().get(0);
            assertEquals("Col du Galibier", galibier.name());
            assertEquals(45.0641, galibier.latDeg(), 1e-6);
            assertEquals(6.4078, galibier.lonDeg(), 1e-6);
            assertEquals(2642, galibier.eleM(), 0.2);
            assertEquals("summit", galibier.description());
            assertEquals(Instant.parse("2024-06-01T08:00:01Z"), galibier.time());
            GPXWaypoint fontaine = gpx.getWaypoints().get(1);
            assertEquals("Fontaine", fontaine.name());
            assertEquals(212.4, fontaine.eleM(), 0.2);
            assertNull(fontaine.description());
            GPXWaypoint unnamed = gpx.getWaypoints().get(2);
            assertNull(unnamed.name());
            assertEquals(-33.8568, unnamed.latDeg(), 1e-6);
            assertEquals(151.2153, unnamed.lonDeg(), 1e-6);
            assertTrue(Double.isNaN(unnamed.eleM()));
        }
        assertEquals(3, TrackFiles.read(file).getWaypoints().size());
    }

    @Test
    void aLocationWithoutPositionIsSkipped(@TempDir Path dir) throws IOException {
        Path file = FitLocationsFixture.write(
                dir.resolve("l.fit"), new FitLocationsFixture.Place("nowhere", 95, 0, Double.NaN, null));
        // 95° is past the pole: a latitude no place has
        assertEquals(0, new FitFileReader().read(file).getWaypoints().size());
    }

    @Test
    void coursePointTypesBecomeSymbols() {
        assertEquals("summit", FitLocations.symbol(com.garmin.fit.CoursePoint.SUMMIT));
        assertEquals("water", FitLocations.symbol(com.garmin.fit.CoursePoint.WATER));
        assertNull(FitLocations.symbol(com.garmin.fit.CoursePoint.GENERIC));
        assertNull(FitLocations.symbol(null));
    }
}
