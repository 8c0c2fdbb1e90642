package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.lang.management.CompilationMXBean;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalTime;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Times {@link GPXFileReader#read(Path)} of one file the way {@code bench/fastgpx.sh} times
 * fastgpx's {@code load}, one thread, after a warm-up that lasts until the JIT is done (at least 200
 * reads and then no compilation for 3 s, at most 90 s: on a loaded machine a fixed number of reads
 * left parts of the read in C1's profiling code, e.g. {@code GPXPath.computeArrays}' loop reached
 * C2 only after 13 s).
 *
 * <pre>
 * java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.ReadTimer FILE.gpx [fast|full] [cpu N]
 * java -cp bench/target/benchmarks.jar io.github.glandais.gpx.bench.ReadTimer FILE.gpx fast rounds R N PEER...
 * </pre>
 *
 * <p>Without {@code cpu}: the best wall time of 10 reads of the file from the page cache; prints
 * milliseconds, MB/s (10⁶ bytes), points and the channels read. With {@code cpu N}, on a loaded
 * machine: the best of N thread CPU times ({@link ThreadMXBean#getCurrentThreadCpuTime()}) of {@link
 * GPXFileReader#read(java.io.InputStream, String)} on the file's bytes from memory.
 *
 * <p>With {@code rounds R N PEER...}: R rounds, each the best of N wall times of {@code read(Path)}
 * (with their CPU time) and the best of N CPU times from memory, then the command {@code PEER...}
 * run once, whose output must hold {@code wall X ms} and {@code cpu Y ms} (the peer's own best of
 * its loads: {@code bench/fastgpx.sh} passes fastgpx's). Each round prints one line with both, in
 * the same minute, and the last line gives the best of every round for each: on a machine shared
 * with other work, only such interleaved best-of-many pairs compare.
 */
public final class ReadTimer {

    private static final Pattern PEER_WALL = Pattern.compile("wall ([0-9.]+) ms");
    private static final Pattern PEER_CPU = Pattern.compile("cpu ([0-9.]+) ms");

    private ReadTimer() {}

    /**
     * @param args the file, then {@code full} to turn the fast path off, then {@code cpu N} or
     *     {@code rounds R N PEER...}
     * @throws IOException if the file cannot be read
     * @throws InterruptedException if interrupted while the peer runs
     */
    public static void main(String[] args) throws IOException, InterruptedException {
        Path file = Path.of(args[0]);
        boolean fast = args.length < 2 || !"full".equals(args[1]);
        GPXFileReader reader = new GPXFileReader().withFastPath(fast);
        byte[] bytes = Files.readAllBytes(file);
        GPX gpx = warmUp(reader, file, bytes);
        String mode = args.length >= 3 ? args[2] : "";
        if ("rounds".equals(mode)) {
            rounds(reader, file, bytes, Integer.parseInt(args[3]), Integer.parseInt(args[4]), args, 5);
            return;
        }
        boolean cpu = "cpu".equals(mode) && args.length >= 4;
        long best;
        if (cpu) {
            best = bestCpuFromMemory(reader, file, bytes, Integer.parseInt(args[3]));
        } else {
            best = bestWall(reader, file, 10)[0];
        }
        double ms = best / 1e6;
        System.out.printf(
                Locale.ROOT,
                "gpx2web %s%s: %.1f ms, %.0f MB/s, %d points (lat,lon,%s)%n",
                fast ? "GPXFileReader" : "GPXFileReader (fast path off)",
                cpu ? " CPU time" : "",
                ms,
                bytes.length / 1e3 / ms,
                points(gpx),
                channels(gpx));
    }

    /** Reads until the JIT has compiled the reader: ≥ 200 reads, then 3 s without compilation (≤ 90 s). */
    private static GPX warmUp(GPXFileReader reader, Path file, byte[] bytes) throws IOException {
        CompilationMXBean jit = ManagementFactory.getCompilationMXBean();
        boolean monitored = jit != null && jit.isCompilationTimeMonitoringSupported();
        long start = System.nanoTime();
        long lastChange = start;
        long compileMs = monitored ? jit.getTotalCompilationTime() : 0;
        GPX gpx = null;
        for (int i = 0; ; i++) {
            gpx = (i & 1) == 0 ? reader.read(file) : reader.read(new ByteArrayInputStream(bytes), file.toString());
            long now = System.nanoTime();
            if (monitored) {
                long c = jit.getTotalCompilationTime();
                if (c != compileMs) {
                    compileMs = c;
                    lastChange = now;
                }
            }
            boolean quiet = monitored ? now - lastChange > 3_000_000_000L : i >= 400;
            if ((i >= 200 && quiet) || now - start > 90_000_000_000L) {
                return gpx;
            }
        }
    }

    /** @return the best wall time of n reads of the file, and the CPU time of that read, ns */
    private static long[] bestWall(GPXFileReader reader, Path file, int n) throws IOException {
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        long best = Long.MAX_VALUE;
        long cpuOfBest = 0;
        for (int i = 0; i < n; i++) {
            long c = mx.getCurrentThreadCpuTime();
            long t = System.nanoTime();
            reader.read(file);
            long wall = System.nanoTime() - t;
            long cpu = mx.getCurrentThreadCpuTime() - c;
            if (wall < best) {
                best = wall;
                cpuOfBest = cpu;
            }
        }
        return new long[] {best, cpuOfBest};
    }

    /** @return the best thread CPU time of n reads of the bytes from memory, ns */
    private static long bestCpuFromMemory(GPXFileReader reader, Path file, byte[] bytes, int n) throws IOException {
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        long best = Long.MAX_VALUE;
        for (int i = 0; i < n; i++) {
            long t = mx.getCurrentThreadCpuTime();
            reader.read(new ByteArrayInputStream(bytes), file.toString());
            best = Math.min(best, mx.getCurrentThreadCpuTime() - t);
        }
        return best;
    }

    private static void rounds(
            GPXFileReader reader, Path file, byte[] bytes, int rounds, int n, String[] args, int peerAt)
            throws IOException, InterruptedException {
        List<String> peer = new ArrayList<>(List.of(args).subList(peerAt, args.length));
        System.out.printf(
                Locale.ROOT,
                "%-8s %-15s | %-27s | %-30s | %s%n",
                "UTC",
                "load (1 min)",
                "peer: wall, cpu (ms)",
                "gpx2web: wall (its cpu), cpu",
                "gpx2web / peer, cpu");
        double bestPeerWall = Double.MAX_VALUE;
        double bestPeerCpu = Double.MAX_VALUE;
        long bestWall = Long.MAX_VALUE;
        long bestCpu = Long.MAX_VALUE;
        DateTimeFormatter hms = DateTimeFormatter.ofPattern("HH:mm:ss", Locale.ROOT);
        for (int r = 0; r < rounds; r++) {
            String load = load();
            long[] wall = bestWall(reader, file, n);
            long cpu = bestCpuFromMemory(reader, file, bytes, n);
            double[] p = peer.isEmpty() ? new double[] {Double.NaN, Double.NaN} : runPeer(peer);
            bestWall = Math.min(bestWall, wall[0]);
            bestCpu = Math.min(bestCpu, cpu);
            bestPeerWall = Math.min(bestPeerWall, p[0]);
            bestPeerCpu = Math.min(bestPeerCpu, p[1]);
            System.out.printf(
                    Locale.ROOT,
                    "%-8s %-15s | %10.1f %14.1f  | %9.1f (%5.1f) %12.1f   | %.2f%n",
                    LocalTime.now(ZoneOffset.UTC).format(hms),
                    load,
                    p[0],
                    p[1],
                    wall[0] / 1e6,
                    wall[1] / 1e6,
                    cpu / 1e6,
                    cpu / 1e6 / p[1]);
        }
        System.out.printf(
                Locale.ROOT,
                "best of %d rounds: peer wall %.1f ms, cpu %.1f ms; gpx2web wall %.1f ms (%.0f MB/s), cpu %.1f ms"
                        + " (%.0f MB/s); gpx2web cpu / peer cpu %.2f, wall / wall %.2f%n",
                rounds,
                bestPeerWall,
                bestPeerCpu,
                bestWall / 1e6,
                bytes.length / 1e3 / (bestWall / 1e6),
                bestCpu / 1e6,
                bytes.length / 1e3 / (bestCpu / 1e6),
                bestCpu / 1e6 / bestPeerCpu,
                bestWall / 1e6 / bestPeerWall);
    }

    /** Runs the peer's timing once: its wall and CPU figures, ms (NaN when it printed none). */
    private static double[] runPeer(List<String> command) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        String out;
        try (InputStream in = p.getInputStream()) {
            out = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        int code = p.waitFor();
        if (code != 0) {
            throw new IOException("peer " + command + " failed (exit " + code + "): " + out.strip());
        }
        return new double[] {number(PEER_WALL.matcher(out)), number(PEER_CPU.matcher(out))};
    }

    private static double number(Matcher m) {
        return m.find() ? Double.parseDouble(m.group(1)) : Double.NaN;
    }

    private static String load() throws IOException {
        String[] f = Files.readString(Path.of("/proc/loadavg")).split(" ");
        return f[0] + " " + f[1] + " " + f[2];
    }

    private static long points(GPX gpx) {
        long points = 0;
        for (GPXPath p : gpx.getPaths()) {
            points += p.size();
        }
        return points;
    }

    private static String channels(GPX gpx) {
        StringBuilder channels = new StringBuilder();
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
        return channels.toString();
    }
}
