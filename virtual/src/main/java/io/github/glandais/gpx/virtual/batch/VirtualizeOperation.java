package io.github.glandais.gpx.virtual.batch;

import io.github.glandais.gpx.batch.BatchOperation;
import io.github.glandais.gpx.batch.BatchOperations;
import io.github.glandais.gpx.batch.BatchOutputs;
import io.github.glandais.gpx.batch.OutputFormat;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.CourseFactory;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.Objects;

/**
 * The batch operation that rides every file: read it, {@link GPXEnhancer#virtualize(GPX, Instant,
 * CourseFactory, boolean) virtualize} each of its paths (by the enhancer's {@link
 * io.github.glandais.gpx.virtual.PathStart} rule: by default each when the previous one ended), and
 * write the ride in each of the chosen formats — by default {@code <name>.gpx} (every
 * path) and {@code <name>.fit}, a FIT activity ({@code <name>-1.fit}, {@code <name>-2.fit}, … for
 * several paths; at most the enhancer's {@link io.github.glandais.gpx.data.OutputLimits} paths per
 * file). A file without any point fails. A start whose rides a FIT file or a GPX document could not
 * hold is refused by the constructor, before any file. All the outputs of a file are committed
 * together, or none. The points reported are those of the rides (one
 * per second).
 *
 * <pre>{@code
 * GPXEnhancer enhancer = new GPXEnhancer(
 *         new GPXElevationFixer(MapterhornConfig.defaults())::fixElevation,
 *         HRSimulator.withDefaultModel()::simulateHeartRate);
 * BatchSummary s = new BatchRunner().run(List.of(Path.of("routes")), Path.of("rides"),
 *         new VirtualizeOperation(enhancer, Instant.parse("2025-07-14T08:00:00Z")));
 * }</pre>
 *
 * <p>Thread-safe when the enhancer is (the shipped steps are): one operation serves every worker.
 */
public final class VirtualizeOperation implements BatchOperation {

    private final GPXEnhancer enhancer;
    private final Instant start;
    private final CourseFactory courseFactory;
    private final boolean simplify;
    private final List<OutputFormat> formats;
    private final BatchOperations.Reader reader;

    /**
     * The specification's default course ({@link Course#getDefault}), no simplification, GPX and FIT
     * activity outputs, strict reading.
     *
     * @param enhancer the pipeline
     * @param start the start of every file's first path (the results are reproducible for a given
     *     start)
     */
    public VirtualizeOperation(GPXEnhancer enhancer, Instant start) {
        this(
                enhancer,
                start,
                Course::getDefault,
                false,
                List.of(OutputFormat.GPX, OutputFormat.FIT_ACTIVITY),
                BatchOperations.STRICT);
    }

    /**
     * @param enhancer the pipeline
     * @param start the start of every file's first path
     * @param courseFactory the rider, bike and providers of each path
     * @param simplify whether to run the pipeline's optional Douglas-Peucker step
     * @param formats the outputs to write, at least one, no duplicate
     * @param reader how to read the inputs
     * @throws IllegalArgumentException when {@code formats} is empty or has a duplicate
     */
    public VirtualizeOperation(
            GPXEnhancer enhancer,
            Instant start,
            CourseFactory courseFactory,
            boolean simplify,
            List<OutputFormat> formats,
            BatchOperations.Reader reader) {
        this.enhancer = Objects.requireNonNull(enhancer, "enhancer");
        this.start = Objects.requireNonNull(start, "start");
        this.courseFactory = Objects.requireNonNull(courseFactory, "courseFactory");
        this.simplify = simplify;
        this.formats = List.copyOf(formats);
        this.reader = Objects.requireNonNull(reader, "reader");
        if (this.formats.isEmpty()) {
            throw new IllegalArgumentException("at least one output format is needed");
        }
        if (this.formats.stream().distinct().count() != this.formats.size()) {
            throw new IllegalArgumentException("duplicate output format in " + this.formats);
        }
        if (this.formats.contains(OutputFormat.FIT_ACTIVITY) && this.formats.contains(OutputFormat.FIT_COURSE)) {
            throw new IllegalArgumentException("FIT_ACTIVITY and FIT_COURSE would both write <name>.fit");
        }
        // before any file: a start whose rides a FIT file (or a GPX document) could not hold
        int paths = enhancer.getOutputLimits().maxPathsPerDocument();
        enhancer.checkTimeRange(start, paths, GPXFileWriter.MIN_TIME, GPXFileWriter.MAX_TIME, "a GPX document");
        if (writesFit()) {
            enhancer.checkTimeRange(start, paths, FitFileWriter.MIN_TIME, FitFileWriter.MAX_TIME, "a FIT file");
        }
    }

    private boolean writesFit() {
        return formats.contains(OutputFormat.FIT_ACTIVITY) || formats.contains(OutputFormat.FIT_COURSE);
    }

    /** @return the output formats, in writing order */
    public List<OutputFormat> getFormats() {
        return formats;
    }

    @Override
    public long process(Path input, BatchOutputs outputs) throws IOException {
        GPX gpx = reader.read(input);
        if (writesFit()) {
            enhancer.checkTimeRange(
                    start, gpx.getPaths().size(), FitFileWriter.MIN_TIME, FitFileWriter.MAX_TIME, "a FIT file");
        }
        List<Course> courses = enhancer.virtualize(gpx, start, courseFactory, simplify);
        if (courses.isEmpty()) {
            throw new IllegalArgumentException("no point to ride: the file has no non-empty track or route");
        }
        for (OutputFormat format : formats) {
            format.write(gpx, outputs, enhancer.getOutputLimits());
        }
        return gpx.getPointCount();
    }
}
