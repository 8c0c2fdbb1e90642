package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.hr.PersonalHRModel;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.virtual.rider.RiderHeartRate;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code hr simulate [--model M | --rider FILE] IN OUT.gpx}: replaces a ride's heart rate by a
 * simulated one.
 */
@Command(
        name = "simulate",
        mixinStandardHelpOptions = true,
        description = "Writes IN's tracks to OUT.gpx with the heart rate simulated from their recorded power,"
                + " starting from each track's first recorded heart rate (" + HRSimulator.DEFAULT_START_HR_BPM
                + " bpm when it has none, or --start-hr); with --rider, the rider's personal model (from its first"
                + " recorded heart rate, else its rest level).")
final class HrSimulateCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "IN", description = "GPX, TCX or FIT ride with time and power, or a folder")
    private Path input;

    @Parameters(
            index = "1",
            paramLabel = "OUT.gpx",
            description = "GPX file to write; with a folder IN (or an existing folder OUT): the output folder, one"
                    + " <name>.gpx per ride")
    private Path output;

    @Mixin
    private HrModelOptions model;

    @Option(
            names = "--rider",
            paramLabel = "FILE",
            description = "rider profile (from `hr calibrate`): its personal heart-rate model, else the population"
                    + " model plus its heart-rate offset")
    private Path riderFile;

    @Option(names = "--start-hr", paramLabel = "BPM", description = "starting heart rate instead of the first recorded")
    @OptionRange(min = 30, max = 230, unit = "bpm")
    private Double startHrBpm;

    /** The personal model of the rider profile, or a population model plus the profile's offset. */
    private record Simulation(PersonalHRModel personal, HRSimulator population) {
        /** @return the starting heart rate used */
        double simulate(GPXPath path, Double startHrBpm) {
            if (personal != null) {
                if (startHrBpm != null) {
                    personal.simulateHeartRate(path, startHrBpm);
                    return startHrBpm;
                }
                double start = personal.startHr(path);
                personal.simulateHeartRate(path);
                return start;
            }
            double start = startHrBpm != null ? startHrBpm : HRSimulator.startHr(path);
            population.simulateHeartRate(path, start);
            return start;
        }
    }

    private Simulation simulation(HRModel population) throws IOException {
        if (riderFile == null) {
            return new Simulation(null, new HRSimulator(population));
        }
        RiderProfile profile = RiderProfile.read(riderFile);
        PersonalHRModel personal =
                RiderHeartRate.personalModel(profile, riderFile.toString()).orElse(null);
        if (personal != null && model.model != null) {
            throw new IllegalArgumentException(
                    "--model and a --rider profile with a personal heart-rate model: use" + " one of them");
        }
        return new Simulation(personal, HRSimulator.withOffset(population, profile.hrOffsetBpm()));
    }

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        HRModel m = model.load();
        Simulation sim = simulation(m);
        if (CliFiles.isFolderMode(input, output)) {
            Simulation shared = sim;
            return CliFiles.forEachInto(input, output, ".gpx", err, "gpx2web hr simulate", (file, target) -> {
                GPX gpx = TrackFiles.read(file);
                if (gpx.getPaths().isEmpty()) {
                    throw new IOException("no track");
                }
                for (GPXPath path : gpx.getPaths()) {
                    shared.simulate(path, startHrBpm);
                }
                gpx.markRewritten();
                new GPXFileWriter().write(gpx, target);
                out.println(file + " -> " + target);
                return gpx.getPointCount();
            });
        }
        GPX gpx = TrackFiles.read(input);
        if (gpx.getPaths().isEmpty()) {
            err.println("gpx2web hr simulate: " + input + ": no track");
            return 1;
        }
        for (GPXPath path : gpx.getPaths()) {
            try {
                double start = sim.simulate(path, startHrBpm);
                out.printf(
                        Locale.ROOT,
                        "%s: %d points, heart rate simulated from %.0f bpm%n",
                        path.getName() == null ? "track" : path.getName(),
                        path.size(),
                        start);
            } catch (IllegalArgumentException e) {
                err.println("gpx2web hr simulate: " + Cli.failure(input, e));
                return 1;
            }
        }
        gpx.markRewritten();
        new GPXFileWriter().write(gpx, output);
        out.println("wrote " + output);
        out.flush();
        return 0;
    }
}
