package io.github.glandais.gpx.batch;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.io.fit.FitFileType;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.fit.FitWriteOptions;
import io.github.glandais.gpx.io.fit.FitWriteResult;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.io.write.PathCsvWriter;
import io.github.glandais.gpx.io.write.PathJsonWriter;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The formats a batch can write, each a {@link BatchOperations.Writer}. GPX, JSON and CSV write the
 * whole document as {@code <name>.gpx}, {@code .json}, {@code .csv}. FIT holds a single path: a
 * document with one non-empty path gives {@code <name>.fit}, with several {@code <name>-1.fit},
 * {@code <name>-2.fit}, … numbered in document order over its non-empty paths, at most {@link
 * OutputLimits#maxPathsPerDocument()} of them (100 by default; past it the document fails before
 * anything is written); a document without any point fails. A path that FIT cannot hold is logged
 * (SLF4J warning) and left out, the document's other paths written and numbered in order; the
 * document fails only when none can be written. What the FIT writer changes ({@link
 * FitWriteResult#warnings()}: moved times, a course timed at the course speed, stops, far waypoints)
 * is logged as a warning per path; an unnamed course takes the input's name.
 */
public enum OutputFormat implements BatchOperations.Writer {
    /** GPX 1.1 with Garmin extensions ({@link GPXFileWriter}, power as PowerInWatts). */
    GPX(".gpx"),
    /** FIT course ({@link FitFileWriter#writeCourse}), to follow on a device. */
    FIT_COURSE(".fit"),
    /** FIT activity ({@link FitFileWriter#writeActivity}), for Garmin Connect or Strava; needs times. */
    FIT_ACTIVITY(".fit"),
    /** JSON export of the paths ({@link PathJsonWriter}). */
    JSON(".json"),
    /** CSV export of the paths ({@link PathCsvWriter}, comma-separated). */
    CSV(".csv");

    private static final Logger LOG = LoggerFactory.getLogger(OutputFormat.class);
    private static final GPXFileWriter GPX_WRITER = new GPXFileWriter();
    private static final FitFileWriter FIT_WRITER = new FitFileWriter();
    private static final PathJsonWriter JSON_WRITER = new PathJsonWriter();
    private static final PathCsvWriter CSV_WRITER = new PathCsvWriter();

    private final String extension;

    OutputFormat(String extension) {
        this.extension = extension;
    }

    /** @return the file extension, with its dot: {@code ".gpx"} */
    public String extension() {
        return extension;
    }

    /**
     * @param name a format name, case-insensitive: {@code gpx}, {@code fit} (= course), {@code
     *     fit-course}, {@code fit-activity}, {@code json}, {@code csv}
     * @return the format
     * @throws IllegalArgumentException for another name
     */
    public static OutputFormat byName(String name) {
        switch (name.toLowerCase(Locale.ROOT).replace('_', '-')) {
            case "gpx":
                return GPX;
            case "fit":
            case "fit-course":
                return FIT_COURSE;
            case "fit-activity":
                return FIT_ACTIVITY;
            case "json":
                return JSON;
            case "csv":
                return CSV;
            default:
                throw new IllegalArgumentException(
                        "unknown output format '" + name + "': gpx, fit, fit-course, fit-activity, json or csv");
        }
    }

    @Override
    public void write(GPX gpx, BatchOutputs outputs) throws IOException {
        write(gpx, outputs, OutputLimits.defaults());
    }

    /**
     * @param gpx the document
     * @param outputs where to write
     * @param limits the most FIT files (one per non-empty path) the document may give
     * @throws IOException when an output cannot be written
     * @throws io.github.glandais.gpx.data.LimitExceededException for FIT, when the document has more
     *     non-empty paths than {@link OutputLimits#maxPathsPerDocument()} (before anything is written)
     */
    public void write(GPX gpx, BatchOutputs outputs, OutputLimits limits) throws IOException {
        if (gpx.getPointCount() == 0 && gpx.getWaypoints().isEmpty()) {
            // never an empty output (a FIT ride without positions has no point to write)
            throw new IllegalArgumentException("nothing to write: no point with a position and no waypoint");
        }
        switch (this) {
            case GPX:
                outputs.write(extension, out -> GPX_WRITER.write(gpx, out));
                break;
            case JSON:
                outputs.write(extension, out -> JSON_WRITER.write(gpx, out));
                break;
            case CSV:
                outputs.write(extension, out -> CSV_WRITER.write(gpx, out));
                break;
            default:
                writeFit(gpx, outputs, this == FIT_COURSE ? FitFileType.COURSE : FitFileType.ACTIVITY, limits);
        }
    }

    private static void writeFit(GPX gpx, BatchOutputs outputs, FitFileType type, OutputLimits limits)
            throws IOException {
        List<GPXPath> paths = new ArrayList<>();
        for (GPXPath p : gpx.getPaths()) {
            if (!p.isEmpty()) {
                paths.add(p);
            }
        }
        if (paths.isEmpty()) {
            throw new IllegalArgumentException("no point to write as FIT (a FIT file holds one non-empty path)");
        }
        limits.checkPaths("FIT conversion", outputs.baseName(), paths.size());
        // an unnamed course takes the input's name; what the writer changes is logged (nothing moved silently)
        FitWriteOptions options = FitWriteOptions.defaults().withCourseName(outputs.baseName());
        List<byte[]> encoded = new ArrayList<>();
        IllegalArgumentException firstFailure = null;
        for (int i = 0; i < paths.size(); i++) {
            GPXPath path = paths.get(i);
            String which = paths.size() == 1
                    ? FitFileWriter.describe(path)
                    : "path " + (i + 1) + " (" + FitFileWriter.describe(path) + ")";
            // encode first, so that a path FIT cannot hold fails before any output is opened
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            FitWriteResult result;
            try {
                result = FIT_WRITER.write(path, bytes, type, options);
            } catch (IllegalArgumentException e) {
                // one bad path never stops the document's good ones
                LOG.warn("{}: {} not written: {}", outputs.baseName(), which, e.getMessage());
                outputs.warn(which + " not written: " + e.getMessage());
                if (firstFailure == null) {
                    firstFailure =
                            paths.size() == 1 ? e : new IllegalArgumentException(which + ": " + e.getMessage(), e);
                }
                continue;
            }
            for (String w : result.warnings()) {
                LOG.warn("{}: {}: {}", outputs.baseName(), which, w);
                outputs.warn(which + ": " + w);
            }
            encoded.add(bytes.toByteArray());
        }
        if (encoded.isEmpty()) {
            throw firstFailure;
        }
        for (int i = 0; i < encoded.size(); i++) {
            byte[] bytes = encoded.get(i);
            String suffix = encoded.size() == 1 ? ".fit" : "-" + (i + 1) + ".fit";
            outputs.write(suffix, out -> out.write(bytes));
        }
    }
}
