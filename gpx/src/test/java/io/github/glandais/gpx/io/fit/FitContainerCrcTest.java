package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.garmin.fit.CRC;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** {@link FitContainer#crc}, a byte per table lookup, against the SDK's own {@code CRC.get16}. */
class FitContainerCrcTest {

    @Test
    void tableCrcIsTheSdkCrc() {
        Random random = new Random(22);
        for (int n : new int[] {0, 1, 2, 12, 255, 256, 1000, 65_537}) {
            byte[] data = new byte[n + 7];
            random.nextBytes(data);
            int sdk = 0;
            for (int i = 3; i < 3 + n; i++) {
                sdk = CRC.get16(sdk, data[i]);
            }
            assertEquals(sdk, FitContainer.crc(data, 3, 3 + n), "length " + n);
        }
        byte[] all = new byte[256];
        for (int b = 0; b < 256; b++) {
            all[b] = (byte) b;
        }
        int sdk = 0;
        for (byte b : all) {
            sdk = CRC.get16(sdk, b);
        }
        assertEquals(sdk, FitContainer.crc(all, 0, all.length));
    }
}
