package io.github.glandais.gpx.io.fit;

import com.garmin.fit.DateTime;
import com.garmin.fit.Field;
import com.garmin.fit.FileEncoder;
import com.garmin.fit.FileIdMesg;
import com.garmin.fit.Fit;
import com.garmin.fit.Manufacturer;
import com.garmin.fit.Mesg;
import com.garmin.fit.Profile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Writes a small FIT Locations file (a device's saved places) with the Garmin SDK's own encoder, at
 * test time: {@code file_id} of type 8 (locations), then one {@code location} message (global
 * number 29) per place, its fields as the FIT profile defines them (see {@link FitLocations}). The
 * SDK's Java profile has no class for this message, so it is built field by field.
 */
final class FitLocationsFixture {

    /** A place to write: altitude NaN for none, name {@code null} for none. */
    record Place(String name, double latDeg, double lonDeg, double altitudeM, String description) {}

    static final Place[] PLACES = {
        new Place("Col du Galibier", 45.0641, 6.4078, 2642, "summit"),
        new Place("Fontaine", 45.1885, 5.7245, 212.4, null),
        new Place(null, -33.8568, 151.2153, Double.NaN, "no name, no altitude"),
    };

    /** 2024-06-01T08:00:00Z in FIT seconds. */
    static final long CREATED_FIT_S = 1_717_228_800L - 631_065_600L;

    private FitLocationsFixture() {}

    /** A message the SDK's profile does not describe (its constructor is protected). */
    private static final class RawMesg extends Mesg {
        RawMesg(String name, int num) {
            super(name, num);
        }
    }

    /** A field the SDK's profile does not describe (its constructor is protected). */
    private static final class RawField extends Field {
        RawField(String name, int num, int baseType, double scale, double offset) {
            super(name, num, baseType, scale, offset, "", false, Profile.Type.ENUM);
        }
    }

    static Path write(Path file, Place... places) throws IOException {
        Files.deleteIfExists(file);
        FileEncoder encoder = new FileEncoder(file.toFile(), Fit.ProtocolVersion.V2_0);
        try {
            FileIdMesg id = new FileIdMesg();
            id.setFieldValue(FileIdMesg.TypeFieldNum, (short) FitLocations.LOCATIONS_FILE_TYPE);
            id.setManufacturer(Manufacturer.DEVELOPMENT);
            id.setProduct(1);
            id.setSerialNumber(12345L);
            id.setTimeCreated(new DateTime(CREATED_FIT_S));
            encoder.write(id);
            int index = 0;
            for (Place p : places) {
                Mesg m = new RawMesg("location", FitLocations.LOCATION_MESG_NUM);
                m.addField(new RawField("message_index", 254, Fit.BASE_TYPE_UINT16, 1, 0));
                m.setFieldValue(254, index++);
                m.addField(new RawField("timestamp", FitLocations.TIMESTAMP, Fit.BASE_TYPE_UINT32, 1, 0));
                m.setFieldValue(FitLocations.TIMESTAMP, CREATED_FIT_S + index);
                if (p.name() != null) {
                    m.addField(new RawField("name", FitLocations.NAME, Fit.BASE_TYPE_STRING, 1, 0));
                    m.setFieldValue(FitLocations.NAME, p.name());
                }
                m.addField(new RawField("position_lat", FitLocations.LAT, Fit.BASE_TYPE_SINT32, 1, 0));
                m.setFieldValue(FitLocations.LAT, (int) Math.round(p.latDeg() * (1L << 31) / 180.0));
                m.addField(new RawField("position_long", FitLocations.LON, Fit.BASE_TYPE_SINT32, 1, 0));
                m.setFieldValue(FitLocations.LON, (int) Math.round(p.lonDeg() * (1L << 31) / 180.0));
                m.addField(new RawField("symbol", 3, Fit.BASE_TYPE_UINT16, 1, 0));
                m.setFieldValue(3, 0);
                if (!Double.isNaN(p.altitudeM())) {
                    m.addField(new RawField("altitude", FitLocations.ALTITUDE, Fit.BASE_TYPE_UINT16, 1, 0));
                    m.setFieldValue(FitLocations.ALTITUDE, (int) Math.round((p.altitudeM() + 500) * 5));
                }
                if (p.description() != null) {
                    m.addField(new RawField("description", FitLocations.DESCRIPTION, Fit.BASE_TYPE_STRING, 1, 0));
                    m.setFieldValue(FitLocations.DESCRIPTION, p.description());
                }
                encoder.write(m);
            }
        } finally {
            encoder.close();
        }
        return file;
    }
}
