package io.github.glandais.gpx.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.batch.BatchInput;
import io.github.glandais.gpx.batch.BatchOutputs;
import io.github.glandais.gpx.cli.Gpx2Web;
import io.github.glandais.gpx.data.GPX;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FileSystem;
import org.apache.spark.TaskContext;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.SparkSession;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * The batch job's contract on {@code local[2,2]} (a failed task is retried once), with the
 * project's sample route: failures collected per file, names, atomic commits, retries, options.
 */
class SparkBatchTest {

    static final Path SAMPLE = Path.of("../samples/col-de-l-exemple.gpx");
    static final String START = "2025-06-01T08:00:00Z";
    static SparkSession spark;

    @TempDir
    Path tmp;

    @BeforeAll
    static void start() {
        spark = SparkTesting.session("local[2,2]");
    }

    @AfterAll
    static void stop() {
        spark.stop();
    }

    /** in/a.gpx, in/sub/b.gpx (the sample route) and in/c.gpx (not GPX: cut in the middle of a point). */
    private Path inputs() throws IOException {
        Path in = tmp.resolve("in");
        Files.createDirectories(in.resolve("sub"));
        Files.copy(SAMPLE, in.resolve("a.gpx"));
        Files.copy(SAMPLE, in.resolve("sub/b.gpx"));
        String cut = Files.readString(SAMPLE, StandardCharsets.UTF_8).substring(0, 2000);
        Files.writeString(in.resolve("c.gpx"), cut, StandardCharsets.UTF_8);
        return in;
    }

    private static JobOptions virtualize(Path in, Path out) {
        return JobOptions.parse(
                "virtualize", in.toString(), out.toString(), "--no-elevation-fix", "--start", START, "--no-hr");
    }

    private static Set<String> reportEntries(Path out) throws IOException {
        Set<String> names = new TreeSet<>();
        try (Stream<Path> s = Files.list(out.resolve(SparkBatch.REPORT_DIR))) {
            s.forEach(p -> names.add(p.getFileName().toString()));
        }
        return names;
    }

    @Test
    void aCorruptFileIsOneFailureRowAndEveryOtherFileIsWritten() throws Exception {
        Path in = inputs();
        Path out = tmp.resolve("out");
        SparkBatch.Report report = SparkBatch.run(spark, virtualize(in, out));

        assertEquals(3, report.filesTotal());
        assertEquals(2, report.filesOk());
        assertEquals(1, report.filesFailed());
        assertEquals(
                Set.of("a.fit", "a.gpx", "sub/b.fit", "sub/b.gpx"),
                SparkTesting.files(out).keySet());

        List<Row> failures = spark.read()
                .parquet(out.resolve("_gpx2web/failures").toString())
                .collectAsList();
        assertEquals(1, failures.size());
        Row f = failures.get(0);
        assertTrue(f.<String>getAs("file").endsWith("/in/c.gpx"), f.toString());
        assertEquals("read", f.<String>getAs("stage"));
        assertTrue(f.<String>getAs("error").contains("line"), f.toString());
        assertFalse(f.<String>getAs("error").startsWith("file:"), "the file is not named twice: " + f);

        String summary = Files.readString(out.resolve("_gpx2web/summary.json"));
        assertTrue(summary.contains("\"files\":3,\"ok\":2,\"failed\":1"), summary);
        assertEquals(
                3,
                spark.read().parquet(out.resolve("_gpx2web/files").toString()).count());
        // no temporary file is left
        assertEquals(Set.of("failures", "files", "summary.json"), reportEntries(out));
    }

