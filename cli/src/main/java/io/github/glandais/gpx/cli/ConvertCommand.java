package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitDocument;
import io.github.glandais.gpx.io.fit.FitEditResult;
import io.github.glandais.gpx.io.fit.FitEdits;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitFileType;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.io.fit.FitWriteOptions;
import io.github.glandais.gpx.io.fit.FitWriteResult;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.io.write.PathCsvWriter;
import io.github.glandais.gpx.io.write.PathJsonWriter;
import io.github.glandais.gpx.util.AtomicFiles;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code convert IN OUT}: GPX/FIT in; GPX, FIT (course or activity), JSON or CSV out. */
@Command(
        name = "convert",
        mixinStandardHelpOptions = true,
        description = {
            "Converts a GPX, TCX or FIT file. The output format follows OUT's extension: .gpx, .fit, .json or .csv.",
            "A FIT file holds one path: a GPX document with several paths gives OUT, OUT-2.fit, OUT-3.fit, ..."
                    + " (at most --max-paths files; the outputs of a file are written together or not at all).",
            "FIT -> FIT is an edit: OUT holds the source's messages (every lap and session, multisport"
                    + " included), changed only by --drop-spikes (each change listed on stderr); with"
                    + " --fit-type course a course is built from the positions instead.",
            "A FIT ride without positions converts to FIT, JSON and CSV, not to GPX.",
            "With a folder as IN, every .gpx/.fit file under it is converted into the folder OUT, in the format"
                    + " given by --to (two inputs of one name, ride.gpx and ride.fit: the later one gives ride-fit)."
        })
final class ConvertCommand implements Callable<Integer> {

    enum Format {
        gpx,
        fit,
        json,
        csv
    }

