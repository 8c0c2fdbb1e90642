package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.CourseMesg;
import com.garmin.fit.CoursePoint;
import com.garmin.fit.CoursePointMesg;
import com.garmin.fit.FileIdMesg;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.RecordMesg;
import io.github.glandais.gpx.io.fit.FitValidator;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** convert to FIT says what it changed: moved clocks, routes timed at the course speed, far waypoints; bad paths skipped. */
class ConvertClocksTest {

    private static final Instant START = Instant.parse("2024-05-01T08:00:00Z");

    private static String pt(String tag, int i, Instant t) {
        return String.format(
                Locale.ROOT,
                "<%s lat=\"%.6f\" lon=\"6.000000\">%s</%s>%n",
                tag,
                45.0 + i * 5e-4,
                t == null ? "" : "<time>" + t + "</time>",
                tag);
    }

    private static String gpx(String body) {
        return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                + "<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n" + body
                + "</gpx>\n";
    }

    /** 21 points 10 s apart whose clock steps back 12 minutes at point 6. */
    static String clockStepsBack() {
        StringBuilder b = new StringBuilder("<trk><name>log</name><trkseg>\n");
        for (int i = 0; i < 21; i++) {
            b.append(pt("trkpt", i, START.plusSeconds(i * 10L - (i >= 6 ? 730 : 0))));
        }
        return b.append("</trkseg></trk>\n").toString();
    }

    /** A route whose rtept times are one instant (waypoint creation times), unnamed. */
    static String oneInstantRoute() {
        StringBuilder b = new StringBuilder("<rte>\n");
        for (int i = 0; i < 9; i++) {
            b.append(pt("rtept", i * 20, START));
        }
        return b.append("</rte>\n").toString();
    }

    private static List<Mesg> decode(Path fit) throws IOException {
        byte[] bytes = Files.readAllBytes(fit);
        FitValidator.assertValid(bytes, fit.toString());
        return FitOutputCommandTest.decode(fit);
    }

    @Test
    void aClockSteppingBackIsSaidOnStderr(@TempDir Path dir) throws IOException {
        Path in = dir.resolve("log.gpx");
        Files.writeString(in, gpx(clockStepsBack()));
        CliRun run = CliRun.of("convert", in.toString(), dir.resolve("x.fit").toString());
        assertEquals(0, run.exitCode(), run.err());
        assertEquals(
                "gpx2web convert: " + in + ": track \"log\": 15 of 21 record times moved forward to keep them"
                        + " ascending (largest 12 min 0 s)",
                run.err().strip());
        decode(dir.resolve("x.fit"));
    }

    @Test
    void infoShowsTheClockFixes(@TempDir Path dir) throws IOException {
        Path in = dir.resolve("log.gpx");
        Files.writeString(in, gpx(clockStepsBack() + oneInstantRoute()));
        CliRun run = CliRun.of("info", in.toString(), "--json");
        assertEquals(0, run.exitCode(), run.err());
        com.fasterxml.jackson.databind.JsonNode paths = new com.fasterxml.jackson.databind.ObjectMapper()
                .readTree(run.out())
                .findValue("paths");
        com.fasterxml.jackson.databind.JsonNode log = paths.get(0).get("clock");
        assertEquals(15, log.get("movedTimes").asInt());
        assertEquals(720, log.get("stepBackS").asLong());
        assertTrue(log.get("saysUntimed").asBoolean());
        com.fasterxml.jackson.databind.JsonNode route = paths.get(1).get("clock");
        assertTrue(route.get("oneInstant").asBoolean());
        CliRun text = CliRun.of("info", in.toString());
        assertTrue(
                text.out()
                        .contains("clock:               15 times not ascending (largest step back 720 s);"
                                + " untimed by evidence"),
                text.out());
    }

    @Test
    void aRouteAtOneInstantIsACourseAtTheCourseSpeedNamedAfterTheFile(@TempDir Path dir) throws IOException {
        Path in = dir.resolve("gdb-sample.gpx");
        Files.writeString(in, gpx(oneInstantRoute()));
        Path out = dir.resolve("c.fit");
        CliRun run = CliRun.of("convert", in.toString(), out.toString(), "--course-speed", "36");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(
                run.err()
                        .contains("unnamed route: its times say it is untimed: all at 2024-05-01T08:00:00Z;"
                                + " timed at the course speed instead (36.0 km/h)"),
                run.err());
        List<Mesg> m = decode(out);
        assertEquals(
                com.garmin.fit.File.COURSE,
                new FileIdMesg(FitOutputCommandTest.of(m, MesgNum.FILE_ID, x -> x)
                                .get(0))
                        .getType());
        List<RecordMesg> r = FitOutputCommandTest.of(m, MesgNum.RECORD, RecordMesg::new);
        long elapsed =
                r.get(8).getTimestamp().getTimestamp() - r.get(0).getTimestamp().getTimestamp();
        assertEquals(r.get(8).getDistance() / 10, elapsed, 1.0, "36 km/h");
        assertEquals(
                "gdb-sample",
                FitOutputCommandTest.of(m, MesgNum.COURSE, CourseMesg::new)
                        .get(0)
                        .getName());
    }

