package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.garmin.fit.CourseMesg;
import com.garmin.fit.CoursePoint;
import com.garmin.fit.CoursePointMesg;
import com.garmin.fit.DateTime;
import com.garmin.fit.Event;
import com.garmin.fit.EventMesg;
import com.garmin.fit.EventType;
import com.garmin.fit.File;
import com.garmin.fit.FileEncoder;
import com.garmin.fit.FileIdMesg;
import com.garmin.fit.Fit;
import com.garmin.fit.LapMesg;
import com.garmin.fit.Manufacturer;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.Sport;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.FitValidator;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Course points of a FIT course and places of a FIT Locations file, both written here with the
 * Garmin SDK, read as waypoints; and read as GPSBabel reads them ({@code gpsbabel -i garmin_fit}),
 * when GPSBabel is installed.
 */
class FitCoursePointsTest {

    /** 2024-06-01T08:00:00Z in FIT seconds. */
    private static final long START_FIT_S = 1_717_228_800L - 631_065_600L;

    record Cp(String name, double latDeg, double lonDeg, int atSecond, CoursePoint type) {}

    static final Cp[] POINTS = {
        new Cp("Water", 45.0004, 6.0, 4, CoursePoint.WATER),
        new Cp("Top", 45.0008, 6.0, 8, CoursePoint.SUMMIT),
        new Cp(null, 45.0009, 6.0, 9, CoursePoint.GENERIC),
    };

    private static int sc(double deg) {
        return (int) Math.round(deg * (1L << 31) / 180.0);
    }

    static Path writeCourse(Path file) throws IOException {
        FileEncoder encoder = new FileEncoder(file.toFile(), Fit.ProtocolVersion.V2_0);
        try {
            FileIdMesg id = new FileIdMesg();
            id.setType(File.COURSE);
            id.setManufacturer(Manufacturer.DEVELOPMENT);
            id.setProduct(1);
            id.setSerialNumber(4242L);
            id.setTimeCreated(new DateTime(START_FIT_S));
            encoder.write(id);
            CourseMesg course = new CourseMesg();
            course.setName("Ten seconds");
            course.setSport(Sport.CYCLING);
            encoder.write(course);
            LapMesg lap = new LapMesg();
            lap.setTimestamp(new DateTime(START_FIT_S));
            lap.setStartTime(new DateTime(START_FIT_S));
            lap.setStartPositionLat(sc(45));
            lap.setStartPositionLong(sc(6));
            lap.setEndPositionLat(sc(45.001));
            lap.setEndPositionLong(sc(6));
            lap.setTotalElapsedTime(10f);
            lap.setTotalTimerTime(10f);
            lap.setTotalDistance(111.2f);
            encoder.write(lap);
            EventMesg start = new EventMesg();
            start.setTimestamp(new DateTime(START_FIT_S));
            start.setEvent(Event.TIMER);
            start.setEventType(EventType.START);
            encoder.write(start);
            for (int i = 0; i <= 10; i++) {
                RecordMesg r = new RecordMesg();
                r.setTimestamp(new DateTime(START_FIT_S + i));
                r.setPositionLat(sc(45 + i * 1e-4));
                r.setPositionLong(sc(6));
                r.setDistance((float) (i * 11.12));
                r.setAltitude(500f + i);
                encoder.write(r);
            }
            int index = 0;
            for (Cp p : POINTS) {
                CoursePointMesg m = new CoursePointMesg();
                m.setMessageIndex(index++);
                m.setTimestamp(new DateTime(START_FIT_S + p.atSecond()));
                m.setPositionLat(sc(p.latDeg()));
                m.setPositionLong(sc(p.lonDeg()));
                m.setDistance((float) (p.atSecond() * 11.12));
                m.setType(p.type());
                if (p.name() != null) {
                    m.setName(p.name());
                }
                encoder.write(m);
            }
            EventMesg stop = new EventMesg();
            stop.setTimestamp(new DateTime(START_FIT_S + 10));
            stop.setEvent(Event.TIMER);
            stop.setEventType(EventType.STOP_DISABLE_ALL);
            encoder.write(stop);
        } finally {
            encoder.close();
        }
        return file;
    }