    @Test
    void tcxIsReadByContentWhateverItsName() throws Exception {
        Path in = tmp.resolve("tcx");
        Files.createDirectories(in);
        Path tcx = Path.of("../gpx/src/test/resources/tcx/multi-lap.tcx");
        Files.copy(tcx, in.resolve("run.tcx"));
        Files.copy(tcx, in.resolve("misnamed.gpx"));
        Path out = tmp.resolve("tcx-out");
        SparkBatch.Report report =
                SparkBatch.run(spark, JobOptions.parse("convert", in.toString(), out.toString(), "--to", "gpx"));
        assertEquals(2, report.filesOk(), () -> report.results().toString());
        assertEquals(Set.of("run.gpx", "misnamed.gpx"), SparkTesting.files(out).keySet());
        for (String name : List.of("run.gpx", "misnamed.gpx")) {
            GPX gpx = io.github.glandais.gpx.io.TrackFiles.read(out.resolve(name));
            assertEquals(5, gpx.getPointCount(), name);
            assertEquals(2, gpx.getPaths().get(0).getSegmentCount(), name);
        }
    }

    @Test
    void inputsAreNamedAsTheBatchRunnerNamesThem() throws Exception {
        Path in = tmp.resolve("names");
        for (String name : List.of(
                "ride.gpx", "ride.fit", "RIDE.Gpx", "x/ride.gpx", "x/y/z.FIT", "run.TCX", "notes.txt", ".hidden.gpx")) {
            Files.createDirectories(in.resolve(name).getParent());
            Files.writeString(in.resolve(name), "x");
        }
        Path single = tmp.resolve("ride.gpx");
        Files.writeString(single, "x");
        List<Path> paths = List.of(in, single, tmp.resolve("missing.gpx"));
        List<String> expected = new ArrayList<>();
        for (BatchInput b : BatchInput.expand(paths, tmp.resolve("names/x/y"))) {
            expected.add(b.file().toAbsolutePath() + " -> " + b.outputBase());
        }
        List<String> actual = new ArrayList<>();
        for (HadoopInputs.Input i : HadoopInputs.expand(
                paths.stream().map(Path::toString).toList(),
                tmp.resolve("names/x/y").toString(),
                new Configuration())) {
            actual.add(new org.apache.hadoop.fs.Path(i.file()).toUri().getPath() + " -> " + i.outputBase());
        }
        assertEquals(expected, actual);
        assertTrue(actual.contains(in.toAbsolutePath() + "/ride.fit -> ride-fit"), actual.toString());
    }

    /** A factory whose operation writes the GPX, then fails on the FIT. */
    static FileOperation failingOnFit(JobOptions options, Configuration conf) throws IOException {
        FileOperation real = FileOperations.of(options, conf);
        return new FileOperation() {
            @Override
            public void process(GPX gpx) throws IOException {
                real.process(gpx);
            }

            @Override
            public long write(GPX gpx, BatchOutputs outputs) throws IOException {
                outputs.write(".gpx", out -> out.write("<gpx/>".getBytes(StandardCharsets.UTF_8)));
                outputs.write(".fit", out -> {
                    out.write(new byte[10]);
                    throw new IOException("disk full");
                });
                return 1;
            }
        };
    }

    @Test
    void aFileFailingWhileWritingLeavesNoOutput() throws Exception {
        Path in = tmp.resolve("one");
        Files.createDirectories(in);
        Files.copy(SAMPLE, in.resolve("a.gpx"));
        Path out = tmp.resolve("out");
        SparkBatch.Report report = SparkBatch.run(spark, virtualize(in, out), SparkBatchTest::failingOnFit);
        assertEquals(1, report.filesFailed());
        FileResult f = report.failures().get(0);
        assertEquals("write", f.stage());
        assertEquals("disk full", f.error());
        assertEquals(Map.of(), SparkTesting.files(out));
        assertEquals(Set.of("failures", "files", "summary.json"), reportEntries(out));
    }

