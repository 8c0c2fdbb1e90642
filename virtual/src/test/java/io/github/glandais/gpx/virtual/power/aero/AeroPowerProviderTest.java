package io.github.glandais.gpx.virtual.power.aero;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Bike;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderConstant;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class AeroPowerProviderTest {

    private static final double K = 0.7 * 0.5 * 1.225 / 2;

    @Test
    void stillAirIsCubic() {
        Course c = Course.getDefault(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        Point p = new Point(45, 6);
        p.setSpeed(10);
        p.setBearing(1.0);
        assertEquals(-K * 1000, new AeroPowerProvider().getPowerW(c, p), 1e-9);
    }

    @Test
    void isvanHeadTailAndCrossWind() {
        double u = 10;
        double w = 5;
        // riding north (bearing 0), wind from the north: headwind, alpha = 0
        assertEquals(-K * (u + w) * (u + w) * u, AeroPowerProvider.computePAirWithWind(K, u, 0, w, 0), 1e-9);
        // wind from the south: tailwind
        assertEquals(-K * (u - w) * (u - w) * u, AeroPowerProvider.computePAirWithWind(K, u, 0, w, Math.PI), 1e-9);
        // riding east (bearing π/2) into an east wind (from π/2)
        assertEquals(
                -K * (u + w) * (u + w) * u,
                AeroPowerProvider.computePAirWithWind(K, u, Math.PI / 2, w, Math.PI / 2),
                1e-9);
        // crosswind: l1 = u, l3 = u² + w², λ = l4 + 1.2 (1 − l4)
        double l3 = u * u + w * w;
        double l4 = u * u / l3;
        double lambda = l4 + 1.2 * (1 - l4);
        assertEquals(
                -K * lambda * Math.sqrt(l3) * u * u,
                AeroPowerProvider.computePAirWithWind(K, u, 0, w, Math.PI / 2),
                1e-9);
        // a tailwind faster than the rider pushes
        assertEquals(K * 9 * 2, AeroPowerProvider.computePAirWithWind(K, 2, 0, 5, Math.PI), 1e-9);
        // no apparent wind
        assertEquals(0.0, AeroPowerProvider.computePAirWithWind(K, 5, 0, 5, Math.PI), 1e-12);
    }

    @Test
    void usesTheCourseWind() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        Course c = new Course(
                path,
                Instant.EPOCH,
                Cyclist.getDefault(),
                Bike.getDefault(),
                new PowerProviderConstant(),
                new WindProviderConstant(3, 0),
                new AeroProviderConstant());
        Point p = new Point(45, 6);
        p.setSpeed(7);
        p.setBearing(0);
        assertEquals(-K * 100 * 7, new AeroPowerProvider().getPowerW(c, p), 1e-9);
    }
}
