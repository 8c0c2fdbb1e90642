package io.github.glandais.gpx.io.fit;

import com.garmin.fit.CoursePoint;
import com.garmin.fit.Field;
import com.garmin.fit.Mesg;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import java.time.Instant;
import java.util.Locale;

/**
 * The places of a FIT file that become waypoints: the {@code location} messages of a FIT Locations
 * file (a device's saved places) and the symbol of course points.
 *
 * <p>The FIT SDK's Java profile (21.212) has no class for the {@code location} message, so it is
 * decoded by field number, as the FIT profile defines it: message 29, field 0 {@code name}
 * (string), 1 {@code position_lat} and 2 {@code position_long} (sint32 semicircles), 3 {@code symbol}
 * (uint16 {@code map_symbol}, not mapped: no GPX symbol name is known for it), 4 {@code altitude}
 * (uint16, scale 5, offset 500 m), 6 {@code description} (string), 253 {@code timestamp}. A location
 * without a valid position is skipped; an invalid altitude is NaN.
 */
final class FitLocations {

    /** The global message number of {@code location}. */
    static final int LOCATION_MESG_NUM = 29;

    /** The {@code file_id.type} of a Locations file. */
    static final int LOCATIONS_FILE_TYPE = 8;

    static final int NAME = 0;
    static final int LAT = 1;
    static final int LON = 2;
    static final int ALTITUDE = 4;
    static final int DESCRIPTION = 6;
    static final int TIMESTAMP = 253;

    private static final int INVALID_SINT32 = 0x7FFFFFFF;
    private static final int INVALID_UINT16 = 0xFFFF;
    private static final long INVALID_UINT32 = 0xFFFFFFFFL;

    private FitLocations() {}

    /**
     * @param m a {@code location} message
     * @return its waypoint, {@code null} when it has no valid position
     */
    static GPXWaypoint fromLocation(Mesg m) {
        Integer latSc = m.getFieldIntegerValue(LAT);
        Integer lonSc = m.getFieldIntegerValue(LON);
        if (latSc == null || lonSc == null || latSc == INVALID_SINT32 || lonSc == INVALID_SINT32) {
            return null;
        }
        double lat = FitUnits.semicirclesToDeg(latSc);
        double lon = FitUnits.semicirclesToDeg(lonSc);
        if (!(lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180)) {
            return null;
        }
        double eleM = Double.NaN;
        Field alt = m.getField(ALTITUDE);
        if (alt != null && alt.getDoubleValue() != null) {
            double v = alt.getDoubleValue();
            // raw when the SDK's profile does not know the field (this SDK), scaled when a later one does
            boolean raw = "unknown".equals(m.getName());
            if (!raw || v != INVALID_UINT16) {
                eleM = raw ? v / 5.0 - FitUnits.ALTITUDE_OFFSET_M : v;
            }
        }
        Instant time = null;
        Long ts = m.getFieldLongValue(TIMESTAMP);
        if (ts != null && ts != INVALID_UINT32) {
            time = GPXPath.toInstant(FitUnits.fitToUnixSeconds(ts));
        }
        return new GPXWaypoint(
                blankToNull(m.getFieldStringValue(NAME)),
                lat,
                lon,
                eleM,
                time,
                blankToNull(m.getFieldStringValue(DESCRIPTION)),
                null);
    }

    /**
     * @param type a course point's type, may be {@code null}
     * @return its FIT name in lower case ({@code summit}, {@code water}…) as a waypoint symbol, {@code
     *     null} for none, {@link CoursePoint#GENERIC} or an unknown value
     */
    static String symbol(CoursePoint type) {
        if (type == null || type == CoursePoint.GENERIC || type == CoursePoint.INVALID) {
            return null;
        }
        return type.name().toLowerCase(Locale.ROOT);
    }

    private static String blankToNull(String s) {
        return s == null || s.isBlank() ? null : s;
    }
}
