package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRModelTrainer;
import io.github.glandais.gpx.hr.PersonalHREvaluation;
import io.github.glandais.gpx.hr.RideFiles;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The heart-rate error per ride of {@code docs/hr.md} ("Personal model"): free-running after minute
 * 20, the population model (leave-one-ride-out on its own training rides), the population model plus
 * its minutes 5–20 offset, the personal model calibrated on minutes 0–20 of the same ride, and the
 * personal model calibrated on a whole earlier ride of the same rider.
 *
 * <pre>
 * mvn -q -Pbench -pl bench -am package -DskipTests
 * java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.PersonalHrReport \
 *      ../shared/testdata/fit/hr_power ../shared/testdata/gpx/cycling
 * </pre>
 *
 * <p>{@code --pair LATER=EARLIER} (file names) names two rides of the same rider; without any, the
 * corpus's pair: {@code gc_Garmin1000_withFirstbeat.fit} after {@code gc_Weather_XDATA_2016-02-06.fit}
 * (the same Edge 1000, serial 3888124157).
 */
public final class PersonalHrReport {

    private PersonalHrReport() {}

    /**
     * Prints the table (stdout) and progress (stderr).
     *
     * @param args GPX/FIT files and folders, and {@code --pair LATER=EARLIER} options
     * @throws IOException if a file cannot be read
     */
    public static void main(String[] args) throws IOException {
        List<Path> inputs = new ArrayList<>();
        Map<String, String> pairs = new LinkedHashMap<>();
        for (int i = 0; i < args.length; i++) {
            if (args[i].equals("--pair") && i + 1 < args.length) {
                String[] kv = args[++i].split("=", 2);
                if (kv.length != 2) {
                    throw new IllegalArgumentException("--pair LATER=EARLIER, got " + args[i]);
                }
                pairs.put(kv[0], kv[1]);
            } else {
                inputs.add(Path.of(args[i]));
            }
        }
        if (inputs.isEmpty()) {
            throw new IllegalArgumentException("usage: PersonalHrReport [--pair LATER=EARLIER]… FILE|DIR…");
        }
        if (pairs.isEmpty()) {
            pairs.put("gc_Garmin1000_withFirstbeat.fit", "gc_Weather_XDATA_2016-02-06.fit");
        }
        PrintStream err = System.err;
        RideFiles.Found found = new RideFiles().find(inputs, err::println);
        found.skipped().forEach(s -> err.println("skipped " + s));
        List<HRModelTrainer.Ride> rides = found.rides();
        HRModel shipped = HRModel.defaultModel();
        PersonalHREvaluation.Report report = new PersonalHREvaluation()
                .evaluate(rides, PersonalHREvaluation.populationLeaveOneOut(shipped, rides), pairs);
        report.skipped().forEach(s -> err.println("not scored: " + s));
        System.out.println("free-running MAE after minute 20 of recording, bpm:");
        System.out.print(PersonalHREvaluation.table(report));
        for (PersonalHREvaluation.RideErrors r : report.rides()) {
            if (r.personal() != null) {
                for (String w : r.personal().calibration().warnings()) {
                    System.out.println("warning " + r.ride() + ": " + w);
                }
            }
        }
    }
}
