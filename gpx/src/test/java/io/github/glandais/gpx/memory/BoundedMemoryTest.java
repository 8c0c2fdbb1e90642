package io.github.glandais.gpx.memory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.data.Limits;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Climbs, resampling, smoothing, FIT writing and reading (the activity written, read back) on a
 * valid timed ride at the point limit (10^6 points, 880 km, 9.3 days) fit in a 256 MB heap: each runs in a child JVM with {@code -Xmx256m}.
 */
class BoundedMemoryTest {

    static String runChild(String mainClass, String... args) throws IOException, InterruptedException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String[] command = new String[5 + args.length];
        command[0] = java;
        command[1] = "-Xmx256m";
        command[2] = "-cp";
        command[3] = System.getProperty("java.class.path");
        command[4] = mainClass;
        System.arraycopy(args, 0, command, 5, args.length);
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        byte[] out = p.getInputStream().readAllBytes();
        assertTrue(p.waitFor(300, TimeUnit.SECONDS), "child JVM did not end");
        String text = new String(out, StandardCharsets.UTF_8).strip();
        assertEquals(0, p.exitValue(), text);
        return text;
    }

    @ParameterizedTest
    @ValueSource(strings = {"climbs", "perDistance", "perSecond", "smooth", "fit", "fitRead"})
    void atThePointLimitIn256Mb(String op) throws Exception {
        String out = runChild(BoundedMemoryMain.class.getName(), op, Integer.toString(Limits.DEFAULT_MAX_POINTS));
        assertTrue(out.contains("ok " + op + " " + Limits.DEFAULT_MAX_POINTS), out);
    }
}
