package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.batch.BatchOperations;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.filter.GPXFilter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code simplify IN OUT [--tolerance M]}: Douglas-Peucker on location and elevation. */
@Command(
        name = "simplify",
        mixinStandardHelpOptions = true,
        description = "Simplifies every track and route (Douglas-Peucker on location and elevation, elevation"
                + " weighted ×3, each segment kept) and writes a GPX file. Waypoints are copied. With a folder IN"
                + " (or an existing folder OUT), every .gpx/.fit file under IN is simplified into OUT/<name>.gpx,"
                + " sub-folders kept, with a progress bar on stderr.")
final class SimplifyCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Mixin
    private SpikeOptions spikes;

    @Mixin
    private GpxInOut files;

    @Option(names = "--tolerance", paramLabel = "M", description = "tolerance in metres (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 0, max = 1_000, unit = "m")
    private double toleranceM = GPXFilter.DEFAULT_TOLERANCE_M;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (!(toleranceM >= 0) || Double.isInfinite(toleranceM)) {
            err.println("gpx2web simplify: --tolerance must be a finite number of metres >= 0, got " + toleranceM);
            return 2;
        }
        Path input = files.input;
        Path output = files.output;
        if (Files.isDirectory(input) || Files.isDirectory(output)) {
            return CliFiles.convert(
                    List.of(input),
                    output,
                    BatchOperations.simplify(spikes.reader(err, "gpx2web simplify"), toleranceM),
                    err,
                    "gpx2web simplify");
        }
        if (!output.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gpx")) {
            err.println(
                    "gpx2web simplify: " + output + ": the output must be a .gpx file (use convert for other formats)");
            return 2;
        }
        GPX gpx;
        try {
            gpx = spikes.read(input, err, "gpx2web simplify");
        } catch (IOException | RuntimeException e) {
            err.println("gpx2web simplify: " + Cli.failure(input, e));
            return 1;
        }
        long before = 0;
        long after = 0;
        for (GPXPath path : gpx.getPaths()) {
            before += path.size();
            GPXFilter.filterPointsDouglasPeucker(path, toleranceM);
            after += path.size();
        }
        gpx.markRewritten();
        try {
            CliFiles.removeStaleTemporaries(output);
            new GPXFileWriter().write(gpx, output);
        } catch (IOException | RuntimeException e) {
            err.println("gpx2web simplify: " + Cli.failure(output, e));
            return 1;
        }
        out.printf(
                Locale.ROOT,
                "%s: %d -> %d points (tolerance %s m) -> %s%n",
                input,
                before,
                after,
                Double.toString(toleranceM),
                output);
        out.flush();
        return 0;
    }
}
