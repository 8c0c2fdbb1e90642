package io.github.glandais.gpx.spark;

import io.github.glandais.gpx.batch.BatchOperations;
import io.github.glandais.gpx.batch.BatchOutputs;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.elevation.GainPreset;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GPXFilter;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.hr.PersonalHRModel;
import io.github.glandais.gpx.io.fit.FitDocument;
import io.github.glandais.gpx.io.fit.FitEditResult;
import io.github.glandais.gpx.io.fit.FitEdits;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitFileType;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.io.fit.FitWriteOptions;
import io.github.glandais.gpx.io.fit.FitWriteResult;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.io.write.PathCsvWriter;
import io.github.glandais.gpx.io.write.PathJsonWriter;
import io.github.glandais.gpx.io.write.PowerEncoding;
import io.github.glandais.gpx.virtual.Bike;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.CourseFactory;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.ElevationStep;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.HeartRateModel;
import io.github.glandais.gpx.virtual.RideDocuments;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderConstant;
import io.github.glandais.gpx.virtual.power.aero.wind.WindProviderNone;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderConstant;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import io.github.glandais.gpx.virtual.rider.AirDensityRule;
import io.github.glandais.gpx.virtual.rider.RiderHeartRate;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.time.DateTimeException;
import java.time.Instant;
import java.time.ZoneId;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.WeakHashMap;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FileSystem;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The built-in {@link FileOperation}s, each writing what the corresponding {@code gpx2web} command
 * writes, byte for byte and named the same way:
 *
 * <ul>
 *   <li>{@code convert --to gpx|json|csv}: {@code <name>.gpx|.json|.csv}; {@code --to fit}: {@code
 *       <name>.fit} for the first path, {@code <name>-2.fit}, {@code <name>-3.fit}, … for the others
 *       (course or activity by {@code --fit-type}, {@code auto}: activity when every point is timed);
 *       a FIT source not asked for a course is an edit of its messages ({@link FitEdits}, spikes
 *       dropped with {@code --drop-spikes}), one {@code <name>.fit} whatever its sessions;
 *   <li>{@code simplify}, {@code fix-elevation}: {@code <name>.gpx}, GPS spikes dropped first (as
 *       {@link BatchOperations#simplify(double)} and {@link BatchOperations#fixElevation});
 *   <li>{@code virtualize}: per non-empty path a track {@code <name>.gpx} and a FIT activity {@code
 *       <name>.fit}, named {@code <name>_1}, {@code <name>_2}, … when the file has several paths;
 *       the paths start one after the other (the enhancer's {@link
 *       io.github.glandais.gpx.virtual.PathStart}, sequential by default).
 * </ul>
 */
public final class FileOperations {

    private static final Logger LOG = LoggerFactory.getLogger(FileOperations.class);

    private FileOperations() {}

    /**
     * Builds the operation the options describe (the services it needs included: tile source, heart
     * rate model…). Called once per executor and options by {@link Services}.
     *
     * @param options the options
     * @param conf the Hadoop configuration, to read a {@code --hr-model} file
     * @return the operation
     * @throws IOException when the heart-rate model cannot be read
     * @throws IllegalArgumentException when the options are not those of a batch operation
     */
    public static FileOperation of(JobOptions options, Configuration conf) throws IOException {
        switch (options.operation()) {
            case CONVERT:
                return convert(options);
            case SIMPLIFY:
                return simplify(options.toleranceM(), options.keepSpikes(), options.readLimits());
            case FIX_ELEVATION:
                return fixElevation(
                        options.keepSpikes(),
                        new GPXElevationFixer(
                                mapterhorn(options),
                                options.withTileBudget(ElevationFixOptions.defaults()
                                        .withSmooth(!options.noSmooth())
                                        .withDensifyMaxStepM(options.densifyM()))),
                        options.readLimits());
            case VIRTUALIZE:
                RiderProfile profile = riderProfile(options, conf);
                GPXEnhancer enhancer = new GPXEnhancer(elevationStep(options), heartRateModel(options, conf))
                        .withKeepSpikes(options.keepSpikes())
                        .withStrictQuality(options.strict())
                        .withPathStart(options.pathStartRule())
                        .withOutputLimits(options.outputLimits())
                        .withPacing(options.pacingPlanner(profile.maxPowerW()));
                // before any file (on the driver, where the services are built first): the times the
                // outputs can hold, for the longest rides the limits allow, as gpx2web virtualize
                try {
                    enhancer.checkTimeRange(
                            options.start(),
                            options.maxPaths(),
                            FitFileWriter.MIN_TIME,
                            FitFileWriter.MAX_TIME,
                            "a FIT file");
                    enhancer.checkTimeRange(
                            options.start(),
                            options.maxPaths(),
                            GPXFileWriter.MIN_TIME,
                            GPXFileWriter.MAX_TIME,
                            "a GPX document");
                } catch (IllegalArgumentException e) {
                    throw new IllegalArgumentException("--" + e.getMessage(), e);
                }
                return virtualize(
                        enhancer,
                        courseFactory(options, profile),
                        options.start(),
                        options.simplify(),
                        powerEncoding(options),
                        options.fitType().equals("course") ? FitFileType.COURSE : FitFileType.ACTIVITY,
                        options.activityType(),
                        fitWriteOptions(
                                        options,
                                        options.startOffset() == null ? null : ZoneId.of(options.startOffset()))
                                // elevations from the terrain model (or the file's, smoothed over 150 m)
                                .withGainPreset(options.noElevationFix() ? GainPreset.GPS : GainPreset.DEM),
                        options.readLimits());
            default:
                throw new IllegalArgumentException(
                        options.operation().command() + " is a table, not a batch operation");
        }
    }

    /**
     * The FIT writer's options of {@code --climb-points}, {@code --course-speed}, {@code
     * --pause-threshold}, {@code --time-zone}, {@code --ftp}, {@code --exclude-power-zeros} and {@code
     * --fit-sub-sport}, checked as the command line checks them.
     *
     * @param o the options
     * @param defaultZone the zone when {@code --time-zone} is not given, may be {@code null}
     * @return the writer options
     * @throws IllegalArgumentException for an invalid value, naming the option
     */
    static FitWriteOptions fitWriteOptions(JobOptions o, ZoneId defaultZone) {
        FitWriteOptions f = FitWriteOptions.defaults().withClimbCoursePoints(o.climbPoints());
        if (o.courseSpeedKmh() != null) {
            if (!(o.courseSpeedKmh() > 0) || o.courseSpeedKmh().isInfinite()) {
                throw new IllegalArgumentException("--course-speed must be > 0 km/h, got " + o.courseSpeedKmh());
            }
            f = f.withCourseSpeedMs(o.courseSpeedKmh() / 3.6);
        }
        if (o.courseTiming() != null) {
            try {
                f = f.withCourseTiming(FitWriteOptions.CourseTiming.valueOf(
                        o.courseTiming().trim().toUpperCase(Locale.ROOT)));
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(
                        "--course-timing must be moving, recorded or speed, got " + o.courseTiming(), e);
            }
        }
        if (o.coursePointMaxDistanceM() != null) {
            if (!(o.coursePointMaxDistanceM() >= 0 && o.coursePointMaxDistanceM() <= 1_000_000)) {
                throw new IllegalArgumentException(
                        "--course-point-max-distance must be in [0, 1000000] m, got " + o.coursePointMaxDistanceM());
            }
            f = f.withCoursePointMaxDistanceM(o.coursePointMaxDistanceM());
        }
        if (o.pauseThresholdS() != null) {
            if (!(o.pauseThresholdS() > 0)) {
                throw new IllegalArgumentException("--pause-threshold must be > 0 s, got " + o.pauseThresholdS());
            }
            f = f.withPauseThresholdS(o.pauseThresholdS());
        }
        ZoneId zone = defaultZone;
        if (o.timeZone() != null) {
            try {
                zone = ZoneId.of(o.timeZone());
            } catch (DateTimeException e) {
                throw new IllegalArgumentException("--time-zone: not a time zone or offset: " + o.timeZone(), e);
            }
        }
        f = f.withZone(zone);
        if (o.ftpW() != null) {
            if (!(o.ftpW() > 0 && o.ftpW() < FitWriteOptions.MAX_THRESHOLD_POWER_W)) {
                throw new IllegalArgumentException("--ftp must be > 0 and < 65535 W, got " + o.ftpW());
            }
            f = f.withThresholdPowerW(o.ftpW());
        }
        f = f.withAveragePowerIncludingZeros(!o.excludePowerZeros());
        if (o.fitSubSport() != null) {
            try {
                f = f.withSubSport(o.fitSubSport());
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("--fit-sub-sport: " + e.getMessage(), e);
            }
        }
        return f;
    }

    private static PowerEncoding powerEncoding(JobOptions options) {
        return options.stravaPower() ? PowerEncoding.STRAVA_POWER : PowerEncoding.GARMIN_POWER_EXTENSION;
    }

    /**
     * @param options the {@code --tiles}, {@code --cache} and {@code --offline} options
     * @return the tile configuration, as the command line's
     */
    static MapterhornConfig mapterhorn(JobOptions options) {
        MapterhornConfig c = MapterhornConfig.defaults();
        if (options.tiles() != null) {
            c = c.withTileUrlTemplate(options.tiles());
        }
        if (options.cache() != null) {
            c = c.withCacheRoot(Path.of(options.cache()));
        }
        return c.withOffline(options.offline());
    }

    /**
     * @param toleranceM the Douglas-Peucker tolerance, metres
     * @param keepSpikes keep the GPS spikes (by default dropped first, as the batch's simplify)
     * @return {@code simplify}: every path simplified, written as {@code <name>.gpx}
     */
    public static FileOperation simplify(double toleranceM, boolean keepSpikes) {
        return simplify(toleranceM, keepSpikes, ReadLimits.defaults());
    }

    /**
     * @param toleranceM the Douglas-Peucker tolerance, metres
     * @param keepSpikes keep the GPS spikes (by default dropped first, as the batch's simplify)
     * @param limits the readers' limits
     * @return {@code simplify}: every path simplified, written as {@code <name>.gpx}
     */
    public static FileOperation simplify(double toleranceM, boolean keepSpikes, ReadLimits limits) {
        GPXFileWriter writer = new GPXFileWriter();
        return new FileOperation() {
            @Override
            public GPX read(String source, byte[] bytes) throws IOException {
                return keepSpikes ? FileOperation.readTrack(source, bytes, limits) : dropSpikes(source, bytes, limits);
            }

            @Override
            public void process(GPX gpx) {
                for (GPXPath path : gpx.getPaths()) {
                    GPXFilter.filterPointsDouglasPeucker(path, toleranceM);
                }
                gpx.markRewritten();
            }

            @Override
            public long write(GPX gpx, BatchOutputs outputs) throws IOException {
                outputs.write(".gpx", out -> writer.write(gpx, out));
                return gpx.getPointCount();
            }
        };
    }

    /**
     * @param keepSpikes keep the GPS spikes (by default dropped first, as the batch's fix-elevation)
     * @param fixer the elevation fixer, shared by every file (and so its tile caches)
     * @return {@code fix-elevation}: terrain elevations, written as {@code <name>.gpx}
     */
    public static FileOperation fixElevation(boolean keepSpikes, GPXElevationFixer fixer) {
        return fixElevation(keepSpikes, fixer, ReadLimits.defaults());
    }

    /**
     * @param keepSpikes keep the GPS spikes (by default dropped first, as the batch's fix-elevation)
     * @param fixer the elevation fixer, shared by every file (and so its tile caches)
     * @param limits the readers' limits
     * @return {@code fix-elevation}: terrain elevations, written as {@code <name>.gpx}
     */
    public static FileOperation fixElevation(boolean keepSpikes, GPXElevationFixer fixer, ReadLimits limits) {
        GPXFileWriter writer = new GPXFileWriter();
        return new FileOperation() {
            @Override
            public GPX read(String source, byte[] bytes) throws IOException {
                return keepSpikes ? FileOperation.readTrack(source, bytes, limits) : dropSpikes(source, bytes, limits);
            }

            @Override
            public void process(GPX gpx) {
                fixer.fixElevation(gpx);
            }

            @Override
            public long write(GPX gpx, BatchOutputs outputs) throws IOException {
                outputs.write(".gpx", out -> writer.write(gpx, out));
                return gpx.getPointCount();
            }
        };
    }

    /**
     * Reads a file as the batch's simplify and fix-elevation do: GPS spikes, (0, 0) positions and
     * glitched times dropped, each finding logged ({@link BatchOperations#dropSpikes}).
     */
    private static GPX dropSpikes(String source, byte[] bytes, ReadLimits limits) throws IOException {
        return BatchOperations.dropSpikes(file -> FileOperation.readTrack(source, bytes, limits))
                .read(Path.of(source));
    }

    private static FileOperation convert(JobOptions options) {
        String to = options.to();
        GPXFileWriter gpxWriter = new GPXFileWriter(powerEncoding(options)).withDerivedValues(options.derivedSpeed());
        PathJsonWriter jsonWriter = new PathJsonWriter();
        PathCsvWriter csvWriter = new PathCsvWriter(options.csvSeparator());
        FitFileWriter fitWriter = new FitFileWriter();
        String fitType = options.fitType();
        boolean drop = options.dropSpikes();
        ReadLimits limits = options.readLimits();
        OutputLimits outputLimits = options.outputLimits();
        FitWriteOptions fitOptions = fitWriteOptions(options, null);
        // FIT -> FIT is an edit of the source's messages (as gpx2web convert): kept per document read
        Map<GPX, FitDocument> documents = Collections.synchronizedMap(new WeakHashMap<>());
        return new FileOperation() {
            @Override
            public GPX read(String source, byte[] bytes) throws IOException {
                if (to.equals("fit") && !fitType.equals("course") && FileOperation.isFit(bytes)) {
                    FitReadResult r = new FitFileReader()
                            .withReadLimits(limits)
                            .keepingDocument()
                            .readDetailed(new ByteArrayInputStream(bytes), source);
                    GPX gpx = r.gpx();
                    FitDocument document = r.document().orElseThrow();
                    if (drop) {
                        FitEditResult edit = FitEdits.dropSpikes(document, gpx, new GpsSpikeFilter());
                        edit.changes().forEach(change -> LOG.info("{}: {}", source, change));
                        document = edit.document();
                    }
                    documents.put(gpx, document);
                    return gpx;
                }
                GPX gpx = FileOperation.readTrack(source, bytes, limits);
                if (drop) {
                    BatchOperations.dropSpikes(file -> gpx).read(Path.of(source));
                }
                return gpx;
            }

            @Override
            public void process(GPX gpx) {
                // convert writes the document as read
            }

            @Override
            public long write(GPX gpx, BatchOutputs outputs) throws IOException {
                if (gpx.getPointCount() == 0 && gpx.getWaypoints().isEmpty() && !documents.containsKey(gpx)) {
                    // never an empty output, as gpx2web convert (a FIT ride without positions has no point)
                    throw new IllegalArgumentException("no point and no waypoint: nothing to write");
                }
                switch (to) {
                    case "gpx":
                        outputs.write(".gpx", out -> gpxWriter.write(gpx, out));
                        break;
                    case "json":
                        outputs.write(".json", out -> jsonWriter.write(gpx, out));
                        break;
                    case "csv":
                        outputs.write(".csv", out -> csvWriter.write(gpx, out));
                        break;
                    default:
                        writeFit(gpx, outputs);
                }
                return gpx.getPointCount();
            }

            private void writeFit(GPX gpx, BatchOutputs outputs) throws IOException {
                FitDocument document = documents.remove(gpx);
                if (document != null) {
                    // the source's messages written back with the SDK's encoder: one file, every session
                    byte[] bytes = document.toBytes();
                    outputs.write(".fit", out -> out.write(bytes));
                    return;
                }
                if (gpx.getPaths().isEmpty()) {
                    throw new IllegalArgumentException("no track or route to write as FIT");
                }
                // one file per path, at most --max-paths, as gpx2web convert
                outputLimits.checkPaths(
                        "FIT conversion", gpx.getName(), gpx.getPaths().size());
                // encode every path first: a path FIT cannot hold is logged and left out (the others
                // are written, as gpx2web convert), the file fails only when none can be written
                FitWriteOptions withWaypoints =
                        fitOptions.withWaypoints(gpx.getWaypoints()).withCourseName(outputs.baseName());
                List<byte[]> files = new ArrayList<>();
                IllegalArgumentException firstFailure = null;
                int paths = gpx.getPaths().size();
                for (int i = 0; i < paths; i++) {
                    GPXPath path = gpx.getPaths().get(i);
                    String which = paths == 1
                            ? FitFileWriter.describe(path)
                            : "path " + (i + 1) + " (" + FitFileWriter.describe(path) + ")";
                    ByteArrayOutputStream bytes = new ByteArrayOutputStream();
                    FitWriteResult result;
                    try {
                        result = fitWriter.write(path, bytes, fitType(path), withWaypoints);
                    } catch (IllegalArgumentException e) {
                        LOG.warn("{}: {} not written: {}", outputs.baseName(), which, e.getMessage());
                        outputs.warn(which + " not written: " + e.getMessage());
                        if (firstFailure == null) {
                            firstFailure =
                                    paths == 1 ? e : new IllegalArgumentException(which + ": " + e.getMessage(), e);
                        }
                        continue;
                    }
                    // nothing moved silently: what the writer changed, logged per path
                    for (String w : result.warnings()) {
                        LOG.warn("{}: {}: {}", outputs.baseName(), which, w);
                        outputs.warn(which + ": " + w);
                    }
                    files.add(bytes.toByteArray());
                }
                if (files.isEmpty()) {
                    throw firstFailure;
                }
                for (int i = 0; i < files.size(); i++) {
                    byte[] bytes = files.get(i);
                    outputs.write(i == 0 ? ".fit" : "-" + (i + 1) + ".fit", out -> out.write(bytes));
                }
            }

            private FitFileType fitType(GPXPath path) {
                switch (fitType) {
                    case "course":
                        return FitFileType.COURSE;
                    case "activity":
                        return FitFileType.ACTIVITY;
                    default:
                        return FitFileWriter.autoType(path);
                }
            }
        };
    }

    /**
     * The virtual ride of every path, written as {@code gpx2web virtualize} writes it.
     *
     * @param enhancer the pipeline
     * @param courseFactory the rider, bike and providers of each path
     * @param start the start of the first path
     * @param simplify whether the pipeline simplifies the ride
     * @return the operation
     */
    public static FileOperation virtualize(
            GPXEnhancer enhancer, CourseFactory courseFactory, Instant start, boolean simplify) {
        return virtualize(
                enhancer,
                courseFactory,
                start,
                simplify,
                PowerEncoding.GARMIN_POWER_EXTENSION,
                FitFileType.ACTIVITY,
                "VirtualRide",
                FitWriteOptions.defaults().withGainPreset(GainPreset.DEM));
    }

    /**
     * @param enhancer the pipeline
     * @param courseFactory the rider, bike and providers of each path
     * @param start the start of the first path
     * @param simplify whether the pipeline simplifies the ride
     * @param power how the GPX writes power ({@code --strava-power})
     * @param fitType the FIT output, activity or course ({@code --fit-type})
     * @param activityType the rides' activity type ({@code --activity-type})
     * @param fitOptions the FIT writer's options (the file's waypoints are added)
     * @return the operation
     */
    public static FileOperation virtualize(
            GPXEnhancer enhancer,
            CourseFactory courseFactory,
            Instant start,
            boolean simplify,
            PowerEncoding power,
            FitFileType fitType,
            String activityType,
            FitWriteOptions fitOptions) {
        return virtualize(
                enhancer,
                courseFactory,
                start,
                simplify,
                power,
                fitType,
                activityType,
                fitOptions,
                ReadLimits.defaults());
    }

    /**
     * @param enhancer the pipeline
     * @param courseFactory the rider, bike and providers of each path
     * @param start the start of the first path
     * @param simplify whether the pipeline simplifies the ride
     * @param power how the GPX writes power ({@code --strava-power})
     * @param fitType the FIT output, activity or course ({@code --fit-type})
     * @param activityType the rides' activity type ({@code --activity-type})
     * @param fitOptions the FIT writer's options (the file's waypoints are added)
     * @param limits the readers' limits
     * @return the operation
     */
    public static FileOperation virtualize(
            GPXEnhancer enhancer,
            CourseFactory courseFactory,
            Instant start,
            boolean simplify,
            PowerEncoding power,
            FitFileType fitType,
            String activityType,
            FitWriteOptions fitOptions,
            ReadLimits limits) {
        GPXFileWriter gpxWriter = new GPXFileWriter(power);
        FitFileWriter fitWriter = new FitFileWriter();
        return new FileOperation() {
            @Override
            public GPX read(String source, byte[] bytes) throws IOException {
                return FileOperation.readTrack(source, bytes, limits);
            }

            @Override
            public void process(GPX gpx) throws IOException {
                if (gpx.getPaths().isEmpty() || gpx.getPaths().stream().allMatch(GPXPath::isEmpty)) {
                    throw new IOException("no track or route with points");
                }
                enhancer.virtualize(gpx, start, courseFactory, simplify);
            }

            @Override
            public long write(GPX gpx, BatchOutputs outputs) throws IOException {
                int pathCount = gpx.getPaths().size();
                long points = 0;
                for (int k = 0; k < pathCount; k++) {
                    GPXPath path = gpx.getPaths().get(k);
                    if (path.isEmpty()) {
                        continue;
                    }
                    GPXPath ride = RideDocuments.asTrack(path);
                    ride.setActivityType(activityType);
                    points += ride.size();
                    String name = RideDocuments.outputSuffix(gpx, k);
                    GPX doc = RideDocuments.document(gpx, ride);
                    byte[] fit = fitWriter.toBytes(ride, fitType, fitOptions.withWaypoints(gpx.getWaypoints()));
                    outputs.write(name + ".gpx", out -> gpxWriter.write(doc, out));
                    outputs.write(name + ".fit", out -> out.write(fit));
                }
                return points;
            }
        };
    }

    private static ElevationStep elevationStep(JobOptions options) {
        if (options.noElevationFix()) {
            return ElevationStep.smoothFileElevations();
        }
        return new GPXElevationFixer(mapterhorn(options), options.withTileBudget(ElevationFixOptions.defaults()))
                ::fixElevation;
    }

    /**
     * As {@code gpx2web virtualize}: the {@code --rider} profile's personal heart-rate model when it
     * has one and no {@code --hr-model} is given, else the population model ({@code --hr-model} or the
     * shipped one) plus the profile's heart-rate offset.
     */
    private static HeartRateModel heartRateModel(JobOptions options, Configuration conf) throws IOException {
        if (options.noHr()) {
            return HeartRateModel.none();
        }
        RiderProfile profile = RiderProfile.defaults();
        if (options.riderFile() != null) {
            org.apache.hadoop.fs.Path file = new org.apache.hadoop.fs.Path(options.riderFile());
            try (InputStream in = file.getFileSystem(conf).open(file)) {
                profile = RiderProfile.read(in, options.riderFile());
            }
            if (options.hrModel() == null) {
                Optional<PersonalHRModel> personal = RiderHeartRate.personalModel(profile, options.riderFile());
                if (personal.isPresent()) {
                    return personal.get()::simulateHeartRate;
                }
            }
        }
        HRModel population;
        if (options.hrModel() != null) {
            org.apache.hadoop.fs.Path file = new org.apache.hadoop.fs.Path(options.hrModel());
            FileSystem fs = file.getFileSystem(conf);
            try (InputStream in = fs.open(file)) {
                population = HRModel.read(in, options.hrModel());
            }
        } else {
            population = HRModel.defaultModel();
        }
        return HRSimulator.withOffset(population, profile.hrOffsetBpm())::simulateHeartRate;
    }

    /**
     * The rider of {@code gpx2web virtualize}: the {@code --rider} profile (read with the Hadoop
     * configuration) or the defaults, the rider options on top (with a profile, only those given),
     * {@code --air-density} fixing the density.
     */
    private static CourseFactory courseFactory(JobOptions o, RiderProfile profile) {
        Cyclist cyclist =
                new Cyclist(o.massKg(), o.powerW(), o.maxBrakeG(), o.cd(), o.areaM2(), o.maxLeanDeg(), o.maxSpeedKmh());
        Bike bike = new Bike(
                o.crr(),
                Constants.DEFAULT_INERTIA_FRONT,
                Constants.DEFAULT_INERTIA_REAR,
                o.wheelRadiusM(),
                o.efficiency());
        PowerProvider power = o.powerFromData() ? new PowerProviderFromData() : new PowerProviderConstant();
        WindProvider wind = o.windSpeedMs() == 0
                ? new WindProviderNone()
                : new WindProviderConstant(o.windSpeedMs(), Math.toRadians(o.windDirectionDeg()));
        return CourseFactory.of(profile, cyclist, bike, power, wind);
    }

    /**
     * The rider profile as gpx2web virtualize builds it: {@code --rider} (read through Hadoop) or the
     * defaults, the explicit options on top, {@code --air-density} fixing the density.
     */
    private static RiderProfile riderProfile(JobOptions o, Configuration conf) throws IOException {
        RiderProfile profile = RiderProfile.defaults();
        boolean fromFile = o.riderFile() != null;
        if (fromFile) {
            org.apache.hadoop.fs.Path file = new org.apache.hadoop.fs.Path(o.riderFile());
            try (InputStream in = file.getFileSystem(conf).open(file)) {
                profile = RiderProfile.read(in, o.riderFile());
            }
        }
        List<String> given = o.explicitRiderOptions();
        if (!fromFile || given.contains("--mass")) {
            profile = profile.withMassKg(o.massKg(), source(given, "--mass"));
        }
        if (!fromFile || given.contains("--cd") || given.contains("--area")) {
            double cd = fromFile && !given.contains("--cd") ? profile.cdAM2() / Constants.DEFAULT_FRONTAL_AREA : o.cd();
            double area = fromFile && !given.contains("--area") ? Constants.DEFAULT_FRONTAL_AREA : o.areaM2();
            profile = profile.withCdAM2(cd * area, source(given, given.contains("--cd") ? "--cd" : "--area"));
        }
        if (!fromFile || given.contains("--crr")) {
            profile = profile.withCrr(o.crr(), source(given, "--crr"));
        }
        if (!fromFile || given.contains("--efficiency")) {
            profile = profile.withEfficiency(o.efficiency(), source(given, "--efficiency"));
        }
        if (o.airDensityKgM3() != null) {
            profile = profile.withAirDensity(AirDensityRule.fixed(o.airDensityKgM3()), "option --air-density");
        }
        return profile;
    }

    private static String source(List<String> given, String option) {
        return given.contains(option) ? "option " + option : RiderProfile.DEFAULT_SOURCE;
    }
}
