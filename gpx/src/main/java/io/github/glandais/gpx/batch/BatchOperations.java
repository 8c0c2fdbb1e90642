package io.github.glandais.gpx.batch;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.filter.GPXFilter;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.util.Checks;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Batch operations built from three steps: read a file into a {@link GPX}, transform it in place,
 * write it as one or more outputs. The operation reports the points of the document after the
 * transformation (the points written).
 *
 * <pre>{@code
 * BatchOperation toFit = BatchOperations.convert(OutputFormat.FIT_ACTIVITY);
 * BatchOperation simplify = BatchOperations.simplify(GPXFilter.DEFAULT_TOLERANCE_M);
 * BatchOperation fix = BatchOperations.fixElevation(new GPXElevationFixer(MapterhornConfig.defaults()));
 * BatchOperation custom = BatchOperations.of(BatchOperations.STRICT,
 *         gpx -> gpx.getPaths().forEach(p -> new GPXPerDistance().computeOnePointPerDistance(p, 10)),
 *         OutputFormat.GPX);
 * }</pre>
 *
 * <p>Every operation here is thread-safe (its services are).
 */
public final class BatchOperations {

    /** Reads GPX (strict: a malformed file fails) or FIT, recognised by content ({@link TrackFiles#read}). */
    public static final Reader STRICT = TrackFiles::read;

    /**
     * Reads GPX leniently (unreadable points are skipped, see {@link GPXFileReader#lenient()}) or FIT.
     */
    public static final Reader LENIENT = new Reader() {
        private final GPXFileReader lenient = GPXFileReader.lenient();

        @Override
        public GPX read(Path file) throws IOException {
            return TrackFiles.read(file, lenient);
        }
    };

    private static final Logger LOG = LoggerFactory.getLogger(BatchOperations.class);

    private BatchOperations() {}

    /**
     * Converts every file as read ({@link #STRICT}) to a format.
     *
     * @param format the output format
     * @return the operation
     */
    public static BatchOperation convert(OutputFormat format) {
        return convert(STRICT, format);
    }

    /**
     * Converts every file as read to a format. A FIT input converted to a FIT activity is an edit,
     * not a rebuild: its messages as decoded, written back with the SDK's encoder ({@link
     * io.github.glandais.gpx.io.fit.FitDocument}), one file whatever its sessions (the reader is not
     * used for it).
     *
     * @param reader how to read the inputs ({@link #STRICT} or {@link #LENIENT})
     * @param format the output format
     * @return the operation
     */
    public static BatchOperation convert(Reader reader, OutputFormat format) {
        BatchOperation rebuild = of(reader, Transform.NONE, format);
        if (format != OutputFormat.FIT_ACTIVITY) {
            return rebuild; // a course is made from the path, whatever the source
        }
        // FIT -> FIT is an edit: the source's messages written back (every lap and session, one file
        // even for a multisport ride), never a rebuild from the GPX view
        return (input, outputs) -> {
            if (!TrackFiles.isFit(input)) {
                return rebuild.process(input, outputs);
            }
            FitReadResult r = new FitFileReader().keepingDocument().readDetailed(input);
            byte[] bytes = r.document().orElseThrow().toBytes();
            outputs.write(".fit", out -> out.write(bytes));
            return r.gpx().getPointCount();
        };
    }

    /**
     * Simplifies every path with {@link GPXFilter#filterPointsDouglasPeucker(GPXPath, double)}
     * (location and elevation) after dropping its GPS spikes ({@link #dropSpikes}), written as GPX; the document is {@linkplain GPX#markRewritten()
     * marked as rewritten}.
     *
     * @param toleranceM the tolerance, metres, finite and {@code >= 0}
     * @return the operation
     * @throws IllegalArgumentException when the tolerance is negative, NaN or infinite
     */
    public static BatchOperation simplify(double toleranceM) {
        return simplify(dropSpikes(STRICT), toleranceM);
    }

    /**
     * As {@link #simplify(double)} with another reader ({@link #STRICT} keeps the spikes).
     *
     * @param reader how to read the inputs
     * @param toleranceM the tolerance, metres, finite and {@code >= 0}
     * @return the operation
     * @throws IllegalArgumentException when the tolerance is negative, NaN or infinite
     */
    public static BatchOperation simplify(Reader reader, double toleranceM) {
        Checks.nonNegative("toleranceM", toleranceM);
        return of(
                reader,
                gpx -> {
                    for (GPXPath path : gpx.getPaths()) {
                        GPXFilter.filterPointsDouglasPeucker(path, toleranceM);
                    }
                    gpx.markRewritten();
                },
                OutputFormat.GPX);
    }

