package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.SessionMesg;
import io.github.glandais.gpx.testsupport.FitValidator;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code virtualize --pacing np}: issue 21's "done when" on the bundled sample, measured on the written
 * FIT files with the Garmin SDK (records' timestamps and power, NP recomputed here: 1 Hz, 30 s rolling
 * mean, fourth-power mean).
 */
class VirtualizePacingTest {

    private static final String START = "2025-07-14T08:00:00Z";

    /** A written ride as the Garmin SDK reads it. */
    private record FitRide(double durationS, double npW, double maxPowerW, Integer sessionNpW) {}

    private static FitRide readFit(Path fit) throws IOException {
        byte[] bytes = Files.readAllBytes(fit);
        assertNull(FitValidator.validationError(bytes), fit.toString());
        List<long[]> records = new ArrayList<>();
        Integer sessionNp = null;
        for (Mesg m : FitValidator.decode(bytes)) {
            if (m.getNum() == MesgNum.RECORD) {
                RecordMesg r = new RecordMesg(m);
                Integer p = r.getPower();
                records.add(new long[] {r.getTimestamp().getTimestamp(), p == null ? -1 : p});
            } else if (m.getNum() == MesgNum.SESSION) {
                sessionNp = new SessionMesg(m).getNormalizedPower();
            }
        }
        long t0 = records.get(0)[0];
        long tn = records.get(records.size() - 1)[0];
        // the 1 Hz series: each record's power for the seconds since the previous record
        double[] perSecond = new double[(int) (tn - t0) + 1];
        double max = 0;
        int k = 0;
        for (int s = 0; s < perSecond.length; s++) {
            while (k + 1 < records.size() && records.get(k)[0] - t0 < s) {
                k++;
            }
            long[] r = records.get(k);
            assertTrue(r[1] >= 0, "every record has power");
            perSecond[s] = r[1];
            max = Math.max(max, r[1]);
        }
        double fourth = 0;
        int windows = 0;
        double sum = 0;
        for (int s = 0; s < perSecond.length; s++) {
            sum += perSecond[s];
            if (s >= 30) {
                sum -= perSecond[s - 30];
            }
            if (s >= 29) {
                double mean = sum / 30;
                fourth += mean * mean * mean * mean;
                windows++;
            }
        }
        return new FitRide(tn - t0, Math.pow(fourth / windows, 0.25), max, sessionNp);
    }

    private static JsonNode virtualize(Path dir, String... extra) throws IOException {
        List<String> args = new ArrayList<>(List.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START,
                "--json"));
        args.addAll(List.of(extra));
        CliRun run = CliRun.of(args.toArray(String[]::new));
        assertEquals(0, run.exitCode(), run.err());
        return new ObjectMapper().readTree(run.out()).get(0);
    }

    @Test
    void pacedAtTheConstantRidesNormalizedPowerIsAtLeastTwoPercentFaster(@TempDir Path dir) throws IOException {
        JsonNode constantJson = virtualize(dir.resolve("constant"));
        JsonNode pacedJson = virtualize(dir.resolve("paced"), "--pacing", "np");
        FitRide constant = readFit(dir.resolve("constant/col-de-l-exemple.fit"));
        FitRide paced = readFit(dir.resolve("paced/col-de-l-exemple.fit"));
        double saving = 1 - paced.durationS() / constant.durationS();
        assertTrue(saving >= 0.02, "saving " + saving + " (" + paced + " vs " + constant + ")");
        assertEquals(1, paced.npW() / constant.npW(), 0.01, paced + " vs " + constant);
        // within the default maximum power, 1.5 × 280 W
        assertTrue(paced.maxPowerW() <= 420, paced.toString());
        // the summaries print the NP the session carries
        assertTrue(constantJson.get("normalizedPowerW").isNumber(), constantJson.toString());
        assertTrue(pacedJson.get("normalizedPowerW").isNumber(), pacedJson.toString());
        assertEquals(constant.npW(), constantJson.get("normalizedPowerW").asDouble(), 1.0);
        assertEquals(paced.npW(), pacedJson.get("normalizedPowerW").asDouble(), 1.0);
        assertEquals(paced.npW(), paced.sessionNpW(), 1.0);
        assertEquals(paced.durationS(), pacedJson.get("totalTimeS").asDouble(), 1.0);
    }

    @Test
    void theTextSummaryPrintsTheNormalizedPower(@TempDir Path dir) {
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--pacing",
                "np",
                "--max-power",
                "350",
                "--start",
                START);
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().matches("(?s).*col-de-l-exemple\\.gpx: .* W \\(NP \\d+ W\\), no heart rate.*"), run.out());
    }

    @Test
    void theRiderProfilesMaximumPowerBoundsThePacingUnlessGiven(@TempDir Path dir) throws IOException {
        Path rider = dir.resolve("rider.json");
        RiderProfile.defaults().withMaxPowerW(320, "test").write(rider);
        virtualize(dir.resolve("profile"), "--pacing", "np", "--rider", rider.toString());
        FitRide bounded = readFit(dir.resolve("profile/col-de-l-exemple.fit"));
        assertTrue(bounded.maxPowerW() <= 320, bounded.toString());
        virtualize(dir.resolve("option"), "--pacing", "np", "--rider", rider.toString(), "--max-power", "400");
        FitRide option = readFit(dir.resolve("option/col-de-l-exemple.fit"));
        assertTrue(option.maxPowerW() > 320 && option.maxPowerW() <= 400, option.toString());
        assertTrue(option.durationS() < bounded.durationS(), option + " vs " + bounded);
    }

    @Test
    void badPacingOptionsAreRefused(@TempDir Path dir) {
        CliRun unknown =
                CliRun.of("virtualize", InfoCommandTest.SAMPLE.toString(), "-o", dir.toString(), "--pacing", "fast");
        assertEquals(2, unknown.exitCode());
        assertTrue(unknown.err().contains("--pacing"), unknown.err());
        CliRun zero = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.toString(),
                "--pacing",
                "np",
                "--max-power",
                "0");
        assertEquals(2, zero.exitCode());
        assertTrue(zero.err().contains("--max-power"), zero.err());
        CliRun alone =
                CliRun.of("virtualize", InfoCommandTest.SAMPLE.toString(), "-o", dir.toString(), "--max-power", "400");
        assertEquals(2, alone.exitCode());
        assertTrue(alone.err().contains("--max-power is for --pacing np"), alone.err());
    }
}
