package io.github.glandais.gpx.spark;

import io.github.glandais.gpx.batch.BatchFailure;
import io.github.glandais.gpx.climb.Climb;
import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.climb.ClimbPart;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.ElevationGain;
import io.github.glandais.gpx.elevation.GainPreset;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import java.io.IOException;
import java.io.Serializable;
import java.sql.Timestamp;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FileSystem;
import org.apache.hadoop.fs.Path;
import org.apache.spark.api.java.JavaRDD;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.sql.Dataset;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.RowFactory;
import org.apache.spark.sql.SaveMode;
import org.apache.spark.sql.SparkSession;
import org.apache.spark.sql.types.DataTypes;
import org.apache.spark.sql.types.StructType;
import org.apache.spark.storage.StorageLevel;
import org.apache.spark.util.SerializableConfiguration;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * GPX and FIT files as Spark tables, one task per file:
 *
 * <ul>
 *   <li>{@link #points}: one row per point ({@link #POINTS_SCHEMA}), the values as read (a missing
 *       value is {@code null});
 *   <li>{@link #paths}: one row per path with what {@code gpx2web info --json} says of it ({@link
 *       #PATHS_SCHEMA}, same rounding);
 *   <li>{@link #climbs}: one row per climb with what {@code gpx2web climbs --json} says ({@link
 *       #CLIMBS_SCHEMA}: 10 m resampling, 150 m smoothing or {@code --fix-elevation}, the parts as
 *       an array of structs).
 * </ul>
 *
 * <pre>{@code
 * Dataset<Row> points = RideTables.points(spark, "s3a://bucket/rides");
 * points.groupBy("file").agg(avg("heart_rate")).show();
 * }</pre>
 *
 * <p>A file that cannot be read has no row (it is logged); {@link #write} records it in the
 * failures table of the run.
 */
public final class RideTables {

    /** The points table. */
    public static final StructType POINTS_SCHEMA = new StructType()
            .add("file", DataTypes.StringType, false)
            .add("path_index", DataTypes.IntegerType, false)
            .add("path_name", DataTypes.StringType, true)
            .add("path_type", DataTypes.StringType, false)
            .add("segment", DataTypes.IntegerType, false)
            .add("point_index", DataTypes.IntegerType, false)
            .add("time", DataTypes.TimestampType, true)
            .add("lat", DataTypes.DoubleType, false)
            .add("lon", DataTypes.DoubleType, false)
            .add("ele", DataTypes.DoubleType, true)
            .add("dist", DataTypes.DoubleType, true)
            .add("speed", DataTypes.DoubleType, true)
            .add("heart_rate", DataTypes.DoubleType, true)
            .add("cadence", DataTypes.DoubleType, true)
            .add("power", DataTypes.DoubleType, true)
            .add("temperature", DataTypes.DoubleType, true);

    /** The paths table. */
    public static final StructType PATHS_SCHEMA = new StructType()
            .add("file", DataTypes.StringType, false)
            .add("file_name", DataTypes.StringType, true)
            .add("waypoints", DataTypes.IntegerType, false)
            .add("path_index", DataTypes.IntegerType, false)
            .add("name", DataTypes.StringType, true)
            .add("type", DataTypes.StringType, false)
            .add("points", DataTypes.IntegerType, false)
            .add("segments", DataTypes.IntegerType, false)
            .add("distance_m", DataTypes.DoubleType, true)
            .add("ascent_m", DataTypes.DoubleType, true)
            .add("descent_m", DataTypes.DoubleType, true)
            .add("ascent_hysteresis_m", DataTypes.DoubleType, true)
            .add("descent_hysteresis_m", DataTypes.DoubleType, true)
            .add("min_ele_m", DataTypes.DoubleType, true)
            .add("max_ele_m", DataTypes.DoubleType, true)
            .add("start", DataTypes.TimestampType, true)
            .add("end", DataTypes.TimestampType, true)
            .add("duration_s", DataTypes.DoubleType, true)
            .add("has_hr", DataTypes.BooleanType, false)
            .add("has_cadence", DataTypes.BooleanType, false)
            .add("has_power", DataTypes.BooleanType, false)
            .add("has_temperature", DataTypes.BooleanType, false)
            .add("has_time", DataTypes.BooleanType, false)
            .add("has_ele", DataTypes.BooleanType, false);

    /** A part of a climb. */
    public static final StructType CLIMB_PART_SCHEMA = new StructType()
            .add("start_dist_m", DataTypes.DoubleType, false)
            .add("start_ele_m", DataTypes.DoubleType, false)
            .add("end_dist_m", DataTypes.DoubleType, false)
            .add("end_ele_m", DataTypes.DoubleType, false)
            .add("length_m", DataTypes.DoubleType, false)
            .add("gain_m", DataTypes.DoubleType, false)
            .add("grade_pct", DataTypes.DoubleType, false);

    /** The climbs table. */
    public static final StructType CLIMBS_SCHEMA = new StructType()
            .add("file", DataTypes.StringType, false)
            .add("path_index", DataTypes.IntegerType, false)
            .add("path_name", DataTypes.StringType, true)
            .add("path_type", DataTypes.StringType, false)
            .add("climb_index", DataTypes.IntegerType, false)
            .add("start_dist_m", DataTypes.DoubleType, false)
            .add("start_ele_m", DataTypes.DoubleType, false)
            .add("end_dist_m", DataTypes.DoubleType, false)
            .add("end_ele_m", DataTypes.DoubleType, false)
            .add("length_m", DataTypes.DoubleType, false)
            .add("net_gain_m", DataTypes.DoubleType, false)
            .add("positive_gain_m", DataTypes.DoubleType, false)
            .add("negative_gain_m", DataTypes.DoubleType, false)
            .add("grade_pct", DataTypes.DoubleType, false)
            .add("climbing_grade_pct", DataTypes.DoubleType, false)
            .add("category", DataTypes.StringType, false)
            .add("category_label", DataTypes.StringType, false)
            .add("fiets_index", DataTypes.DoubleType, false)
            .add("parts", DataTypes.createArrayType(CLIMB_PART_SCHEMA, false), false);

    private static final Logger LOG = LoggerFactory.getLogger(RideTables.class);

    private RideTables() {}

    /**
     * @param spark the session
     * @param inputs files and folders (folders listed recursively for .gpx and .fit)
     * @return one row per point
     * @throws IOException when a folder cannot be listed
     */
    public static Dataset<Row> points(SparkSession spark, String... inputs) throws IOException {
        return table(spark, options(Operation.POINTS, inputs));
    }

    /**
     * @param spark the session
     * @param inputs files and folders
     * @return one row per path
     * @throws IOException when a folder cannot be listed
     */
    public static Dataset<Row> paths(SparkSession spark, String... inputs) throws IOException {
        return table(spark, options(Operation.PATHS, inputs));
    }

    /**
     * @param spark the session
     * @param inputs files and folders
     * @return one row per climb (the files' own elevations, smoothed over 150 m)
     * @throws IOException when a folder cannot be listed
     */
    public static Dataset<Row> climbs(SparkSession spark, String... inputs) throws IOException {
        return table(spark, options(Operation.CLIMBS, inputs));
    }

    /**
     * @param spark the session
     * @param options {@link Operation#POINTS}, {@link Operation#PATHS} or {@link Operation#CLIMBS}
     *     (with {@code --fix-elevation} and the tile options), and the inputs
     * @return the table
     * @throws IOException when a folder cannot be listed
     */
    public static Dataset<Row> table(SparkSession spark, JobOptions options) throws IOException {
        JavaRDD<FileRows> files = compute(spark, options);
        return spark.createDataFrame(files.flatMap(f -> f.rows().iterator()), schema(options.operation()));
    }

    /**
     * Writes a table as Parquet to {@code options.output()} (replaced), and the run's failures
     * ({@code _gpx2web/failures/}) and summary ({@code _gpx2web/summary.json}) under it.
     *
     * @param spark the session
     * @param options the table operation, inputs and output
     * @return the report of the run (one result per input file; the points are the rows written)
     * @throws IOException when a folder cannot be listed or the reports cannot be written
     */
    public static SparkBatch.Report write(SparkSession spark, JobOptions options) throws IOException {
        long t0 = System.nanoTime();
        JavaRDD<FileRows> files = compute(spark, options).persist(StorageLevel.MEMORY_AND_DISK());
        try {
            spark.createDataFrame(files.flatMap(f -> f.rows().iterator()), schema(options.operation()))
                    .write()
                    .mode(SaveMode.Overwrite)
                    .parquet(options.output());
            List<FileResult> results = files.map(FileRows::result).collect();
            Duration wall = Duration.ofNanos(System.nanoTime() - t0);
            int ok = 0;
            long rows = 0;
            List<Row> failures = new ArrayList<>();
            for (FileResult r : results) {
                if (r.ok()) {
                    ok++;
                    rows += r.points();
                } else {
                    LOG.warn("{}: {} ({})", r.file(), r.error(), r.stage());
                    failures.add(RowFactory.create(r.file(), r.stage(), r.errorType(), r.error()));
                }
            }
            Path out = new Path(options.output());
            FileSystem fs = HadoopInputs.fileSystem(out, spark.sparkContext().hadoopConfiguration());
            Path reports = new Path(fs.makeQualified(out), SparkBatch.REPORT_DIR);
            spark.createDataFrame(failures, SparkBatch.FAILURES_SCHEMA)
                    .coalesce(1)
                    .write()
                    .mode(SaveMode.Overwrite)
                    .parquet(new Path(reports, "failures").toString());
            SparkBatch.writeSummary(fs, new Path(reports, "summary.json"), options, results.size(), ok, rows, wall);
            SparkBatch.Report report =
                    new SparkBatch.Report(results.size(), ok, results.size() - ok, rows, wall, results);
            LOG.info("{} table {}: {} rows; {}", options.operation().command(), options.output(), rows, report);
            return report;
        } finally {
            files.unpersist(false);
        }
    }

    /**
     * @param operation a table operation
     * @return its schema
     */
    public static StructType schema(Operation operation) {
        switch (operation) {
            case POINTS:
                return POINTS_SCHEMA;
            case PATHS:
                return PATHS_SCHEMA;
            case CLIMBS:
                return CLIMBS_SCHEMA;
            default:
                throw new IllegalArgumentException(operation.command() + " is not a table");
        }
    }

    private static JobOptions options(Operation operation, String... inputs) {
        List<String> args = new ArrayList<>();
        args.add(operation.command());
        args.addAll(Arrays.asList(inputs));
        args.add("-");
        return JobOptions.parse(args.toArray(String[]::new));
    }

    /** The rows of one file, and what happened to it. */
    record FileRows(FileResult result, List<Row> rows) implements Serializable {
        private static final long serialVersionUID = 1L;
    }

    private static JavaRDD<FileRows> compute(SparkSession spark, JobOptions options) throws IOException {
        schema(options.operation());
        Configuration conf = spark.sparkContext().hadoopConfiguration();
        List<HadoopInputs.Input> inputs = HadoopInputs.expand(options.inputs(), null, conf);
        JavaSparkContext jsc = JavaSparkContext.fromSparkContext(spark.sparkContext());
        Broadcast<SerializableConfiguration> bconf = jsc.broadcast(new SerializableConfiguration(conf));
        int slices = Math.max(1, (inputs.size() + options.filesPerTask() - 1) / options.filesPerTask());
        int maxTaskFailures = FileGuard.maxTaskFailures(spark.sparkContext());
        return jsc.parallelize(inputs, slices)
                .map(in -> rowsOf(in, options, bconf.value().value(), maxTaskFailures));
    }

    /** The services of the tables on an executor. */
    record TableServices(GPXElevationFixer fixer) {
        static TableServices create(JobOptions options, Configuration conf) {
            return new TableServices(
                    options.fixElevation()
                            ? new GPXElevationFixer(
                                    FileOperations.mapterhorn(options),
                                    options.withTileBudget(ElevationFixOptions.defaults()))
                            : null);
        }
    }

    private static final SmoothService SMOOTH = new SmoothService();
    private static final GPXPerDistance PER_DISTANCE = new GPXPerDistance();
    private static final ClimbDetector DETECTOR = new ClimbDetector();
    private static final GpsSpikeFilter SPIKES = new GpsSpikeFilter();

    static FileRows rowsOf(HadoopInputs.Input input, JobOptions options, Configuration conf, int maxTaskFailures)
            throws IOException {
        long t0 = System.nanoTime();
        String stage = "read";
        try {
            byte[] bytes = FileGuard.read(input.file(), conf, options.maxFileBytes());
            GPX gpx = FileOperation.readTrack(input.file(), bytes, options.readLimits());
            bytes = null;
            stage = "process";
            List<Row> rows;
            switch (options.operation()) {
                case POINTS:
                    rows = pointRows(input.file(), gpx);
                    break;
                case PATHS:
                    rows = pathRows(input.file(), gpx);
                    break;
                default:
                    if (!options.keepSpikes()) {
                        // as gpx2web climbs: GPS spikes dropped first unless --keep-spikes
                        for (GPXPath path : gpx.getPaths()) {
                            SPIKES.drop(path);
                        }
                    }
                    rows = climbRows(
                            input.file(),
                            gpx,
                            Services.get(options, conf, TableServices::create).fixer());
            }
            long ms = (System.nanoTime() - t0) / 1_000_000;
            return new FileRows(
                    new FileResult(
                            input.file(), input.outputBase(), null, null, null, rows.size(), List.of(), ms, List.of()),
                    rows);
        } catch (Throwable e) {
            if (!FileGuard.isFileFailure(e) && !FileGuard.lastAttempt(maxTaskFailures)) {
                throw e;
            }
            BatchFailure f = FileGuard.failure(input.file(), e);
            LOG.warn("{}: {}", input.file(), f.message());
            long ms = (System.nanoTime() - t0) / 1_000_000;
            return new FileRows(
                    new FileResult(
                            input.file(),
                            input.outputBase(),
                            stage,
                            f.errorType(),
                            f.message(),
                            0,
                            List.of(),
                            ms,
                            List.of()),
                    List.of());
        }
    }

    private static Double value(GPXPath path, PropertyKeys key, int i) {
        double v = path.get(key, i);
        return Double.isNaN(v) ? null : v;
    }

    static List<Row> pointRows(String file, GPX gpx) {
        List<Row> rows = new ArrayList<>();
        for (int p = 0; p < gpx.getPaths().size(); p++) {
            GPXPath path = gpx.getPaths().get(p);
            for (int i = 0; i < path.size(); i++) {
                double t = path.get(PropertyKeys.time, i);
                Timestamp time = Double.isNaN(t) ? null : timestamp(t);
                rows.add(RowFactory.create(
                        file,
                        p,
                        path.getName(),
                        path.getType().name(),
                        path.getSegment(i),
                        i,
                        time,
                        path.get(PropertyKeys.lat, i),
                        path.get(PropertyKeys.lon, i),
                        value(path, PropertyKeys.ele, i),
                        value(path, PropertyKeys.dist, i),
                        value(path, PropertyKeys.speed, i),
                        value(path, PropertyKeys.heartRate, i),
                        value(path, PropertyKeys.cadence, i),
                        value(path, PropertyKeys.power, i),
                        value(path, PropertyKeys.temperature, i)));
            }
        }
        return rows;
    }

    private static Timestamp timestamp(double epochSeconds) {
        long seconds = (long) Math.floor(epochSeconds);
        long nanos = Math.round((epochSeconds - seconds) * 1e9);
        return Timestamp.from(Instant.ofEpochSecond(seconds, nanos));
    }

    private static Double round1(double v) {
        return Double.isNaN(v) ? null : Math.round(v * 10) / 10.0;
    }

    static List<Row> pathRows(String file, GPX gpx) {
        List<Row> rows = new ArrayList<>();
        for (int p = 0; p < gpx.getPaths().size(); p++) {
            GPXPath path = gpx.getPaths().get(p);
            boolean hasEle = path.has(PropertyKeys.ele);
            ElevationGain original = hasEle ? SMOOTH.getTotalElevation(path) : null;
            ElevationGain hysteresis = hasEle ? SMOOTH.getElevationGain(path, GainPreset.DEFAULT) : null;
            double min = Double.NaN;
            double max = Double.NaN;
            for (int i = 0; i < path.size(); i++) {
                double e = path.get(PropertyKeys.ele, i);
                if (!Double.isNaN(e)) {
                    min = Double.isNaN(min) ? e : Math.min(min, e);
                    max = Double.isNaN(max) ? e : Math.max(max, e);
                }
            }
            Instant start = path.getStartTime().orElse(null);
            Instant end = path.getEndTime().orElse(null);
            rows.add(RowFactory.create(
                    file,
                    gpx.getName(),
                    gpx.getWaypoints().size(),
                    p,
                    path.getName(),
                    path.getType().name(),
                    path.size(),
                    path.getSegmentCount(),
                    round1(path.getTotalDistanceM()),
                    original == null ? null : round1(original.ascentM()),
                    original == null ? null : round1(original.descentM()),
                    hysteresis == null ? null : round1(hysteresis.ascentM()),
                    hysteresis == null ? null : round1(hysteresis.descentM()),
                    round1(min),
                    round1(max),
                    start == null ? null : Timestamp.from(start),
                    end == null ? null : Timestamp.from(end),
                    start == null ? null : round1(Duration.between(start, end).toMillis() / 1000.0),
                    path.has(PropertyKeys.heartRate),
                    path.has(PropertyKeys.cadence),
                    path.has(PropertyKeys.power),
                    path.has(PropertyKeys.temperature),
                    path.has(PropertyKeys.time),
                    hasEle));
        }
        return rows;
    }

    static List<Row> climbRows(String file, GPX gpx, GPXElevationFixer fixer) {
        List<Row> rows = new ArrayList<>();
        for (int p = 0; p < gpx.getPaths().size(); p++) {
            GPXPath original = gpx.getPaths().get(p);
            boolean hasEle = fixer != null ? original.size() >= 2 : original.count(PropertyKeys.ele) >= 2;
            if (!hasEle) {
                continue;
            }
            GPXPath path = original.copy();
            PER_DISTANCE.computeOnePointPerDistance(path, 10.0);
            if (fixer != null) {
                fixer.fixElevation(path);
            } else {
                SMOOTH.smoothEle(path, SmoothService.ELE_HALF_WIDTH_M);
            }
            int k = 0;
            for (Climb c : DETECTOR.getClimbs(path)) {
                List<Row> parts = new ArrayList<>();
                for (ClimbPart part : c.parts()) {
                    parts.add(RowFactory.create(
                            part.startDistM(),
                            part.startEleM(),
                            part.endDistM(),
                            part.endEleM(),
                            part.lengthM(),
                            part.gainM(),
                            part.gradePct()));
                }
                rows.add(RowFactory.create(
                        file,
                        p,
                        original.getName(),
                        original.getType().name(),
                        k++,
                        c.startDistM(),
                        c.startEleM(),
                        c.endDistM(),
                        c.endEleM(),
                        c.lengthM(),
                        c.netGainM(),
                        c.positiveGainM(),
                        c.negativeGainM(),
                        c.gradePct(),
                        c.climbingGradePct(),
                        c.category().name(),
                        c.category().label(),
                        c.fietsIndex(),
                        // an array column of an RDD of rows is a Scala sequence
                        scala.jdk.javaapi.CollectionConverters.asScala(parts)));
            }
        }
        return rows;
    }
}