    /**
     * Replaces every elevation by the terrain's ({@link GPXElevationFixer#fixElevation(GPX)}) after
     * dropping the GPS spikes ({@link #dropSpikes}), written as GPX. A tile that cannot be had fails the file (its message names the tile and URL).
     *
     * @param fixer the fixer, shared by all the files (and so its tile caches)
     * @return the operation
     */
    public static BatchOperation fixElevation(GPXElevationFixer fixer) {
        return fixElevation(dropSpikes(STRICT), fixer);
    }

    /**
     * As {@link #fixElevation(GPXElevationFixer)} with another reader ({@link #STRICT} keeps the
     * spikes).
     *
     * @param reader how to read the inputs
     * @param fixer the fixer, shared by all the files
     * @return the operation
     */
    public static BatchOperation fixElevation(Reader reader, GPXElevationFixer fixer) {
        Objects.requireNonNull(fixer, "fixer");
        return of(reader, fixer::fixElevation, OutputFormat.GPX);
    }

    /**
     * A reader that drops the GPS spikes and (0, 0) positions of every path and clears its glitched
     * timestamps ({@link GpsSpikeFilter#drop(GPXPath)}, default thresholds) and clears its power spikes
     * ({@link PowerSpikeFilter#drop(GPXPath)}), and says so: one SLF4J
     * WARN line per finding, naming the file and the path. {@link #simplify(double)} and {@link
     * #fixElevation(GPXElevationFixer)} read through it; {@link #convert} keeps the data as read.
     *
     * @param reader the reader to wrap
     * @return the spike-dropping reader
     */
    public static Reader dropSpikes(Reader reader) {
        Objects.requireNonNull(reader, "reader");
        GpsSpikeFilter filter = new GpsSpikeFilter();
        PowerSpikeFilter powerFilter = new PowerSpikeFilter();
        return file -> {
            GPX gpx = reader.read(file);
            List<GPXPath> paths = gpx.getPaths();
            for (int k = 0; k < paths.size(); k++) {
                SpikeReport r = filter.drop(paths.get(k));
                if (!r.isClean() && LOG.isWarnEnabled()) {
                    for (String line : r.describe()) {
                        LOG.warn("{}: {}{}", file, GpsSpikeFilter.label(k, r.pathName()), line);
                    }
                }
                PowerSpikeFilter.Report p = powerFilter.drop(paths.get(k));
                if (!p.isClean() && LOG.isWarnEnabled()) {
                    LOG.warn(
                            "{}: {}{}",
                            file,
                            GpsSpikeFilter.label(k, p.pathName()),
                            p.describe().get(0));
                }
            }
            return gpx;
        };
    }

    /** Reads one input file. Must be thread-safe. */
    @FunctionalInterface
    public interface Reader {
        /**
         * @param file the input
         * @return the document
         * @throws IOException when the file is unreadable or malformed
         */
        GPX read(Path file) throws IOException;
    }

    /** Changes a document in place. Must be thread-safe (it sees a different document each call). */
    @FunctionalInterface
    public interface Transform {
        /** The transformation that leaves the document as read. */
        Transform NONE = gpx -> {};

        /**
         * @param gpx the document, modified in place
         * @throws IOException when the transformation needs data it cannot get
         */
        void apply(GPX gpx) throws IOException;
    }

    /** Writes a document as the outputs of its input. Must be thread-safe. */
    @FunctionalInterface
    public interface Writer {
        /**
         * @param gpx the document
         * @param outputs where to write, named after the input
         * @throws IOException when writing fails
         */
        void write(GPX gpx, BatchOutputs outputs) throws IOException;
    }

    /**
     * @param reader reads each input
     * @param transform changes the document
     * @param writer writes the outputs
     * @return the operation read → transform → write, reporting the document's point count after the
     *     transformation
     */
    public static BatchOperation of(Reader reader, Transform transform, Writer writer) {
        Objects.requireNonNull(reader, "reader");
        Objects.requireNonNull(transform, "transform");
        Objects.requireNonNull(writer, "writer");
        return (input, outputs) -> {
            GPX gpx = reader.read(input);
            transform.apply(gpx);
            writer.write(gpx, outputs);
            return gpx.getPointCount();
        };
    }
}
