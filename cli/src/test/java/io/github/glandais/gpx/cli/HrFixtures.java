package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;

/** Generated rides for the {@code hr} command tests. */
final class HrFixtures {

    private HrFixtures() {}

    /**
     * A 1 Hz ride of {@code n} s with a seeded random power (constant over 30 s blocks) and a heart rate
     * following it with a first-order response from {@code hr0}.
     */
    static GPXPath ride(String name, int n, long seed, double hr0, boolean withHr, boolean timed) {
        Random r = new Random(seed);
        double[] levels = new double[n / 30 + 1];
        for (int k = 0; k < levels.length; k++) {
            levels[k] = 80 + 240 * r.nextDouble();
        }
        GPXPath path = new GPXPath(name, PathType.TRACK);
        double hr = hr0;
        for (int i = 0; i < n; i++) {
            int k = path.addPoint(45.0 + i * 8.0 / 111_000, 6.0);
            path.set(PropertyKeys.ele, k, 200);
            if (timed) {
                path.set(PropertyKeys.time, k, 1_700_000_000 + i);
            }
            double p = levels[i / 30];
            path.set(PropertyKeys.power, k, p);
            hr += (90 + 0.25 * p - hr) / 40;
            if (withHr) {
                path.set(PropertyKeys.heartRate, k, Math.round(hr));
            }
        }
        path.computeArrays();
        return path;
    }

    static Path write(Path file, GPXPath path) throws IOException {
        java.nio.file.Files.createDirectories(file.toAbsolutePath().getParent());
        new GPXFileWriter().write(new GPX(path.getName(), List.of(path), List.of()), file);
        return file;
    }
}
