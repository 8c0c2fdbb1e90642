package io.github.glandais.gpx.testsupport;

import com.garmin.fit.Decode;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import java.io.ByteArrayInputStream;
import java.util.ArrayList;
import java.util.List;

/**
 * Checks written FIT files with the Garmin SDK's own decoder (DESIGN §5): the SDK's integrity check
 * (header, data size, CRC), a full decode, and timestamps ascending over every timestamped message.
 */
public final class FitValidator {

    private FitValidator() {}

    /**
     * @param fit the bytes of a FIT file
     * @return {@code null} when the file passes, else what is wrong
     */
    public static String validationError(byte[] fit) {
        try {
            if (!new Decode().checkFileIntegrity(new ByteArrayInputStream(fit))) {
                return "the Garmin SDK integrity check failed (header, size or CRC)";
            }
            List<Mesg> all = decode(fit);
            long last = Long.MIN_VALUE;
            for (int i = 0; i < all.size(); i++) {
                Long t = all.get(i).getFieldLongValue(253);
                if (t != null) {
                    if (t < last) {
                        return "message " + i + " (" + all.get(i).getName() + ") timestamp " + t + " < " + last;
                    }
                    last = t;
                }
            }
            return null;
        } catch (RuntimeException e) {
            return "the Garmin SDK decoder failed: " + e;
        }
    }

    /**
     * @param fit the bytes of a valid FIT file
     * @return every message, in file order
     */
    public static List<Mesg> decode(byte[] fit) {
        List<Mesg> all = new ArrayList<>();
        new Decode().read(new ByteArrayInputStream(fit), all::add);
        return all;
    }

    /**
     * @param fit the bytes of a valid FIT file
     * @return the number of {@code record} messages
     */
    public static int recordCount(byte[] fit) {
        int n = 0;
        for (Mesg m : decode(fit)) {
            if (m.getNum() == MesgNum.RECORD) {
                n++;
            }
        }
        return n;
    }
}
