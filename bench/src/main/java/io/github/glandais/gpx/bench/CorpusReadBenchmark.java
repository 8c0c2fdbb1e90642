package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Threads;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Reading every GPX, FIT and TCX file of the corpus ({@code ../shared/testdata}) through {@link
 * TrackFiles#read(Path, GPXFileReader)} with a lenient reader, files from the page cache. One
 * operation is one pass over the whole corpus: the score is passes/s, the {@code bytes} counter
 * gives MB/s and the {@code files} counter files/s (files that are refused, such as the hostile
 * inputs, count: their refusal is read work too). One thread and two threads.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 2, time = 3)
@Measurement(iterations = 3, time = 3)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class CorpusReadBenchmark {

    List<Path> files;
    long totalBytes;
    private final GPXFileReader reader = GPXFileReader.lenient();

    /** Files read and bytes read, as rates. */
    @State(Scope.Thread)
    @org.openjdk.jmh.annotations.AuxCounters(org.openjdk.jmh.annotations.AuxCounters.Type.OPERATIONS)
    public static class Work {
        /** Bytes read. */
        public long bytes;

        /** Files read. */
        public long files;

        /** Clears the counters before each iteration. */
        @Setup(org.openjdk.jmh.annotations.Level.Iteration)
        public void clear() {
            bytes = 0;
            files = 0;
        }
    }

    @Setup
    public void setup() throws IOException {
        Path root = BenchData.corpus().orElseThrow(() -> new IllegalStateException("no corpus"));
        try (Stream<Path> s = Files.walk(root)) {
            files = s.filter(Files::isRegularFile)
                    .filter(p -> {
                        String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
                        return n.endsWith(".gpx") || n.endsWith(".fit") || n.endsWith(".tcx");
                    })
                    .sorted()
                    .collect(Collectors.toList());
        }
        for (Path p : files) {
            totalBytes += Files.size(p);
        }
    }

    private int pass(Work w) {
        int read = 0;
        for (Path p : files) {
            try {
                read += TrackFiles.read(p, reader).getPaths().size();
            } catch (IOException | RuntimeException e) {
                // a refused file (hostile input, truncated FIT): its refusal is the work
            }
        }
        w.bytes += totalBytes;
        w.files += files.size();
        return read;
    }

    /** The whole corpus, one thread. */
    @Benchmark
    @Threads(1)
    public int corpusOneThread(Work w) {
        return pass(w);
    }

    /** The whole corpus, two threads each reading it all (counters are summed over the threads). */
    @Benchmark
    @Threads(2)
    public int corpusTwoThreads(Work w) {
        return pass(w);
    }
}
