package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.SessionMesg;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** {@link NormalizedPower}: the public face of the session's NP. */
class NormalizedPowerTest {

    private static GPXPath ride(double[] power, double stepS) {
        GPXPath p = new GPXPath("p", PathType.TRACK);
        for (int i = 0; i < power.length; i++) {
            int k = p.addPoint(45.0 + i * 8 * stepS / 111_195.0, 6.0);
            p.set(PropertyKeys.time, k, FitTestSupport.START_S + i * stepS);
            p.set(PropertyKeys.power, k, power[i]);
        }
        p.computeArrays();
        return p;
    }

    @Test
    void constantPowerIsItsOwnNormalizedPower() {
        double[] p = new double[600];
        Arrays.fill(p, 250);
        assertEquals(250, NormalizedPower.ofPath(ride(p, 1)), 1e-9);
        assertEquals(250, NormalizedPower.ofSeconds(p), 1e-9);
    }

    @Test
    void alternatingPowerWeighsTheHardMinutesMore() {
        // 60 s at 400 W, 60 s at 100 W, ten times: mean 250 W, NP well above
        double[] p = new double[1200];
        for (int i = 0; i < p.length; i++) {
            p[i] = (i / 60) % 2 == 0 ? 400 : 100;
        }
        double np = NormalizedPower.ofSeconds(p);
        assertTrue(np > 290 && np < 330, "NP " + np);
        assertEquals(np, NormalizedPower.ofPath(ride(p, 1)), 1e-9);
    }

    @Test
    void itIsTheNormalizedPowerTheWrittenSessionCarries() {
        double[] p = new double[3600];
        for (int i = 0; i < p.length; i++) {
            p[i] = 200 + 150 * Math.sin(i / 97.0) + (i % 7) * 10;
        }
        GPXPath ride = ride(p, 1);
        byte[] fit = new FitFileWriter().toBytes(ride, FitFileType.ACTIVITY, FitWriteOptions.defaults());
        Integer sessionNp = null;
        for (Mesg m : FitTestSupport.decodeChecked(fit)) {
            if (m.getNum() == MesgNum.SESSION) {
                sessionNp = new SessionMesg(m).getNormalizedPower();
            }
        }
        assertEquals(Math.round(NormalizedPower.ofPath(ride)), sessionNp.longValue());
        // a sparser recording (every 2 s) is held as 1 Hz samples, as the session does
        double[] sparse = new double[1800];
        for (int i = 0; i < sparse.length; i++) {
            sparse[i] = p[2 * i];
        }
        double np2 = NormalizedPower.ofPath(ride(sparse, 2));
        assertEquals(NormalizedPower.ofPath(ride), np2, 0.02 * np2);
    }

    @Test
    void withoutPowerOrTimeOrEnoughSecondsThereIsNone() {
        GPXPath untimed = new GPXPath("u", PathType.ROUTE);
        untimed.addPoint(45, 6);
        untimed.set(PropertyKeys.power, 0, 200);
        untimed.computeArrays();
        assertTrue(Double.isNaN(NormalizedPower.ofPath(untimed)));
        assertTrue(Double.isNaN(NormalizedPower.ofPath(ride(new double[29], 1))), "under 30 s");
        assertEquals(0, NormalizedPower.ofPath(ride(new double[30], 1)));
        assertTrue(Double.isNaN(NormalizedPower.ofSeconds(new double[0])));
        assertThrows(
                IllegalArgumentException.class,
                () -> NormalizedPower.of(new double[2], new double[1], null, new int[2]));
    }
}
