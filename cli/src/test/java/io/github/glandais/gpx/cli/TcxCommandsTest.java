package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.testsupport.FitValidator;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Every command reads TCX, chosen by content. */
class TcxCommandsTest {

    static final Path MULTI_LAP = Path.of("../gpx/src/test/resources/tcx/multi-lap.tcx");
    static final Path POSITIONLESS = Path.of("../gpx/src/test/resources/tcx/positionless.tcx");

    @Test
    void convertToGpxFitJsonAndCsv(@TempDir Path dir) throws IOException {
        Path gpx = dir.resolve("run.gpx");
        CliRun run = CliRun.of("convert", MULTI_LAP.toString(), gpx.toString());
        assertEquals(0, run.exitCode(), run.err());
        GPXPath p = TrackFiles.read(gpx).getPaths().get(0);
        assertEquals(5, p.size());
        assertEquals(2, p.getSegmentCount(), "the pause inside lap 1 is kept as a <trkseg>");
        assertEquals(120, p.get(PropertyKeys.heartRate, 0), 0);
        assertEquals(84, p.get(PropertyKeys.cadence, 0), 0);

        Path fit = dir.resolve("run.fit");
        run = CliRun.of("convert", MULTI_LAP.toString(), fit.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertNull(FitValidator.validationError(Files.readAllBytes(fit)));
        assertEquals(5, TrackFiles.read(fit).getPointCount());

        for (String ext : new String[] {"json", "csv"}) {
            Path out = dir.resolve("run." + ext);
            assertEquals(
                    0,
                    CliRun.of("convert", MULTI_LAP.toString(), out.toString()).exitCode());
            assertTrue(Files.size(out) > 0);
        }
    }

    @Test
    void aFolderOfTcxIsConverted(@TempDir Path dir) throws IOException {
        Path in = Files.createDirectories(dir.resolve("in"));
        Files.copy(MULTI_LAP, in.resolve("a.tcx"));
        Files.copy(InfoCommandTest.SAMPLE, in.resolve("b.gpx"));
        CliRun run = CliRun.of("convert", in.toString(), dir.resolve("out").toString(), "--to", "gpx");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(Files.exists(dir.resolve("out/a.gpx")), run.err());
        assertTrue(Files.exists(dir.resolve("out/b.gpx")), run.err());
    }

    @Test
    void aPositionlessTcxSaysSoAndWritesNothing(@TempDir Path dir) {
        Path out = dir.resolve("x.gpx");
        CliRun run = CliRun.of("convert", POSITIONLESS.toString(), out.toString());
        assertEquals(1, run.exitCode());
        assertTrue(run.err().contains("3 trackpoints without a position"), run.err());
        assertTrue(run.err().contains("nothing to write"), run.err());
        assertFalse(run.err().contains("\tat "), run.err());
        assertFalse(Files.exists(out));
    }

    @Test
    void simplifyClimbsProfileAndVirtualize(@TempDir Path dir) throws IOException {
        Path tcx = TestData.file("tcx/gpsbabel_gtrnctr_power.tcx");
        Path simple = dir.resolve("s.gpx");
        CliRun run = CliRun.of("simplify", tcx.toString(), simple.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("5109 -> "), run.out());
        run = CliRun.of("climbs", tcx.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("climbs"), run.out());
        Path png = dir.resolve("p.png");
        assertEquals(0, CliRun.of("profile", tcx.toString(), png.toString()).exitCode());
        assertTrue(Files.size(png) > 0);
        run = CliRun.of(
                "virtualize", MULTI_LAP.toString(), "-o", dir.resolve("v").toString(), "--no-elevation-fix");
        assertEquals(0, run.exitCode(), run.err());
        GPX ride = TrackFiles.read(dir.resolve("v/multi-lap.gpx"));
        assertTrue(ride.getPointCount() > 5);
    }
}
