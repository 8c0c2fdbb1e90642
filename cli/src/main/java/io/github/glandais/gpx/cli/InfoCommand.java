package io.github.glandais.gpx.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.analysis.PathGaps;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.TrackReadResult;
import io.github.glandais.gpx.io.fit.FitFileIdType;
import io.github.glandais.gpx.io.fit.PathTimes;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code info FILE… [--json]}: what a GPX, TCX or FIT file holds. */
@Command(
        name = "info",
        mixinStandardHelpOptions = true,
        description = "Prints, per file and per path, points, distance, ascent, elevation range, times and the"
                + " recorded properties. Folders are read recursively.")
final class InfoCommand implements Callable<Integer> {

    private static final GpsSpikeFilter SPIKES = new GpsSpikeFilter();

    @Spec
    private CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "GPX, TCX or FIT files, or folders")
    private List<Path> inputs;

    @Mixin
    private JsonOption output;

    @Option(
            names = "--lenient",
            description = "GPX and TCX: skip unreadable points (counted, each said with its line and column) and"
                    + " keep what precedes malformed XML, instead of failing")
    private boolean lenient;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<Map<String, Object>> files = new ArrayList<>();
        // folders recursively, a progress bar on stderr for several files, errors per file
        int code = CliFiles.forEach(inputs, err, "gpx2web info", file -> {
            // content decides the format (FIT header, XML root); a name saying another one is a warning
            TrackReadResult r = TrackFiles.readDetailed(file, lenient ? GPXFileReader.lenient() : new GPXFileReader());
            TrackFiles.Format format = r.format();
            if (r.extensionWarning() != null) {
                err.println("gpx2web info: " + file + ": " + r.extensionWarning());
            }
            Map<String, Object> f = describe(file, format, r.gpx());
            if (format == TrackFiles.Format.FIT) {
                // FIT records without a position cannot become points (indoor rides): say how many
                f.put("fitFileType", FitFileIdType.of(file));
                f.put("fitRecords", r.fitResult().recordCount());
                f.put("skippedRecords", r.fitResult().skippedRecords());
            } else {
                f.put("skippedPoints", r.skippedPoints());
                f.put("truncated", r.truncated());
            }
            f.put("warnings", r.warnings());
            files.add(f);
            return r.gpx().getPointCount();
        });
        if (output.json) {
            ObjectMapper mapper = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
            out.println(mapper.writeValueAsString(files.size() == 1 && inputs.size() == 1 ? files.get(0) : files));
        } else {
            for (Map<String, Object> f : files) {
                printText(out, f);
            }
        }
        out.flush();
        return code;
    }

    static Map<String, Object> describe(Path file, TrackFiles.Format format, GPX gpx) {
        Map<String, Object> f = new LinkedHashMap<>();
        f.put("file", file.toString());
        f.put("format", format.name());
        f.put("name", gpx.getName());
        f.put("waypoints", gpx.getWaypoints().size());
        List<Map<String, Object>> paths = new ArrayList<>();
        for (GPXPath path : gpx.getPaths()) {
            paths.add(describe(path));
        }
        f.put("paths", paths);
        return f;
    }

    static Map<String, Object> describe(GPXPath path) {
        Map<String, Object> p = new LinkedHashMap<>();
        p.put("name", path.getName());
        p.put("type", path.getType().name());
        p.put("points", path.size());
        p.put("segments", path.getSegmentCount());
        p.put("distanceM", round1(path.getTotalDistanceM()));
        PathGaps gaps = PathGaps.of(path);
        if (gaps.count() > 0) {
            // the straight lines between segments: not distance (travel distance sums inside segments)
            Map<String, Object> g = new LinkedHashMap<>();
            g.put("count", gaps.count());
            g.put("longestM", round1(gaps.longestM()));
            g.put("longestAtPoint", gaps.longestIndex());
            g.put("totalM", round1(gaps.totalM()));
            g.put("totalS", round1(gaps.totalS()));
            p.put("gaps", g);
        }
        PathTimes clock = PathTimes.of(path);
        if (clock.movedTimes() > 0 || clock.oneInstant()) {
            // what FIT writing would fix in the times (convert to .fit says it too)
            Map<String, Object> c = new LinkedHashMap<>();
            c.put("movedTimes", clock.movedTimes());
            c.put("stepBackS", clock.stepBackS());
            c.put("oneInstant", clock.oneInstant());
            c.put("saysUntimed", clock.saysUntimed());
            c.put("earliest", formatTime(clock.earliest()));
            c.put("latest", formatTime(clock.latest()));
            p.put("clock", c);
        }
        Elevations.describe(path, p);
        Instant start = path.getStartTime().orElse(null);
        Instant end = path.getEndTime().orElse(null);
        p.put("start", formatTime(start));
        p.put("end", formatTime(end));
        p.put(
                "durationS",
                start == null ? null : round1(Duration.between(start, end).toMillis() / 1000.0));
        Map<String, Object> has = new LinkedHashMap<>();
        has.put("hr", path.has(PropertyKeys.heartRate));
        has.put("cadence", path.has(PropertyKeys.cadence));
        has.put("power", path.has(PropertyKeys.power));
        has.put("temperature", path.has(PropertyKeys.temperature));
        has.put("time", path.has(PropertyKeys.time));
        has.put("ele", path.has(PropertyKeys.ele));
        p.put("has", has);
        SpikeReport r = SPIKES.detect(path);
        Map<String, Object> glitches = new LinkedHashMap<>();
        finding(glitches, "spikes", "offM", r.spikes());
        finding(glitches, "missingPositions", "offM", r.missingPositions());
        finding(glitches, "timeGlitches", "jumpS", r.timeGlitches());
        finding(glitches, "positionJumps", "jumpM", r.jumps());
        p.put("glitches", glitches);
        return p;
    }

    /**
     * @param t an instant held as double epoch seconds (sub-microsecond binary noise), may be null
     * @return it rounded to the millisecond (GPX and FIT times carry at most milliseconds), in ISO-8601
     *     with no fraction when whole ({@code 2014-01-16T18:48:44.340Z}), or {@code null}
     */
    static String formatTime(Instant t) {
        if (t == null) {
            return null;
        }
        long ms = Math.round(t.getEpochSecond() * 1000.0 + t.getNano() / 1e6);
        return Instant.ofEpochMilli(ms).toString();
    }

    private static void finding(Map<String, Object> to, String name, String amount, SpikeReport.Finding f) {
        if (f.found()) {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("count", f.count());
            m.put("firstIndex", f.firstIndex());
            m.put(amount, round1(f.firstAmount()));
            to.put(name, m);
        }
    }

    static Double round1(double v) {
        return Double.isNaN(v) ? null : Math.round(v * 10) / 10.0;
    }

    @SuppressWarnings("unchecked")
    private static void printText(PrintWriter out, Map<String, Object> f) {
        out.printf(Locale.ROOT, "%s%n", f.get("file"));
        out.printf(
                Locale.ROOT,
                "  format: %s%s%n",
                f.get("format"),
                f.get("fitFileType") == null ? "" : " (" + f.get("fitFileType") + " file)");
        if (f.get("name") != null) {
            out.printf(Locale.ROOT, "  name: %s%n", f.get("name"));
        }
        out.printf(Locale.ROOT, "  waypoints: %s%n", f.get("waypoints"));
        if (f.get("skippedRecords") instanceof Integer skipped && skipped > 0) {
            out.printf(
                    Locale.ROOT,
                    "  skipped: %d of %s FIT records have no position (an indoor ride?) and are not points%n",
                    skipped,
                    f.get("fitRecords"));
        }
        if (f.get("skippedPoints") instanceof Integer skipped && skipped > 0) {
            out.printf(Locale.ROOT, "  skipped: %d unreadable points (lenient read)%n", skipped);
        }
        if (Boolean.TRUE.equals(f.get("truncated"))) {
            out.printf(Locale.ROOT, "  truncated: reading stopped at malformed XML%n");
        }
        if (f.get("warnings") instanceof List<?> warnings) {
            for (Object w : warnings) {
                out.printf(Locale.ROOT, "  warning: %s%n", w);
            }
        }
        for (Map<String, Object> p : (List<Map<String, Object>>) f.get("paths")) {
            String type = p.get("type").toString().toLowerCase(Locale.ROOT);
            if (p.get("name") == null) {
                out.printf(Locale.ROOT, "  %s (unnamed)%n", type);
            } else {
                out.printf(Locale.ROOT, "  %s \"%s\"%n", type, p.get("name"));
            }
            for (Map.Entry<String, Object> e : p.entrySet()) {
                if (e.getKey().equals("name")
                        || e.getKey().equals("type")
                        || e.getKey().equals("glitches")) {
                    continue;
                }
                Object v = e.getValue();
                if (e.getKey().equals("gaps") && v instanceof Map<?, ?> g) {
                    out.printf(
                            Locale.ROOT,
                            "    %-20s %s (longest %.1f m before point %s, total %.1f m, %s s; not in distanceM)%n",
                            "gaps:",
                            g.get("count"),
                            ((Number) g.get("longestM")).doubleValue(),
                            g.get("longestAtPoint"),
                            ((Number) g.get("totalM")).doubleValue(),
                            g.get("totalS"));
                    continue;
                }
                if (e.getKey().equals("clock") && v instanceof Map<?, ?> c) {
                    out.printf(
                            Locale.ROOT,
                            "    %-20s %s times not ascending (largest step back %s s)%s%s%n",
                            "clock:",
                            c.get("movedTimes"),
                            c.get("stepBackS"),
                            Boolean.TRUE.equals(c.get("oneInstant")) ? ", all one instant" : "",
                            Boolean.TRUE.equals(c.get("saysUntimed"))
                                    ? "; untimed by evidence (a FIT course is timed at --course-speed)"
                                    : "");
                    continue;
                }
                if (v instanceof Map) {
                    List<String> present = new ArrayList<>();
                    ((Map<String, Object>) v).forEach((k, b) -> {
                        if (Boolean.TRUE.equals(b)) {
                            present.add(k);
                        }
                    });
                    v = present.isEmpty() ? "-" : String.join(", ", present);
                }
                out.printf(Locale.ROOT, "    %-20s %s%n", e.getKey() + ":", v == null ? "-" : v);
            }
        }
    }
}
