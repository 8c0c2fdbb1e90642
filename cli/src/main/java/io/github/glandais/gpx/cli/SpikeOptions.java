package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.batch.BatchOperations;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.TrackReadResult;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import picocli.CommandLine.Option;

/**
 * {@code --keep-spikes}, shared by the commands that analyse or ride a track ({@code @Mixin}): by
 * default the GPS spikes and (0, 0) positions of every path are dropped and its glitched timestamps
 * cleared ({@link GpsSpikeFilter}) and its power spikes cleared ({@link PowerSpikeFilter}), with one
 * warning line per finding on stderr ({@code gpx2web
 * climbs: FILE: path 1 'name': 1 GPS spike (first at point 812, 4953.1 km off the track), dropped}).
 */
final class SpikeOptions {

    private static final GpsSpikeFilter FILTER = new GpsSpikeFilter();
    private static final PowerSpikeFilter POWER = new PowerSpikeFilter();

    @Option(
            names = "--keep-spikes",
            description = "keep GPS spikes, positions at (0, 0), timestamps jumping years and power spikes (by default"
                    + " they are"
                    + " dropped, with a warning on stderr)")
    boolean keepSpikes;

    /**
     * Reads a file and drops its spikes unless kept.
     *
     * @param file a GPX, TCX or FIT file
     * @param err where the warnings go
     * @param command the start of warning lines, e.g. {@code "gpx2web climbs"}
     * @return the document
     * @throws IOException when the file is unreadable or malformed
     */
    GPX read(Path file, PrintWriter err, String command) throws IOException {
        GPX gpx = readWarningElevations(file, err, command);
        if (!keepSpikes) {
            drop(gpx, file, err, command);
        }
        return gpx;
    }

    /**
     * Reads a GPX or TCX (strict) or FIT file like {@link TrackFiles#read(Path)}, the format chosen by
     * content, printing on stderr the readers' warnings that something was not read as such: a file
     * name saying another format, elevations read as missing, TCX trackpoints without a position
     * (the spike findings are printed by {@link #drop}).
     *
     * @param file the file
     * @param err where the warnings go
     * @param command the start of warning lines
     * @return the document
     * @throws IOException when the file is unreadable or malformed
     */
    static GPX readWarningElevations(Path file, PrintWriter err, String command) throws IOException {
        if (!Files.isRegularFile(file)) {
            return TrackFiles.read(file); // its "not a readable file" error
        }
        TrackReadResult r = TrackFiles.readDetailed(file, new GPXFileReader());
        GPX gpx = r.gpx();
        FitReadResult fit = r.fitResult();
        if (fit != null && gpx.getPointCount() == 0 && fit.recordCount() > 0) {
            // an indoor ride: nothing this command can place, never an empty output
            throw new IllegalArgumentException(FitEditNotes.positionless(fit.recordCount())
                    .replace("GPX needs", command.replace("gpx2web ", "") + " needs"));
        }
        for (String w : r.warnings()) {
            if (w.equals(r.extensionWarning())
                    || w.contains(" read as missing ")
                    || w.contains(" without a position (heart rate, cadence or power only)")) {
                err.println(command + ": " + file + ": " + w);
            }
        }
        return gpx;
    }

    /** @param err where the warnings go @param command the start of warning lines @return a batch reader */
    BatchOperations.Reader reader(PrintWriter err, String command) {
        return file -> read(file, err, command);
    }

    /**
     * Drops the spikes of every path and prints what was dropped.
     *
     * @param gpx the document, changed in place
     * @param file its file, for the messages
     * @param err where the warnings go
     * @param command the start of warning lines
     * @return one report per path
     */
    static List<SpikeReport> drop(GPX gpx, Path file, PrintWriter err, String command) {
        List<SpikeReport> reports = new ArrayList<>();
        List<GPXPath> paths = gpx.getPaths();
        for (int k = 0; k < paths.size(); k++) {
            SpikeReport r = FILTER.drop(paths.get(k));
            reports.add(r);
            warn(r, k, file, err, command);
            warn(POWER.drop(paths.get(k)), k, file, err, command);
        }
        err.flush();
        return reports;
    }

    /**
     * Prints what was found in a file without changing it.
     *
     * @param gpx the document (unchanged)
     * @param file its file
     * @param err where the warnings go
     * @param command the start of warning lines
     */
    static void warnKept(GPX gpx, Path file, PrintWriter err, String command) {
        List<GPXPath> paths = gpx.getPaths();
        for (int k = 0; k < paths.size(); k++) {
            warn(FILTER.detect(paths.get(k)), k, file, err, command);
            warn(POWER.detect(paths.get(k)), k, file, err, command);
        }
        err.flush();
    }

    private static void warn(PowerSpikeFilter.Report r, int k, Path file, PrintWriter err, String command) {
        for (String line : r.describe()) {
            err.println(command + ": " + file + ": " + GpsSpikeFilter.label(k, r.pathName()) + line);
        }
    }

    private static void warn(SpikeReport r, int k, Path file, PrintWriter err, String command) {
        for (String line : r.describe()) {
            err.println(command + ": " + file + ": " + GpsSpikeFilter.label(k, r.pathName()) + line);
        }
    }
}
