package io.github.glandais.gpx.bench;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Turns a JMH JSON result file into the markdown tables of docs/benchmarks.md:
 * {@code java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.BenchReport bench/results.json}.
 *
 * <p>The first table puts ours beside the peer on the same work, with the ratio (how many times
 * faster, or smaller, ours is) and the project's target; the second lists every raw score.
 */
public final class BenchReport {

    private static final String PKG = "io.github.glandais.gpx.bench.";

    private BenchReport() {}

    /** How a row reads its numbers. */
    private enum Metric {
        /** the {@code bytes} counter, in MB/s; higher is better */
        MB_S("MB/s", true),
        /** the average time, ms/op; lower is better */
        MS("ms", false),
        /** a throughput benchmark, shown as ms per op */
        MS_FROM_THRPT("ms", false),
        /** the {@code points} counter or the primary ops/s, in M points/s; higher is better */
        MPOINTS_S("M points/s", true),
        /** the {@code files} counter, files/s; higher is better */
        FILES_S("files/s", true),
        /** the {@code bytesPerPoint} counter; lower is better */
        BYTES_PER_POINT("B/point", false);

        final String unit;
        final boolean higherIsBetter;

        Metric(String unit, boolean higherIsBetter) {
            this.unit = unit;
            this.higherIsBetter = higherIsBetter;
        }
    }

    private record Row(String work, Metric metric, String ours, String peer, String peerName, String target) {}

