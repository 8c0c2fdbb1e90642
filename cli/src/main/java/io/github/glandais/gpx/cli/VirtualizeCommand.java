package io.github.glandais.gpx.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.batch.BatchInput;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.elevation.GainPreset;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.hr.PersonalHRModel;
import io.github.glandais.gpx.io.fit.FitFileType;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.fit.FitWriteOptions;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.util.AtomicFiles;
import io.github.glandais.gpx.virtual.Bike;
import io.github.glandais.gpx.virtual.CourseFactory;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.ElevationStep;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.HeartRateModel;
import io.github.glandais.gpx.virtual.PathStart;
import io.github.glandais.gpx.virtual.QualityCheckException;
import io.github.glandais.gpx.virtual.QualityReport;
import io.github.glandais.gpx.virtual.RideDocuments;
import io.github.glandais.gpx.virtual.RideSummary;
import io.github.glandais.gpx.virtual.VirtualizeService;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProvider;
import io.github.glandais.gpx.virtual.power.cyclist.PacingPlanner;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import io.github.glandais.gpx.virtual.rider.AirDensityRule;
import io.github.glandais.gpx.virtual.rider.RiderHeartRate;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.LocalDate;
import java.time.LocalDateTime;
import java.time.LocalTime;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.time.format.DateTimeParseException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code virtualize IN… -o DIR}: the {@link GPXEnhancer} pipeline on every path of every input
 * file; writes {@code <name>.gpx} and {@code <name>.fit} (activity) per path.
 */
@Command(
        name = "virtualize",
        mixinStandardHelpOptions = true,
        sortOptions = false,
        description = {
            "Rides every track and route of GPX, TCX or FIT files with a virtual cyclist (10 m resampling, elevation"
                    + " fix, cornering and braking limits, power-balance simulation, heart rate, one point per"
                    + " second) and writes, per path, DIR/<name>.gpx and DIR/<name>.fit (a FIT activity).",
            "<name> is the input file's name without extension, with _1, _2… appended when the file has several"
                    + " paths; a folder's files keep their sub-folder under DIR (two inputs of one name, ride.gpx and"
                    + " ride.fit: the later one gives ride-fit). The outputs of a file are written together or not at"
                    + " all. The paths of a file after the first start by --path-start."
        })
final class VirtualizeCommand implements Callable<Integer> {

    /** Strava's sport type of a virtual ride; FIT cycling / virtual_activity. */
    static final String VIRTUAL_RIDE = "VirtualRide";

