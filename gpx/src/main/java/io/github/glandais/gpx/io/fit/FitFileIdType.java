package io.github.glandais.gpx.io.fit;

import com.garmin.fit.File;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * The {@code file_id.type} of a FIT file ({@code activity}, {@code course}, {@code locations}…),
 * read from its first messages only (the FIT protocol puts {@code file_id} first), never decoding the
 * whole file.
 */
public final class FitFileIdType {

    /** How many bytes are looked at, at most. */
    static final int MAX_BYTES = 4096;

    private FitFileIdType() {}

    /**
     * @param file a FIT file
     * @return the FIT profile's name of its {@code file_id.type} in lower case ({@code "activity"},
     *     {@code "course"}, {@code "locations"}, {@code "settings"}…), the number when the profile has
     *     no name for it, {@code null} when the first {@value #MAX_BYTES} bytes hold no {@code file_id}
     *     (not FIT, or malformed)
     * @throws IOException when the file cannot be read
     */
    public static String of(Path file) throws IOException {
        byte[] b;
        try (InputStream in = Files.newInputStream(file)) {
            b = in.readNBytes(MAX_BYTES);
        }
        return of(b, b.length);
    }

    /**
     * @param b the first bytes of a FIT file
     * @param n how many are valid
     * @return as {@link #of(Path)}
     */
    static String of(byte[] b, int n) {
        if (n < 12 || b[8] != '.' || b[9] != 'F' || b[10] != 'I' || b[11] != 'T') {
            return null;
        }
        int i = b[0] & 0xFF; // header size
        int[][] sizes = new int[16][];
        int[][] numbers = new int[16][];
        int[] globals = new int[16];
        int[] devBytes = new int[16];
        while (i < n) {
            int h = b[i++] & 0xFF;
            if ((h & 0x80) != 0) {
                return null; // a compressed-timestamp data message before file_id
            }
            int local = h & 0x0F;
            if ((h & 0x40) != 0) {
                if (i + 5 > n) {
                    return null;
                }
                boolean big = b[i + 1] == 1;
                int global = big
                        ? ((b[i + 2] & 0xFF) << 8) | (b[i + 3] & 0xFF)
                        : (b[i + 2] & 0xFF) | ((b[i + 3] & 0xFF) << 8);
                int fields = b[i + 4] & 0xFF;
                i += 5;
                if (i + 3 * fields > n) {
                    return null;
                }
                sizes[local] = new int[fields];
                numbers[local] = new int[fields];
                for (int f = 0; f < fields; f++) {
                    numbers[local][f] = b[i] & 0xFF;
                    sizes[local][f] = b[i + 1] & 0xFF;
                    i += 3;
                }
                globals[local] = global;
                devBytes[local] = 0;
                if ((h & 0x20) != 0) {
                    if (i >= n) {
                        return null;
                    }
                    int dev = b[i++] & 0xFF;
                    if (i + 3 * dev > n) {
                        return null;
                    }
                    for (int f = 0; f < dev; f++) {
                        devBytes[local] += b[i + 1] & 0xFF;
                        i += 3;
                    }
                }
            } else {
                if (sizes[local] == null) {
                    return null;
                }
                if (globals[local] == 0) {
                    int at = i;
                    for (int f = 0; f < sizes[local].length; f++) {
                        if (numbers[local][f] == 0 && sizes[local][f] >= 1 && at < n) {
                            int type = b[at] & 0xFF;
                            if (type == 0xFF) {
                                return null;
                            }
                            if (type == FitLocations.LOCATIONS_FILE_TYPE) {
                                return "locations"; // not in this SDK's profile
                            }
                            File known = File.getByValue((short) type);
                            return known == File.INVALID
                                    ? Integer.toString(type)
                                    : known.name().toLowerCase(Locale.ROOT);
                        }
                        at += sizes[local][f];
                    }
                    return null;
                }
                for (int s : sizes[local]) {
                    i += s;
                }
                i += devBytes[local];
            }
        }
        return null;
    }
}
