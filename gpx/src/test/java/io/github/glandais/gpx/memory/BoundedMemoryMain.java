package io.github.glandais.gpx.memory;

import io.github.glandais.gpx.climb.ClimbAnalysis;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Runs one analysis on a generated valid timed ride at the point limit, for {@link
 * BoundedMemoryTest}'s child JVM (run with {@code -Xmx256m}): prints {@code ok OPERATION POINTS}
 * and exits 0, or fails (an {@link OutOfMemoryError} ends the JVM with a non-zero status).
 */
public final class BoundedMemoryMain {

    private BoundedMemoryMain() {}

    /**
     * A ride of {@code n} points 0.8 s (under the 10-day limit at 10^6 points) and {@code stepM} metres apart, heading east at 45°N
     * with rolling hills (up to 400 m of relief): lat, lon, ele, time and the derived columns.
     *
     * @param n points
     * @param stepM metres between points
     * @return the path
     */
    public static GPXPath ride(int n, double stepM) {
        GPXPath path = new GPXPath("long ride", PathType.TRACK);
        double mPerDegLon = 111_319.49 * Math.cos(Math.toRadians(45));
        for (int i = 0; i < n; i++) {
            double d = i * stepM;
            int k = path.addPoint(45.0, 5.0 + d / mPerDegLon);
            path.set(PropertyKeys.ele, k, 500 + 400 * Math.sin(d / 7000.0) + 50 * Math.sin(d / 900.0));
            path.set(PropertyKeys.time, k, 1_717_200_000.0 + i * 0.8);
        }
        path.trimToSize();
        path.computeArrays();
        return path;
    }

    /**
     * @param args the operation ({@code climbs}, {@code perDistance}, {@code perSecond}, {@code
     *     smooth}, {@code fit}, {@code fitRead}) and the number of points
     * @throws Exception on failure
     */
    public static void main(String[] args) throws Exception {
        String op = args[0];
        int n = Integer.parseInt(args[1]);
        GPXPath path = ride(n, 0.88);
        long result;
        switch (op) {
            case "climbs" -> result = ClimbAnalysis.analyse(path).climbs().size();
            case "perDistance" -> {
                new GPXPerDistance().computeOnePointPerDistance(path, 10.0);
                result = path.size();
            }
            case "perSecond" -> {
                new GPXPerSecond().computeOnePointPerSecond(path);
                result = path.size();
            }
            case "smooth" -> {
                new SmoothService().smoothEle(path, 150.0);
                result = path.size();
            }
            case "fit" -> {
                Path file = Files.createTempFile("bounded-memory-", ".fit");
                try {
                    new FitFileWriter().writeActivity(path, file);
                    result = Files.size(file);
                } finally {
                    Files.deleteIfExists(file);
                }
            }
            case "fitRead" -> {
                // the activity of the ride at the point limit, read back with the ride released
                Path file = Files.createTempFile("bounded-memory-", ".fit");
                try {
                    new FitFileWriter().writeActivity(path, file);
                    path = null;
                    result = new FitFileReader().read(file).getPaths().get(0).size();
                } finally {
                    Files.deleteIfExists(file);
                }
            }
            default -> throw new IllegalArgumentException("unknown operation " + op);
        }
        System.out.println("ok " + op + " " + n + " " + result);
    }
}
