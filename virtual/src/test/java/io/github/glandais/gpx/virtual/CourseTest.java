package io.github.glandais.gpx.virtual;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.virtual.power.aero.AeroPowerProvider;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import io.github.glandais.gpx.virtual.power.grav.GravPowerProvider;
import io.github.glandais.gpx.virtual.power.rolling.RollingResistancePowerProvider;
import io.github.glandais.gpx.virtual.power.rolling.WheelBearingsPowerProvider;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;

class CourseTest {

    @Test
    void defaultCourseHasTheFourResistancesAndSeaLevelAir() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        Instant start = Instant.parse("2024-01-01T08:00:00Z");
        Course c = Course.getDefault(path, start);
        assertSame(path, c.getPath());
        assertEquals(start, c.getStart());
        assertEquals(1.225, c.getRho());
        assertEquals(Cyclist.getDefault(), c.getCyclist());
        assertEquals(Bike.getDefault(), c.getBike());
        assertTrue(c.getCyclistPowerProvider() instanceof PowerProviderConstant);
        assertTrue(c.getWindProvider() instanceof WindProviderNone);
        assertTrue(c.getAeroProvider() instanceof AeroProviderConstant);
        List<Class<?>> kinds =
                c.getPowerProviders().stream().<Class<?>>map(Object::getClass).toList();
        assertEquals(
                List.of(
                        RollingResistancePowerProvider.class,
                        WheelBearingsPowerProvider.class,
                        GravPowerProvider.class,
                        AeroPowerProvider.class),
                kinds);
    }

    @Test
    void withPathKeepsEverythingElse() {
        Course c = Course.getDefault(new GPXPath("a", PathType.TRACK), Instant.EPOCH)
                .withPowerProviders(List.of(new GravPowerProvider()));
        GPXPath other = new GPXPath("b", PathType.ROUTE);
        Course d = c.withPath(other, Instant.EPOCH.plusSeconds(86_400));
        assertSame(other, d.getPath());
        assertEquals(1, d.getPowerProviders().size());
        assertEquals(86_400, d.getStart().getEpochSecond());
    }

    @Test
    void rejectsNullsAndBadDensity() {
        GPXPath path = new GPXPath("p", PathType.TRACK);
        assertThrows(NullPointerException.class, () -> Course.getDefault(path, null));
        assertThrows(
                IllegalArgumentException.class,
                () -> new Course(
                        path,
                        Instant.EPOCH,
                        Cyclist.getDefault(),
                        Bike.getDefault(),
                        new PowerProviderConstant(),
                        new WindProviderNone(),
                        new AeroProviderConstant(),
                        List.of(),
                        -1));
    }
}
