package io.github.glandais.gpx.spark;

import io.github.glandais.gpx.batch.BatchFailure;
import io.github.glandais.gpx.data.GPX;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.UUID;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FileStatus;
import org.apache.hadoop.fs.FileSystem;
import org.apache.hadoop.fs.Path;
import org.apache.spark.TaskContext;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.RowFactory;
import org.apache.spark.sql.SaveMode;
import org.apache.spark.sql.SparkSession;
import org.apache.spark.sql.types.DataTypes;
import org.apache.spark.sql.types.StructType;
import org.apache.spark.util.SerializableConfiguration;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The batch operations of gpx2web on Spark: every input file is one task (or {@code
 * --files-per-task N} files), its outputs written atomically through the Hadoop file system
 * ({@link HadoopOutputs}) under the names the command line gives them, its failure recorded without
 * failing the job.
 *
 * <pre>{@code
 * SparkSession spark = SparkSession.builder().appName("rides").getOrCreate();
 * JobOptions options = JobOptions.parse("virtualize", "s3a://bucket/routes", "s3a://bucket/rides",
 *         "--start", "2025-07-14T08:00:00Z", "--cache", "/mnt/tiles");
 * SparkBatch.Report report = SparkBatch.run(spark, options);
 * report.failures().forEach(f -> log.warn("{}", f));
 * }</pre>
 *
 * <p>Besides the outputs, the run writes under {@code OUT/_gpx2web/} (a folder Spark and Hadoop
 * readers skip): {@code failures/} (Parquet: file, stage, error_type, error), {@code files/}
 * (Parquet: one row per input with its outputs, points and duration) and {@code summary.json}.
 */
public final class SparkBatch {

    /** The folder under the output that holds the run's reports and temporary files. */
    public static final String REPORT_DIR = "_gpx2web";

    /** The schema of the failures table. */
    public static final StructType FAILURES_SCHEMA = new StructType()
            .add("file", DataTypes.StringType, false)
            .add("stage", DataTypes.StringType, false)
            .add("error_type", DataTypes.StringType, true)
            .add("error", DataTypes.StringType, true);

    /** The schema of the files table. */
    public static final StructType FILES_SCHEMA = new StructType()
            .add("file", DataTypes.StringType, false)
            .add("output_base", DataTypes.StringType, false)
            .add("ok", DataTypes.BooleanType, false)
            .add("stage", DataTypes.StringType, true)
            .add("error", DataTypes.StringType, true)
            .add("points", DataTypes.LongType, false)
            .add("outputs", DataTypes.createArrayType(DataTypes.StringType, false), false)
            .add("duration_ms", DataTypes.LongType, false)
            .add("warnings", DataTypes.createArrayType(DataTypes.StringType, false), false);

    private static final Logger LOG = LoggerFactory.getLogger(SparkBatch.class);

    /** The name of a run's temporary folder under {@link #REPORT_DIR}: {@code tmp-<uuid>}. */
    private static final java.util.regex.Pattern STALE_TMP =
            java.util.regex.Pattern.compile("tmp-[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}");

    private SparkBatch() {}

    /**
     * What a run did.
     *
     * @param filesTotal the input files
     * @param filesOk the files processed, outputs committed
     * @param filesFailed the files that failed
     * @param points the points written
     * @param wallTime from the listing of the inputs to the end of the last task
     * @param results every file, in input order
     */
    public record Report(
            int filesTotal, int filesOk, int filesFailed, long points, Duration wallTime, List<FileResult> results) {

        /** Copies the list. */
        public Report {
            results = List.copyOf(results);
        }

        /** @return the failed files, in input order */
        public List<FileResult> failures() {
            return results.stream().filter(r -> !r.ok()).toList();
        }

        @Override
        public String toString() {
            return String.format(
                    Locale.ROOT,
                    "%d files: %d ok, %d failed, %d points, %.3f s",
                    filesTotal,
                    filesOk,
                    filesFailed,
                    points,
                    wallTime.toNanos() / 1e9);
        }
    }

    /**
     * Runs a built-in batch operation ({@link FileOperations#of}).
     *
     * @param spark the session
     * @param options the operation, inputs, output and options
     * @return the report (also written under {@code OUT/_gpx2web/})
     * @throws IOException when an input folder cannot be listed or the reports cannot be written
     */
    public static Report run(SparkSession spark, JobOptions options) throws IOException {
        return run(spark, options, FileOperations::of);
    }

