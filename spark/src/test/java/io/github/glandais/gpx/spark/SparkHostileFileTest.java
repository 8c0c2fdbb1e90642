package io.github.glandais.gpx.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedWriter;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.UUID;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.SparkSession;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 19's Spark case: a 43 MB file of 800 000 one-point tracks among good files. The job runs in
 * a child JVM (the job's own main class on {@code local[2]}, as {@code spark/run-local.sh} runs it)
 * with a 512 MB heap, so that the test JVM is never at risk: it exits 0, writes every good file's
 * outputs and one failures row for the hostile file, and removes the temporary folder an earlier,
 * killed run left in the same output (only that one).
 */
class SparkHostileFileTest {

    static final String START = "2025-06-01T08:00:00Z";

    @TempDir
    Path tmp;

    /** 800 000 {@code <trk>}s of one point each, about 43 MB. */
    static void writeOnePointTracks(Path file, int tracks) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    + "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n");
            for (int i = 0; i < tracks; i++) {
                w.write("<trk><trkseg><trkpt lat=\"45.1\" lon=\"6.1\"/></trkseg></trk>\n");
            }
            w.write("</gpx>\n");
        }
    }

    /** The JVM options of this test JVM that Spark needs (the --add-opens), without its heap size. */
    static List<String> sparkJvmArgs() {
        List<String> args = new ArrayList<>();
        for (String a : ManagementFactory.getRuntimeMXBean().getInputArguments()) {
            if (a.startsWith("--add-opens")
                    || a.startsWith("-XX:+IgnoreUnrecognizedVMOptions")
                    || a.startsWith("-Djdk.reflect")
                    || a.startsWith("-Dio.netty")
                    || a.startsWith("-Duser.")) {
                args.add(a);
            }
        }
        return args;
    }

    @Test
    void aJobOverGoodFilesAndOneOf800000TracksFinishesWithEveryGoodOutputAndOneFailureRow() throws Exception {
        Path in = tmp.resolve("in");
        Files.createDirectories(in.resolve("sub"));
        List<String> good = List.of("a", "b", "c", "sub/d");
        for (String name : good) {
            Files.copy(SparkBatchTest.SAMPLE, in.resolve(name + ".gpx"));
        }
        Path hostile = in.resolve("tracks.gpx");
        writeOnePointTracks(hostile, 800_000);
        assertTrue(Files.size(hostile) > 40_000_000L, "size " + Files.size(hostile));

        // what a killed run leaves: its temporary folder with an attempt's files; and a folder of the
        // same report directory that is not ours (kept)
        Path out = tmp.resolve("out");
        Path stale = out.resolve(SparkBatch.REPORT_DIR + "/tmp-" + UUID.randomUUID() + "/attempt-7");
        Files.createDirectories(stale);
        Files.writeString(stale.resolve("a.gpx"), "<gpx>half");
        Path notOurs = out.resolve(SparkBatch.REPORT_DIR + "/tmp-notes");
        Files.createDirectories(notOurs);

        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.add("-Xmx512m");
        command.addAll(sparkJvmArgs());
        command.addAll(List.of(
                "-Dspark.master=local[2]",
                "-Dspark.ui.enabled=false",
                "-Dspark.driver.host=127.0.0.1",
                "-Dspark.driver.bindAddress=127.0.0.1",
                "-cp",
                System.getProperty("java.class.path"),
                GpxSparkJob.class.getName(),
                "virtualize",
                in.toString(),
                out.toString(),
                "--no-elevation-fix",
                "--no-hr",
                "--start",
                START));
        Path log = tmp.resolve("job.log");
        ProcessBuilder pb =
                new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile());
        pb.environment().put("SPARK_LOCAL_IP", "127.0.0.1");
        Process p = pb.start();
        boolean ended = p.waitFor(4, TimeUnit.MINUTES);
        if (!ended) {
            p.destroyForcibly().waitFor();
        }
        String text = Files.readString(log, StandardCharsets.UTF_8);
        assertTrue(ended, "the job ends: " + tail(text));
        assertEquals(0, p.exitValue(), tail(text));

        Set<String> expected = new TreeSet<>();
        for (String name : good) {
            expected.add(name + ".gpx");
            expected.add(name + ".fit");
        }
        assertEquals(expected, SparkTesting.files(out).keySet());
        String summary = Files.readString(out.resolve("_gpx2web/summary.json"));
        assertTrue(summary.contains("\"files\":5,\"ok\":4,\"failed\":1"), summary);
        assertFalse(Files.exists(stale.getParent()), "the stale temporary folder is removed");
        assertTrue(Files.isDirectory(notOurs), "a folder that is not a run's is kept");
        try (Stream<Path> s = Files.list(out.resolve(SparkBatch.REPORT_DIR))) {
            assertEquals(
                    Set.of("failures", "files", "summary.json", "tmp-notes"),
                    s.map(f -> f.getFileName().toString()).collect(java.util.stream.Collectors.toSet()));
        }

        SparkSession spark = SparkTesting.session("local[1]");
        try {
            List<Row> failures = spark.read()
                    .parquet(out.resolve("_gpx2web/failures").toString())
                    .collectAsList();
            assertEquals(1, failures.size(), failures.toString());
            Row f = failures.get(0);
            assertTrue(f.<String>getAs("file").endsWith("/in/tracks.gpx"), f.toString());
            assertEquals("read", f.<String>getAs("stage"), f.toString());
            String error = f.getAs("error");
            assertEquals("LimitExceededException", f.<String>getAs("error_type"), f.toString());
            assertTrue(error.contains("ReadLimits.maxPathsPerDocument"), error);
            assertFalse(error.contains("\n") || error.contains("\tat "), error);
            assertTrue(text.contains("tracks.gpx: " + error), tail(text));
        } finally {
            spark.stop();
        }
    }

    private static String tail(String text) {
        return text.length() <= 4000 ? text : "…" + text.substring(text.length() - 4000);
    }
}