    @Test
    void oneBadPathNeverStopsTheGoodOnes(@TempDir Path dir) throws IOException {
        StringBuilder good = new StringBuilder("<trk><name>good</name><trkseg>\n");
        for (int i = 0; i < 64; i++) {
            good.append(pt("trkpt", i, START.plusSeconds(i)));
        }
        good.append("</trkseg></trk>\n");
        String bad = "<trk><name>bad</name><trkseg>\n" + pt("trkpt", 0, START)
                + pt("trkpt", 1, START.plusSeconds(60 * 86_400)) + pt("trkpt", 2, START.plusSeconds(60 * 86_400 + 1))
                + pt("trkpt", 3, START.minusSeconds(1)) + "</trkseg></trk>\n";
        Path in = dir.resolve("two.gpx");
        Files.writeString(in, gpx(bad + good));
        Path out = dir.resolve("a.fit");
        CliRun run = CliRun.of("convert", in.toString(), out.toString(), "--fit-type", "activity");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(
                run.err().contains("path 1 (track \"bad\") not written: track \"bad\": an activity cannot last longer"),
                run.err());
        assertTrue(run.err().contains("from 2024-05-01T08:00:00Z to 2024-05-01T07:59:59Z (earliest"), run.err());
        assertEquals(
                64, FitOutputCommandTest.of(decode(out), MesgNum.RECORD, x -> x).size());
        assertFalse(Files.exists(dir.resolve("a-2.fit")));
        assertTrue(run.out().contains(in + " -> " + out), run.out());
        // auto: the bad one is a course (its times, made ascending, span 60 days), the good one an activity
        CliRun auto = CliRun.of("convert", in.toString(), dir.resolve("b.fit").toString());
        assertEquals(0, auto.exitCode(), auto.err());
        assertTrue(auto.err().contains("path 1 (track \"bad\"): its times say it is untimed"), auto.err());
        assertEquals(
                64,
                FitOutputCommandTest.of(decode(dir.resolve("b-2.fit")), MesgNum.RECORD, x -> x)
                        .size());
        // only bad: one line, exit != 0
        Path onlyBad = dir.resolve("bad.gpx");
        Files.writeString(onlyBad, gpx(bad));
        CliRun fail =
                CliRun.of("convert", onlyBad.toString(), dir.resolve("c.fit").toString(), "--fit-type", "activity");
        assertTrue(fail.exitCode() != 0);
        assertEquals(1, fail.err().strip().lines().count(), fail.err());
        assertTrue(fail.err().contains("track \"bad\": an activity cannot last longer"), fail.err());
    }

    @Test
    void farWaypointsAreSaidAndTypesKept(@TempDir Path dir) throws IOException {
        StringBuilder b = new StringBuilder();
        b.append("<wpt lat=\"45.005000\" lon=\"6.000000\"><name>Aire</name><type>rest_area</type></wpt>\n");
        b.append("<wpt lat=\"45.080000\" lon=\"6.000000\"><name>Loin</name></wpt>\n");
        b.append("<rte><name>r</name>\n");
        for (int i = 0; i < 40; i++) {
            b.append(pt("rtept", i, null));
        }
        b.append("</rte>\n");
        Path in = dir.resolve("wpts.gpx");
        Files.writeString(in, gpx(b.toString()));
        Path out = dir.resolve("w.fit");
        CliRun run = CliRun.of("convert", in.toString(), out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(
                run.err()
                        .contains("route \"r\": 1 of 2 waypoints farther than 200 m from the route not made course"
                                + " points (farthest 6.7 km: \"Loin\")"),
                run.err());
        List<CoursePointMesg> cps = FitOutputCommandTest.of(decode(out), MesgNum.COURSE_POINT, CoursePointMesg::new);
        assertEquals(1, cps.size());
        assertEquals(CoursePoint.REST_AREA, cps.get(0).getType());
        CliRun all = CliRun.of(
                "convert", in.toString(), dir.resolve("all.fit").toString(), "--course-point-max-distance", "10000");
        assertEquals(0, all.exitCode(), all.err());
        assertEquals("", all.err());
        // GPX -> GPX keeps the waypoint's type
        CliRun gpx = CliRun.of("convert", in.toString(), dir.resolve("copy.gpx").toString());
        assertEquals(0, gpx.exitCode(), gpx.err());
        assertTrue(Files.readString(dir.resolve("copy.gpx")).contains("<type>rest_area</type>"));
    }
}