    /**
     * Runs any {@link FileOperation}, built once per executor by the factory.
     *
     * @param spark the session
     * @param options the inputs, output and the options handed to the factory
     * @param factory builds the operation on each executor (a serializable lambda or class)
     * @return the report (also written under {@code OUT/_gpx2web/})
     * @throws IOException when an input folder cannot be listed or the reports cannot be written
     */
    public static Report run(SparkSession spark, JobOptions options, Services.Factory<FileOperation> factory)
            throws IOException {
        long t0 = System.nanoTime();
        Configuration conf = spark.sparkContext().hadoopConfiguration();
        // the services once on the driver too (not kept): a bad option (an unreadable --hr-model)
        // fails the run here, with its message, instead of failing every file
        factory.create(options.serviceKey(), conf);
        List<HadoopInputs.Input> inputs = HadoopInputs.expand(options.inputs(), options.output(), conf);
        Path out = new Path(options.output());
        FileSystem fs = HadoopInputs.fileSystem(out, conf);
        Path outDir = fs.makeQualified(out);
        fs.mkdirs(outDir);
        removeStaleTemporaries(fs, new Path(outDir, REPORT_DIR));
        Path tmp = new Path(outDir, REPORT_DIR + "/tmp-" + UUID.randomUUID());
        int maxTaskFailures = FileGuard.maxTaskFailures(spark.sparkContext());
        LOG.info("{}: {} files to {}", options.operation().command(), inputs.size(), outDir);

        JavaSparkContext jsc = JavaSparkContext.fromSparkContext(spark.sparkContext());
        Broadcast<SerializableConfiguration> bconf = jsc.broadcast(new SerializableConfiguration(conf));
        String outText = outDir.toString();
        String tmpText = tmp.toString();
        List<FileResult> results;
        try {
            if (inputs.isEmpty()) {
                results = List.of();
            } else {
                int slices = (inputs.size() + options.filesPerTask() - 1) / options.filesPerTask();
                results = jsc.parallelize(inputs, slices)
                        .map(in ->
                                process(in, options, bconf.value().value(), outText, tmpText, factory, maxTaskFailures))
                        .collect();
            }
        } finally {
            fs.delete(tmp, true);
            bconf.destroy();
        }
        Duration wall = Duration.ofNanos(System.nanoTime() - t0);
        int ok = 0;
        long points = 0;
        for (FileResult r : results) {
            if (r.ok()) {
                ok++;
                points += r.points();
            } else {
                LOG.warn("{}: {} ({})", r.file(), r.error(), r.stage());
            }
        }
        Report report = new Report(results.size(), ok, results.size() - ok, points, wall, results);
        writeReports(spark, fs, new Path(outDir, REPORT_DIR), options, report);
        LOG.info("{}", report);
        return report;
    }

    /**
     * Processes one file on an executor: read (refused from its length past {@code
     * --max-file-bytes}), process, write to the attempt's temporary folder, commit. A failure of the
     * file ({@link FileGuard#isFileFailure}: any exception, an out-of-memory, a stack overflow, a
     * linkage or assertion error) is returned as its result; any other error fails the task, which
     * Spark retries, except on the task's last attempt, where it is the file's result too: so no file
     * aborts the job.
     */
    static FileResult process(
            HadoopInputs.Input input,
            JobOptions options,
            Configuration conf,
            String outDir,
            String tmpDir,
            Services.Factory<FileOperation> factory,
            int maxTaskFailures)
            throws IOException {
        long t0 = System.nanoTime();
        TaskContext task = TaskContext.get();
        String attempt = task == null ? UUID.randomUUID().toString() : "attempt-" + task.taskAttemptId();
        Path out = new Path(outDir);
        FileSystem fs = HadoopInputs.fileSystem(out, conf);
        HadoopOutputs outputs = new HadoopOutputs(fs, out, input.outputBase(), new Path(tmpDir, attempt));
        String stage = "read";
        try {
            byte[] bytes = FileGuard.read(input.file(), conf, options.maxFileBytes());
            FileOperation operation = Services.get(options, conf, factory);
            GPX gpx = operation.read(input.file(), bytes);
            bytes = null;
            stage = "process";
            operation.process(gpx);
            stage = "write";
            long points = operation.write(gpx, outputs);
            if (points < 0) {
                throw new IllegalStateException("the operation returned a negative point count: " + points);
            }
            stage = "commit";
            List<String> written = outputs.commit();
            return new FileResult(
                    input.file(),
                    input.outputBase(),
                    null,
                    null,
                    null,
                    points,
                    written,
                    millisSince(t0),
                    outputs.warnings());
        } catch (Throwable e) {
            if (!FileGuard.isFileFailure(e) && !FileGuard.lastAttempt(maxTaskFailures)) {
                throw e;
            }
            BatchFailure f = FileGuard.failure(input.file(), e);
            return new FileResult(
                    input.file(),
                    input.outputBase(),
                    stage,
                    f.errorType(),
                    f.message(),
                    0,
                    List.of(),
                    millisSince(t0),
                    outputs.warnings());
        } finally {
            outputs.discard();
        }
    }

