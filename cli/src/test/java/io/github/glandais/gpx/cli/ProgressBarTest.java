package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.batch.BatchFailure;
import io.github.glandais.gpx.batch.BatchProgress;
import io.github.glandais.gpx.batch.BatchSummary;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;

class ProgressBarTest {

    private static BatchProgress started(String file, int done, int total, long elapsedS) {
        return new BatchProgress(
                BatchProgress.Stage.STARTED, Path.of(file), done, 0, total, Duration.ofSeconds(elapsedS), null);
    }

    private static BatchProgress ok(String file, int done, int total, long elapsedS) {
        return new BatchProgress(
                BatchProgress.Stage.SUCCEEDED, Path.of(file), done, 0, total, Duration.ofSeconds(elapsedS), null);
    }

    private static BatchProgress failed(String file, int done, int total, long elapsedS) {
        BatchFailure f = new BatchFailure(Path.of(file), "line 2, column 3: bad", "GPXParseException");
        return new BatchProgress(
                BatchProgress.Stage.FAILED, Path.of(file), done, 1, total, Duration.ofSeconds(elapsedS), f);
    }

    @Test
    void plainModePrintsOneLinePerFinishedFileWithEta() {
        StringWriter sw = new StringWriter();
        ProgressBar bar = new ProgressBar(new PrintWriter(sw), false, 80, "gpx2web test");
        bar.onProgress(started("a.gpx", 0, 4, 0));
        bar.onProgress(ok("a.gpx", 1, 4, 10));
        bar.onProgress(failed("b.gpx", 2, 4, 20));
        bar.onProgress(ok("c.gpx", 4, 4, 40));
        String[] lines = sw.toString().split("\n");
        assertEquals("[1/4] ok a.gpx (ETA 0:30)", lines[0]);
        assertEquals("gpx2web test: b.gpx: line 2, column 3: bad", lines[1]);
        assertEquals("[4/4] ok c.gpx", lines[2]);
        assertFalse(sw.toString().contains("\r"));
    }

    @Test
    void terminalModeRedrawsOneLineAndKeepsErrorsOnTheirOwnLine() {
        StringWriter sw = new StringWriter();
        ProgressBar bar = new ProgressBar(new PrintWriter(sw), true, 120, "gpx2web test");
        bar.onProgress(started("rides/a.gpx", 0, 4, 0));
        bar.onProgress(ok("rides/a.gpx", 1, 4, 65));
        String s = sw.toString();
        assertTrue(s.startsWith("\r[                    ] 0/4   0%  ETA --:--  rides/a.gpx"), s);
        assertTrue(s.contains("\r[#####               ] 1/4  25%  ETA 3:15  rides/a.gpx"), s);
        bar.onProgress(failed("rides/b.gpx", 2, 4, 70));
        assertTrue(sw.toString().contains("\rgpx2web test: rides/b.gpx: line 2, column 3: bad\n"), sw.toString());
        BatchFailure f = failed("rides/b.gpx", 2, 4, 70).failure();
        bar.finish(new BatchSummary(4, 0, 1, 3, 10, Duration.ofMillis(1500), true, List.of(), List.of(f)));
        assertTrue(sw.toString().endsWith("\r4 files: 0 ok, 1 failed, 3 not run, 10 points, 1.500 s\n"), sw.toString());
    }

    @Test
    void longLinesAreCutToTheWidth() {
        StringWriter sw = new StringWriter();
        ProgressBar bar = new ProgressBar(new PrintWriter(sw), true, 40, "gpx2web test");
        bar.onProgress(started("a/very/long/path/to/a/file/with/a/long/name.gpx", 0, 4, 0));
        assertEquals(41, sw.toString().length());
    }

    @Test
    void durationsAreMinutesSecondsOrHours() {
        assertEquals("0:00", ProgressBar.format(Duration.ZERO));
        assertEquals("1:05", ProgressBar.format(Duration.ofSeconds(65)));
        assertEquals("2:00:01", ProgressBar.format(Duration.ofSeconds(7201)));
    }
}