    @Test
    void coursePointsAreWaypointsWithTheirTypeAsSymbol(@TempDir Path dir) throws IOException {
        Path fit = writeCourse(dir.resolve("course.fit"));
        assertNull(FitValidator.validationError(Files.readAllBytes(fit)), "the fixture is a valid FIT file");
        GPX gpx = new FitFileReader().read(fit);
        assertEquals(1, gpx.getPaths().size());
        assertEquals("Ten seconds", gpx.getPaths().get(0).getName());
        assertEquals(11, gpx.getPaths().get(0).size());
        List<GPXWaypoint> w = gpx.getWaypoints();
        assertEquals(POINTS.length, w.size());
        for (int i = 0; i < POINTS.length; i++) {
            assertEquals(POINTS[i].name(), w.get(i).name());
            assertEquals(POINTS[i].latDeg(), w.get(i).latDeg(), 1e-6);
            assertEquals(POINTS[i].lonDeg(), w.get(i).lonDeg(), 1e-6);
            assertEquals(
                    Instant.ofEpochSecond(START_FIT_S + 631_065_600L + POINTS[i].atSecond()),
                    w.get(i).time());
        }
        assertEquals("water", w.get(0).symbol());
        assertEquals("summit", w.get(1).symbol());
        assertNull(w.get(2).symbol(), "generic: no symbol");
        assertEquals("course", FitFileIdType.of(fit));
        assertEquals(TrackFiles.Format.FIT, TrackFiles.detect(fit));
    }

    @Test
    void theFileTypeComesFromFileId(@TempDir Path dir) throws IOException {
        Path locations = FitLocationsFixture.write(dir.resolve("Locations.fit"), FitLocationsFixture.PLACES);
        assertEquals("locations", FitFileIdType.of(locations));
        Path xml = Files.writeString(dir.resolve("x.fit"), "<gpx/>");
        assertNull(FitFileIdType.of(xml));
    }

    /**
     * GPSBabel 1.8 on the same files: a Locations file gives the same waypoints (names, positions,
     * altitudes); a course gives the same track points, but GPSBabel does not read {@code
     * course_point} messages (its only waypoints are the {@code LAPnnn} it makes of laps), so there
     * our course points are more than GPSBabel's (see docs/io.md).
     */
    @Test
    void readsAsGpsbabelReads(@TempDir Path dir) throws Exception {
        assumeTrue(gpsbabelAvailable(), "gpsbabel not installed: comparison with GPSBabel skipped");
        Path locations = FitLocationsFixture.write(dir.resolve("Locations.fit"), FitLocationsFixture.PLACES);
        GPX theirs = gpsbabel(locations, dir);
        List<GPXWaypoint> ours = new FitFileReader().read(locations).getWaypoints();
        assertEquals(theirs.getWaypoints().size(), ours.size());
        for (int i = 0; i < ours.size(); i++) {
            GPXWaypoint t = theirs.getWaypoints().get(i);
            assertEquals(t.latDeg(), ours.get(i).latDeg(), 1e-6);
            assertEquals(t.lonDeg(), ours.get(i).lonDeg(), 1e-6);
            if (ours.get(i).name() != null) {
                assertEquals(t.name(), ours.get(i).name());
            }
            assertEquals(Double.isNaN(t.eleM()), Double.isNaN(ours.get(i).eleM()));
            if (!Double.isNaN(t.eleM())) {
                assertEquals(t.eleM(), ours.get(i).eleM(), 0.2);
            }
        }

        Path course = writeCourse(dir.resolve("course.fit"));
        theirs = gpsbabel(course, dir);
        GPX read = new FitFileReader().read(course);
        assertEquals(theirs.getPointCount(), read.getPointCount());
        for (int i = 0; i < read.getPaths().get(0).size(); i++) {
            assertEquals(
                    theirs.getPaths().get(0).get(PropertyKeys.lat, i),
                    read.getPaths().get(0).get(PropertyKeys.lat, i),
                    1e-6);
        }
        assertTrue(theirs.getWaypoints().stream().allMatch(w -> w.name().startsWith("LAP")));
        assertEquals(POINTS.length, read.getWaypoints().size());
    }

    private static GPX gpsbabel(Path fit, Path dir) throws Exception {
        Path out = dir.resolve(fit.getFileName() + ".gpx");
        Path log = dir.resolve("gpsbabel.log");
        Process p = new ProcessBuilder(
                        "gpsbabel", "-i", "garmin_fit", "-f", fit.toString(), "-o", "gpx", "-F", out.toString())
                .redirectErrorStream(true)
                .redirectOutput(log.toFile())
                .start();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(0, p.exitValue(), Files.readString(log));
        return new GPXFileReader().read(out);
    }

    private static boolean gpsbabelAvailable() {
        try {
            Process p = new ProcessBuilder("gpsbabel", "-V")
                    .redirectErrorStream(true)
                    .start();
            p.getInputStream().readAllBytes();
            return p.waitFor(10, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException | InterruptedException e) {
            return false;
        }
    }
}
