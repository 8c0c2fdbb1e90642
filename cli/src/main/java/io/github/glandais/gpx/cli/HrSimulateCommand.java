package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.write.GPXFileWriter;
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

/** {@code hr simulate [--model M] IN OUT.gpx}: replaces a ride's heart rate by a simulated one. */
@Command(
        name = "simulate",
        mixinStandardHelpOptions = true,
        description = "Writes IN's tracks to OUT.gpx with the heart rate simulated from their recorded power,"
                + " starting from each track's first recorded heart rate (" + HRSimulator.DEFAULT_START_HR_BPM
                + " bpm when it has none, or --start-hr).")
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

    @Option(names = "--start-hr", paramLabel = "BPM", description = "starting heart rate instead of the first recorded")
    @OptionRange(min = 30, max = 230, unit = "bpm")
    private Double startHrBpm;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        HRModel m = model.load();
        if (CliFiles.isFolderMode(input, output)) {
            HRSimulator shared = new HRSimulator(m);
            return CliFiles.forEachInto(input, output, ".gpx", err, "gpx2web hr simulate", (file, target) -> {
                GPX gpx = TrackFiles.read(file);
                if (gpx.getPaths().isEmpty()) {
                    throw new IOException("no track");
                }
                for (GPXPath path : gpx.getPaths()) {
                    shared.simulateHeartRate(path, startHrBpm != null ? startHrBpm : HRSimulator.startHr(path));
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
        HRSimulator simulator = new HRSimulator(m);
        for (GPXPath path : gpx.getPaths()) {
            try {
                double start = startHrBpm != null ? startHrBpm : HRSimulator.startHr(path);
                simulator.simulateHeartRate(path, start);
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