    /**
     * Deletes the temporary folders ({@code tmp-<uuid>}) that earlier runs into the same output left
     * under {@code _gpx2web/} (a run whose driver died never deletes its own). Only folders of that
     * exact name are touched; two runs into one output at the same time are not supported.
     *
     * @param fs the output's file system
     * @param reportDir {@code OUT/_gpx2web}
     * @return the folders deleted
     * @throws IOException when the folder cannot be listed or one cannot be deleted
     */
    static int removeStaleTemporaries(FileSystem fs, Path reportDir) throws IOException {
        if (!fs.exists(reportDir)) {
            return 0;
        }
        int removed = 0;
        for (FileStatus s : fs.listStatus(reportDir)) {
            if (s.isDirectory() && STALE_TMP.matcher(s.getPath().getName()).matches()) {
                if (!fs.delete(s.getPath(), true) && fs.exists(s.getPath())) {
                    throw new IOException("cannot delete the stale temporary folder " + s.getPath());
                }
                LOG.info("removed the temporary folder {} of an earlier run", s.getPath());
                removed++;
            }
        }
        return removed;
    }

    private static long millisSince(long t0) {
        return (System.nanoTime() - t0) / 1_000_000;
    }

    private static void writeReports(SparkSession spark, FileSystem fs, Path reportDir, JobOptions options, Report r)
            throws IOException {
        List<Row> failures = new ArrayList<>();
        List<Row> files = new ArrayList<>();
        for (FileResult f : r.results()) {
            if (!f.ok()) {
                failures.add(RowFactory.create(f.file(), f.stage(), f.errorType(), f.error()));
            }
            files.add(RowFactory.create(
                    f.file(),
                    f.outputBase(),
                    f.ok(),
                    f.stage(),
                    f.error(),
                    f.points(),
                    f.outputs(),
                    f.durationMs(),
                    f.warnings()));
        }
        spark.createDataFrame(failures, FAILURES_SCHEMA)
                .coalesce(1)
                .write()
                .mode(SaveMode.Overwrite)
                .parquet(new Path(reportDir, "failures").toString());
        spark.createDataFrame(files, FILES_SCHEMA)
                .coalesce(1)
                .write()
                .mode(SaveMode.Overwrite)
                .parquet(new Path(reportDir, "files").toString());
        writeSummary(
                fs,
                new Path(reportDir, "summary.json"),
                options,
                r.filesTotal(),
                r.filesOk(),
                r.points(),
                r.wallTime());
    }

    /** Writes the summary of a run as a small JSON document. */
    static void writeSummary(
            FileSystem fs, Path file, JobOptions options, long files, long ok, long points, Duration wall)
            throws IOException {
        String json = String.format(
                Locale.ROOT,
                "{\"operation\":\"%s\",\"files\":%d,\"ok\":%d,\"failed\":%d,\"points\":%d,\"wallTimeS\":%.3f}%n",
                options.operation().command(),
                files,
                ok,
                files - ok,
                points,
                wall.toNanos() / 1e9);
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        bytes.write(json.getBytes(StandardCharsets.UTF_8));
        try (OutputStream out = fs.create(file, true)) {
            bytes.writeTo(out);
        }
    }
}
