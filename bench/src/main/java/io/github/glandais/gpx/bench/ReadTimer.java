package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Times {@link GPXFileReader#read(Path)} of one file the way {@code bench/fastgpx.sh} times
 * fastgpx's {@code load}: the best of 10 loads from the page cache (after 8 s or 400 loads of
 * warm-up, so that the JIT has compiled the reader), one thread. Prints one line: milliseconds, MB/s (10⁶ bytes), points and the channels
 * read.
 *
 * <pre>
 * java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.ReadTimer FILE.gpx [fast|full]
 * </pre>
 */
public final class ReadTimer {

    private ReadTimer() {}

    /**
     * @param args the file, then {@code full} to turn the fast path off
     * @throws IOException if the file cannot be read
     */
    public static void main(String[] args) throws IOException {
        Path file = Path.of(args[0]);
        boolean fast = args.length < 2 || !"full".equals(args[1]);
        GPXFileReader reader = new GPXFileReader().withFastPath(fast);
        GPX gpx = null;
        long warmUntil = System.nanoTime() + 8_000_000_000L;
        for (int i = 0; i < 400 && System.nanoTime() < warmUntil; i++) {
            gpx = reader.read(file);
        }
        long best = Long.MAX_VALUE;
        for (int i = 0; i < 10; i++) {
            long t = System.nanoTime();
            gpx = reader.read(file);
            best = Math.min(best, System.nanoTime() - t);
        }
        long points = 0;
        StringBuilder channels = new StringBuilder();
        for (GPXPath p : gpx.getPaths()) {
            points += p.size();
        }
        if (!gpx.getPaths().isEmpty()) {
            GPXPath p = gpx.getPaths().get(0);
            for (PropertyKeys k : new PropertyKeys[] {
                PropertyKeys.ele,
                PropertyKeys.time,
                PropertyKeys.heartRate,
                PropertyKeys.cadence,
                PropertyKeys.power,
                PropertyKeys.temperature
            }) {
                if (p.has(k)) {
                    channels.append(channels.length() == 0 ? "" : ",").append(k);
                }
            }
        }
        double ms = best / 1e6;
        System.out.printf(
                Locale.ROOT,
                "gpx2web %s: %.1f ms, %.0f MB/s, %d points (lat,lon,%s)%n",
                fast ? "GPXFileReader" : "GPXFileReader (fast path off)",
                ms,
                Files.size(file) / 1e3 / ms,
                points,
                channels);
    }
}
