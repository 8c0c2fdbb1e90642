package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.climb.ClimbAnalysis;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.OutputLimits;
import io.github.glandais.gpx.elevation.fix.GPXElevationFixer;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.filter.GPXFilter;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import io.github.glandais.gpx.hr.HRSimulator;
import io.github.glandais.gpx.io.write.GPXFileWriter;
import io.github.glandais.gpx.virtual.power.cyclist.PacingPlanner;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import java.time.Clock;
import java.time.Instant;
import java.time.LocalDate;
import java.time.LocalTime;
import java.time.ZoneOffset;
import java.time.temporal.ChronoUnit;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The virtual-ride pipeline: turns a route or a recorded track into the ride of a virtual cyclist,
 * timed, with speed, power and heart rate, in the specification's seven steps:
 *
 * <ol>
 *   <li>resample to one point every {@value #STEP_M} m ({@link GPXPerDistance});
 *   <li>fix the elevation ({@link ElevationStep}: Mapterhorn tiles, or the file's elevations
 *       smoothed);
 *   <li>compute the cornering and braking speed limits ({@link MaxSpeedComputer});
 *   <li>ride it ({@link VirtualizeService});
 *   <li>simulate the heart rate from the power ({@link HeartRateModel});
 *   <li>resample to one point per second ({@link GPXPerSecond});
 *   <li>optionally simplify with Douglas-Peucker ({@link GPXFilter}, 3 m).
 * </ol>
 *
 * <p>Before step 1, GPS spikes and (0, 0) positions are dropped and glitched timestamps cleared
 * ({@link GpsSpikeFilter}; {@link #withKeepSpikes(boolean)} keeps them), and with {@link
 * PowerProviderFromData} the short dropouts of the recorded power are bridged. After each step the
 * specification's quality checks run; {@link #virtualizeWithReport(Course, boolean)} returns them as
 * a {@link QualityReport} ({@link #withStrictQuality(boolean)} makes a failed check throw).
 *
 * <p>Every step is deterministic, so the same input, course and start time give the same ride. The
 * enhancer is thread-safe when its steps are (the shipped ones are): different paths may be ridden
 * concurrently.
 *
 * <pre>{@code
 * GPX gpx = new GPXFileReader().read(Path.of("route.gpx"));
 * GPXEnhancer enhancer = GPXEnhancer.withDefaults(MapterhornConfig.defaults());
 * enhancer.virtualize(gpx, Instant.parse("2025-07-14T08:00:00Z"), Course::getDefault, false);
 * new GPXFileWriter().write(gpx, Path.of("ride.gpx"));
 * }</pre>
 */
public final class GPXEnhancer {

    /** Recorded power values no rider produces, cleared with the GPS spikes (before dropouts are bridged). */
    private static final PowerSpikeFilter POWER_SPIKES = new PowerSpikeFilter();

    /**
     * The shortest travel distance a ride needs, metres (the resampler's {@link
     * GPXPerDistance#MIN_SPACING_M}): a path covering no more cannot be ridden.
     */
    public static final double MIN_RIDE_M = GPXPerDistance.MIN_SPACING_M;

    /** Decides which segment gaps are ridden when the spikes are kept (the default thresholds). */
    private static final GpsSpikeFilter DEFAULT_GAPS = new GpsSpikeFilter();

    /** Resampling step before the ride, metres: the one of {@link ClimbAnalysis#STEP_M}. */
    public static final double STEP_M = ClimbAnalysis.STEP_M;

    private static final Logger LOG = LoggerFactory.getLogger(GPXEnhancer.class);

    private final GPXPerDistance gpxPerDistance;
    private final ElevationStep elevationStep;
    private final MaxSpeedComputer maxSpeedComputer;
    private final VirtualizeService virtualizeService;
    private final HeartRateModel heartRateModel;
    private final GPXPerSecond gpxPerSecond;
    private final GpsSpikeFilter spikeFilter;
    private final boolean strictQuality;
    private final PathStart pathStart;
    private final OutputLimits outputLimits;
    /** {@code null}: the course's own rider (the constant P*, the original's rule). */
    private final PacingPlanner pacing;

    /**
     * With the standard resampling, max-speed and ride services.
     *
     * @param elevationStep step 2, e.g. {@code new GPXElevationFixer(config)::fixElevation} or {@link
     *     ElevationStep#smoothFileElevations()}
     * @param heartRateModel step 5, e.g. {@code HRSimulator.withDefaultModel()::simulateHeartRate}
     *     ({@link HeartRateModel#none()} to ride without heart rate)
     */
    public GPXEnhancer(ElevationStep elevationStep, HeartRateModel heartRateModel) {
        this(
                new GPXPerDistance(),
                elevationStep,
                new MaxSpeedComputer(),
                new VirtualizeService(),
                heartRateModel,
                new GPXPerSecond());
    }

    /**
     * Every step injected.
     *
     * @param gpxPerDistance step 1
     * @param elevationStep step 2
     * @param maxSpeedComputer step 3
     * @param virtualizeService step 4
     * @param heartRateModel step 5
     * @param gpxPerSecond step 6
     */
    public GPXEnhancer(
            GPXPerDistance gpxPerDistance,
            ElevationStep elevationStep,
            MaxSpeedComputer maxSpeedComputer,
            VirtualizeService virtualizeService,
            HeartRateModel heartRateModel,
            GPXPerSecond gpxPerSecond) {
        this.gpxPerDistance = Objects.requireNonNull(gpxPerDistance, "gpxPerDistance");
        this.elevationStep = Objects.requireNonNull(elevationStep, "elevationStep");
        this.maxSpeedComputer = Objects.requireNonNull(maxSpeedComputer, "maxSpeedComputer");
        this.virtualizeService = Objects.requireNonNull(virtualizeService, "virtualizeService");
        this.heartRateModel = Objects.requireNonNull(heartRateModel, "heartRateModel");
        this.gpxPerSecond = Objects.requireNonNull(gpxPerSecond, "gpxPerSecond");
        this.spikeFilter = new GpsSpikeFilter();
        this.strictQuality = false;
        this.pathStart = PathStart.SEQUENTIAL;
        this.outputLimits = OutputLimits.defaults();
        this.pacing = null;
    }

    private GPXEnhancer(GPXEnhancer base, GpsSpikeFilter spikeFilter, boolean strictQuality) {
        this(base, spikeFilter, strictQuality, base.pathStart, base.outputLimits);
    }

    private GPXEnhancer(
            GPXEnhancer base,
            GpsSpikeFilter spikeFilter,
            boolean strictQuality,
            PathStart pathStart,
            OutputLimits outputLimits) {
        this.gpxPerDistance = base.gpxPerDistance;
        this.elevationStep = base.elevationStep;
        this.maxSpeedComputer = base.maxSpeedComputer;
        this.virtualizeService = base.virtualizeService;
        this.heartRateModel = base.heartRateModel;
        this.gpxPerSecond = base.gpxPerSecond;
        this.spikeFilter = spikeFilter;
        this.strictQuality = strictQuality;
        this.pathStart = Objects.requireNonNull(pathStart, "pathStart");
        this.outputLimits = Objects.requireNonNull(outputLimits, "outputLimits");
        this.pacing = base.pacing;
    }

    private GPXEnhancer(GPXEnhancer base, PacingPlanner pacing) {
        this.gpxPerDistance = base.gpxPerDistance;
        this.elevationStep = base.elevationStep;
        this.maxSpeedComputer = base.maxSpeedComputer;
        this.virtualizeService = base.virtualizeService;
        this.heartRateModel = base.heartRateModel;
        this.gpxPerSecond = base.gpxPerSecond;
        this.spikeFilter = base.spikeFilter;
        this.strictQuality = base.strictQuality;
        this.pathStart = base.pathStart;
        this.outputLimits = base.outputLimits;
        this.pacing = pacing;
    }

    /**
     * How the rider spends its power: {@code null} (the default) rides each course with its own
     * cyclist provider (the constant P* of the original); a {@link PacingPlanner} replaces it, after
     * step 3, by a paced rider at the same normalized power ({@code --pacing np}).
     *
     * @param planner the planner, {@code null} for none
     * @return an enhancer like this one
     */
    public GPXEnhancer withPacing(PacingPlanner planner) {
        return new GPXEnhancer(this, planner);
    }

    /** @return the pacing planner, {@code null} when the course's own rider rides */
    public PacingPlanner getPacing() {
        return pacing;
    }

    /**
     * When each path of a document starts ({@link PathStart#SEQUENTIAL} by default: one after the
     * other).
     *
     * @param rule the rule
     * @return an enhancer like this one
     */
    public GPXEnhancer withPathStart(PathStart rule) {
        return new GPXEnhancer(this, spikeFilter, strictQuality, rule, outputLimits);
    }

    /**
     * The most non-empty paths a document may have ({@link OutputLimits#defaults()} by default):
     * every path becomes a ride, and a ride is written as its own files.
     *
     * @param limits the limits
     * @return an enhancer like this one
     */
    public GPXEnhancer withOutputLimits(OutputLimits limits) {
        return new GPXEnhancer(this, spikeFilter, strictQuality, pathStart, limits);
    }

    /** @return when each path starts */
    public PathStart getPathStart() {
        return pathStart;
    }

    /** @return the most paths of a document */
    public OutputLimits getOutputLimits() {
        return outputLimits;
    }

    /**
     * The latest time the rides of a document may end, from the limits alone (before any ride): a
     * ride lasts at most {@link io.github.glandais.gpx.data.Limits#maxDurationS()}, the rides of a
     * document together at most {@link io.github.glandais.gpx.data.Limits#maxPoints()} seconds (one
     * point per second), and the {@link PathStart} rule places the paths.
     *
     * @param start the start of the first path
     * @param paths the number of paths of the document (empty ones included)
     * @return the latest possible end of its last ride
     */
    public Instant latestEnd(Instant start, int paths) {
        Limits limits = gpxPerSecond.getLimits();
        double rideS = limits.maxDurationS();
        int n = Math.max(1, paths);
        double spanS =
                switch (pathStart) {
                    case SAME -> rideS;
                    case SEQUENTIAL -> Math.min((double) n * rideS, limits.maxPoints());
                    case DAILY -> (n - 1) * 86_400.0 + rideS;
                };
        return start.plusSeconds((long) Math.ceil(spanS));
    }

    /**
     * Refuses a start whose rides could fall outside the times a format holds, before any work.
     *
     * @param start the start of the first path
     * @param paths the number of paths of the document (empty ones included)
     * @param min the earliest time the format holds
     * @param max the latest time the format holds
     * @param format the format, for the message, e.g. {@code "a FIT file"}
     * @throws IllegalArgumentException when {@code start} is before {@code min} or {@link
     *     #latestEnd(Instant, int)} after {@code max}, naming both
     */
    public void checkTimeRange(Instant start, int paths, Instant min, Instant max, String format) {
        Instant end = latestEnd(start, paths);
        String range = format + " holds times from " + min + " to " + max;
        if (start.isBefore(min) || start.isAfter(max)) {
            throw new IllegalArgumentException("start " + start + ": " + range);
        }
        if (end.isAfter(max)) {
            throw new IllegalArgumentException("start " + start + ": " + range + ", and the rides could end as late as "
                    + end + " (" + pathStart.name().toLowerCase(Locale.ROOT) + " path starts, " + Math.max(1, paths)
                    + " path(s), each ride up to "
                    + Math.round(gpxPerSecond.getLimits().maxDurationS() / 86_400.0)
                    + " days)");
        }
    }

    /**
     * Whether GPS spikes are dropped before the ride (the default, with {@link GpsSpikeFilter}'s
     * default thresholds), or kept.
     *
     * @param keep {@code true} to ride the path exactly as given
     * @return an enhancer like this one
     */
    public GPXEnhancer withKeepSpikes(boolean keep) {
        return new GPXEnhancer(this, keep ? null : new GpsSpikeFilter(), strictQuality);
    }

    /**
     * @param filter the spike filter run before the ride, {@code null} to keep spikes
     * @return an enhancer like this one
     */
    public GPXEnhancer withSpikeFilter(GpsSpikeFilter filter) {
        return new GPXEnhancer(this, filter, strictQuality);
    }

    /**
     * Whether a failed quality check ({@link QualityReport.Check#isFailure()}) throws a {@link
     * QualityCheckException} at the step where it happens (strict) or is only reported (the default).
     *
     * @param strict {@code true} for the strict pipeline
     * @return an enhancer like this one
     */
    public GPXEnhancer withStrictQuality(boolean strict) {
        return new GPXEnhancer(this, spikeFilter, strict);
    }

    /** @return whether spikes are kept */
    public boolean isKeepSpikes() {
        return spikeFilter == null;
    }

    /** @return whether failed quality checks throw */
    public boolean isStrictQuality() {
        return strictQuality;
    }

    /**
     * The standard pipeline: the Mapterhorn elevation fixer with {@code config} and the shipped
     * heart-rate model ({@link HRSimulator#withDefaultModel()}).
     *
     * @param config where the elevation tiles come from
     * @return the enhancer
     * @throws IllegalStateException when the shipped heart-rate model is missing or malformed
     */
    public static GPXEnhancer withDefaults(MapterhornConfig config) {
        HRSimulator hr = HRSimulator.withDefaultModel();
        return new GPXEnhancer(new GPXElevationFixer(config)::fixElevation, hr::simulateHeartRate);
    }

    /**
     * The documented default start time: today (UTC) at 08:00 UTC.
     *
     * @param clock the clock giving "today"
     * @return today 08:00:00Z
     */
    public static Instant defaultStart(Clock clock) {
        return LocalDate.now(clock.withZone(ZoneOffset.UTC))
                .atTime(LocalTime.of(8, 0))
                .toInstant(ZoneOffset.UTC);
    }

    /** @return {@link #defaultStart(Clock)} with the system clock */
    public static Instant defaultStart() {
        return defaultStart(Clock.systemUTC());
    }

    /**
     * The seven steps on the course's path, in place (the specification's {@code virtualize(course,
     * filter)}).
     *
     * @param course the course (its path is replaced by the ride)
     * @param filter whether to run step 7 (Douglas-Peucker simplification)
     * @throws IllegalArgumentException when the path is empty, or when dropping its spikes leaves fewer
     *     than 2 of its points (a path that cannot be ridden says so)
     * @throws java.io.UncheckedIOException when the elevation step cannot read its tiles
     */
    public void virtualize(Course course, boolean filter) {
        virtualizeWithReport(course, filter);
    }

    /**
     * {@link #virtualize(Course, boolean)}, returning the quality report of the ride (also logged at
     * WARN level through SLF4J when not clean): spikes dropped before step 1 (unless {@link
     * #withKeepSpikes(boolean) kept}), recorded-power dropouts bridged or ridden by the fallback
     * rider ({@link PowerProviderFromData}), and the specification's checks after each step.
     *
     * @param course the course (its path is replaced by the ride)
     * @param filter whether to run step 7
     * @return the report, path index 0
     * @throws IllegalArgumentException when the path is empty, or when dropping its spikes leaves fewer
     *     than 2 of its points (a path that cannot be ridden says so)
     * @throws QualityCheckException in strict mode, at the first failed check
     * @throws java.io.UncheckedIOException when the elevation step cannot read its tiles
     */
    public QualityReport virtualizeWithReport(Course course, boolean filter) {
        return ride(course, filter, 0);
    }

    private QualityReport ride(Course course, boolean filter, int pathIndex) {
        GPXPath gpxPath = course.getPath();
        if (gpxPath.isEmpty()) {
            throw new IllegalArgumentException("cannot virtualize an empty path: " + gpxPath);
        }
        // steps 1-2 as ClimbAnalysis.prepare (same STEP_M), with the quality checks in between
        QualityReport.Builder q = new QualityReport.Builder(pathIndex, gpxPath.getName());
        SpikeReport.Finding cleared = GpsSpikeFilter.clearImplausibleElevations(gpxPath);
        if (cleared.found()) {
            gpxPath.computeArrays();
            q.clearedElevations(cleared);
        }
        if (spikeFilter != null) {
            int before = gpxPath.size();
            SpikeReport spikes = spikeFilter.drop(gpxPath);
            q.spikes(spikes);
            if (before >= 2 && gpxPath.size() < 2) {
                // (0, 0) positions around a single real point: no ride is left, say so
                throw new UnrideablePathException(GpsSpikeFilter.label(pathIndex, gpxPath.getName())
                        + "cannot be ridden: " + gpxPath.size() + " of its " + before
                        + " points left after " + String.join("; ", spikes.describe()));
            }
            q.powerSpikes(POWER_SPIKES.drop(gpxPath));
        }
        // segment gaps: a short one is ridden, at a longer one the ride pauses (VirtualizeService)
        (spikeFilter == null ? DEFAULT_GAPS : spikeFilter).joinRideableGaps(gpxPath);
        checkRideable(gpxPath, pathIndex);
        if (course.getCyclistPowerProvider() instanceof PowerProviderFromData fromData) {
            if (gpxPath.getStartTime().isPresent()) {
                // recorded stops and gaps are pauses, not riding
                q.pauses(PowerProviderFromData.dropPauses(gpxPath));
            }
            // recorded 0 W while the recorded motion needs pedalling: a dropout, filled like a missing value
            q.zeroDropouts(PowerProviderFromData.markZeroDropouts(gpxPath));
            q.power(
                    fromData.bridgeDropouts(gpxPath),
                    fromData.getMaxBridgeS(),
                    gpxPath.getStartTime().isPresent());
        }
        gpxPerDistance.computeOnePointPerDistance(gpxPath, STEP_M);
        q.pointSpacing(gpxPath, STEP_M);
        check(q);
        elevationStep.fixElevation(gpxPath);
        q.elevations(gpxPath);
        check(q);
        maxSpeedComputer.computeMaxSpeeds(course);
        double maxPowerW = ride(course, pathIndex);
        q.speeds(gpxPath, course.getCyclist().getMaxSpeedMs());
        q.powers(gpxPath, maxPowerW);
        check(q);
        heartRateModel.simulate(gpxPath);
        q.heartRates(gpxPath);
        check(q);
        gpxPerSecond.computeOnePointPerSecond(gpxPath);
        if (filter) {
            GPXFilter.filterPointsDouglasPeucker(gpxPath);
        }
        QualityReport report = q.build();
        if (!report.isClean() && LOG.isWarnEnabled()) {
            for (String w : report.warnings()) {
                LOG.warn("path {} '{}': {}", pathIndex + 1, gpxPath.getName(), w);
            }
        }
        return report;
    }

    /**
     * Step 4: the course's own rider, or the paced one when pacing is on (the planner's last ride is
     * the ride).
     *
     * @return the most the rider's provider can give, watts at the pedals (for the quality check)
     */
    private double ride(Course course, int pathIndex) {
        if (pacing == null) {
            double maxPowerW = course.getCyclistPowerProvider().getMaxPowerW(course);
            virtualizeService.virtualizeTrack(course);
            return maxPowerW;
        }
        PacingPlanner.Plan plan = pacing.ride(course);
        if (LOG.isInfoEnabled()) {
            LOG.info(
                    "path {} '{}': paced at NP {} W (reference {} W), {} s instead of {} s, max {} W, {} ride(s)",
                    pathIndex + 1,
                    course.getPath().getName(),
                    Math.round(plan.npW()),
                    Math.round(plan.referenceNpW()),
                    Math.round(plan.timeS()),
                    Math.round(plan.referenceTimeS()),
                    Math.round(plan.maxPowerW()),
                    plan.rides());
        }
        return plan.provider().getMaxPowerW(course);
    }

    /**
     * A path that cannot be ridden says so (DESIGN §3 "Untrusted input"): one point, or a travel
     * distance of at most {@value #MIN_RIDE_M} m (every point at one position, e.g. a FIT of 99 998
     * records of a unit standing still), would give a ride of 0 s.
     */
    private static void checkRideable(GPXPath path, int pathIndex) {
        if (path.size() < 2) {
            throw new UnrideablePathException(
                    GpsSpikeFilter.label(pathIndex, path.getName()) + "cannot be ridden: it has a single point");
        }
        double distanceM = path.getTotalDistanceM();
        if (!(distanceM > MIN_RIDE_M)) {
            throw new UnrideablePathException(String.format(
                    Locale.ROOT,
                    "%scannot be ridden: its %d points cover %.1f m (all at one position%s)",
                    GpsSpikeFilter.label(pathIndex, path.getName()),
                    path.size(),
                    distanceM,
                    path.getGapCount() > 0 ? " in each segment" : ""));
        }
    }

    private void check(QualityReport.Builder q) {
        if (!strictQuality) {
            return;
        }
        QualityReport sofar = q.build();
        List<QualityReport.Finding> failures = sofar.failures();
        if (!failures.isEmpty()) {
            throw new QualityCheckException(sofar, failures.get(0));
        }
    }

    /**
     * Rides every non-empty path of a document, in place: the first starts at {@code start}, the
     * others by the {@linkplain #withPathStart path-start rule} (by default each when the previous
     * ride ended; {@link PathStart#DAILY}: path number i, counting empty paths, i days after {@code
     * start}). Before any work, the document is refused when it has more non-empty paths than the
     * {@linkplain #withOutputLimits output limits} allow, or when its rides could end after the last
     * time a GPX document holds (year 9999, {@link #checkTimeRange}). Empty paths are left as they
     * are; waypoints are kept. The
     * document is {@linkplain GPX#markRewritten() marked as rewritten} (its creator becomes this
     * library) and its metadata time becomes {@code start}, the ride's; the rest of its metadata is
     * kept.
     *
     * @param gpx the document
     * @param start the start of the first path
     * @param courseFactory makes each path's course, e.g. {@code Course::getDefault}
     * @param filter whether to simplify each ride (step 7)
     * @return the courses ridden, in order (one per non-empty path)
     * @throws java.io.UncheckedIOException when the elevation step cannot read its tiles
     * @throws IllegalArgumentException when dropping a path's spikes leaves fewer than 2 of its points
     * @throws io.github.glandais.gpx.data.LimitExceededException when a path's ride, or the rides of
     *     the document together, would pass the per-second resampler's {@link
     *     io.github.glandais.gpx.data.Limits#maxPoints()} (the paths ridden so far stay ridden)
     */
    public List<Course> virtualize(GPX gpx, Instant start, CourseFactory courseFactory, boolean filter) {
        List<Course> courses = new ArrayList<>();
        virtualizeWithReport(gpx, start, courseFactory, filter, courses);
        return List.copyOf(courses);
    }

    /**
     * {@link #virtualize(GPX, Instant, CourseFactory, boolean)}, returning one quality report per
     * ridden path (see {@link #virtualizeWithReport(Course, boolean)}), in order, each with its path's
     * index in the document.
     *
     * @param gpx the document
     * @param start the start of the first path
     * @param courseFactory makes each path's course
     * @param filter whether to simplify each ride (step 7)
     * @return the reports, one per non-empty path
     * @throws QualityCheckException in strict mode, at the first failed check
     * @throws IllegalArgumentException when dropping a path's spikes leaves fewer than 2 of its points
     * @throws io.github.glandais.gpx.data.LimitExceededException when a path's ride, or the rides of
     *     the document together, would pass the per-second resampler's {@link
     *     io.github.glandais.gpx.data.Limits#maxPoints()} (the paths ridden so far stay ridden)
     * @throws java.io.UncheckedIOException when the elevation step cannot read its tiles
     */
    public List<QualityReport> virtualizeWithReport(
            GPX gpx, Instant start, CourseFactory courseFactory, boolean filter) {
        return virtualizeWithReport(gpx, start, courseFactory, filter, new ArrayList<>());
    }

    private List<QualityReport> virtualizeWithReport(
            GPX gpx, Instant start, CourseFactory courseFactory, boolean filter, List<Course> ridden) {
        Objects.requireNonNull(start, "start");
        Objects.requireNonNull(courseFactory, "courseFactory");
        List<GPXPath> paths = gpx.getPaths();
        // before any work: the number of rides, and times a GPX document can hold (xs:dateTime)
        outputLimits.checkPaths("the virtual ride", gpx.getName(), OutputLimits.nonEmptyPaths(gpx));
        checkTimeRange(start, paths.size(), GPXFileWriter.MIN_TIME, GPXFileWriter.MAX_TIME, "a GPX document");
        gpx.markRewritten();
        gpx.setTime(start);
        List<QualityReport> reports = new ArrayList<>();
        UnrideablePathException unrideable = null;
        double points = 0;
        Instant next = start;
        for (int i = 0; i < paths.size(); i++) {
            GPXPath path = paths.get(i);
            if (path.isEmpty()) {
                continue;
            }
            Instant pathStartTime =
                    switch (pathStart) {
                        case SAME -> start;
                        case SEQUENTIAL -> next;
                        case DAILY -> start.plus(i, ChronoUnit.DAYS);
                    };
            Course course = courseFactory.create(path, pathStartTime);
            if (course.getPath() != path) {
                throw new IllegalArgumentException("the course factory must ride the path it is given");
            }
            try {
                reports.add(ride(course, filter, i));
            } catch (UnrideablePathException e) {
                // one path that cannot be ridden never stops the document's others: said, left empty
                if (unrideable == null) {
                    unrideable = e;
                }
                path.retain(new boolean[path.size()]);
                QualityReport.Builder q = new QualityReport.Builder(i, path.getName());
                q.add(QualityReport.Check.UNRIDEABLE, 1, -1, Double.NaN, e.getMessage() + ", not ridden");
                reports.add(q.build());
                continue;
            }
            ridden.add(course);
            next = path.getEndTime().orElse(next);
            // the rides stay in the document: bound their sum too, not only each path
            points += path.size();
            gpxPerSecond.getLimits().checkPoints("the virtual rides of the document", gpx.getName(), points);
        }
        if (unrideable != null && ridden.isEmpty()) {
            throw unrideable;
        }
        return List.copyOf(reports);
    }
}