    @Spec
    private CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "IN", description = "GPX, TCX or FIT files, or folders (read recursively)")
    private List<Path> inputs;

    @Option(
            names = {"-o", "--output"},
            required = true,
            paramLabel = "DIR",
            description = "output folder (created)")
    private Path outputDir;

    @Mixin
    private RiderOptions rider;

    @Mixin
    private WindOptions wind;

    @Option(
            names = "--start",
            paramLabel = "ISO-8601",
            description = "start of the first path: 2025-07-14T08:00:00Z, an offset date-time, a"
                    + " local date-time (UTC) or a date (08:00 UTC); default: today 08:00 UTC")
    private String start;

    /** {@link PathStart} as the option spells it. */
    enum PathStartRule {
        sequential(PathStart.SEQUENTIAL),
        same(PathStart.SAME),
        daily(PathStart.DAILY);

        final PathStart rule;

        PathStartRule(PathStart rule) {
            this.rule = rule;
        }
    }

    @Option(
            names = "--path-start",
            paramLabel = "RULE",
            description = "when the paths of a file after the first start: sequential (each when the previous ride"
                    + " ended), same (all at --start) or daily (path k, counting from 0, k days after --start: the"
                    + " original library's rule); default: ${DEFAULT-VALUE}")
    private PathStartRule pathStart = PathStartRule.sequential;

    @Option(
            names = "--max-paths",
            paramLabel = "N",
            description = "the most tracks and routes with points one file may have (each gives a .gpx and a .fit);"
                    + " a file with more fails before any work (default: ${DEFAULT-VALUE})")
    @OptionRange(min = 1, max = 10_000)
    private int maxPaths = OutputLimits.DEFAULT_MAX_PATHS_PER_DOCUMENT;

    @Option(names = "--no-elevation-fix", description = "keep the file's elevations (still smoothed over 150 m)")
    private boolean noElevationFix;

    @Option(
            names = "--power-from-data",
            description = "ride with the file's recorded power instead of the constant power")
    private boolean powerFromData;

    /** How the rider spends its power. */
    enum Pacing {
        /** The course's rider as it is: the constant P* (or the recorded power). */
        constant,
        /** Power varied with grade at the constant rider's normalized power ({@link PacingPlanner}). */
        np
    }

    @Option(
            names = "--pacing",
            paramLabel = "RULE",
            description = "constant (the optimal power P* with the original's speed band) or np (power varied with"
                    + " grade, more uphill, less downhill, at the normalized power of the constant ride, bounded by"
                    + " --max-power and the speed limits); default: ${DEFAULT-VALUE}")
    private Pacing pacing = Pacing.constant;

    @Option(
            names = "--max-power",
            paramLabel = "W",
            description = "the rider's maximum power for --pacing np, W (default: the --rider profile's maxPowerW, else"
                    + " 1.5 x --power)")
    @OptionRange(min = 0, minExclusive = true, max = Cyclist.MAX_POWER_W, unit = "W")
    private Double maxPower;

    @Option(
            names = "--rider",
            paramLabel = "FILE",
            description = "rider profile (JSON, from `calibrate`): mass, CdA, Crr, efficiency, air density,"
                    + " resistance factor; --mass/--cd/--area/--crr/--efficiency given explicitly override it")
    private Path riderFile;

    @Option(
            names = "--air-density",
            paramLabel = "KG_M3",
            description = "fixed air density, kg/m³ (default: from each point's temperature and elevation,"
                    + " 1.225 where the file has no temperature)")
    @OptionRange(min = AirDensityRule.MIN_KG_M3, max = AirDensityRule.MAX_KG_M3, unit = "kg/m³")
    private Double airDensityKgM3;

    @Option(names = "--no-hr", description = "do not simulate heart rate")
    private boolean noHr;

    @Option(
            names = "--hr-model",
            paramLabel = "MODEL",
            description = "heart-rate model file (JSON, from `hr train`) instead of the shipped one")
    private Path hrModel;

    @Option(names = "--simplify", description = "simplify the ride with Douglas-Peucker (3 m)")
    private boolean simplify;

    @Mixin
    private MapterhornOptions mapterhorn;

    @Mixin
    private TileBudgetOptions tileBudget;

    @Mixin
    private StravaPowerOption gpxPower;

    /** What the FIT output of a ride is. */
    enum FitType {
        activity,
        course
    }

    @Option(
            names = "--fit-type",
            paramLabel = "TYPE",
            description = "FIT output: activity (to upload) or course (to follow on a device, as the original"
                    + " library wrote it: the virtual ride's times, the waypoints as course points); default:"
                    + " ${DEFAULT-VALUE}")
    private FitType fitType = FitType.activity;

    @Option(
            names = "--activity-type",
            paramLabel = "TYPE",
            description = "activity type of the ride: the GPX <type> and, for FIT, the sport and sub-sport"
                    + " (default: ${DEFAULT-VALUE}, FIT cycling / virtual_activity, so that it does not compete on"
                    + " real segments; e.g. cycling for a plain ride)")
    private String activityType = VIRTUAL_RIDE;

    @Mixin
    private FitOutputOptions fitOptions;

    @Mixin
    private SpikeOptions spikes;

    @Option(
            names = "--strict",
            description = "fail a file when a quality check of the pipeline fails (point spacing, elevation bounds,"
                    + " speed and power limits, heart-rate bounds) instead of only warning")
    private boolean strict;

    @Option(names = "--json", description = "print a JSON summary per path on stdout")
    private boolean json;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        Settings settings;
        try {
            settings = settings();
        } catch (IllegalArgumentException | IllegalStateException | IOException e) {
            err.println("gpx2web virtualize: " + Cli.message(e));
            return 2;
        }
        List<Map<String, Object>> rides = new ArrayList<>();
        // folders recursively, a progress bar on stderr for several files, errors per file
        int code = CliFiles.forEachInput(inputs, outputDir, err, "gpx2web virtualize", input -> {
            long[] points = new long[1];
            rides.addAll(ride(input, settings, out, err, points));
            return points[0];
        });
        if (json) {
            ObjectMapper mapper = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
            out.println(mapper.writeValueAsString(rides));
        }
        out.flush();
        return code;
    }

    /** Everything built from the options, once. */
    private record Settings(
            GPXEnhancer enhancer,
            CourseFactory courseFactory,
            Instant start,
            FitWriteOptions fitOptions,
            RiderProfile profile) {}

    /** The rider profile: {@code --rider} or the defaults, the explicit options on top. */
    private RiderProfile profile() throws IOException {
        RiderProfile base = riderFile == null ? RiderProfile.defaults() : RiderProfile.read(riderFile);
        RiderProfile p = rider.applyTo(base, spec.commandLine().getParseResult(), riderFile != null);
        if (airDensityKgM3 != null) {
            p = p.withAirDensity(AirDensityRule.fixed(airDensityKgM3), "option --air-density");
        }
        return p;
    }

    private Settings settings() throws IOException {
        Cyclist cyclist = rider.cyclist();
        Bike bike = rider.bike();
        RiderProfile profile = profile();
        PowerProvider power = powerFromData ? new PowerProviderFromData() : new PowerProviderConstant();
        WindProvider windProvider = wind.wind();
        CourseFactory factory = CourseFactory.of(profile, cyclist, bike, power, windProvider);
        if (activityType == null || activityType.isBlank()) {
            throw new IllegalArgumentException("--activity-type must not be blank");
        }
        FitWriteOptions fit = fitOptions
                .options(startOffset(start))
                // elevations from the terrain model (or the file's, smoothed over 150 m)
                .withGainPreset(noElevationFix ? GainPreset.GPS : GainPreset.DEM);
        if (fitOptions.ftpW == null && !Double.isNaN(profile.thresholdPowerW())) {
            // the profile's threshold power when --ftp is not given
            fit = fit.withThresholdPowerW(profile.thresholdPowerW());
        }
        GPXEnhancer enhancer = new GPXEnhancer(elevationStep(), heartRateModel(profile))
                .withKeepSpikes(spikes.keepSpikes)
                .withStrictQuality(strict)
                .withPathStart(pathStart.rule)
                .withOutputLimits(OutputLimits.defaults().withMaxPathsPerDocument(maxPaths));
        if (maxPower != null && pacing != Pacing.np) {
            throw new IllegalArgumentException("--max-power is for --pacing np");
        }
        if (pacing == Pacing.np) {
            // --max-power, else the profile's (--rider), else the planner's default (1.5 x --power)
            double maxW = maxPower != null ? maxPower : profile.maxPowerW();
            enhancer = enhancer.withPacing(new PacingPlanner(new VirtualizeService(), maxW));
        }
        Instant startTime = parseStart(start);
        // before any work: times the outputs can hold, for the longest rides the limits allow
        try {
            enhancer.checkTimeRange(startTime, maxPaths, FitFileWriter.MIN_TIME, FitFileWriter.MAX_TIME, "a FIT file");
            enhancer.checkTimeRange(
                    startTime, maxPaths, GPXFileWriter.MIN_TIME, GPXFileWriter.MAX_TIME, "a GPX document");
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("--" + e.getMessage(), e);
        }
        return new Settings(enhancer, factory, startTime, fit, profile);
    }

    private ElevationStep elevationStep() {
        if (noElevationFix) {
            return ElevationStep.smoothFileElevations();
        }
        MapterhornConfig config = mapterhorn.config();
        return new GPXElevationFixer(config, tileBudget.apply(ElevationFixOptions.defaults()))::fixElevation;
    }

    /**
     * The rider's personal heart-rate model when the profile has one (and no --hr-model is given),
     * else the population model (--hr-model or the shipped one) plus the profile's heart-rate offset.
     */
    private HeartRateModel heartRateModel(RiderProfile profile) throws IOException {
        if (noHr) {
            return HeartRateModel.none();
        }
        if (hrModel == null && riderFile != null) {
            Optional<PersonalHRModel> personal = RiderHeartRate.personalModel(profile, riderFile.toString());
            if (personal.isPresent()) {
                return personal.get()::simulateHeartRate;
            }
        }
        HRModel population;
        if (hrModel != null) {
            population = HRModel.read(hrModel);
        } else {
            try {
                population = HRModel.defaultModel();
            } catch (IllegalStateException e) {
                throw new IllegalStateException(
                        "no heart-rate model (" + e.getMessage() + "); use --no-hr or --hr-model", e);
            }
        }
        return HRSimulator.withOffset(population, profile.hrOffsetBpm())::simulateHeartRate;
    }

    /**
     * @param text the --start value, may be null
     * @return its offset when it is an offset date-time ({@code 2025-07-14T08:00:00+02:00}), else null
     */
    static ZoneOffset startOffset(String text) {
        if (text == null) {
            return null;
        }
        try {
            return OffsetDateTime.parse(text).getOffset();
        } catch (DateTimeParseException e) {
            return null;
        }
    }

    /**
     * @param text null for the default, else an instant, an offset date-time, a local date-time (UTC)
     *     or a date (08:00 UTC)
     * @return the start instant
     */
    static Instant parseStart(String text) {
        if (text == null) {
            return GPXEnhancer.defaultStart();
        }
        try {
            return OffsetDateTime.parse(text).toInstant();
        } catch (DateTimeParseException e) {
            // next form
        }
        try {
            return LocalDateTime.parse(text).toInstant(ZoneOffset.UTC);
        } catch (DateTimeParseException e) {
            // next form
        }
        try {
            return LocalDate.parse(text).atTime(LocalTime.of(8, 0)).toInstant(ZoneOffset.UTC);
        } catch (DateTimeParseException e) {
            throw new IllegalArgumentException("--start: not an ISO-8601 date-time or date: " + text);
        }
    }

    private List<Map<String, Object>> ride(
            BatchInput input, Settings settings, PrintWriter out, PrintWriter err, long[] points) throws IOException {
        Path file = input.file();
        GPX gpx = SpikeOptions.readWarningElevations(file, err, "gpx2web virtualize");
        int pathCount = gpx.getPaths().size();
        if (pathCount == 0 || gpx.getPaths().stream().allMatch(GPXPath::isEmpty)) {
            throw new IOException("no track or route with points");
        }
        // before any work (the enhancer checks the number of paths and the GPX times itself)
        settings.enhancer()
                .checkTimeRange(
                        settings.start(), pathCount, FitFileWriter.MIN_TIME, FitFileWriter.MAX_TIME, "a FIT file");
        List<QualityReport> reports;
        try {
            reports =
                    settings.enhancer().virtualizeWithReport(gpx, settings.start(), settings.courseFactory(), simplify);
        } catch (QualityCheckException e) {
            throw new IOException(e.getMessage(), e);
        }
        Map<Integer, QualityReport> reportOf = new HashMap<>();
        for (QualityReport q : reports) {
            reportOf.put(q.pathIndex(), q);
            for (String w : q.warnings()) {
                err.println(
                        "gpx2web virtualize: " + file + ": " + GpsSpikeFilter.label(q.pathIndex(), q.pathName()) + w);
            }
        }
        err.flush();
        Path base = outputDir.resolve(input.outputBase());
        Path dir = base.toAbsolutePath().getParent();
        Files.createDirectories(dir);
        CliFiles.removeStaleTemporaries(base);
        String name0 = base.getFileName().toString();
        List<Map<String, Object>> rides = new ArrayList<>();
        List<String> lines = new ArrayList<>();
        long ridePoints = 0;
        // every output of the file to temporary files, moved into place together at the end
        try (AtomicFiles.Group outputs = AtomicFiles.group()) {
            for (int k = 0; k < pathCount; k++) {
                GPXPath path = gpx.getPaths().get(k);
                if (path.isEmpty()) {
                    QualityReport left = reportOf.get(k);
                    // a path left out as unrideable was said above, with its reason
                    if (left == null
                            || left.findings().stream().noneMatch(f -> f.check() == QualityReport.Check.UNRIDEABLE)) {
                        err.println("gpx2web virtualize: " + file + ": " + GpsSpikeFilter.label(k, path.getName())
                                + "no point, skipped");
                    }
                    continue;
                }
                GPXPath ride = RideDocuments.asTrack(path);
                ride.setActivityType(activityType);
                ridePoints += ride.size();
                String name = name0 + RideDocuments.outputSuffix(gpx, k);
                Path gpxOut = base.resolveSibling(name + ".gpx");
                Path fitOut = base.resolveSibling(name + ".fit");
                GPX doc = RideDocuments.document(gpx, ride);
                GPXFileWriter gpxWriter = new GPXFileWriter(gpxPower.powerEncoding());
                outputs.add(gpxOut, o -> gpxWriter.write(doc, o));
                java.io.ByteArrayOutputStream fitBytes = new java.io.ByteArrayOutputStream();
                // what the FIT writer changes (far waypoints, moved times) is said, one line each
                for (String w : new FitFileWriter()
                        .write(
                                ride,
                                fitBytes,
                                fitType == FitType.course ? FitFileType.COURSE : FitFileType.ACTIVITY,
                                settings.fitOptions().withWaypoints(gpx.getWaypoints()))
                        .warnings()) {
                    err.println("gpx2web virtualize: " + file + ": " + name + ".fit: " + w);
                }
                byte[] fit = fitBytes.toByteArray();
                outputs.add(fitOut, o -> o.write(fit));
                RideSummary s = RideSummary.of(ride);
                Map<String, Object> r = new LinkedHashMap<>();
                r.put("file", file.toString());
                r.put("path", ride.getName());
                r.put("gpx", gpxOut.toString());
                r.put("fit", fitOut.toString());
                r.put("start", ride.getStartTime().orElseThrow().toString());
                r.put("totalTimeS", round(s.totalTimeS(), 1));
                r.put("distanceM", round(s.distanceM(), 1));
                r.put("avgSpeedMs", round(s.avgSpeedMs(), 3));
                r.put("maxSpeedMs", round(s.maxSpeedMs(), 3));
                r.put("avgPowerW", round(s.avgPowerW(), 1));
                r.put("normalizedPowerW", round(s.normalizedPowerW(), 1));
                r.put("avgHrBpm", round(s.avgHrBpm(), 1));
                r.put("movingTimeS", round(s.movingTimeS(), 1));
                r.put("pauses", ride.getGapCount());
                QualityReport q = reportOf.get(k);
                r.put("stalledS", round(s.stalledS(), 1));
                // a replay (--power-from-data): the recorded stops and gaps not ridden
                r.put(
                        "stopsDropped",
                        q == null ? 0 : q.pauses().map(p -> p.count()).orElse(0));
                r.put(
                        "stoppedRecordedS",
                        q == null ? 0.0 : round(q.pauses().map(p -> p.pausedS()).orElse(0.0), 1));
                r.put("spikesDropped", q == null ? 0 : q.spikesDropped());
                r.put("warnings", q == null ? List.of() : q.warnings());
                rides.add(r);
                lines.add(String.format(
                        Locale.ROOT,
                        "%s: %.2f km in %s%s, %.1f km/h (max %.1f), %s%s, %s",
                        gpxOut,
                        s.distanceM() / 1000,
                        hms(s.totalTimeS()),
                        ride.getGapCount() == 0
                                ? ""
                                : " (" + hms(s.movingTimeS()) + " moving, " + ride.getGapCount() + " pause"
                                        + (ride.getGapCount() == 1 ? "" : "s") + " between segments)",
                        s.avgSpeedMs() * 3.6,
                        s.maxSpeedMs() * 3.6,
                        Double.isNaN(s.avgPowerW()) ? "no power" : String.format(Locale.ROOT, "%.0f W", s.avgPowerW()),
                        Double.isNaN(s.normalizedPowerW())
                                ? ""
                                : String.format(Locale.ROOT, " (NP %.0f W)", s.normalizedPowerW()),
                        Double.isNaN(s.avgHrBpm())
                                ? "no heart rate"
                                : String.format(Locale.ROOT, "%.0f bpm", s.avgHrBpm())));
            }
            outputs.commit();
        }
        points[0] += ridePoints;
        if (!json) {
            for (String line : lines) {
                out.println(line);
            }
        }
        return rides;
    }

    private static Double round(double v, int decimals) {
        if (Double.isNaN(v) || Double.isInfinite(v)) {
            return null;
        }
        double f = Math.pow(10, decimals);
        return Math.round(v * f) / f;
    }

    private static String hms(double seconds) {
        long s = Math.round(seconds);
        return String.format(Locale.ROOT, "%d:%02d:%02d", s / 3600, (s / 60) % 60, s % 60);
    }
}
