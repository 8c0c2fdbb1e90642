package io.github.glandais.gpx.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.climb.Climb;
import io.github.glandais.gpx.climb.ClimbAnalysis;
import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.climb.ClimbParameters;
import io.github.glandais.gpx.climb.ClimbPart;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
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

/**
 * {@code climbs FILE… [--json] [--fix-elevation [--tiles URL] [--cache DIR] [--offline]]}: every path
 * resampled at 10 m, its elevation smoothed over 150 m (or, with {@code --fix-elevation}, replaced by
 * the Mapterhorn terrain elevation and smoothed over 150 m), then {@link ClimbDetector} with the
 * default rules.
 */
@Command(
        name = "climbs",
        mixinStandardHelpOptions = true,
        description = "Detects the climbs of every track and route of GPX, TCX or FIT files (resampled at 10 m,"
                + " elevation smoothed over 150 m) and prints them with their parts, category and FIETS index."
                + " Folders are read recursively, with a progress bar on stderr.")
final class ClimbsCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(
            arity = "1..*",
            paramLabel = "FILE",
            description = "GPX, TCX or FIT files, or folders (read recursively)")
    private List<Path> inputs;

    @Mixin
    private SpikeOptions spikes;

    @Mixin
    private JsonOption output;

    @Option(
            names = "--fix-elevation",
            description = "replace the file's elevations by the terrain's from Mapterhorn tiles (then smoothed"
                    + " over 150 m) before detecting; elevation data (c) Mapterhorn and its sources, mostly CC BY 4.0")
    private boolean fixElevation;

    @Mixin
    private MapterhornOptions tiles;

    @Mixin
    private TileBudgetOptions tileBudget;

    private GPXElevationFixer fixer;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (fixElevation) {
            try {
                fixer = new GPXElevationFixer(tiles.config(), tileBudget.apply(ElevationFixOptions.defaults()));
            } catch (IllegalArgumentException e) {
                err.println("gpx2web climbs: " + e.getMessage());
                return 2;
            }
        } else if (tiles.tiles != null || tiles.cache != null || tiles.offline) {
            err.println("gpx2web climbs: --tiles, --cache and --offline need --fix-elevation");
            return 2;
        }
        List<Map<String, Object>> docs = new ArrayList<>();
        // folders recursively, a progress bar on stderr for several files, errors per file
        int code = CliFiles.forEach(inputs, err, "gpx2web climbs", file -> {
            GPX gpx = spikes.read(file, err, "gpx2web climbs");
            docs.add(climbsOf(file, gpx));
            return gpx.getPointCount();
        });
        if (output.json) {
            ObjectMapper mapper = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
            List<Map<String, Object>> jsonDocs = new ArrayList<>(docs.size());
            for (Map<String, Object> doc : docs) {
                jsonDocs.add(jsonDoc(mapper, doc));
            }
            boolean single = inputs.size() == 1 && !Files.isDirectory(inputs.get(0));
            out.println(mapper.writeValueAsString(single && jsonDocs.size() == 1 ? jsonDocs.get(0) : jsonDocs));
        } else {
            for (Map<String, Object> doc : docs) {
                printText(out, doc);
            }
        }
        out.flush();
        return code;
    }

    /**
     * The JSON form of a document: each climb is its {@link Climb} record, and each part also gets
     * {@code relStartDistM} and {@code relEndDistM}, its distances from the climb's start (the
     * original library's reference for parts).
     */
    @SuppressWarnings("unchecked")
    static Map<String, Object> jsonDoc(ObjectMapper mapper, Map<String, Object> doc) {
        Map<String, Object> copy = new LinkedHashMap<>(doc);
        List<Map<String, Object>> paths = new ArrayList<>();
        for (Map<String, Object> p : (List<Map<String, Object>>) doc.get("paths")) {
            Map<String, Object> path = new LinkedHashMap<>(p);
            List<Map<String, Object>> climbs = new ArrayList<>();
            for (Climb c : (List<Climb>) p.get("climbs")) {
                Map<String, Object> climb = mapper.convertValue(c, LinkedHashMap.class);
                List<Map<String, Object>> parts = new ArrayList<>();
                for (ClimbPart part : c.parts()) {
                    Map<String, Object> json = mapper.convertValue(part, LinkedHashMap.class);
                    json.put("relStartDistM", part.startDistM() - c.startDistM());
                    json.put("relEndDistM", part.endDistM() - c.startDistM());
                    parts.add(json);
                }
                climb.put("parts", parts);
                climbs.add(climb);
            }
            path.put("climbs", climbs);
            paths.add(path);
        }
        copy.put("paths", paths);
        return copy;
    }

    /**
     * @param file the file read
     * @param gpx its document
     * @return the JSON-ready description of its climbs
     * @throws java.io.UncheckedIOException when {@code --fix-elevation} cannot read its tiles
     */
    private Map<String, Object> climbsOf(Path file, GPX gpx) {
        List<Map<String, Object>> paths = new ArrayList<>();
        for (GPXPath original : gpx.getPaths()) {
            Map<String, Object> p = new LinkedHashMap<>();
            p.put("name", original.getName());
            p.put("type", original.getType().name());
            boolean hasEle = fixElevation ? original.size() >= 2 : original.count(PropertyKeys.ele) >= 2;
            p.put("hasElevation", hasEle);
            ClimbAnalysis.Result analysis =
                    hasEle ? ClimbAnalysis.analyse(original, this::elevation, ClimbParameters.defaults()) : null;
            p.put(
                    "distanceM",
                    InfoCommand.round1(analysis != null ? analysis.distanceM() : original.getTotalDistanceM()));
            p.put("climbs", analysis != null ? analysis.climbs() : List.of());
            paths.add(p);
        }
        Map<String, Object> doc = new LinkedHashMap<>();
        doc.put("file", file.toString());
        doc.put("paths", paths);
        return doc;
    }

    /**
     * The elevation step of {@link ClimbAnalysis} (after its 10 m resampling, on a copy of the path):
     * with {@code --fix-elevation} {@link GPXElevationFixer#fixElevation(GPXPath)}
     * (terrain elevations, smoothed over 150 m by the fixer), otherwise {@link #elevationStep}.
     */
    private void elevation(GPXPath path) {
        if (fixer != null) {
            fixer.fixElevation(path);
        } else {
            elevationStep(path);
        }
    }

    /** The elevation step without elevation fix: the file's elevations smoothed over 150 m. */
    void elevationStep(GPXPath path) {
        ClimbAnalysis.smoothElevation(path);
    }

    @SuppressWarnings("unchecked")
    private void printText(PrintWriter out, Map<String, Object> doc) {
        out.printf(Locale.ROOT, "%s%n", doc.get("file"));
        List<Map<String, Object>> paths = (List<Map<String, Object>>) doc.get("paths");
        for (Map<String, Object> p : paths) {
            List<Climb> climbs = (List<Climb>) p.get("climbs");
            String type = p.get("type").toString().toLowerCase(Locale.ROOT);
            if (!Boolean.TRUE.equals(p.get("hasElevation"))) {
                out.printf(Locale.ROOT, "  %s \"%s\": no elevation, no climb detected%n", type, p.get("name"));
                continue;
            }
            out.printf(
                    Locale.ROOT,
                    "  %s \"%s\": %d climb%s%n",
                    type,
                    p.get("name"),
                    climbs.size(),
                    climbs.size() == 1 ? "" : "s");
            int k = 1;
            for (Climb c : climbs) {
                out.printf(
                        Locale.ROOT,
                        "    %d. km %.2f -> %.2f: %.2f km, %.0f m -> %.0f m, +%.0f m at %.1f %% (climbing grade %.1f %%),"
                                + " category %s, FIETS %.2f%n",
                        k++,
                        c.startDistM() / 1000,
                        c.endDistM() / 1000,
                        c.lengthM() / 1000,
                        c.startEleM(),
                        c.endEleM(),
                        c.netGainM(),
                        c.gradePct(),
                        c.climbingGradePct(),
                        c.category().label(),
                        c.fietsIndex());
                for (ClimbPart part : c.parts()) {
                    out.printf(
                            Locale.ROOT,
                            "         part km %.2f -> %.2f: %.2f km at %.1f %% (%+.0f m)%n",
                            part.startDistM() / 1000,
                            part.endDistM() / 1000,
                            part.lengthM() / 1000,
                            part.gradePct(),
                            part.gainM());
                }
            }
        }
    }
}
