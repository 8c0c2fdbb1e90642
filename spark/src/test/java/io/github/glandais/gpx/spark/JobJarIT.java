package io.github.glandais.gpx.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.batch.BatchProgressListener;
import io.github.glandais.gpx.batch.BatchRunner;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.zip.ZipFile;
import org.apache.hadoop.conf.Configuration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The job jar as {@code spark-submit} sees it (run by failsafe after {@code package}): a child JVM
 * with only the job jar and what a Spark installation has (Spark, Scala, Hadoop, Jackson, SLF4J),
 * none of gpx2web's own libraries beside it, runs {@code virtualize} and writes the bytes the library
 * writes in this JVM.
 */
class JobJarIT {

    static final String START = "2025-06-01T08:00:00Z";

    @TempDir
    Path tmp;

    /** Entries of the module's classpath that the job jar holds itself, absent from a cluster. */
    private static boolean inTheJobJar(String entry) {
        return entry.contains("/target/")
                || entry.contains("/com/garmin/")
                || entry.contains("/com/twelvemonkeys/")
                || entry.contains("/com/github/ben-manes/")
                || entry.contains("/com/github/haifengl/")
                || entry.contains("/org/jspecify/")
                || entry.contains("/org/bytedeco/");
    }

    @Test
    void theJobJarRunsBesideSparkAloneAndWritesTheLibrarysBytes() throws Exception {
        Path jar = Path.of("target/gpx2web-spark-job.jar");
        assertTrue(Files.isRegularFile(jar), "run after package: " + jar);
        try (ZipFile zip = new ZipFile(jar.toFile())) {
            assertTrue(zip.getEntry("io/github/glandais/gpx/spark/GpxSparkJob.class") != null);
            assertTrue(zip.getEntry("io/github/glandais/gpx/virtual/GPXEnhancer.class") != null);
            assertTrue(
                    zip.stream().anyMatch(e -> e.getName().startsWith("io/github/glandais/gpx/spark/shaded/jackson/")));
            assertFalse(zip.stream().anyMatch(e -> e.getName().startsWith("org/apache/spark/")), "no Spark inside");
            assertFalse(
                    zip.stream().anyMatch(e -> e.getName().startsWith("com/fasterxml/jackson/")), "Jackson relocated");
            // the readers' XML parser travels with the job, without its StAX service registration
            // (XMLInputFactory.newFactory() on the cluster stays the cluster's)
            assertTrue(zip.getEntry("com/fasterxml/aalto/stax/InputFactoryImpl.class") != null, "Aalto inside");
            assertTrue(zip.getEntry("META-INF/services/javax.xml.stream.XMLInputFactory") == null, "no StAX service");
            assertFalse(zip.stream().anyMatch(e -> e.getName().startsWith("org/slf4j/")), "the cluster's SLF4J");
        }

        List<String> cluster = Arrays.stream(
                        Files.readString(Path.of("target/classpath.txt")).trim().split(":"))
                .filter(e -> !inTheJobJar(e))
                .toList();
        Path in = tmp.resolve("in");
        Files.createDirectories(in.resolve("sub"));
        Files.copy(Path.of("../samples/col-de-l-exemple.gpx"), in.resolve("a.gpx"));
        Files.copy(Path.of("../samples/col-de-l-exemple.gpx"), in.resolve("sub/b.gpx"));
        Path out = tmp.resolve("out");

        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.add("-Xmx1g");
        command.addAll(
                Arrays.asList(System.getProperty("spark.jvm.args", "").trim().split("\\s+")));
        command.addAll(List.of(
                "-Dspark.master=local[2]",
                "-Dspark.ui.enabled=false",
                "-Dspark.driver.host=127.0.0.1",
                "-Dspark.driver.bindAddress=127.0.0.1",
                "-Dlog4j2.configurationFile="
                        + Path.of("conf/log4j2.properties").toAbsolutePath(),
                "-cp",
                jar.toAbsolutePath() + ":" + String.join(":", cluster),
                "io.github.glandais.gpx.spark.GpxSparkJob",
                "virtualize",
                in.toString(),
                out.toString(),
                "--no-elevation-fix",
                "--start",
                START));
        Path log = tmp.resolve("job.log");
        ProcessBuilder pb =
                new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile());
        pb.environment().put("SPARK_LOCAL_IP", "127.0.0.1");
        Process p = pb.start();
        if (!p.waitFor(5, TimeUnit.MINUTES)) {
            p.destroyForcibly();
        }
        String output = Files.readString(log);
        assertEquals(0, p.exitValue(), output);
        assertTrue(output.contains("2 files: 2 ok, 0 failed"), output);

        Path expectedOut = tmp.resolve("expected");
        JobOptions options =
                JobOptions.parse("virtualize", in.toString(), "OUT", "--no-elevation-fix", "--start", START);
        new BatchRunner(1, BatchProgressListener.NONE)
                .run(
                        List.of(in),
                        expectedOut,
                        FileOperations.of(options, new Configuration()).asBatchOperation());
        Map<String, byte[]> expected = SparkTesting.files(expectedOut);
        Map<String, byte[]> actual = SparkTesting.files(out);
        assertEquals(List.of("a.fit", "a.gpx", "sub/b.fit", "sub/b.gpx"), new ArrayList<>(actual.keySet()));
        assertEquals(expected.keySet(), actual.keySet());
        for (String name : expected.keySet()) {
            assertArrayEquals(expected.get(name), actual.get(name), name);
        }
    }
}
