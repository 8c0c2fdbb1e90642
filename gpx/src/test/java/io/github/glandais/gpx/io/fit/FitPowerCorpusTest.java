package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Event;
import com.garmin.fit.EventMesg;
import com.garmin.fit.EventType;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import com.garmin.fit.SessionMesg;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * Our normalized power, IF, TSS and average power computed on the device's own records (decoded with
 * the SDK, so rides without positions count too), against what the device wrote in its session, for
 * every single-session ride of the corpus whose session has a normalized power. Writes the table of
 * {@code docs/fit.md} ("Power summary vs the device") to {@code target/fit-power-vs-device.md}.
 */
class FitPowerCorpusTest {

    /** A ride: its records, timer, and the device's session. */
    record Ride(
            String file,
            long[] t,
            double[] power,
            double[] cad,
            FitTimer timer,
            double deviceNp,
            double deviceFtp,
            double deviceTss,
            double deviceAvg,
            double deviceMax,
            double deviceTimerS) {}

    static List<Ride> rides() throws IOException {
        List<Ride> rides = new ArrayList<>();
        for (Path file : TestData.files("fit", "fit")) {
            String rel = TestData.corpus().resolve("fit").relativize(file).toString();
            if (!rel.startsWith("hr_power")) {
                continue; // the rides with a power meter
            }
            List<Mesg> mesgs = FitTestSupport.decodeChecked(Files.readAllBytes(file));
            List<SessionMesg> sessions = new ArrayList<>();
            List<long[]> events = new ArrayList<>();
            int n = 0;
            long[] t = new long[mesgs.size()];
            double[] power = new double[mesgs.size()];
            double[] cad = new double[mesgs.size()];
            for (Mesg m : mesgs) {
                if (m.getNum() == MesgNum.SESSION) {
                    sessions.add(new SessionMesg(m));
                } else if (m.getNum() == MesgNum.EVENT) {
                    EventMesg e = new EventMesg(m);
                    if (e.getEvent() == Event.TIMER && e.getTimestamp() != null && e.getEventType() != null) {
                        EventType et = e.getEventType();
                        boolean start = et == EventType.START;
                        boolean stop = et == EventType.STOP
                                || et == EventType.STOP_ALL
                                || et == EventType.STOP_DISABLE
                                || et == EventType.STOP_DISABLE_ALL;
                        if (start || stop) {
                            events.add(new long[] {e.getTimestamp().getTimestamp(), start ? 1 : 0});
                        }
                    }
                } else if (m.getNum() == MesgNum.RECORD) {
                    RecordMesg r = new RecordMesg(m);
                    if (r.getTimestamp() == null || (n > 0 && r.getTimestamp().getTimestamp() < t[n - 1])) {
                        continue;
                    }
                    t[n] = r.getTimestamp().getTimestamp();
                    power[n] = r.getPower() == null ? Double.NaN : r.getPower();
                    cad[n] = r.getCadence() == null ? Double.NaN : r.getCadence();
                    n++;
                }
            }
            if (sessions.size() != 1 || n < 60 || sessions.get(0).getNormalizedPower() == null) {
                continue;
            }
            SessionMesg s = sessions.get(0);
            t = Arrays.copyOf(t, n);
            power = Arrays.copyOf(power, n);
            cad = Arrays.copyOf(cad, n);
            long[] evT = new long[events.size()];
            boolean[] evStart = new boolean[events.size()];
            for (int k = 0; k < evT.length; k++) {
                evT[k] = events.get(k)[0];
                evStart[k] = events.get(k)[1] == 1;
            }
            FitTimer timer = evT.length > 0
                    ? FitTimer.fromEvents(t, evT, evStart, FitWriteOptions.DEFAULT_PAUSE_THRESHOLD_S)
                    : FitTimer.fromGaps(t, new int[n], FitWriteOptions.DEFAULT_PAUSE_THRESHOLD_S);
            rides.add(new Ride(
                    rel,
                    t,
                    power,
                    cad,
                    timer,
                    num(s.getNormalizedPower()),
                    num(s.getThresholdPower()),
                    num(s.getTrainingStressScore()),
                    num(s.getAvgPower()),
                    num(s.getMaxPower()),
                    num(s.getTotalTimerTime())));
        }
        return rides;
    }

    private static double num(Number v) {
        return v == null ? Double.NaN : v.doubleValue();
    }

    /** The power column with the spikes left out, as the summary does. */
    private static double[] withoutSpikes(Ride r) {
        double[] p = r.power().clone();
        boolean[] spikes = new PowerSpikeFilter().flags(p, r.cad());
        if (spikes != null) {
            for (int i = 0; i < p.length; i++) {
                if (spikes[i]) {
                    p[i] = Double.NaN;
                }
            }
        }
        return p;
    }

