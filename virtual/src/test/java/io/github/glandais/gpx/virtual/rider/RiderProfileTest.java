package io.github.glandais.gpx.virtual.rider;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.CourseFactory;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderAirDensity;
import io.github.glandais.gpx.virtual.power.aero.AeroProviderConstant;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RiderProfileTest {

    private static RiderProfile sample() throws Exception {
        return RiderProfile.defaults()
                .withMassKg(72, "option --mass")
                .withResistanceFactor(0.91, "calibrate timematch on ride.fit")
                .withMaxPowerW(900, "option --max-power")
                .withAirDensity(AirDensityRule.fixed(1.1), "option --air-density")
                .withCalibration(new RiderProfile.Calibration(
                        "timematch", "ride.fit", Map.of("errorPct", 0.2), List.of("a warning")))
                .withHeartRateModel(new ObjectMapper().readTree("{\"kind\":\"personal\",\"a\":[1,2]}"));
    }

    @Test
    void roundTripsThroughAFile(@TempDir Path dir) throws Exception {
        RiderProfile p = sample();
        Path f = dir.resolve("rider.json");
        p.write(f);
        RiderProfile back = RiderProfile.read(f);
        assertEquals(p, back);
        assertEquals("option --mass", back.source("massKg"));
        assertEquals("default", back.source("crr"));
        assertTrue(Double.isNaN(back.thresholdPowerW()));
        assertEquals(2, back.heartRateModel().get("a").size());
        assertTrue(Files.readString(f).contains("\"format\" : \"gpx2web-rider-profile\""));
    }

    @Test
    void leftOutValuesAreTheDefaults() throws Exception {
        RiderProfile p =
                RiderProfile.fromJson("{\"format\":\"gpx2web-rider-profile\",\"version\":1,\"massKg\":70}", "x");
        assertEquals(70, p.massKg());
        assertEquals(RiderProfile.defaults().cdAM2(), p.cdAM2());
        assertEquals(AirDensityRule.Mode.FILE, p.airDensity().mode());
        assertNull(p.calibration());
        assertNull(p.heartRateModel());
    }

    @Test
    void refusesOtherFormatsVersionsUnknownFieldsAndBadValues() {
        String v = "{\"format\":\"gpx2web-rider-profile\",\"version\":";
        RiderProfileFormatException e = assertThrows(
                RiderProfileFormatException.class, () -> RiderProfile.fromJson("{\"format\":\"hr\"}", "f.json"));
        assertTrue(e.getMessage().startsWith("f.json: \"format\" must be"), e.getMessage());
        e = assertThrows(RiderProfileFormatException.class, () -> RiderProfile.fromJson(v + "2}", "f.json"));
        assertTrue(e.getMessage().contains("unsupported \"version\" 2"), e.getMessage());
        e = assertThrows(
                RiderProfileFormatException.class, () -> RiderProfile.fromJson(v + "1,\n\"mass\":3}", "f.json"));
        assertTrue(e.getMessage().contains("line 2"), e.getMessage());
        e = assertThrows(
                RiderProfileFormatException.class, () -> RiderProfile.fromJson(v + "1,\"massKg\":1e308}", "f"));
        assertTrue(e.getMessage().contains("massKg"), e.getMessage());
        e = assertThrows(
                RiderProfileFormatException.class,
                () -> RiderProfile.fromJson(v + "1,\"airDensity\":{\"rule\":\"moon\"}}", "f"));
        assertTrue(e.getMessage().contains("airDensity.rule"), e.getMessage());
        assertThrows(RiderProfileFormatException.class, () -> RiderProfile.fromJson("", "f"));
        assertThrows(
                IllegalArgumentException.class, () -> RiderProfile.defaults().withCrr(0.5, "x"));
    }

    @Test
    void courseFactoryRidesTheProfile() throws Exception {
        RiderProfile p = sample().withCdAM2(0.3, "option --cd/--area");
        Course c = CourseFactory.of(p).create(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        assertEquals(72, c.getCyclist().massKg());
        assertEquals(0.3 * 0.91, c.getCyclist().getCd() * c.getCyclist().getA(), 1e-12);
        assertEquals(0.004 * 0.91, c.getBike().getCrr(), 1e-12);
        assertEquals(1.1, c.getRho());
        assertTrue(c.getAeroProvider() instanceof AeroProviderConstant);
        Course f = CourseFactory.of(RiderProfile.defaults()).create(new GPXPath("p", PathType.TRACK), Instant.EPOCH);
        assertTrue(f.getAeroProvider() instanceof AeroProviderAirDensity);
        assertEquals(1.225, f.getRho());
    }

    @Test
    void airDensityFromTemperatureAndElevation() {
        assertEquals(1.225, AirDensityRule.densityKgM3(15, 0), 0.001);
        assertEquals(1.050, AirDensityRule.densityKgM3(25, 1_000), 0.001);
        assertEquals(1.014, AirDensityRule.densityKgM3(0, 2_000), 0.001);
        assertTrue(Double.isNaN(AirDensityRule.densityKgM3(Double.NaN, 0)));
    }
}