    /**
     * A factory whose first attempt at {@code a.gpx} writes half of its GPX output and then dies with
     * an error that fails the task (not a per-file failure), so that Spark retries the task.
     */
    static FileOperation dyingOnFirstAttempt(JobOptions options, Configuration conf) throws IOException {
        FileOperation real = FileOperations.of(options, conf);
        return new FileOperation() {
            @Override
            public void process(GPX gpx) throws IOException {
                real.process(gpx);
            }

            @Override
            public long write(GPX gpx, BatchOutputs outputs) throws IOException {
                if (outputs.baseName().equals("a") && TaskContext.get().attemptNumber() == 0) {
                    outputs.write(".gpx", out -> {
                        out.write("<?xml version=\"1.0\"?><gpx><trk>".getBytes(StandardCharsets.UTF_8));
                        out.flush();
                        throw new Error("executor lost in the middle of a.gpx");
                    });
                }
                return real.write(gpx, outputs);
            }
        };
    }

    @Test
    void aTaskRetriedAfterAFailureLeavesOnlyCompleteOutputs() throws Exception {
        Path in = tmp.resolve("two");
        Files.createDirectories(in);
        Files.copy(SAMPLE, in.resolve("a.gpx"));
        Files.copy(SAMPLE, in.resolve("b.gpx"));
        Path expectedOut = tmp.resolve("expected");
        SparkBatch.run(spark, virtualize(in, expectedOut));

        Path out = tmp.resolve("out");
        SparkBatch.Report report = SparkBatch.run(spark, virtualize(in, out), SparkBatchTest::dyingOnFirstAttempt);
        assertEquals(2, report.filesOk(), () -> report.failures().toString());
        Map<String, byte[]> expected = SparkTesting.files(expectedOut);
        Map<String, byte[]> actual = SparkTesting.files(out);
        assertEquals(Set.of("a.fit", "a.gpx", "b.fit", "b.gpx"), actual.keySet());
        for (String name : expected.keySet()) {
            assertArrayEquals(expected.get(name), actual.get(name), name);
        }
        assertEquals(Set.of("failures", "files", "summary.json"), reportEntries(out));

        // running again over the same output replaces the files with the same bytes
        SparkBatch.run(spark, virtualize(in, out));
        Map<String, byte[]> again = SparkTesting.files(out);
        for (String name : expected.keySet()) {
            assertArrayEquals(expected.get(name), again.get(name), name);
        }
    }

    /** A factory whose operation dies with an {@link Error} (not the file's kind) on every attempt at {@code a.gpx}. */
    static FileOperation alwaysDyingOnA(JobOptions options, Configuration conf) throws IOException {
        FileOperation real = FileOperations.of(options, conf);
        return new FileOperation() {
            @Override
            public void process(GPX gpx) throws IOException {
                real.process(gpx);
            }

            @Override
            public long write(GPX gpx, BatchOutputs outputs) throws IOException {
                if (outputs.baseName().equals("a")) {
                    throw new Error("attempt " + TaskContext.get().attemptNumber() + " lost");
                }
                return real.write(gpx, outputs);
            }
        };
    }

    @Test
    void anErrorOnEveryAttemptIsTheFilesFailureRowOnTheLastOne() throws Exception {
        Path in = tmp.resolve("two");
        Files.createDirectories(in);
        Files.copy(SAMPLE, in.resolve("a.gpx"));
        Files.copy(SAMPLE, in.resolve("b.gpx"));
        Path out = tmp.resolve("out");
        SparkBatch.Report report = SparkBatch.run(spark, virtualize(in, out), SparkBatchTest::alwaysDyingOnA);
        assertEquals(1, report.filesOk(), () -> report.results().toString());
        FileResult f = report.failures().get(0);
        assertTrue(f.file().endsWith("/two/a.gpx"), f.toString());
        assertEquals("write", f.stage());
        // local[2,2]: the first attempt failed the task, the second (the last) recorded the row
        assertEquals("Error: attempt 1 lost", f.error());
        assertEquals(Set.of("b.fit", "b.gpx"), SparkTesting.files(out).keySet());
    }

    private static String spaced(long n) {
        return String.format(java.util.Locale.ROOT, "%,d", n).replace(',', ' ');
    }