    enum FitType {
        auto,
        course,
        activity
    }

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "IN", description = "a GPX, TCX or FIT file, or a folder")
    private Path input;

    @Parameters(index = "1", paramLabel = "OUT", description = "the file (or folder) to write")
    private Path output;

    @Option(
            names = "--to",
            paramLabel = "FORMAT",
            description = "output format when IN is a folder: ${COMPLETION-CANDIDATES}")
    private Format to;

    @Option(
            names = "--fit-type",
            paramLabel = "TYPE",
            description =
                    "FIT file type: ${COMPLETION-CANDIDATES} (default: ${DEFAULT-VALUE}: activity when the path is"
                            + " timed, course otherwise; a route whose times say it is untimed, all one instant or"
                            + " stepping back, is a course at --course-speed, and so is a track at one instant or"
                            + " one whose times, made ascending, span more than FIT's 49.7 days)")
    private FitType fitType = FitType.auto;

    @Option(
            names = "--drop-spikes",
            description = "drop GPS spikes and positions at (0, 0), clear timestamps jumping years and power values"
                    + " no rider produces (over 2500 W, or 1000 W below 20 rpm); by default the data is converted"
                    + " as recorded, what was found is said on stderr, and FIT summaries leave power spikes out")
    private boolean dropSpikes;

    @Mixin
    private StravaPowerOption power;

    @Mixin
    private FitOutputOptions fitOptions;

    @Option(
            names = "--derived-speed",
            description = "GPX: also write the speed computed from the times on every timed point whose source"
                    + " had none (by default the output keeps only the values the source had)")
    private boolean derivedSpeed;

    @Option(
            names = "--csv-separator",
            paramLabel = "CHAR",
            description = "CSV separator: ',' or ';' (default: ${DEFAULT-VALUE})")
    private char csvSeparator = ',';

    @Option(
            names = "--max-paths",
            paramLabel = "N",
            description = "FIT: the most files one input may give (one per track or route with points); an input with"
                    + " more fails before anything is written (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 1, max = 10_000)
    private int maxPaths = OutputLimits.DEFAULT_MAX_PATHS_PER_DOCUMENT;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (csvSeparator != ',' && csvSeparator != ';') {
            err.println("gpx2web convert: --csv-separator must be ',' or ';', got '" + csvSeparator + "'");
            return 2;
        }
        try {
            fitOptions.options(null);
        } catch (IllegalArgumentException e) {
            err.println("gpx2web convert: " + e.getMessage());
            return 2;
        }
        boolean folder = Files.isDirectory(input);
        if (folder) {
            if (to == null) {
                err.println("gpx2web convert: " + input + " is a folder: give the output format with --to");
                return 2;
            }
        } else if (formatOf(output) == null) {
            err.println("gpx2web convert: " + output + ": unknown output extension (use .gpx, .fit, .json or .csv)");
            return 2;
        }
        // folders recursively, a progress bar on stderr for several files, errors per file
        // output names unique in a folder run (ride.gpx and ride.fit: ride and ride-fit)
        int code = CliFiles.forEachInput(List.of(input), folder ? output : null, err, "gpx2web convert", in -> {
            Path file = in.file();
            Path target = folder ? output.resolve(in.outputBase() + "." + to.name()) : output;
            GPX gpx;
            if (TrackFiles.isFit(file) && Files.isRegularFile(file)) {
                // the messages are kept for FIT -> FIT (an edit of them), or for a ride without
                // positions to JSON/CSV (written from its records): read again only then
                boolean edit = formatOf(target) == Format.fit && fitType != FitType.course;
                FitReadResult r =
                        (edit ? new FitFileReader().keepingDocument() : new FitFileReader()).readDetailed(file);
                String named = TrackFiles.extensionWarning(file, TrackFiles.Format.FIT);
                if (named != null) {
                    err.println("gpx2web convert: " + file + ": " + named);
                }
                for (String w : r.warnings()) {
                    if (w.contains(" read as missing ")) {
                        err.println("gpx2web convert: " + file + ": " + w);
                    }
                }
                gpx = r.gpx();
                if (edit) {
                    // FIT -> FIT is an edit of the source's messages, not a rebuild from the GPX view
                    return editFit(file, target, r.document().orElseThrow(), gpx, out, err);
                }
                if (r.skippedRecords() > 0 && gpx.getPointCount() > 0) {
                    // nothing lost silently: the points of GPX, JSON and CSV are the records with a position
                    err.println("gpx2web convert: " + file + ": " + FitEditNotes.count(r.skippedRecords()) + " of "
                            + FitEditNotes.count(r.recordCount())
                            + " records without a position not written (a point needs one; FIT -> FIT keeps them)");
                }
                if (gpx.getPointCount() == 0 && gpx.getWaypoints().isEmpty()) {
                    if (formatOf(target) == Format.gpx) {
                        throw new IllegalArgumentException(FitEditNotes.positionless(r.recordCount()));
                    }
                    // JSON and CSV need no position: every record, with the device's distance
                    gpx = new FitFileReader()
                            .keepingDocument()
                            .readDetailed(file)
                            .document()
                            .orElseThrow()
                            .recordsView();
                    if (gpx.getPointCount() > 0) {
                        err.println("gpx2web convert: " + file + ": " + FitEditNotes.count(gpx.getPointCount())
                                + " records without a position written with the device's distance");
                    }
                }
            } else {
                gpx = SpikeOptions.readWarningElevations(file, err, "gpx2web convert");
            }
            if (gpx.getPointCount() == 0 && gpx.getWaypoints().isEmpty()) {
                throw new IllegalArgumentException("no point and no waypoint: nothing to write");
            }
            if (dropSpikes) {
                SpikeOptions.drop(gpx, file, err, "gpx2web convert");
            } else {
                SpikeOptions.warnKept(gpx, file, err, "gpx2web convert");
            }
            if (formatOf(target) == Format.fit) {
                // a FIT file holds one path: an empty one has nothing to write, said and skipped
                for (int i = 0; i < gpx.getPaths().size(); i++) {
                    GPXPath path = gpx.getPaths().get(i);
                    if (path.isEmpty()) {
                        err.println("gpx2web convert: " + file + ": " + GpsSpikeFilter.label(i, path.getName())
                                + "no point, skipped (not written as FIT)");
                    }
                }
            }
            List<Path> written = write(gpx, file, target, err);
            out.printf(
                    Locale.ROOT,
                    "%s -> %s%n",
                    file,
                    String.join(", ", written.stream().map(Path::toString).toList()));
            return gpx.getPointCount();
        });
        out.flush();
        return code;
    }

    /**
     * FIT -> FIT: the source's messages written back with the SDK's encoder, edited only by what was
     * asked ({@code --drop-spikes}), every change listed on stderr.
     */
    private int editFit(Path file, Path target, FitDocument document, GPX view, PrintWriter out, PrintWriter err)
            throws IOException {
        FitDocument result = document;
        if (dropSpikes) {
            FitEditResult edit = FitEdits.dropSpikes(document, view, new GpsSpikeFilter());
            for (String change : edit.changes()) {
                err.println("gpx2web convert: " + file + ": " + change);
            }
            result = edit.document();
        } else {
            SpikeOptions.warnKept(view, file, err, "gpx2web convert");
        }
        for (String ignored : fitOptions.givenOptions()) {
            err.println("gpx2web convert: " + file + ": " + ignored
                    + " ignored: a FIT source keeps its own messages (FIT -> FIT is an edit)");
        }
        err.flush();
        Path parent = target.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        CliFiles.removeStaleTemporaries(target);
        result.write(target);
        out.printf(Locale.ROOT, "%s -> %s%n", file, target);
        return result.count(com.garmin.fit.MesgNum.RECORD);
    }

    /**
     * Writes every output of one input to temporary files, then moves them into place together (a
     * failure leaves none of them).
     */
    private List<Path> write(GPX gpx, Path file, Path target, PrintWriter err) throws IOException {
        Path parent = target.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        CliFiles.removeStaleTemporaries(target);
        List<Path> written;
        try (AtomicFiles.Group outputs = AtomicFiles.group()) {
            written = write(gpx, file, target, outputs, err);
            outputs.commit();
        }
        return written;
    }

    /** @return the files written */
    private List<Path> write(GPX gpx, Path file, Path target, AtomicFiles.Group outputs, PrintWriter err)
            throws IOException {
        Format format = formatOf(target);
        switch (format) {
            case gpx -> {
                GPXFileWriter writer = new GPXFileWriter(power.powerEncoding()).withDerivedValues(derivedSpeed);
                outputs.add(target, o -> writer.write(gpx, o));
                return List.of(target);
            }
            case json -> {
                outputs.add(target, o -> new PathJsonWriter().write(gpx, o));
                return List.of(target);
            }
            case csv -> {
                outputs.add(target, o -> new PathCsvWriter(csvSeparator).write(gpx, o));
                return List.of(target);
            }
            case fit -> {
                List<GPXPath> paths = nonEmptyPaths(gpx);
                if (paths.isEmpty()) {
                    throw new IllegalArgumentException("no track or route with points to write as FIT");
                }
                // before any work: one file per non-empty path, at most --max-paths
                OutputLimits.defaults()
                        .withMaxPathsPerDocument(maxPaths)
                        .checkPaths("FIT conversion", gpx.getName(), paths.size());
                FitFileWriter writer = new FitFileWriter();
                FitWriteOptions options = fitOptions
                        .options(null)
                        .withWaypoints(gpx.getWaypoints())
                        .withCourseName(TrackFiles.baseName(file)); // an unnamed course takes the file's name
                // every path on its own: one that FIT cannot hold is said and the others are written
                List<byte[]> encoded = new ArrayList<>();
                IllegalArgumentException firstFailure = null;
                int all = gpx.getPaths().size();
                for (int i = 0; i < all; i++) {
                    GPXPath path = gpx.getPaths().get(i);
                    if (path.isEmpty()) {
                        continue; // said above
                    }
                    String which = all == 1
                            ? FitFileWriter.describe(path)
                            : "path " + (i + 1) + " (" + FitFileWriter.describe(path) + ")";
                    java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
                    FitWriteResult result;
                    try {
                        result = writer.write(path, bytes, fitTypeFor(path), options);
                    } catch (IllegalArgumentException e) {
                        if (firstFailure == null) {
                            firstFailure = paths.size() == 1
                                    ? e
                                    : new IllegalArgumentException(which + ": " + e.getMessage(), e);
                        }
                        if (paths.size() > 1) {
                            err.println("gpx2web convert: " + file + ": " + which + " not written: " + e.getMessage());
                        }
                        continue;
                    }
                    // nothing moved silently: what the writer changed, one line each
                    for (String w : result.warnings()) {
                        err.println("gpx2web convert: " + file + ": " + which + ": " + w);
                    }
                    encoded.add(bytes.toByteArray());
                }
                if (encoded.isEmpty()) {
                    throw firstFailure;
                }
                List<Path> files = fitFiles(target, encoded.size());
                for (int i = 0; i < encoded.size(); i++) {
                    byte[] bytes = encoded.get(i);
                    outputs.add(files.get(i), o -> o.write(bytes));
                }
                return files;
            }
            default -> throw new IllegalStateException("unknown format " + format);
        }
    }

    /** The paths a FIT conversion writes: the non-empty ones, in order (an empty one is skipped). */
    private static List<GPXPath> nonEmptyPaths(GPX gpx) {
        return gpx.getPaths().stream().filter(p -> !p.isEmpty()).toList();
    }

    /** OUT, then OUT-2.fit, OUT-3.fit… for the further paths written (skipped ones are not counted). */
    private static List<Path> fitFiles(Path target, int count) {
        List<Path> files = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            files.add(i == 0 ? target : target.resolveSibling(TrackFiles.baseName(target) + "-" + (i + 1) + ".fit"));
        }
        return files;
    }

    private FitFileType fitTypeFor(GPXPath path) {
        return switch (fitType) {
            case course -> FitFileType.COURSE;
            case activity -> FitFileType.ACTIVITY;
            case auto -> FitFileWriter.autoType(path);
        };
    }

    private static Format formatOf(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        for (Format f : Format.values()) {
            if (name.endsWith("." + f.name())) {
                return f;
            }
        }
        return null;
    }
}
