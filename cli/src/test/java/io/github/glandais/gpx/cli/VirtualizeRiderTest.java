package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code virtualize --rider}: the profile replaces the defaults, explicit options replace the profile. */
class VirtualizeRiderTest {

    private static double ride(Path dir, String name, String... extra) throws IOException {
        Path out = dir.resolve(name);
        String[] base = {
            "virtualize",
            InfoCommandTest.SAMPLE.toString(),
            "-o",
            out.toString(),
            "--no-elevation-fix",
            "--no-hr",
            "--start",
            "2025-07-14T08:00:00Z"
        };
        String[] args = new String[base.length + extra.length];
        System.arraycopy(base, 0, args, 0, base.length);
        System.arraycopy(extra, 0, args, base.length, extra.length);
        CliRun run = CliRun.of(args);
        assertEquals(0, run.exitCode(), run.err());
        GPXPath p = new GPXFileReader()
                .read(out.resolve("col-de-l-exemple.gpx"))
                .getPaths()
                .get(0);
        return p.get(PropertyKeys.elapsed, p.size() - 1);
    }

    @Test
    void theProfileRidesAndExplicitOptionsOverrideIt(@TempDir Path dir) throws IOException {
        Path rider = dir.resolve("rider.json");
        RiderProfile.defaults()
                .withMassKg(65, "test")
                .withResistanceFactor(0.8, "test")
                .write(rider);
        double defaults = ride(dir, "defaults");
        double light = ride(dir, "light", "--rider", rider.toString());
        double heavy = ride(dir, "heavy", "--rider", rider.toString(), "--mass", "80");
        double sameAsLight = ride(dir, "same", "--rider", rider.toString(), "--power", "280");
        assertTrue(light < 0.95 * defaults, light + " < " + defaults);
        assertTrue(heavy > light && heavy < defaults, light + " < " + heavy + " < " + defaults);
        assertEquals(light, sameAsLight, 1e-9);
        // a fixed, thinner air is faster
        double thin = ride(dir, "thin", "--air-density", "1.0");
        assertTrue(thin < defaults, thin + " < " + defaults);
    }

    @Test
    void aBadProfileIsOneLineNamingTheFile(@TempDir Path dir) throws IOException {
        Path rider = dir.resolve("rider.json");
        Files.writeString(rider, "{\"format\":\"gpx2web-rider-profile\",\"version\":9}");
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.resolve("o").toString(),
                "--rider",
                rider.toString());
        assertEquals(2, run.exitCode());
        assertTrue(run.err().contains("rider.json") && run.err().contains("version"), run.err());
        assertEquals(1, run.err().strip().lines().count(), run.err());
    }

    @Test
    void calibrateWritesAProfileVirtualizeRides(@TempDir Path dir) throws IOException {
        Path fit = io.github.glandais.gpx.testsupport.TestData.file("fit/hr_power/gc_osynce_20130717_143733.fit");
        Path rider = dir.resolve("rider.json");
        CliRun run = CliRun.of("calibrate", fit.toString(), "-o", rider.toString(), "--mass", "75", "--json");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains("\"resistanceFactor\""), run.out());
        RiderProfile p = RiderProfile.read(rider);
        assertEquals(75, p.massKg());
        assertEquals("calibrate timematch on gc_osynce_20130717_143733.fit", p.source("resistanceFactor"));
        assertTrue(Math.abs(p.calibration().figures().get("errorPct")) < 0.1, p.toString());
        run = CliRun.of(
                "virtualize",
                fit.toString(),
                "-o",
                dir.resolve("o").toString(),
                "--rider",
                rider.toString(),
                "--power-from-data",
                "--no-elevation-fix",
                "--no-hr",
                "--json");
        assertEquals(0, run.exitCode(), run.err());
        CliRun ve = CliRun.of(
                "calibrate", fit.toString(), "-o", dir.resolve("ve.json").toString(), "--method", "ve");
        assertEquals(0, ve.exitCode(), ve.err());
        assertTrue(ve.out().contains("cdAFirstHalfM2"), ve.out());
    }

    @Test
    void calibrateRefusesARideWithoutPowerInOneLine(@TempDir Path dir) {
        CliRun run = CliRun.of(
                "calibrate",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.resolve("r.json").toString());
        assertEquals(1, run.exitCode());
        assertTrue(run.err().contains("col-de-l-exemple.gpx") && run.err().contains("no time"), run.err());
        assertEquals(1, run.err().strip().lines().count(), run.err());
        assertTrue(!Files.exists(dir.resolve("r.json")));
    }
}
