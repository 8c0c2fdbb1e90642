package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.batch.BatchOperations;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitDocument;
import io.github.glandais.gpx.io.fit.FitEditResult;
import io.github.glandais.gpx.io.fit.FitEdits;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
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

/**
 * {@code fix-elevation IN OUT [--tiles URL] [--cache DIR] [--offline] [--no-smooth] [--densify M]}:
 * every point's elevation from Mapterhorn terrain tiles, smoothed over 150 m.
 */
@Command(
        name = "fix-elevation",
        mixinStandardHelpOptions = true,
        description = {
            "Replaces the elevation of every point (and waypoint) of a GPX, TCX or FIT file by the terrain elevation"
                    + " from Mapterhorn tiles (zoom 12, bilinear), smooths it over 150 m, and writes a GPX file.",
            "A FIT input may be written as .fit: an edit of its messages (record altitudes, the ascent, descent"
                    + " and altitude range of its laps and sessions), everything else kept.",
            "With a folder IN (or an existing folder OUT), every .gpx/.fit file under IN is fixed into"
                    + " OUT/<name>.gpx, sub-folders kept, with a progress bar on stderr; the tiles are shared.",
            "Elevation data (c) Mapterhorn and its upstream sources, mostly CC BY 4.0: credit them when you publish."
        })
final class FixElevationCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Mixin
    private SpikeOptions spikes;

    @Mixin
    private GpxInOut files;

    @Mixin
    private MapterhornOptions tiles;

    @Mixin
    private TileBudgetOptions tileBudget;

    @Option(names = "--no-smooth", description = "keep the raw terrain elevations (no 150 m smoothing)")
    private boolean noSmooth;

    @Option(
            names = "--densify",
            paramLabel = "M",
            description = "first add points so that none is more than M metres from the previous one"
                    + " (default: 0, the points are kept as they are)")
    @OptionRange(min = 0, max = 1_000, unit = "m")
    private double densifyM;

    @Override
    public Integer call() {
        Path input = files.input;
        Path output = files.output;
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        String cmd = "gpx2web fix-elevation: ";
        boolean folders = Files.isDirectory(input) || Files.isDirectory(output);
        String outName = output.getFileName().toString().toLowerCase(Locale.ROOT);
        boolean fitToFit = !folders && outName.endsWith(".fit") && isFit(input);
        if (!folders && !outName.endsWith(".gpx") && !fitToFit) {
            err.println(cmd + output + ": the output must be a .gpx file (or a .fit file for a FIT input)");
            return 2;
        }
        if (fitToFit && densifyM > 0) {
            err.println(cmd + "--densify adds points, a FIT -> FIT edit keeps the device's records: write a .gpx");
            return 2;
        }
        MapterhornConfig config;
        ElevationFixOptions options;
        try {
            config = tiles.config();
            options = tileBudget.apply(
                    ElevationFixOptions.defaults().withSmooth(!noSmooth).withDensifyMaxStepM(densifyM));
        } catch (IllegalArgumentException e) {
            err.println(cmd + e.getMessage());
            return 2;
        }
        if (folders) {
            GPXElevationFixer shared = new GPXElevationFixer(config, options);
            return CliFiles.convert(
                    List.of(input),
                    output,
                    BatchOperations.fixElevation(spikes.reader(err, "gpx2web fix-elevation"), shared),
                    err,
                    "gpx2web fix-elevation");
        }
        if (fitToFit) {
            return fixFit(input, output, new GPXElevationFixer(config, options), out, err);
        }
        GPX gpx;
        try {
            gpx = spikes.read(input, err, "gpx2web fix-elevation");
        } catch (IOException | RuntimeException e) {
            err.println(cmd + Cli.failure(input, e));
            return 1;
        }
        if (gpx.getPointCount() == 0 && gpx.getWaypoints().isEmpty()) {
            err.println(cmd + input + ": " + (isFit(input) ? "no record with a position" : "no point")
                    + ": GPX needs positions, nothing written");
            return 1;
        }
        GPXElevationFixer fixer = new GPXElevationFixer(config, options);
        try {
            fixer.fixElevation(gpx);
        } catch (UncheckedIOException | IllegalArgumentException e) {
            err.println(cmd + input + ": " + e.getMessage());
            return 1;
        }
        try {
            CliFiles.removeStaleTemporaries(output);
            new GPXFileWriter().write(gpx, output);
        } catch (IOException | RuntimeException e) {
            err.println(cmd + Cli.failure(output, e));
            return 1;
        }
        out.println(summary(gpx, fixer));
        out.flush();
        return 0;
    }

    /**
     * FIT -> FIT: the altitudes of the source's records (and the altitude totals of their laps and
     * sessions) replaced, everything else kept; each change on stderr.
     */
    private int fixFit(Path input, Path output, GPXElevationFixer fixer, PrintWriter out, PrintWriter err) {
        String cmd = "gpx2web fix-elevation: ";
        try {
            FitReadResult r = new FitFileReader().keepingDocument().readDetailed(input);
            for (String w : r.warnings()) {
                if (w.contains(" read as missing ")) {
                    err.println(cmd + input + ": " + w);
                }
            }
            GPX view = r.gpx();
            FitDocument document = r.document().orElseThrow();
            if (view.getPointCount() == 0) {
                err.println(cmd + input + ": "
                        + FitEditNotes.positionless(r.recordCount())
                                .replace("GPX needs positions", "nothing to fix, nothing written"));
                return 1;
            }
            if (!spikes.keepSpikes) {
                FitEditResult dropped = FitEdits.dropSpikes(document, view, new GpsSpikeFilter());
                dropped.changes().forEach(c -> err.println(cmd + input + ": " + c));
                document = dropped.document();
            }
            fixer.fixElevation(view);
            FitEditResult fixed = FitEdits.replaceAltitudes(document, view);
            fixed.changes().forEach(c -> err.println(cmd + input + ": " + c));
            err.flush();
            fixed.document().write(output);
            out.println(summary(view, fixer));
            out.flush();
            return 0;
        } catch (IOException | RuntimeException e) {
            err.println(cmd + Cli.failure(input, e));
            return 1;
        }
    }

    private static boolean isFit(Path file) {
        try {
            return Files.isRegularFile(file) && TrackFiles.isFit(file);
        } catch (IOException e) {
            return false; // reading it fails later, with its own message
        }
    }

    private String summary(GPX gpx, GPXElevationFixer fixer) {
        long points = 0;
        double min = Double.NaN;
        double max = Double.NaN;
        double ascent = 0;
        for (GPXPath p : gpx.getPaths()) {
            points += p.size();
            for (int i = 0; i < p.size(); i++) {
                double e = p.get(PropertyKeys.ele, i);
                min = Double.isNaN(min) ? e : Math.min(min, e);
                max = Double.isNaN(max) ? e : Math.max(max, e);
            }
            if (p.size() > 1) {
                ascent += SmoothService.sumOfDeltas(p.values(PropertyKeys.ele)).ascentM();
            }
        }
        String range = Double.isNaN(min)
                ? "no point"
                : String.format(Locale.ROOT, "elevation %.1f .. %.1f m, ascent %.0f m", min, max, ascent);
        return String.format(
                Locale.ROOT,
                "%s: %d path%s, %d points, %s, %d tile%s downloaded -> %s",
                files.input,
                gpx.getPaths().size(),
                gpx.getPaths().size() == 1 ? "" : "s",
                points,
                range,
                fixer.getTileSource().getFetchCount(),
                fixer.getTileSource().getFetchCount() == 1 ? "" : "s",
                files.output);
    }
}
