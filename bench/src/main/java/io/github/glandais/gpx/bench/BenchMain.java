package io.github.glandais.gpx.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Entry point of {@code java -jar bench/target/benchmarks.jar [JMH options]}: JMH's own command
 * line, after excluding (with a message) the benchmarks whose inputs are missing on this machine:
 * those reading the shared corpus when it is absent, those needing WebP tiles when {@code cwebp} is
 * not installed.
 */
public final class BenchMain {

    /** Benchmarks that read the BWR file or the whole shared corpus (JMH include/exclude regexps). */
    static final List<String> CORPUS_BENCHMARKS = List.of(
            "GpxReadBenchmark",
            "GpxWriteBenchmark",
            "DouglasPeuckerBenchmark\\.bwr",
            "ResampleBenchmark",
            "FitBenchmark",
            "CorpusReadBenchmark");

    /** Benchmarks that generate WebP tiles with cwebp. */
    static final List<String> WEBP_BENCHMARKS =
            List.of("ElevationBenchmark", "WebpDecodeBenchmark", "PipelineBenchmark");

    private BenchMain() {}

    /**
     * @param args JMH command-line options, e.g. {@code -rf json -rff bench/results.json}
     * @throws Exception as JMH's main
     */
    public static void main(String[] args) throws Exception {
        List<String> excluded = new ArrayList<>();
        if (!BenchData.hasBwr()) {
            System.err.println("gpx2web bench: corpus file " + BenchData.BWR
                    + " not found (run from the repository beside shared/testdata, or set -Dgpx2web.testdata=DIR):"
                    + " skipping " + CORPUS_BENCHMARKS);
            excluded.addAll(CORPUS_BENCHMARKS);
        }
        if (!BenchData.hasCwebp()) {
            System.err.println("gpx2web bench: cwebp not found on the PATH (apt-get install webp):" + " skipping "
                    + WEBP_BENCHMARKS);
            excluded.addAll(WEBP_BENCHMARKS);
        }
        List<String> all = new ArrayList<>(Arrays.asList(args));
        if (!excluded.isEmpty()) {
            all.add("-e");
            all.add(String.join("|", excluded));
        }
        org.openjdk.jmh.Main.main(all.toArray(String[]::new));
    }
}
