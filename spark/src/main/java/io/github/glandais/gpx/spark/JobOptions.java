package io.github.glandais.gpx.spark;

import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.elevation.fix.ElevationFixOptions;
import io.github.glandais.gpx.filter.GPXFilter;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.GPXEnhancer;
import io.github.glandais.gpx.virtual.PathStart;
import io.github.glandais.gpx.virtual.VirtualizeService;
import io.github.glandais.gpx.virtual.power.cyclist.PacingPlanner;
import io.github.glandais.gpx.virtual.rider.AirDensityRule;
import java.io.Serializable;
import java.time.Duration;
import java.time.Instant;
import java.time.LocalDate;
import java.time.LocalDateTime;
import java.time.LocalTime;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.time.format.DateTimeParseException;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * Everything a {@link GpxSparkJob} run is told: the operation, the inputs, the output folder and
 * the options, with the command line's names and defaults ({@code gpx2web convert}, {@code
 * simplify}, {@code fix-elevation}, {@code virtualize}, {@code climbs}). Parsed on the driver by
 * {@link #parse}; the start of a virtual ride is resolved there once (so that every executor uses
 * the same instant). Immutable and {@link Serializable}: it is shipped to the executors, where it
 * is also the key of the services built once per executor ({@link Services}).
 *
 * @param operation what to do with each file
 * @param inputs files and folders, Hadoop paths or URIs ({@code rides/}, {@code file:/…}, {@code
 *     hdfs://…}, {@code s3a://…})
 * @param output the output folder (batch operations) or table folder (points, paths, climbs)
 * @param to convert: the output format, {@code gpx}, {@code fit}, {@code json} or {@code csv}
 * @param fitType convert: {@code auto}, {@code course} or {@code activity}
 * @param stravaPower convert, virtualize: GPX power as the bare {@code <power>} element Strava reads
 * @param derivedSpeed convert: GPX also gets the speed computed from the times where the source had
 *     none
 * @param csvSeparator convert: {@code ','} or {@code ';'}
 * @param dropSpikes convert: drop GPS spikes, (0, 0) positions and glitched times (kept by default)
 * @param keepSpikes simplify, fix-elevation, virtualize, climbs: keep them (dropped by default)
 * @param strict virtualize: fail a file whose ride is implausible instead of warning
 * @param climbPoints convert, virtualize: FIT course points at the start and summit of every climb
 * @param courseSpeedKmh convert, virtualize: FIT course speed of an untimed route, or {@code null}
 * @param courseTiming convert, virtualize: how a FIT course of a timed track is timed ({@code
 *     --course-timing}: {@code moving}, {@code recorded} or {@code speed}), or {@code null} (moving)
 * @param coursePointMaxDistanceM convert, virtualize: the farthest a waypoint may be from the route
 *     to be a FIT course point, metres ({@code --course-point-max-distance}), or {@code null} (200 m)
 * @param pauseThresholdS convert, virtualize: FIT activity pause threshold, or {@code null}
 * @param timeZone convert, virtualize: FIT local time zone, or {@code null}
 * @param fitSubSport convert, virtualize: FIT sub-sport, or {@code null}
 * @param activityType virtualize: the rides' activity type (default {@code VirtualRide})
 * @param startOffset virtualize: the offset of {@code --start} when it has one ({@code +02:00}), or
 *     {@code null}
 * @param toleranceM simplify: Douglas-Peucker tolerance, metres
 * @param noSmooth fix-elevation: keep the raw terrain elevations
 * @param densifyM fix-elevation: add points so that no step is longer than this, 0 for none
 * @param tiles fix-elevation, virtualize, climbs: the tile URL template, or {@code null}
 * @param cache the tile cache folder (local to each executor), or {@code null}
 * @param offline never download tiles
 * @param powerW virtualize: the cyclist's power, W
 * @param massKg virtualize: total mass, kg
 * @param cd virtualize: drag coefficient
 * @param areaM2 virtualize: frontal area, m²
 * @param crr virtualize: rolling resistance coefficient
 * @param efficiency virtualize: drivetrain efficiency
 * @param maxBrakeG virtualize: maximum braking, g
 * @param maxLeanDeg virtualize: maximum lean angle, degrees
 * @param maxSpeedKmh virtualize: maximum speed, km/h
 * @param wheelRadiusM virtualize: wheel radius, m
 * @param windSpeedMs virtualize: wind speed, m/s
 * @param windDirectionDeg virtualize: where the wind comes from, degrees
 * @param start virtualize: the start of every file's first path
 * @param noElevationFix virtualize: keep the files' elevations (smoothed)
 * @param powerFromData virtualize: ride with the recorded power
 * @param noHr virtualize: no heart rate
 * @param hrModel virtualize: a heart-rate model file (readable by every executor), or {@code null}
 * @param simplify virtualize: Douglas-Peucker on the ride
 * @param fixElevation climbs: terrain elevations before detecting
 * @param filesPerTask how many files one Spark task processes, {@code >= 1} (1: one task per file)
 * @param maxFileBytes every operation: the largest input file, bytes, in [14, {@value
 *     #MAX_FILE_BYTES_LIMIT}] ({@code
 *     --max-file-bytes}, default {@value #DEFAULT_MAX_FILE_BYTES}); a larger file is a failure row,
 *     refused from its length before a byte of it is read, and no file is read past it; it is also
 *     the readers' {@link ReadLimits#maxDocumentBytes()} and {@link ReadLimits#maxFitBytes()}
 * @param maxPointsPerPath every operation: the readers' {@link ReadLimits#maxPointsPerPath()}
 *     ({@code --max-points-per-path})
 * @param maxPointsPerDocument every operation: {@link ReadLimits#maxPointsPerDocument()} ({@code
 *     --max-points-per-document})
 * @param maxPathsPerDocument every operation: {@link ReadLimits#maxPathsPerDocument()} ({@code
 *     --max-paths-per-document})
 * @param maxWaypointsPerDocument every operation: {@link ReadLimits#maxWaypointsPerDocument()}
 *     ({@code --max-waypoints-per-document})
 * @param maxTiles fix-elevation, virtualize, climbs: the most distinct elevation tiles one file may
 *     need ({@code --max-tiles}, {@link ElevationFixOptions#maxTilesPerDocument()}), or {@code null}
 *     for the default
 * @param tilesDeadlineS fix-elevation, virtualize, climbs: the longest time getting one file's tiles
 *     may take, seconds ({@code --tiles-deadline}), or {@code null} for the default
 * @param pathStart virtualize: when the paths of a file after the first start ({@code --path-start}
 *     {@code sequential}, the default, {@code same} or {@code daily}: {@link PathStart})
 * @param ftpW convert, virtualize: FIT activity threshold power, W ({@code --ftp}), or {@code null}
 * @param excludePowerZeros convert, virtualize: FIT average power over the non-zero values only
 *     ({@code --exclude-power-zeros})
 * @param riderFile virtualize: a rider profile file ({@code --rider}, readable by every executor), or
 *     {@code null}
 * @param airDensityKgM3 virtualize: a fixed air density, kg/m³ ({@code --air-density}), or {@code
 *     null} (from the points' temperature and elevation)
 * @param explicitRiderOptions virtualize: the rider options given ({@code --mass}, {@code --cd},
 *     {@code --area}, {@code --crr}, {@code --efficiency}): with {@code --rider}, only these override
 *     the profile
 * @param maxPaths virtualize, convert (FIT): the most paths one file may have, in [1, 10 000]
 *     ({@code --max-paths}, default {@value OutputLimits#DEFAULT_MAX_PATHS_PER_DOCUMENT}: {@link
 *     OutputLimits#maxPathsPerDocument()})
 * @param pacing virtualize: {@code constant} (the default) or {@code np} ({@code --pacing}: power varied
 *     with grade at the constant ride's normalized power, {@link PacingPlanner})
 * @param maxPowerW virtualize: the rider's maximum power for {@code --pacing np}, W ({@code
 *     --max-power}, in (0, {@value Cyclist#MAX_POWER_W}]), or {@code null} for the planner's default
 */
public record JobOptions(
        Operation operation,
        List<String> inputs,
        String output,
        String to,
        String fitType,
        boolean stravaPower,
        boolean derivedSpeed,
        char csvSeparator,
        boolean dropSpikes,
        boolean keepSpikes,
        boolean strict,
        boolean climbPoints,
        Double courseSpeedKmh,
        String courseTiming,
        Double coursePointMaxDistanceM,
        Double pauseThresholdS,
        String timeZone,
        String fitSubSport,
        String activityType,
        String startOffset,
        double toleranceM,
        boolean noSmooth,
        double densifyM,
        String tiles,
        String cache,
        boolean offline,
        double powerW,
        double massKg,
        double cd,
        double areaM2,
        double crr,
        double efficiency,
        double maxBrakeG,
        double maxLeanDeg,
        double maxSpeedKmh,
        double wheelRadiusM,
        double windSpeedMs,
        double windDirectionDeg,
        Instant start,
        boolean noElevationFix,
        boolean powerFromData,
        boolean noHr,
        String hrModel,
        boolean simplify,
        boolean fixElevation,
        int filesPerTask,
        long maxFileBytes,
        int maxPointsPerPath,
        int maxPointsPerDocument,
        int maxPathsPerDocument,
        int maxWaypointsPerDocument,
        Integer maxTiles,
        Long tilesDeadlineS,
        String pathStart,
        int maxPaths,
        Double ftpW,
        boolean excludePowerZeros,
        String riderFile,
        Double airDensityKgM3,
        List<String> explicitRiderOptions,
        String pacing,
        Double maxPowerW)
        implements Serializable {

    private static final long serialVersionUID = 1L;

    /**
     * Default {@link #maxFileBytes()}: 64 MiB, the FIT readers' limit (a 1 000 km ride recorded every
     * second is about 30 MB of GPX). A file is held in memory once while it is read, so this bounds
     * what one task holds before the readers' own limits apply.
     */
    public static final long DEFAULT_MAX_FILE_BYTES = 64L << 20;

    /** Largest {@link #maxPaths()}, as the command line's range. */
    public static final int MAX_PATHS_LIMIT = 10_000;

    /** Largest {@link #maxFileBytes()}: a file is held as one array while it is read. */
    public static final long MAX_FILE_BYTES_LIMIT = Integer.MAX_VALUE - 8;

    private static final Set<Operation> CONVERT = EnumSet.of(Operation.CONVERT);
    private static final Set<Operation> SIMPLIFY = EnumSet.of(Operation.SIMPLIFY);
    private static final Set<Operation> FIX = EnumSet.of(Operation.FIX_ELEVATION);
    private static final Set<Operation> VIRTUALIZE = EnumSet.of(Operation.VIRTUALIZE);
    private static final Set<Operation> CLIMBS = EnumSet.of(Operation.CLIMBS);
    private static final Set<Operation> TILES =
            EnumSet.of(Operation.FIX_ELEVATION, Operation.VIRTUALIZE, Operation.CLIMBS);
    private static final Set<Operation> ALL = EnumSet.allOf(Operation.class);

    /** The rider options that override a {@code --rider} profile when given. */
    static final List<String> RIDER_OPTIONS = List.of("--mass", "--cd", "--area", "--crr", "--efficiency");

    /** The options with a value, and the operations that take them. */
    private static final Map<String, Set<Operation>> VALUED = new LinkedHashMap<>();
    /** The flags, and the operations that take them. */
    private static final Map<String, Set<Operation>> FLAGS = new LinkedHashMap<>();

    static {
        VALUED.put("--to", CONVERT);
        VALUED.put("--fit-type", EnumSet.of(Operation.CONVERT, Operation.VIRTUALIZE));
        VALUED.put("--csv-separator", CONVERT);
        FLAGS.put("--strava-power", EnumSet.of(Operation.CONVERT, Operation.VIRTUALIZE));
        FLAGS.put("--derived-speed", CONVERT);
        FLAGS.put("--drop-spikes", CONVERT);
        FLAGS.put(
                "--keep-spikes",
                EnumSet.of(Operation.SIMPLIFY, Operation.FIX_ELEVATION, Operation.VIRTUALIZE, Operation.CLIMBS));
        FLAGS.put("--strict", VIRTUALIZE);
        Set<Operation> fitOut = EnumSet.of(Operation.CONVERT, Operation.VIRTUALIZE);
        FLAGS.put("--climb-points", fitOut);
        VALUED.put("--course-speed", fitOut);
        VALUED.put("--course-timing", fitOut);
        VALUED.put("--course-point-max-distance", fitOut);
        VALUED.put("--pause-threshold", fitOut);
        VALUED.put("--time-zone", fitOut);
        VALUED.put("--fit-sub-sport", fitOut);
        VALUED.put("--ftp", fitOut);
        FLAGS.put("--exclude-power-zeros", fitOut);
        VALUED.put("--activity-type", VIRTUALIZE);
        VALUED.put("--tolerance", SIMPLIFY);
        FLAGS.put("--no-smooth", FIX);
        VALUED.put("--densify", FIX);
        VALUED.put("--tiles", TILES);
        VALUED.put("--cache", TILES);
        FLAGS.put("--offline", TILES);
        VALUED.put("--max-tiles", TILES);
        VALUED.put("--path-start", VIRTUALIZE);
        VALUED.put("--pacing", VIRTUALIZE);
        VALUED.put("--max-power", VIRTUALIZE);
        VALUED.put("--max-paths", EnumSet.of(Operation.CONVERT, Operation.VIRTUALIZE));
        VALUED.put("--tiles-deadline", TILES);
        for (String o : new String[] {
            "--power",
            "--mass",
            "--cd",
            "--area",
            "--crr",
            "--efficiency",
            "--max-brake-g",
            "--max-lean-deg",
            "--max-speed-kmh",
            "--wheel-radius",
            "--wind-speed",
            "--wind-direction",
            "--start",
            "--hr-model",
            "--rider",
            "--air-density"
        }) {
            VALUED.put(o, VIRTUALIZE);
        }
        VALUED.put("-o", VIRTUALIZE);
        VALUED.put("--output", VIRTUALIZE);
        FLAGS.put("--no-elevation-fix", VIRTUALIZE);
        FLAGS.put("--power-from-data", VIRTUALIZE);
        FLAGS.put("--no-hr", VIRTUALIZE);
        FLAGS.put("--simplify", VIRTUALIZE);
        FLAGS.put("--fix-elevation", CLIMBS);
        VALUED.put("--files-per-task", ALL);
        VALUED.put("--max-file-bytes", ALL);
        VALUED.put("--max-points-per-path", ALL);
        VALUED.put("--max-points-per-document", ALL);
        VALUED.put("--max-paths-per-document", ALL);
        VALUED.put("--max-waypoints-per-document", ALL);
    }

    /** Validates the options. */
    public JobOptions {
        Objects.requireNonNull(operation, "operation");
        inputs = List.copyOf(inputs);
        Objects.requireNonNull(output, "output");
        Objects.requireNonNull(start, "start");
        if (inputs.isEmpty()) {
            throw new IllegalArgumentException("at least one input file or folder is needed");
        }
        if (operation == Operation.CONVERT) {
            if (to == null) {
                throw new IllegalArgumentException("convert: give the output format with --to gpx|fit|json|csv");
            }
            if (!List.of("gpx", "fit", "json", "csv").contains(to)) {
                throw new IllegalArgumentException("--to: gpx, fit, json or csv, got '" + to + "'");
            }
        }
        if (operation == Operation.VIRTUALIZE
                ? !List.of("course", "activity").contains(fitType)
                : !List.of("auto", "course", "activity").contains(fitType)) {
            throw new IllegalArgumentException("--fit-type: "
                    + (operation == Operation.VIRTUALIZE ? "activity or course" : "auto, course or activity")
                    + ", got '" + fitType + "'");
        }
        if (activityType == null || activityType.isBlank()) {
            throw new IllegalArgumentException("--activity-type must not be blank");
        }
        if (csvSeparator != ',' && csvSeparator != ';') {
            throw new IllegalArgumentException("--csv-separator must be ',' or ';', got '" + csvSeparator + "'");
        }
        if (!(toleranceM >= 0) || Double.isInfinite(toleranceM)) {
            throw new IllegalArgumentException("--tolerance must be a finite number >= 0, got " + toleranceM);
        }
        if (!Double.isFinite(windDirectionDeg)) {
            throw new IllegalArgumentException("--wind-direction must be finite, got " + windDirectionDeg);
        }
        if (filesPerTask < 1) {
            throw new IllegalArgumentException("--files-per-task must be >= 1, got " + filesPerTask);
        }
        if (maxFileBytes < 14 || maxFileBytes > MAX_FILE_BYTES_LIMIT) {
            throw new IllegalArgumentException(
                    "--max-file-bytes must be in [14, " + MAX_FILE_BYTES_LIMIT + "], got " + maxFileBytes);
        }
        if (maxPointsPerPath < 1) {
            throw new IllegalArgumentException("--max-points-per-path must be >= 1, got " + maxPointsPerPath);
        }
        if (maxPointsPerDocument < 1) {
            throw new IllegalArgumentException("--max-points-per-document must be >= 1, got " + maxPointsPerDocument);
        }
        if (maxPathsPerDocument < 1) {
            throw new IllegalArgumentException("--max-paths-per-document must be >= 1, got " + maxPathsPerDocument);
        }
        if (maxTiles != null && (maxTiles < 1 || maxTiles > ElevationFixOptions.MAX_TILES_PER_DOCUMENT_LIMIT)) {
            throw new IllegalArgumentException("--max-tiles must be in [1, "
                    + ElevationFixOptions.MAX_TILES_PER_DOCUMENT_LIMIT + "], got " + maxTiles);
        }
        if (tilesDeadlineS != null && tilesDeadlineS < 1) {
            throw new IllegalArgumentException("--tiles-deadline must be at least 1 s, got " + tilesDeadlineS);
        }
        if (!List.of("constant", "np").contains(pacing)) {
            throw new IllegalArgumentException("--pacing: constant or np, got '" + pacing + "'");
        }
        if (maxPowerW != null && !(maxPowerW > 0 && maxPowerW <= Cyclist.MAX_POWER_W)) {
            throw new IllegalArgumentException(
                    "--max-power must be in (0, " + Cyclist.MAX_POWER_W + "] W, got " + maxPowerW);
        }
        if (maxPowerW != null && !"np".equals(pacing)) {
            throw new IllegalArgumentException("--max-power is for --pacing np");
        }
        if (!List.of("sequential", "same", "daily").contains(pathStart)) {
            throw new IllegalArgumentException("--path-start: sequential, same or daily, got '" + pathStart + "'");
        }
        if (maxPaths < 1 || maxPaths > MAX_PATHS_LIMIT) {
            throw new IllegalArgumentException("--max-paths must be in [1, " + MAX_PATHS_LIMIT + "], got " + maxPaths);
        }
        explicitRiderOptions = explicitRiderOptions == null ? List.of() : List.copyOf(explicitRiderOptions);
        if (airDensityKgM3 != null
                && !(airDensityKgM3 >= AirDensityRule.MIN_KG_M3 && airDensityKgM3 <= AirDensityRule.MAX_KG_M3)) {
            throw new IllegalArgumentException("--air-density must be in [" + AirDensityRule.MIN_KG_M3 + ", "
                    + AirDensityRule.MAX_KG_M3 + "] kg/m³, got " + airDensityKgM3);
        }
        if (maxWaypointsPerDocument < 0) {
            throw new IllegalArgumentException(
                    "--max-waypoints-per-document must be >= 0, got " + maxWaypointsPerDocument);
        }
    }

    /**
     * Parses a command line {@code OPERATION IN… OUT [options]} (options anywhere; for virtualize
     * {@code -o DIR} may give the output instead of the last positional argument, as in {@code
     * gpx2web virtualize IN… -o DIR}).
     *
     * @param args the arguments
     * @return the options
     * @throws IllegalArgumentException naming the offending argument when the line is not valid
     */
    public static JobOptions parse(String... args) {
        List<String> positional = new ArrayList<>();
        Map<String, String> values = new LinkedHashMap<>();
        for (int i = 0; i < args.length; i++) {
            String a = args[i];
            String name = a;
            String value = null;
            int eq = a.indexOf('=');
            if (a.startsWith("--") && eq > 0) {
                name = a.substring(0, eq);
                value = a.substring(eq + 1);
            }
            if (VALUED.containsKey(name)) {
                if (value == null) {
                    if (i + 1 >= args.length) {
                        throw new IllegalArgumentException(name + " needs a value");
                    }
                    value = args[++i];
                }
                values.put(name, value);
            } else if (FLAGS.containsKey(name)) {
                if (value != null) {
                    throw new IllegalArgumentException(name + " takes no value");
                }
                values.put(name, "true");
            } else if (a.startsWith("-") && a.length() > 1) {
                throw new IllegalArgumentException("unknown option " + a);
            } else {
                positional.add(a);
            }
        }
        if (positional.isEmpty()) {
            throw new IllegalArgumentException(
                    "no operation: convert, simplify, fix-elevation, virtualize, points," + " paths or climbs");
        }
        Operation operation = Operation.byCommand(positional.get(0));
        for (String name : values.keySet()) {
            Set<Operation> allowed = VALUED.containsKey(name) ? VALUED.get(name) : FLAGS.get(name);
            if (!allowed.contains(operation)) {
                throw new IllegalArgumentException(name + " does not apply to " + operation.command());
            }
        }
        List<String> rest = positional.subList(1, positional.size());
        String output = values.containsKey("-o") ? values.get("-o") : values.get("--output");
        List<String> inputs;
        if (output != null) {
            inputs = rest;
        } else {
            if (rest.size() < 2) {
                throw new IllegalArgumentException(
                        operation.command() + ": give the inputs and the output: " + operation.command() + " IN… OUT");
            }
            inputs = rest.subList(0, rest.size() - 1);
            output = rest.get(rest.size() - 1);
        }
        String sep = values.getOrDefault("--csv-separator", ",");
        if (sep.length() != 1) {
            throw new IllegalArgumentException("--csv-separator must be one character, got '" + sep + "'");
        }
        String to = values.get("--to");
        return new JobOptions(
                operation,
                inputs,
                output,
                to == null ? null : to.toLowerCase(Locale.ROOT),
                values.getOrDefault("--fit-type", operation == Operation.VIRTUALIZE ? "activity" : "auto")
                        .toLowerCase(Locale.ROOT),
                values.containsKey("--strava-power"),
                values.containsKey("--derived-speed"),
                sep.charAt(0),
                values.containsKey("--drop-spikes"),
                values.containsKey("--keep-spikes"),
                values.containsKey("--strict"),
                values.containsKey("--climb-points"),
                values.containsKey("--course-speed") ? number(values, "--course-speed", 0) : null,
                values.get("--course-timing"),
                values.containsKey("--course-point-max-distance")
                        ? number(values, "--course-point-max-distance", 0)
                        : null,
                values.containsKey("--pause-threshold") ? number(values, "--pause-threshold", 0) : null,
                values.get("--time-zone"),
                values.get("--fit-sub-sport"),
                values.getOrDefault("--activity-type", "VirtualRide"),
                startOffset(values.get("--start")),
                number(values, "--tolerance", GPXFilter.DEFAULT_TOLERANCE_M),
                values.containsKey("--no-smooth"),
                number(values, "--densify", 0),
                values.get("--tiles"),
                values.get("--cache"),
                values.containsKey("--offline"),
                number(values, "--power", Constants.DEFAULT_CYCLIST_POWER_W),
                number(values, "--mass", Constants.DEFAULT_CYCLIST_MASS_KG),
                number(values, "--cd", Constants.DEFAULT_DRAG_COEFFICIENT),
                number(values, "--area", Constants.DEFAULT_FRONTAL_AREA),
                number(values, "--crr", Constants.DEFAULT_CRR),
                number(values, "--efficiency", Constants.DEFAULT_DRIVETRAIN_EFFICIENCY),
                number(values, "--max-brake-g", Constants.DEFAULT_MAX_BRAKE_G),
                number(values, "--max-lean-deg", Constants.DEFAULT_MAX_LEAN_ANGLE_DEG),
                number(values, "--max-speed-kmh", Constants.DEFAULT_MAX_SPEED_KMH),
                number(values, "--wheel-radius", Constants.DEFAULT_WHEEL_RADIUS),
                number(values, "--wind-speed", 0),
                number(values, "--wind-direction", 0),
                parseStart(values.get("--start")),
                values.containsKey("--no-elevation-fix"),
                values.containsKey("--power-from-data"),
                values.containsKey("--no-hr"),
                values.get("--hr-model"),
                values.containsKey("--simplify"),
                values.containsKey("--fix-elevation"),
                (int) number(values, "--files-per-task", 1),
                integer(values, "--max-file-bytes", DEFAULT_MAX_FILE_BYTES),
                count(values, "--max-points-per-path", ReadLimits.DEFAULT_MAX_POINTS_PER_PATH),
                count(values, "--max-points-per-document", ReadLimits.DEFAULT_MAX_POINTS_PER_DOCUMENT),
                count(values, "--max-paths-per-document", ReadLimits.DEFAULT_MAX_PATHS_PER_DOCUMENT),
                count(values, "--max-waypoints-per-document", ReadLimits.DEFAULT_MAX_WAYPOINTS_PER_DOCUMENT),
                values.containsKey("--max-tiles") ? count(values, "--max-tiles", 0) : null,
                values.containsKey("--tiles-deadline") ? integer(values, "--tiles-deadline", 0) : null,
                values.getOrDefault("--path-start", "sequential").toLowerCase(Locale.ROOT),
                count(values, "--max-paths", OutputLimits.DEFAULT_MAX_PATHS_PER_DOCUMENT),
                values.containsKey("--ftp") ? number(values, "--ftp", 0) : null,
                values.containsKey("--exclude-power-zeros"),
                values.get("--rider"),
                values.containsKey("--air-density") ? number(values, "--air-density", 0) : null,
                RIDER_OPTIONS.stream().filter(values::containsKey).toList(),
                values.getOrDefault("--pacing", "constant").toLowerCase(Locale.ROOT),
                values.containsKey("--max-power") ? number(values, "--max-power", 0) : null);
    }

    /**
     * @param profileMaxPowerW the rider profile's maximum power, W, NaN when it has none
     * @return the pacing planner of {@code --pacing np}, {@code null} for {@code constant}; its maximum
     *     power is {@link #maxPowerW()}, else the profile's, else the planner's default
     */
    public PacingPlanner pacingPlanner(double profileMaxPowerW) {
        if (!"np".equals(pacing)) {
            return null;
        }
        return new PacingPlanner(new VirtualizeService(), maxPowerW == null ? profileMaxPowerW : maxPowerW);
    }

    /** @return {@link #pathStart()} as the enhancer's rule */
    public PathStart pathStartRule() {
        return PathStart.valueOf(pathStart.toUpperCase(Locale.ROOT));
    }

    /** @return the outputs' limit of {@link #maxPaths()} */
    public OutputLimits outputLimits() {
        return OutputLimits.defaults().withMaxPathsPerDocument(maxPaths);
    }

    /**
     * @param fix the operation's elevation fix options
     * @return them with the tile budget of {@code --max-tiles} and {@code --tiles-deadline}, as the
     *     command line applies them
     */
    ElevationFixOptions withTileBudget(ElevationFixOptions fix) {
        ElevationFixOptions o = fix;
        if (maxTiles != null) {
            o = o.withMaxTilesPerDocument(maxTiles);
        }
        if (tilesDeadlineS != null) {
            o = o.withDocumentDeadline(Duration.ofSeconds(tilesDeadlineS));
        }
        return o;
    }

    /**
     * @return the readers' limits of this run: the library's defaults ({@link ReadLimits#defaults()})
     *     with the bytes of a document (GPX and FIT) at {@link #maxFileBytes()} and the counts given
     *     by the options
     */
    public ReadLimits readLimits() {
        return ReadLimits.defaults()
                .withMaxDocumentBytes(maxFileBytes)
                .withMaxFitBytes(maxFileBytes)
                .withMaxPointsPerPath(maxPointsPerPath)
                .withMaxPointsPerDocument(maxPointsPerDocument)
                .withMaxPathsPerDocument(maxPathsPerDocument)
                .withMaxWaypointsPerDocument(maxWaypointsPerDocument);
    }

    /** @return the option names this parser knows (with and without a value) */
    static Set<String> optionNames() {
        Set<String> names = new java.util.TreeSet<>(VALUED.keySet());
        names.addAll(FLAGS.keySet());
        return names;
    }

    /**
     * @param operation an operation
     * @return the option names it takes
     */
    static Set<String> optionNames(Operation operation) {
        Set<String> names = new java.util.TreeSet<>();
        VALUED.forEach((k, v) -> {
            if (v.contains(operation)) {
                names.add(k);
            }
        });
        FLAGS.forEach((k, v) -> {
            if (v.contains(operation)) {
                names.add(k);
            }
        });
        return names;
    }

    private static double number(Map<String, String> values, String name, double defaultValue) {
        String v = values.get(name);
        if (v == null) {
            return defaultValue;
        }
        try {
            return Double.parseDouble(v);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + ": not a number: '" + v + "'", e);
        }
    }

    private static long integer(Map<String, String> values, String name, long defaultValue) {
        String v = values.get(name);
        if (v == null) {
            return defaultValue;
        }
        try {
            return Long.parseLong(v.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + ": not a whole number: '" + v + "'", e);
        }
    }

    private static int count(Map<String, String> values, String name, int defaultValue) {
        long v = integer(values, name, defaultValue);
        if (v > Integer.MAX_VALUE) {
            throw new IllegalArgumentException(name + " must be <= " + Integer.MAX_VALUE + ", got " + v);
        }
        return (int) Math.max(Integer.MIN_VALUE, v);
    }

    /**
     * @param text the {@code --start} value, may be {@code null}
     * @return its offset when it is an offset date-time ({@code 2025-07-14T08:00:00+02:00}), else
     *     {@code null}
     */
    static String startOffset(String text) {
        if (text == null) {
            return null;
        }
        try {
            return OffsetDateTime.parse(text).getOffset().getId();
        } catch (DateTimeParseException e) {
            return null;
        }
    }

    /**
     * The start of a virtual ride, as {@code gpx2web virtualize --start} reads it.
     *
     * @param text {@code null} for the default (today 08:00 UTC), else an instant or offset date-time,
     *     a local date-time (UTC) or a date (08:00 UTC)
     * @return the instant
     * @throws IllegalArgumentException when the text is none of those
     */
    public static Instant parseStart(String text) {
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

    /**
     * @return these options without inputs and output: what the services of an executor depend on
     */
    JobOptions serviceKey() {
        return new JobOptions(
                operation,
                List.of("-"),
                "-",
                to,
                fitType,
                stravaPower,
                derivedSpeed,
                csvSeparator,
                dropSpikes,
                keepSpikes,
                strict,
                climbPoints,
                courseSpeedKmh,
                courseTiming,
                coursePointMaxDistanceM,
                pauseThresholdS,
                timeZone,
                fitSubSport,
                activityType,
                startOffset,
                toleranceM,
                noSmooth,
                densifyM,
                tiles,
                cache,
                offline,
                powerW,
                massKg,
                cd,
                areaM2,
                crr,
                efficiency,
                maxBrakeG,
                maxLeanDeg,
                maxSpeedKmh,
                wheelRadiusM,
                windSpeedMs,
                windDirectionDeg,
                start,
                noElevationFix,
                powerFromData,
                noHr,
                hrModel,
                simplify,
                fixElevation,
                1,
                maxFileBytes,
                maxPointsPerPath,
                maxPointsPerDocument,
                maxPathsPerDocument,
                maxWaypointsPerDocument,
                maxTiles,
                tilesDeadlineS,
                pathStart,
                maxPaths,
                ftpW,
                excludePowerZeros,
                riderFile,
                airDensityKgM3,
                explicitRiderOptions,
                pacing,
                maxPowerW);
    }
}
