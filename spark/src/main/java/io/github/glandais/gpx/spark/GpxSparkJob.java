package io.github.glandais.gpx.spark;

import java.io.IOException;
import org.apache.spark.sql.SparkSession;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The job's main class, for {@code spark-submit} (the job jar {@code
 * spark/target/gpx2web-spark-job.jar}) and for {@code spark/run-local.sh} (the same class on {@code
 * local[*]} from the checkout):
 *
 * <pre>
 * OPERATION IN… OUT [options]
 *   convert IN… OUT --to gpx|fit|json|csv [--fit-type auto|course|activity] [--strava-power] [--derived-speed]
 *       [--csv-separator C]
 *   simplify IN… OUT [--tolerance M]
 *   fix-elevation IN… OUT [--no-smooth] [--densify M] [--tiles URL] [--cache DIR] [--offline]
 *   virtualize IN… OUT [--power W --mass KG --cd --area M2 --crr --efficiency --max-brake-g G
 *       --max-lean-deg DEG --max-speed-kmh KMH --wheel-radius M --wind-speed MS --wind-direction DEG
 *       --start ISO-8601 --no-elevation-fix --power-from-data --rider FILE --air-density KG_M3 --no-hr --hr-model FILE --simplify
 *       --tiles URL --cache DIR --offline --strava-power]
 *   points|paths|climbs IN… OUT [--fix-elevation --tiles URL --cache DIR --offline (climbs)]
 *   every operation: [--files-per-task N]
 * </pre>
 *
 * <p>The options are those of the {@code gpx2web} command of the same name ({@link JobOptions}).
 * Everything it says goes through SLF4J (the summary at INFO, each failed file at WARN); the
 * summary and the failures are also written under {@code OUT/_gpx2web/}. A failed file does not
 * fail the job; a usage error exits with status 2.
 */
public final class GpxSparkJob {

    private static final Logger LOG = LoggerFactory.getLogger(GpxSparkJob.class);

    private GpxSparkJob() {}

    /**
     * @param args {@code OPERATION IN… OUT [options]}
     * @throws IOException when an input folder cannot be listed or the output cannot be written
     */
    public static void main(String[] args) throws IOException {
        JobOptions options;
        try {
            options = JobOptions.parse(args);
        } catch (IllegalArgumentException e) {
            LOG.error("gpx2web-spark: {}", e.getMessage());
            LOG.error("usage: OPERATION IN… OUT [options], OPERATION one of convert, simplify, fix-elevation,"
                    + " virtualize, points, paths, climbs (see docs/spark.md)");
            System.exit(2);
            return;
        }
        SparkSession spark = SparkSession.builder()
                .appName("gpx2web " + options.operation().command())
                .getOrCreate();
        try {
            run(spark, options);
        } finally {
            spark.stop();
        }
    }

    /**
     * Runs one operation.
     *
     * @param spark the session
     * @param options the operation and its options
     * @return the report
     * @throws IOException when an input folder cannot be listed or the output cannot be written
     */
    public static SparkBatch.Report run(SparkSession spark, JobOptions options) throws IOException {
        return options.operation().isBatch() ? SparkBatch.run(spark, options) : RideTables.write(spark, options);
    }
}
