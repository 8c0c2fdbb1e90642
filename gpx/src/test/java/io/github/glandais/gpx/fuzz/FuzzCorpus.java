package io.github.glandais.gpx.fuzz;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.fit.FitFileType;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * Seed inputs of the fuzzers: every GPX and FIT file of the shared corpus ({@code
 * ../shared/testdata/gpx}, {@code ../shared/testdata/fit}, read at test time, never copied),
 * larger files cut to their first bytes, plus a few generated files so that the fuzzers run without
 * the corpus too.
 */
public final class FuzzCorpus {

    private FuzzCorpus() {}

    /**
     * @param maxBytes the most bytes of a seed (larger files are cut)
     * @return GPX seeds
     */
    public static List<byte[]> gpx(int maxBytes) {
        List<byte[]> seeds = new ArrayList<>(corpus("gpx", ".gpx", maxBytes));
        seeds.addAll(generatedGpx());
        return seeds;
    }

    /**
     * @param maxBytes the most bytes of a seed (larger files are cut)
     * @return TCX seeds: the corpus's {@code .tcx} files and our own fixtures ({@code
     *     src/test/resources/tcx}: activities, laps, a course with course points, positionless)
     */
    public static List<byte[]> tcx(int maxBytes) {
        List<byte[]> seeds = new ArrayList<>(corpus("tcx", ".tcx", maxBytes));
        for (String name : new String[] {"multi-activity-course.tcx", "multi-lap.tcx", "positionless.tcx"}) {
            try (java.io.InputStream in = FuzzCorpus.class.getResourceAsStream("/tcx/" + name)) {
                seeds.add(in.readAllBytes());
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return seeds;
    }

    /**
     * @param maxBytes the most bytes of a seed (larger files are cut)
     * @return FIT seeds
     */
    public static List<byte[]> fit(int maxBytes) {
        List<byte[]> seeds = new ArrayList<>(corpus("fit", ".fit", maxBytes));
        seeds.addAll(generatedFit());
        return seeds;
    }

    private static List<byte[]> corpus(String folder, String extension, int maxBytes) {
        if (TestData.root().isEmpty()) {
            return List.of();
        }
        Path dir = TestData.root().get().resolve(folder);
        if (!Files.isDirectory(dir)) {
            return List.of();
        }
        List<byte[]> seeds = new ArrayList<>();
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path f : files.filter(p ->
                            p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(extension))
                    .sorted()
                    .toList()) {
                byte[] b = Files.readAllBytes(f);
                seeds.add(b.length <= maxBytes ? b : Arrays.copyOf(b, maxBytes));
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return seeds;
    }

    /**
     * When Jazzer fuzzes ({@code JAZZER_FUZZ} set), copies seeds into its generated corpus {@code
     * .cifuzz-corpus/<class>/<method>/} of the module (ignored by git; files already there are kept).
     *
     * @param testClass the class of the {@code @FuzzTest}
     * @param method the {@code @FuzzTest} method
     * @param seeds the seeds, only read when fuzzing
     * @throws IOException when the folder cannot be written
     */
    public static void seedJazzer(Class<?> testClass, String method, java.util.function.Supplier<List<byte[]>> seeds)
            throws IOException {
        String fuzz = System.getenv("JAZZER_FUZZ");
        if (fuzz == null || fuzz.isBlank() || fuzz.equals("0")) {
            return;
        }
        Path dir = Path.of(".cifuzz-corpus", testClass.getName(), method);
        Files.createDirectories(dir);
        List<byte[]> list = seeds.get();
        for (int i = 0; i < list.size(); i++) {
            Path file = dir.resolve(String.format(Locale.ROOT, "seed-%03d", i));
            if (!Files.exists(file)) {
                Files.write(file, list.get(i));
            }
        }
    }

    /** @return a timed track with every extension, and a small route, as the writer writes them */
    static List<byte[]> generatedGpx() {
        GPX gpx = new GPX("seed", new ArrayList<>(List.of(track(60), route())), new ArrayList<>());
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            new GPXFileWriter().write(gpx, out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        String gpx10 = "<?xml version=\"1.0\"?><gpx version=\"1.0\" xmlns=\"http://www.topografix.com/GPX/1/0\">"
                + "<name>r</name><rte><rtept lat=\"45\" lon=\"6\"><ele>1000</ele><speed>5</speed></rtept>"
                + "<rtept lat=\"45.01\" lon=\"6.01\"><ele>1100</ele></rtept></rte>"
                + "<wpt lat=\"45\" lon=\"6\"><name>w</name></wpt></gpx>";
        return List.of(out.toByteArray(), gpx10.getBytes(StandardCharsets.UTF_8));
    }

    /** @return an activity and a course written by {@link FitFileWriter} */
    static List<byte[]> generatedFit() {
        FitFileWriter w = new FitFileWriter(
                java.time.Clock.fixed(java.time.Instant.parse("2024-06-01T00:00:00Z"), java.time.ZoneOffset.UTC));
        return List.of(w.toBytes(track(60), FitFileType.ACTIVITY), w.toBytes(track(20), FitFileType.COURSE));
    }

    private static GPXPath track(int n) {
        GPXPath p = new GPXPath("seed track", PathType.TRACK);
        for (int i = 0; i < n; i++) {
            int k = p.addPoint(45 + i * 2e-4, 6 + i * 1e-4);
            p.set(PropertyKeys.ele, k, 1000 + 3 * Math.sin(i / 5.0) + i * 0.8);
            p.set(PropertyKeys.time, k, 1_717_228_800.0 + 2 * i);
            p.set(PropertyKeys.heartRate, k, 120 + i % 30);
            p.set(PropertyKeys.power, k, 150 + i % 50);
            p.set(PropertyKeys.cadence, k, 85);
            p.set(PropertyKeys.temperature, k, 21.5);
        }
        p.computeArrays();
        return p;
    }

    private static GPXPath route() {
        GPXPath p = new GPXPath("seed route", PathType.ROUTE);
        for (int i = 0; i < 10; i++) {
            int k = p.addPoint(44 - i * 1e-3, 5);
            p.set(PropertyKeys.ele, k, 500 - i);
        }
        p.computeArrays();
        return p;
    }
}