    private static final List<Row> ROWS = List.of(
            new Row(
                    "Read BWR GPX (10.8 MB, 32 k points), 1 thread",
                    Metric.MB_S,
                    "GpxReadBenchmark.ours",
                    "GpxReadBenchmark.jpx",
                    "jpx 3.2.1",
                    "≥ 100 MB/s"),
            new Row(
                    "Read BWR GPX: against a bare JDK StAX scan",
                    Metric.MB_S,
                    "GpxReadBenchmark.ours",
                    "GpxReadBenchmark.staxScanJdk",
                    "JDK StAX scan, no work",
                    "≥ 1.8 × (issue 22)"),
            new Row(
                    "Read BWR GPX: against a bare Aalto scan",
                    Metric.MB_S,
                    "GpxReadBenchmark.ours",
                    "GpxReadBenchmark.staxScanAalto",
                    "Aalto 1.3 scan, no work",
                    ""),
            new Row(
                    "Read BWR GPX: against a bare Woodstox scan",
                    Metric.MB_S,
                    "GpxReadBenchmark.ours",
                    "GpxReadBenchmark.staxScanWoodstox",
                    "Woodstox 7 scan, no work",
                    ""),
            new Row(
                    "Read BWR GPX, fast path off (the full StAX parser)",
                    Metric.MB_S,
                    "GpxReadBenchmark.oursFullParser",
                    "GpxReadBenchmark.staxScanJdk",
                    "JDK StAX scan, no work",
                    ""),
            new Row(
                    "Read the whole corpus (GPX, FIT, TCX), 1 thread",
                    Metric.MB_S,
                    "CorpusReadBenchmark.corpusOneThread",
                    null,
                    null,
                    ""),
            new Row(
                    "Read the whole corpus, 1 thread, files",
                    Metric.FILES_S,
                    "CorpusReadBenchmark.corpusOneThread",
                    null,
                    null,
                    ""),
            new Row(
                    "Read the whole corpus, 2 threads",
                    Metric.MB_S,
                    "CorpusReadBenchmark.corpusTwoThreads",
                    null,
                    null,
                    ""),
            new Row(
                    "Read the whole corpus, 2 threads, files",
                    Metric.FILES_S,
                    "CorpusReadBenchmark.corpusTwoThreads",
                    null,
                    null,
                    ""),
            new Row(
                    "GPS spike filter on the BWR path read (GpsSpikeFilter.detect), same bytes",
                    Metric.MB_S,
                    "GpxReadBenchmark.spikeDetect",
                    "GpxReadBenchmark.ours",
                    "reading them, cost share",
                    "≤ 5 % of reading"),
            new Row(
                    "Write BWR GPX",
                    Metric.MB_S,
                    "GpxWriteBenchmark.ours",
                    "GpxWriteBenchmark.jpx",
                    "jpx 3.2.1",
                    "≥ 50 MB/s"),
            new Row(
                    "Douglas-Peucker BWR 32 k points, 2-D, 3 m",
                    Metric.MS,
                    "DouglasPeuckerBenchmark.bwrOurs2d",
                    "DouglasPeuckerBenchmark.bwrJts",
                    "JTS 1.20.0",
                    ""),
            new Row(
                    "Douglas-Peucker BWR 32 k points, 3-D ECEF (library default)",
                    Metric.MS,
                    "DouglasPeuckerBenchmark.bwrOurs3d",
                    "DouglasPeuckerBenchmark.bwrJts",
                    "JTS 1.20.0 (2-D)",
                    ""),
            new Row(
                    "Douglas-Peucker 1 M points, 2-D, 3 m",
                    Metric.MS,
                    "DouglasPeuckerBenchmark.synth1mOurs2d",
                    "DouglasPeuckerBenchmark.synth1mJts",
                    "JTS 1.20.0",
                    "≤ 300 ms"),
            new Row(
                    "Douglas-Peucker 1 M points, 3-D ECEF (library default)",
                    Metric.MS,
                    "DouglasPeuckerBenchmark.synth1mOurs3d",
                    "DouglasPeuckerBenchmark.synth1mJts",
                    "JTS 1.20.0 (2-D)",
                    "≤ 300 ms"),
            new Row("Climbs, 20 k-point path", Metric.MS, "ClimbBenchmark.climbs20k", null, null, "≤ 50 ms"),
            new Row(
                    "Smoothing 1 M points: kernel (150 m)",
                    Metric.MS,
                    "SmoothBenchmark.kernelEle150m",
                    null,
                    null,
                    "≤ 50 ms"),
            new Row(
                    "Smoothing 1 M points: smoothEle (kernel + grades)",
                    Metric.MS,
                    "SmoothBenchmark.smoothEle150m",
                    null,
                    null,
                    ""),
            new Row("Smoothing 1 M points: smoothHr (10 s)", Metric.MS, "SmoothBenchmark.smoothHr", null, null, ""),
            new Row("Resampling BWR at 10 m", Metric.MS, "ResampleBenchmark.perDistance10m", null, null, "≤ 100 ms"),
            new Row("Resampling BWR per second", Metric.MS, "ResampleBenchmark.perSecond", null, null, ""),
            new Row(
                    "Elevation lookups, cached tiles, along a track",
                    Metric.MPOINTS_S,
                    "ElevationBenchmark.alongTrack",
                    null,
                    null,
                    "≥ 10 M/s"),
            new Row(
                    "Elevation lookups, cached tiles, random points",
                    Metric.MPOINTS_S,
                    "ElevationBenchmark.random",
                    null,
                    null,
                    ""),
            new Row(
                    "Decode a 512² lossless WebP tile (ImageIO, TwelveMonkeys)",
                    Metric.MS,
                    "WebpDecodeBenchmark.imageIoRead",
                    null,
                    null,
                    "≤ 20 ms"),
            new Row(
                    "Load a tile from the disk cache (decode + Terrarium)",
                    Metric.MS,
                    "WebpDecodeBenchmark.tileSource",
                    null,
                    null,
                    ""),
            new Row(
                    "Read BWR FIT (1.5 MB)",
                    Metric.MB_S,
                    "FitBenchmark.readOurs",
                    "FitBenchmark.decodeGarminSdk",
                    "Garmin SDK decode (the ceiling)",
                    "≥ 0.9 × (issue 22)"),
            new Row("Write BWR FIT activity", Metric.MS_FROM_THRPT, "FitBenchmark.writeActivity", null, null, ""),
            new Row("Write BWR FIT course", Metric.MS_FROM_THRPT, "FitBenchmark.writeCourse", null, null, ""),
            new Row("Heart-rate simulation, 10 h ride", Metric.MS, "HrBenchmark.simulate10h", null, null, "≤ 50 ms"),
            new Row(
                    "Virtual ride alone, 100 km",
                    Metric.MPOINTS_S,
                    "VirtualBenchmark.simulation100km",
                    null,
                    null,
                    "≥ 1 M points/s"),
            new Row(
                    "Whole pipeline, 100 km route, tiles cached",
                    Metric.MS,
                    "PipelineBenchmark.pipeline100km",
                    null,
                    null,
                    "≤ 200 ms"),
            new Row(
                    "Heap of a loaded 1 M-point path (GPX read)",
                    Metric.BYTES_PER_POINT,
                    "MemoryBenchmark.loadedOurs",
                    null,
                    null,
                    "≤ 200 B/point"),
            new Row(
                    "Heap of a loaded 100 k-point path (GPX read)",
                    Metric.BYTES_PER_POINT,
                    "MemoryBenchmark.loadedOurs100k",
                    "MemoryBenchmark.loadedJpx100k",
                    "jpx 3.2.1",
                    ""),
            new Row(
                    "Heap of a built 1 M-point path, 8 recorded columns",
                    Metric.BYTES_PER_POINT,
                    "MemoryBenchmark.builtOurs",
                    null,
                    null,
                    "≤ 200 B/point"));

