package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderConstant;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import java.time.Instant;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class OptimalSpeedsTest {

    private static final double K = 0.7 * 0.5 * 1.225 / 2;

    private static Course course() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        path.addPoint(45, 6);
        return Course.getDefault(path, Instant.EPOCH);
    }

    private static Point at(double grade, double bearing) {
        Point p = new Point(45, 6);
        p.setGrade(grade);
        p.setBearing(bearing);
        return p;
    }

    @ParameterizedTest
    @CsvSource({"280,0", "280,0.08", "280,-0.04", "280,-0.15", "150,0.25", "500,0.01", "1,0"})
    void solvesTheSteadyPowerBalance(double power, double grade) {
        double expected = TestPaths.steadySpeed(power, 0.976, 80, 0.004, grade, K);
        double got = course().getOptimalSpeeds().getOptimalSpeedMs(at(grade, 0), power);
        assertEquals(expected, got, 1e-9 * expected);
    }

    @Test
    void zeroPowerGivesZeroSpeed() {
        assertEquals(0.0, course().getOptimalSpeeds().getOptimalSpeedMs(at(0.05, 0), 0));
        assertEquals(0.0, course().getOptimalSpeeds().getOptimalSpeedMs(at(0.05, 0), Double.NaN));
    }

    @Test
    void missingGradeIsFlatAndMemoDoesNotMixLocations() {
        OptimalSpeeds speeds = course().getOptimalSpeeds();
        double flat = speeds.getOptimalSpeedMs(at(0, 0), 280);
        double climb = speeds.getOptimalSpeedMs(at(0.08, 0), 280);
        assertEquals(flat, speeds.getOptimalSpeedMs(at(Double.NaN, 0), 280));
        assertEquals(climb, speeds.getOptimalSpeedMs(at(0.08, 0), 280));
        assertEquals(flat, speeds.getOptimalSpeedMs(at(0, 0), 280));
    }

    @Test
    void headwindLowersTheOptimalSpeedByIsvan() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        path.addPoint(45, 6);
        Course c = new Course(
                path,
                Instant.EPOCH,
                Cyclist.getDefault(),
                Bike.getDefault(),
                new PowerProviderConstant(),
                new WindProviderConstant(4, Math.PI / 2),
                new AeroProviderConstant());
        double a = 80 * 9.8 * 0.004;
        // riding east into an east wind
        double expected =
                TestPaths.solve(v -> a * v + v * (91 + 8.7 * v) / 1000 + K * (v + 4) * (v + 4) * v, 280 * 0.976);
        assertEquals(expected, c.getOptimalSpeeds().getOptimalSpeedMs(at(0, Math.PI / 2), 280), 1e-7 * expected);
    }
}