    @Test
    void aFileLongerThanMaxFileBytesIsRefusedBeforeItIsRead() throws Exception {
        Path in = tmp.resolve("two");
        Files.createDirectories(in);
        Files.copy(SAMPLE, in.resolve("a.gpx"));
        // b.gpx: the same route without its last newline, one byte shorter
        String route = Files.readString(SAMPLE, StandardCharsets.UTF_8);
        Files.writeString(in.resolve("b.gpx"), route.substring(0, route.length() - 1), StandardCharsets.UTF_8);
        Path out = tmp.resolve("out");
        long max = Files.size(in.resolve("b.gpx"));
        JobOptions options = JobOptions.parse(
                "virtualize",
                in.toString(),
                out.toString(),
                "--no-elevation-fix",
                "--start",
                START,
                "--no-hr",
                "--max-file-bytes",
                Long.toString(max));
        assertEquals(max, options.maxFileBytes());
        SparkBatch.Report report = SparkBatch.run(spark, options);
        assertEquals(1, report.filesFailed(), () -> report.results().toString());
        FileResult f = report.failures().get(0);
        assertTrue(f.file().endsWith("/two/a.gpx"), f.toString());
        assertEquals("read", f.stage());
        assertEquals("LimitExceededException", f.errorType());
        assertEquals(
                spaced(Files.size(SAMPLE)) + " bytes in one file, more than the limit of " + spaced(max)
                        + " (--max-file-bytes)",
                f.error());
        // b.gpx, exactly at the limit, is read
        assertEquals(Set.of("b.fit", "b.gpx"), SparkTesting.files(out).keySet());
        assertEquals(JobOptions.DEFAULT_MAX_FILE_BYTES, virtualize(in, out).maxFileBytes());
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class,
                () -> JobOptions.parse("simplify", "in", "out", "--max-file-bytes", "0"));
        assertEquals("--max-file-bytes must be in [14, 2147483639], got 0", e.getMessage());
        e = assertThrows(
                IllegalArgumentException.class,
                () -> JobOptions.parse("simplify", "in", "out", "--max-file-bytes", "1e6"));
        assertEquals("--max-file-bytes: not a whole number: '1e6'", e.getMessage());
    }

    @Test
    void theReadLimitsOfTheOptionsRefuseAFileWithOneLine() throws Exception {
        Path in = tmp.resolve("limits");
        Files.createDirectories(in);
        StringBuilder gpx = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                + "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n");
        for (int i = 0; i < 3; i++) {
            gpx.append("<trk><trkseg><trkpt lat=\"45.1\" lon=\"6.1\"/><trkpt lat=\"45.2\" lon=\"6.1\"/>"
                    + "</trkseg></trk>\n");
        }
        Files.writeString(in.resolve("three.gpx"), gpx.append("</gpx>\n"), StandardCharsets.UTF_8);
        Files.copy(SAMPLE, in.resolve("one.gpx"));
        Path out = tmp.resolve("out");
        JobOptions options = JobOptions.parse(
                "convert", in.toString(), out.toString(), "--to", "gpx", "--max-paths-per-document", "2");
        assertEquals(2, options.readLimits().maxPathsPerDocument());
        assertEquals(JobOptions.DEFAULT_MAX_FILE_BYTES, options.readLimits().maxDocumentBytes());
        SparkBatch.Report report = SparkBatch.run(spark, options);
        assertEquals(1, report.filesFailed(), () -> report.results().toString());
        FileResult f = report.failures().get(0);
        assertTrue(f.file().endsWith("/limits/three.gpx"), f.toString());
        assertEquals("read", f.stage());
        assertEquals("LimitExceededException", f.errorType());
        assertTrue(f.error().contains("ReadLimits.maxPathsPerDocument"), f.error());
        assertTrue(f.error().contains("line 5"), f.error());
        assertEquals(Set.of("one.gpx"), SparkTesting.files(out).keySet());
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class,
                () -> JobOptions.parse("simplify", "in", "out", "--max-points-per-path", "0"));
        assertEquals("--max-points-per-path must be >= 1, got 0", e.getMessage());
    }

    @Test
    void speculativeTwinsCommitExactlyOneCompleteFile() throws Exception {
        Path out = tmp.resolve("out");
        Files.createDirectories(out.resolve("sub"));
        Files.writeString(out.resolve("sub/ride.gpx"), "stale output of an earlier run");
        FileSystem fs = HadoopInputs.fileSystem(new org.apache.hadoop.fs.Path(out.toString()), new Configuration());
        org.apache.hadoop.fs.Path dir = new org.apache.hadoop.fs.Path(out.toUri());
        byte[] content = "<gpx>complete</gpx>".getBytes(StandardCharsets.UTF_8);
        HadoopOutputs first =
                new HadoopOutputs(fs, dir, "sub/ride", new org.apache.hadoop.fs.Path(dir, "_gpx2web/t/1"));
        HadoopOutputs second =
                new HadoopOutputs(fs, dir, "sub/ride", new org.apache.hadoop.fs.Path(dir, "_gpx2web/t/2"));
        first.write(".gpx", o -> o.write(content));
        second.write(".gpx", o -> o.write(content));
        // nothing is visible before a commit
        assertEquals("stale output of an earlier run", Files.readString(out.resolve("sub/ride.gpx")));
        first.commit();
        second.commit();
        first.discard();
        second.discard();
        assertArrayEquals(content, Files.readAllBytes(out.resolve("sub/ride.gpx")));
        try (Stream<Path> s = Files.walk(out)) {
            assertEquals(
                    List.of("sub/ride.gpx"),
                    s.filter(Files::isRegularFile)
                            .map(p -> out.relativize(p).toString())
                            .toList());
        }
        assertThrows(IllegalArgumentException.class, () -> first.write("../x", o -> {}));
    }

    @Test
    void anUnreadableHeartRateModelFailsTheRunBeforeAnyFile() throws Exception {
        Path in = tmp.resolve("one");
        Files.createDirectories(in);
        Files.copy(SAMPLE, in.resolve("a.gpx"));
        Path model = tmp.resolve("no-such-model.json");
        JobOptions options = JobOptions.parse(
                "virtualize", in.toString(), tmp.resolve("out").toString(), "--hr-model", model.toString());
        IOException e = assertThrows(IOException.class, () -> SparkBatch.run(spark, options));
        assertTrue(e.getMessage().contains("no-such-model.json"), e.getMessage());
        assertFalse(Files.exists(tmp.resolve("out/a.gpx")));
    }

    @Test
    void theOptionsAreTheCommandLines() {
        CommandLine cli = Gpx2Web.commandLine();
        // help, version, the JSON on stdout and the stack traces of --debug are the terminal's; -o is
        // accepted by both for virtualize
        Set<String> notForSpark = Set.of("-h", "--help", "-V", "--version", "--json", "--debug", "-o", "--output");
        for (Operation op : List.of(
                Operation.CONVERT,
                Operation.SIMPLIFY,
                Operation.FIX_ELEVATION,
                Operation.VIRTUALIZE,
                Operation.CLIMBS)) {
            Set<String> cliNames = new TreeSet<>();
            cli.getSubcommands()
                    .get(op.command())
                    .getCommandSpec()
                    .options()
                    .forEach(o -> cliNames.addAll(List.of(o.names())));
            cliNames.removeAll(notForSpark);
            Set<String> sparkNames = new TreeSet<>(JobOptions.optionNames(op));
            sparkNames.removeAll(notForSpark);
            sparkNames.remove("--files-per-task");
            // the per-file limits of the job (the command line reads one file with the library's limits)
            sparkNames.removeAll(Set.of(
                    "--max-file-bytes",
                    "--max-points-per-path",
                    "--max-points-per-document",
                    "--max-paths-per-document",
                    "--max-waypoints-per-document"));
            assertEquals(
                    cliNames,
                    sparkNames,
                    "gpx2web " + op.command() + " and the Spark job must take the same options: a new option of the"
                            + " command goes to JobOptions and FileOperations (spark module), or, when it only concerns"
                            + " the terminal, to notForSpark here");
        }
    }

    @Test
    void pacingAsTheCommandLine() {
        assertNull(JobOptions.parse("virtualize", "in", "out").pacingPlanner(Double.NaN));
        assertNull(JobOptions.parse("virtualize", "in", "out", "--pacing", "constant")
                .pacingPlanner(Double.NaN));
        assertTrue(Double.isNaN(JobOptions.parse("virtualize", "in", "out", "--pacing", "np")
                .pacingPlanner(Double.NaN)
                .getMaxPowerW()));
        assertEquals(
                350,
                JobOptions.parse("virtualize", "in", "out", "--pacing", "np", "--max-power", "350")
                        .pacingPlanner(300)
                        .getMaxPowerW());
        assertEquals(
                300,
                JobOptions.parse("virtualize", "in", "out", "--pacing", "np")
                        .pacingPlanner(300)
                        .getMaxPowerW(),
                "the profile's maximum when --max-power is not given");
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class, () -> JobOptions.parse("virtualize", "in", "out", "--pacing", "fast"));
        assertEquals("--pacing: constant or np, got 'fast'", e.getMessage());
        e = assertThrows(
                IllegalArgumentException.class,
                () -> JobOptions.parse("virtualize", "in", "out", "--pacing", "np", "--max-power", "0"));
        assertTrue(e.getMessage().startsWith("--max-power must be in (0, 2500"), e.getMessage());
        e = assertThrows(
                IllegalArgumentException.class,
                () -> JobOptions.parse("virtualize", "in", "out", "--max-power", "300"));
        assertEquals("--max-power is for --pacing np", e.getMessage());
    }

    @Test
    void aBadCommandLineIsRefusedWithTheRule() {
        IllegalArgumentException e = assertThrows(
                IllegalArgumentException.class, () -> JobOptions.parse("virtualize", "in", "out", "--to", "gpx"));
        assertEquals("--to does not apply to virtualize", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> JobOptions.parse("convert", "in", "out"));
        assertTrue(e.getMessage().contains("--to"), e.getMessage());
        e = assertThrows(
                IllegalArgumentException.class, () -> JobOptions.parse("virtualize", "in", "out", "--powr", "3"));
        assertEquals("unknown option --powr", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> JobOptions.parse("virtualize", "out"));
        assertTrue(e.getMessage().contains("IN… OUT"), e.getMessage());
        e = assertThrows(
                IllegalArgumentException.class, () -> JobOptions.parse("virtualize", "in", "out", "--start", "soon"));
        assertTrue(e.getMessage().contains("--start"), e.getMessage());

        JobOptions o = JobOptions.parse("virtualize", "a", "b", "-o", "out", "--power=250", "--wind-speed", "3");
        assertEquals(List.of("a", "b"), o.inputs());
        assertEquals("out", o.output());
        assertEquals(250, o.powerW());
        assertEquals(3, o.windSpeedMs());
        assertEquals(JobOptions.parseStart("2025-06-01"), JobOptions.parseStart("2025-06-01T08:00:00Z"));

        // the tile budget, as the command line's --max-tiles and --tiles-deadline
        io.github.glandais.gpx.elevation.fix.ElevationFixOptions fix = JobOptions.parse(
                        "fix-elevation", "in", "out", "--max-tiles", "5", "--tiles-deadline", "7")
                .withTileBudget(io.github.glandais.gpx.elevation.fix.ElevationFixOptions.defaults());
        assertEquals(5, fix.maxTilesPerDocument());
        assertEquals(java.time.Duration.ofSeconds(7), fix.documentDeadline());
        e = assertThrows(
                IllegalArgumentException.class, () -> JobOptions.parse("climbs", "in", "out", "--max-tiles", "0"));
        assertEquals("--max-tiles must be in [1, 1000000], got 0", e.getMessage());
    }
}
