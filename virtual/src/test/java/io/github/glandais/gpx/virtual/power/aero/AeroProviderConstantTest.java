package io.github.glandais.gpx.virtual.power.aero;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.virtual.Bike;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import java.time.Instant;
import org.junit.jupiter.api.Test;

class AeroProviderConstantTest {

    @Test
    void halfCdARho() {
        Course c = new Course(
                new GPXPath("p", PathType.TRACK),
                Instant.EPOCH,
                new Cyclist(75, 250, 0.6, 0.8, 0.4, 35, 90),
                Bike.getDefault(),
                new PowerProviderConstant(),
                new WindProviderNone(),
                new AeroProviderConstant(),
                Course.defaultPowerProviders(),
                1.1);
        assertEquals(0.8 * 0.4 * 1.1 / 2, new AeroProviderConstant().getAeroCoef(c, null), 1e-15);
    }
}