    /**
     * @param args the JMH JSON result files (later files override earlier ones for the same
     *     benchmark, so a re-run of some benchmarks can be merged in)
     * @throws IOException when a file cannot be read
     */
    public static void main(String[] args) throws IOException {
        if (args.length == 0) {
            System.err.println("usage: BenchReport results.json [more.json...]");
            System.exit(2);
        }
        Map<String, JsonNode> results = new LinkedHashMap<>();
        JsonNode any = null;
        for (String arg : args) {
            for (JsonNode r : new ObjectMapper().readTree(Files.readAllBytes(Path.of(arg)))) {
                results.put(r.get("benchmark").asText().replace(PKG, ""), r);
                any = r;
            }
        }
        StringBuilder out = new StringBuilder();
        if (any != null) {
            out.append(String.format(
                    Locale.ROOT,
                    "JVM: %s %s (%s), JMH %s; %d processors: %s%n%n",
                    any.path("vmName").asText(),
                    any.path("vmVersion").asText(),
                    any.path("jdkVersion").asText(),
                    any.path("jmhVersion").asText(),
                    Runtime.getRuntime().availableProcessors(),
                    cpuModel()));
        }
        out.append("| work | ours | peer | ours vs peer | target |\n|---|---|---|---|---|\n");
        for (Row row : ROWS) {
            Double ours = value(results.get(row.ours()), row.metric());
            if (ours == null) {
                continue;
            }
            Double peer = row.peer() == null ? null : value(results.get(row.peer()), row.metric());
            String ratio = "";
            if (peer != null && peer > 0 && ours > 0 && row.peerName().contains("cost share")) {
                // a step of the peer's work: what share of it this one costs
                ratio = String.format(Locale.ROOT, "costs %.1f %% of reading", 100 * peer / ours);
            } else if (peer != null
                    && peer > 0
                    && ours > 0
                    && (row.peerName().contains("scan") || row.peerName().contains("ceiling"))) {
                // a ceiling, not a competitor: how close ours comes to it
                ratio = String.format(Locale.ROOT, "ours at %.0f %% of it", 100 * ours / peer);
            } else if (peer != null && peer > 0 && ours > 0) {
                double r = row.metric().higherIsBetter ? ours / peer : peer / ours;
                ratio = String.format(
                        Locale.ROOT,
                        "%.2f× %s",
                        r,
                        row.metric() == Metric.BYTES_PER_POINT ? "smaller" : (r >= 1 ? "faster" : "(slower)"));
            }
            out.append("| ")
                    .append(row.work())
                    .append(" | ")
                    .append(format(ours, row.metric()))
                    .append(" | ")
                    .append(peer == null ? "" : format(peer, row.metric()) + " (" + row.peerName() + ")")
                    .append(" | ")
                    .append(ratio)
                    .append(" | ")
                    .append(row.target())
                    .append(" |\n");
        }
        out.append("\n| benchmark | mode | score | error | unit | counters |\n|---|---|---|---|---|---|\n");
        for (Map.Entry<String, JsonNode> e : results.entrySet()) {
            JsonNode pm = e.getValue().get("primaryMetric");
            List<String> counters = new ArrayList<>();
            JsonNode secondary = e.getValue().path("secondaryMetrics");
            secondary
                    .fieldNames()
                    .forEachRemaining(name -> counters.add(String.format(
                            Locale.ROOT,
                            "%s %s %s",
                            name,
                            sig(secondary.get(name).get("score").asDouble()),
                            secondary.get(name).get("scoreUnit").asText())));
            out.append(String.format(
                    Locale.ROOT,
                    "| %s | %s | %s | %s | %s | %s |%n",
                    e.getKey(),
                    e.getValue().get("mode").asText(),
                    sig(pm.get("score").asDouble()),
                    pm.get("scoreError").isNumber()
                            ? "± " + sig(pm.get("scoreError").asDouble())
                            : "",
                    pm.get("scoreUnit").asText(),
                    String.join("; ", counters)));
        }
        System.out.print(out);
    }

    private static Double value(JsonNode r, Metric m) {
        if (r == null) {
            return null;
        }
        JsonNode pm = r.get("primaryMetric");
        double score = pm.get("score").asDouble();
        JsonNode sec = r.path("secondaryMetrics");
        switch (m) {
            case MB_S:
                return sec.has("bytes") ? sec.get("bytes").get("score").asDouble() / 1e6 : null;
            case MS:
                return score;
            case MS_FROM_THRPT:
                return 1000.0 / score;
            case MPOINTS_S:
                return (sec.has("points") ? sec.get("points").get("score").asDouble() : score) / 1e6;
            case FILES_S:
                return sec.has("files") ? sec.get("files").get("score").asDouble() : null;
            case BYTES_PER_POINT:
                return sec.has("bytesPerPoint")
                        ? sec.get("bytesPerPoint").get("score").asDouble()
                        : null;
            default:
                throw new AssertionError(m);
        }
    }

    private static String format(double v, Metric m) {
        return sig(v) + " " + m.unit;
    }

    /** Three significant digits, no exponent. */
    static String sig(double v) {
        double a = Math.abs(v);
        if (a >= 100) {
            return String.format(Locale.ROOT, "%.0f", v);
        }
        if (a >= 10) {
            return String.format(Locale.ROOT, "%.1f", v);
        }
        if (a >= 1) {
            return String.format(Locale.ROOT, "%.2f", v);
        }
        return new java.math.BigDecimal(v).round(new java.math.MathContext(3)).toPlainString();
    }

    private static String cpuModel() {
        try {
            for (String line : Files.readAllLines(Path.of("/proc/cpuinfo"))) {
                if (line.startsWith("model name")) {
                    return line.substring(line.indexOf(':') + 1).trim();
                }
            }
        } catch (IOException | RuntimeException ignored) {
            // not Linux: no CPU model
        }
        return System.getProperty("os.arch");
    }
}
