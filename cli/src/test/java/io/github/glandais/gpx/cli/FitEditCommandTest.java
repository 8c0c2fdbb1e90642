package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Decode;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import io.github.glandais.gpx.io.fit.FitDiff;
import io.github.glandais.gpx.io.fit.FitValidator;
import io.github.glandais.gpx.testsupport.LocalTileServer;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** FIT → FIT as an edit through the command line, positionless rides, multisport, {@code fit-diff}. */
class FitEditCommandTest {

    private static List<Mesg> decode(Path fit) throws IOException {
        List<Mesg> all = new ArrayList<>();
        new Decode().read(new ByteArrayInputStream(Files.readAllBytes(fit)), all::add);
        return all;
    }

    private static long count(List<Mesg> ms, int num) {
        return ms.stream().filter(m -> m.getNum() == num).count();
    }

    @Test
    void anIndoorRideConvertsToFitJsonAndCsvAndIsRefusedToGpx(@TempDir Path dir) throws IOException {
        Path in = TestData.file("fit/hr_power/gc_Garmin830_with_Stages.fit");
        Path fit = dir.resolve("x.fit");
        CliRun run = CliRun.of("convert", in.toString(), fit.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(FitDiff.compare(in, fit).equal(), "the source's messages field for field");
        FitValidator.assertNoNewFailures(Files.readAllBytes(in), Files.readAllBytes(fit), "indoor FIT -> FIT");

        Path gpx = dir.resolve("x.gpx");
        run = CliRun.of("convert", in.toString(), gpx.toString());
        assertNotEquals(0, run.exitCode());
        assertFalse(Files.exists(gpx), "no file written");
        assertEquals(1, run.err().strip().lines().count(), run.err());
        assertTrue(run.err().contains(in.toString()), run.err());
        assertTrue(run.err().contains("1 798 records, none with a position: GPX needs positions"), run.err());

        Path csv = dir.resolve("x.csv");
        run = CliRun.of("convert", in.toString(), csv.toString());
        assertEquals(0, run.exitCode(), run.err());
        List<String> lines = Files.readAllLines(csv, StandardCharsets.UTF_8);
        assertEquals(1 + 1798, lines.size(), "a header and one row per record");
        assertTrue(lines.get(0).contains("power") && lines.get(0).contains("heartRate"), lines.get(0));

        Path json = dir.resolve("x.json");
        run = CliRun.of("convert", in.toString(), json.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(Files.readString(json).contains("\"power\""));
    }

    @Test
    void recordsWithoutAPositionLeftOutOfGpxOrCsvAreSaid(@TempDir Path dir) throws IOException {
        // a ride whose 4 records without a fix cannot be points of GPX or CSV: said, never silent
        Path in = TestData.file("fit/hr_power/bwr_San_Diego_Waffle_Ride.fit");
        for (String ext : List.of("gpx", "csv")) {
            Path out = dir.resolve("x." + ext);
            CliRun run = CliRun.of("convert", in.toString(), out.toString());
            assertEquals(0, run.exitCode(), run.err());
            assertTrue(Files.exists(out));
            assertTrue(
                    run.err().contains(in + ": 4 of ") && run.err().contains(" records without a position not written"),
                    run.err());
        }
        // FIT -> FIT keeps them: no such line
        Path fit = dir.resolve("x.fit");
        CliRun run = CliRun.of("convert", in.toString(), fit.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertFalse(run.err().contains("records without a position not written"), run.err());
    }

    @Test
    void aMultisportFitStaysOneFile(@TempDir Path dir) throws IOException {
        Path in = TestData.file("fit/big/gc_MultiSport-2019-11-24.fit");
        Path out = dir.resolve("m.fit");
        CliRun run = CliRun.of("convert", in.toString(), out.toString());
        assertEquals(0, run.exitCode(), run.err());
        try (var files = Files.list(dir)) {
            assertEquals(List.of(out), files.toList(), "one file");
        }
        List<Mesg> a = decode(in);
        List<Mesg> b = decode(out);
        assertTrue(count(a, MesgNum.SESSION) > 1);
        assertEquals(count(a, MesgNum.SESSION), count(b, MesgNum.SESSION));
        assertEquals(count(a, MesgNum.LAP), count(b, MesgNum.LAP));
        assertTrue(FitDiff.compare(in, out).equal());
    }

    @Test
    void fitDiffExitsZeroOneOrTwo(@TempDir Path dir) throws IOException {
        Path a = TestData.file("fit/hr/gc_edge500_2013-04-11.fit");
        Path b = TestData.file("fit/hr/gc_edge500_2012-01-11.fit");
        Path copy = dir.resolve("copy.fit");
        assertEquals(0, CliRun.of("convert", a.toString(), copy.toString()).exitCode());
        CliRun same = CliRun.of("fit-diff", a.toString(), copy.toString());
        assertEquals(0, same.exitCode(), same.out() + same.err());
        assertTrue(same.out().contains("no difference"), same.out());
        CliRun different = CliRun.of("fit-diff", "--max", "3", a.toString(), b.toString());
        assertEquals(1, different.exitCode(), different.err());
        assertTrue(different.out().contains("count record: "), different.out());
        assertTrue(different.out().contains("differs: "), different.out());
        assertTrue(different.out().contains("more differences"), different.out());
        Path junk = dir.resolve("junk.fit");
        Files.writeString(junk, "not a fit file at all", StandardCharsets.UTF_8);
        CliRun bad = CliRun.of("fit-diff", a.toString(), junk.toString());
        assertEquals(2, bad.exitCode());
        assertEquals(1, bad.err().strip().lines().count(), bad.err());
        assertTrue(bad.err().contains("junk.fit"), bad.err());
    }

    @Test
    void fixElevationOfAFitIsAnEditOfItsAltitudes(@TempDir Path dir) throws IOException {
        Path in = TestData.file("fit/hr_power/fitparse_2019-02-17-ELEMNT-ride.fit");
        byte[] ridge;
        try (InputStream s = FitEditCommandTest.class.getResourceAsStream("/tiles/terrarium/ridge/12/2100/1460.webp")) {
            ridge = s.readAllBytes();
        }
        Path out = dir.resolve("fixed.fit");
        CliRun run;
        try (LocalTileServer server = LocalTileServer.start()) {
            server.setDefaultFault((ex, body) -> {
                ex.sendResponseHeaders(200, ridge.length);
                try (OutputStream o = ex.getResponseBody()) {
                    o.write(ridge);
                }
            });
            run = CliRun.of(
                    "fix-elevation",
                    in.toString(),
                    out.toString(),
                    "--tiles",
                    server.url("/t/{z}/{x}/{y}.webp"),
                    "--cache",
                    dir.resolve("cache").toString());
        }
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().contains("altitude of "), run.err());
        assertTrue(run.err().contains("total_ascent"), run.err());
        FitDiff.Result diff = FitDiff.compare(in, out);
        Set<String> fields = Set.of(
                "altitude",
                "enhanced_altitude",
                "total_ascent",
                "total_descent",
                "min_altitude",
                "max_altitude",
                "avg_altitude",
                "enhanced_min_altitude",
                "enhanced_max_altitude",
                "enhanced_avg_altitude");
        assertEquals(diff.countsA(), diff.countsB());
        assertTrue(diff.differences().stream().anyMatch(d -> d.key().equals("session.total_ascent")), "ascent");
        assertTrue(diff.differences().stream()
                .anyMatch(d -> d.key().equals("record.altitude") || d.key().equals("record.enhanced_altitude")));
        FitDiff.Result rest = diff.except(d -> d.field() != null && fields.contains(d.field()));
        assertTrue(rest.differences().isEmpty(), String.join("\n", rest.lines(20)));
        FitValidator.assertNoNewFailures(Files.readAllBytes(in), Files.readAllBytes(out), "fix-elevation FIT -> FIT");
    }
}