    @Test
    void normalizedPowerAndTssMatchTheDevices() throws IOException {
        List<Ride> rides = rides();
        assertTrue(rides.size() >= 6, "expected the corpus's rides with a device NP, got " + rides.size());
        StringBuilder md = new StringBuilder();
        md.append("| ride | NP W device / ours | FTP W | TSS device / ours | avg W device / with zeros /"
                + " without | max W device / ours |\n");
        md.append("|---|---|---|---|---|---|\n");
        int npWithin1 = 0;
        int tssRides = 0;
        int tssWithin2pc = 0;
        int tssFormulaExact = 0;
        int avgWithZerosCloser = 0;
        int avgRides = 0;
        List<String> bad = new ArrayList<>();
        for (Ride r : rides) {
            int[] iv = r.timer().intervalOf(r.t());
            double[] p = withoutSpikes(r);
            double np = FitSummary.normalizedPowerW(r.t(), p, iv);
            FitSummary.Columns columns = new FitSummary.Columns(
                    r.t(),
                    new double[r.t().length],
                    nan(r.t().length),
                    nan(r.t().length),
                    nan(r.t().length),
                    r.cad(),
                    r.power(),
                    nan(r.t().length));
            FitSummary s = FitSummary.of(
                    columns,
                    r.timer(),
                    FitFileWriter.RECORDED_1S,
                    null,
                    new FitSummary.PowerRules(r.deviceFtp() > 0 ? r.deviceFtp() : Double.NaN, true));
            FitSummary noZeros = FitSummary.of(
                    columns, r.timer(), FitFileWriter.RECORDED_1S, null, new FitSummary.PowerRules(Double.NaN, false));
            if (Math.abs(np - s.normalizedPowerW) > 1e-9) {
                bad.add(r.file() + ": the summary's NP " + s.normalizedPowerW + " is not normalizedPowerW " + np);
            }
            if (r.file().contains("osynce_20130717")) {
                // the device's NP (773 W) counts its own four 21 733 W spikes: ours leaves them out
                double raw = FitSummary.normalizedPowerW(r.t(), r.power(), iv);
                if (!(raw > 700 && np < r.deviceMax())) {
                    bad.add(r.file() + ": NP with the spikes " + raw + ", without " + np);
                }
            } else if (Math.abs(Math.round(np) - r.deviceNp()) <= 1) {
                npWithin1++;
            } else if (!(r.file().contains("ELEMNT") && Math.abs(np - r.deviceNp()) <= 0.025 * r.deviceNp())) {
                // the Wahoo ELEMNT's 157 W is 2.2 % above every variant tried (zeros, pauses, gaps)
                bad.add(String.format(Locale.ROOT, "%s: NP device %.0f W, ours %.1f W", r.file(), r.deviceNp(), np));
            }
            double tss = Double.NaN;
            if (r.deviceFtp() > 0 && r.deviceTss() > 0) {
                tssRides++;
                // the device's TSS is over its own timer time: compare the formula, not our timer
                tss = FitSummary.trainingStressScore(r.deviceTimerS(), np, r.deviceFtp());
                if (Math.abs(tss - r.deviceTss()) <= 0.02 * r.deviceTss()) {
                    tssWithin2pc++;
                } else if (Math.abs(tss - r.deviceTss()) > 0.04 * r.deviceTss()) {
                    // outside 2 %: the ELEMNT (its NP), the indoor trainer (its own TSS is 2.9 % below
                    // the formula with its own NP, FTP and timer time)
                    bad.add(String.format(Locale.ROOT, "%s: TSS device %.1f, ours %.1f", r.file(), r.deviceTss(), tss));
                }
                double formula = FitSummary.trainingStressScore(r.deviceTimerS(), r.deviceNp(), r.deviceFtp());
                if (Math.abs(formula - r.deviceTss()) <= 0.005 * r.deviceTss()) {
                    tssFormulaExact++;
                }
                if (Math.abs(s.trainingStressScore - FitSummary.trainingStressScore(s.timerS, np, r.deviceFtp()))
                        > 1e-6) {
                    bad.add(r.file() + ": the summary's TSS is not the formula's");
                }
            }
            if (r.deviceAvg() > 0) {
                avgRides++;
                if (Math.abs(s.avgPowerW - r.deviceAvg()) <= Math.abs(noZeros.avgPowerW - r.deviceAvg())) {
                    avgWithZerosCloser++;
                }
            }
            if (r.deviceMax() > 0 && s.maxPowerW > r.deviceMax() * 1.01 + 1) {
                bad.add(String.format(
                        Locale.ROOT,
                        "%s: max power %.0f W above the device's %.0f W",
                        r.file(),
                        s.maxPowerW,
                        r.deviceMax()));
            }
            md.append(String.format(
                    Locale.ROOT,
                    "| %s | %.0f / %.1f | %s | %s | %.0f / %.1f / %.1f | %.0f / %.0f |%n",
                    r.file(),
                    r.deviceNp(),
                    np,
                    r.deviceFtp() > 0 ? String.format(Locale.ROOT, "%.0f", r.deviceFtp()) : "–",
                    Double.isNaN(tss) ? "–" : String.format(Locale.ROOT, "%.1f / %.1f", r.deviceTss(), tss),
                    r.deviceAvg(),
                    s.avgPowerW,
                    noZeros.avgPowerW,
                    r.deviceMax(),
                    s.maxPowerW));
        }
        Path out = Path.of("target", "fit-power-vs-device.md");
        Files.createDirectories(out.getParent());
        Files.writeString(out, md.toString());
        String table = "\n" + md;
        assertTrue(bad.isEmpty(), String.join("\n", bad) + table);
        assertTrue(
                npWithin1 >= rides.size() - 2,
                "NP within 1 W of the device on " + npWithin1 + " of " + rides.size() + table);
        assertTrue(tssRides >= 5, "rides with a device TSS and threshold power: " + tssRides + table);
        assertTrue(tssWithin2pc >= 3, "TSS within 2 % on " + tssWithin2pc + " of " + tssRides + table);
        assertTrue(
                tssFormulaExact >= 3,
                "the TSS formula on the device's own NP within 0.5 % on " + tssFormulaExact + table);
        // zeros included is what most devices do: the default (BWR's Edge 530 was set to exclude them)
        assertTrue(
                avgWithZerosCloser >= avgRides - 2,
                "average with zeros closer to the device on " + avgWithZerosCloser + " of " + avgRides + table);
    }

    private static double[] nan(int n) {
        double[] a = new double[n];
        Arrays.fill(a, Double.NaN);
        return a;
    }
}
