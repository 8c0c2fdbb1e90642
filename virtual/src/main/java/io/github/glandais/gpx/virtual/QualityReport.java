package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.filter.GpsSpikeFilter;
import io.github.glandais.gpx.filter.PowerSpikeFilter;
import io.github.glandais.gpx.filter.SpikeReport;
import io.github.glandais.gpx.virtual.power.cyclist.PowerProviderFromData;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.function.IntToDoubleFunction;

/**
 * The specification's "Quality Assurance" for one path ridden by {@link GPXEnhancer}: what was
 * dropped or filled before the ride, and the checks run after each step. Immutable.
 *
 * <p>Checks ({@link Check}), each with a count, the first offending point (its index in the path as
 * it was after that step) and that point's value:
 *
 * <ul>
 *   <li>before step 1, informational: {@link Check#IMPLAUSIBLE_ELEVATIONS} read as missing (a path
 *       built in code; the readers already do it), {@link Check#SPIKES} dropped, {@link Check#TIME_GLITCHES}
 *       cleared, {@link Check#POSITION_JUMPS} kept ({@link GpsSpikeFilter}), {@link Check#POWER_SPIKES}
 *       cleared ({@link PowerSpikeFilter}, with the GPS spikes); with recorded power,
 *       {@link Check#POWER_BRIDGED} dropouts interpolated and {@link Check#POWER_FALLBACK} points
 *       ridden by the fallback rider ({@link PowerProviderFromData});
 *   <li>after step 1, {@link Check#POINT_SPACING}: no step longer than {@link GPXEnhancer#STEP_M} m
 *       (plus 1 mm);
 *   <li>after step 2, {@link Check#ELEVATION_BOUNDS}: elevations in the plausible range of {@link
 *       GpsSpikeFilter#isPlausibleElevation} (missing ones are not counted);
 *   <li>after step 4, {@link Check#SPEED_LIMIT}: the speed never above the point's max speed nor the
 *       cyclist's (plus 1 mm/s), and {@link Check#POWER_RANGE}: the simulated pedal power in [0, the
 *       provider's maximum] ({@link io.github.glandais.gpx.virtual.power.PowerProvider#getMaxPowerW},
 *       2 % + 1 W of tolerance for the step's averaging);
 *   <li>after step 5, {@link Check#HEART_RATE_BOUNDS}: heart rates in [{@value #MIN_HR_BPM}, {@value
 *       #MAX_HR_BPM}] bpm.
 * </ul>
 *
 * <p>A finding of the informational kinds is not a failure; the others are, and the strict pipeline
 * ({@link GPXEnhancer#withStrictQuality(boolean)}) throws {@link QualityCheckException} on the
 * first failure.
 */
public final class QualityReport {

    /** Lowest plausible heart rate, bpm. */
    public static final double MIN_HR_BPM = 60;

    /** Highest plausible heart rate, bpm. */
    public static final double MAX_HR_BPM = 220;

    /** The checks, in pipeline order. */
    public enum Check {
        /** Elevations outside the physical bounds, read as missing before the ride (informational). */
        IMPLAUSIBLE_ELEVATIONS("implausible-elevations", false),
        /** GPS spikes and (0, 0) positions dropped before the ride (informational). */
        SPIKES("spikes", false),
        /** Timestamps jumping years, cleared before the ride (informational). */
        TIME_GLITCHES("time-glitches", false),
        /** Position jumps without return, kept (informational). */
        POSITION_JUMPS("position-jumps", false),
        /** Recorded power values no rider produces, cleared before the ride (informational). */
        POWER_SPIKES("power-spikes", false),
        /**
         * Recorded stops and recording gaps made pauses of a replay (informational, {@link
         * PowerProviderFromData#dropPauses}).
         */
        PAUSES("pauses", false),
        /**
         * A path of a document that cannot be ridden (one point, all at one position), left out while
         * the document's other paths are ridden (informational).
         */
        UNRIDEABLE("unrideable", false),
        /** Recorded power dropouts filled by interpolation (informational). */
        POWER_BRIDGED("power-bridged", false),
        /**
         * Points without recorded power, ridden at the recorded speed on a timed path, else by the
         * fallback rider (informational).
         */
        POWER_FALLBACK("power-fallback", false),
        /**
         * Runs of recorded 0 W while the recorded motion needs pedalling, treated as missing power
         * (informational, {@link PowerProviderFromData#markZeroDropouts}).
         */
        POWER_DROPOUTS("power-dropouts", false),
        /** A step longer than the resampling step after step 1. */
        POINT_SPACING("point-spacing", true),
        /** An elevation outside the physical bounds after step 2. */
        ELEVATION_BOUNDS("elevation-bounds", true),
        /** A simulated speed above the max-speed limits after step 4. */
        SPEED_LIMIT("speed-limit", true),
        /** A simulated power outside what the provider can give after step 4. */
        POWER_RANGE("power-range", true),
        /** A heart rate outside the physiological bounds after step 5. */
        HEART_RATE_BOUNDS("heart-rate-bounds", true);

        private final String id;
        private final boolean failure;

        Check(String id, boolean failure) {
            this.id = id;
            this.failure = failure;
        }

        /** @return the stable identifier used in JSON, e.g. {@code "point-spacing"} */
        public String id() {
            return id;
        }

        /** @return whether a finding of this check is a failure (strict mode throws) */
        public boolean isFailure() {
            return failure;
        }
    }

    /**
     * One finding.
     *
     * @param check the check
     * @param count how many points, {@code > 0}
     * @param firstIndex the first point's index in the path after the step checked ({@code -1} when
     *     not about one point)
     * @param firstValue that point's value (metres, m/s, W, bpm; NaN when none)
     * @param message one line in English
     */
    public record Finding(Check check, int count, int firstIndex, double firstValue, String message) {
        /** Validates. */
        public Finding {
            Objects.requireNonNull(check, "check");
            Objects.requireNonNull(message, "message");
            if (count <= 0) {
                throw new IllegalArgumentException("a finding needs count > 0, got " + count);
            }
        }
    }

    private final int pathIndex;
    private final String pathName;
    private final int spikesDropped;
    private final List<Finding> findings;
    private final PowerProviderFromData.Pauses pauses;

    private QualityReport(
            int pathIndex,
            String pathName,
            int spikesDropped,
            List<Finding> findings,
            PowerProviderFromData.Pauses pauses) {
        this.pathIndex = pathIndex;
        this.pathName = pathName;
        this.spikesDropped = spikesDropped;
        this.findings = List.copyOf(findings);
        this.pauses = pauses;
    }

    /**
     * @return the recorded stops and gaps a replay ({@link PowerProviderFromData}) did not ride;
     *     empty when the ride is not a replay of a timed recording
     */
    public java.util.Optional<PowerProviderFromData.Pauses> pauses() {
        return java.util.Optional.ofNullable(pauses);
    }

    /** @return the path's index in its document (0 for a single course) */
    public int pathIndex() {
        return pathIndex;
    }

    /** @return the path's name, may be {@code null} */
    public String pathName() {
        return pathName;
    }

    /** @return how many points were dropped before the ride as GPS spikes or (0, 0) positions */
    public int spikesDropped() {
        return spikesDropped;
    }

    /** @return every finding, in pipeline order (unmodifiable) */
    public List<Finding> findings() {
        return findings;
    }

    /** @return whether nothing was found */
    public boolean isClean() {
        return findings.isEmpty();
    }

    /** @return the failed checks (not the informational findings) */
    public List<Finding> failures() {
        return findings.stream().filter(f -> f.check().isFailure()).toList();
    }

    /** @return one line per finding */
    public List<String> warnings() {
        return findings.stream().map(Finding::message).toList();
    }

    @Override
    public String toString() {
        return "QualityReport{path " + pathIndex + " '" + pathName + "', " + warnings() + '}';
    }

    /** Collects the findings of one ride (not thread-safe; one per path). */
    static final class Builder {
        private final int pathIndex;
        private final String pathName;
        private int spikesDropped;
        private final List<Finding> findings = new ArrayList<>();
        private PowerProviderFromData.Pauses pauses;

        Builder(int pathIndex, String pathName) {
            this.pathIndex = pathIndex;
            this.pathName = pathName;
        }

        void add(Check check, int count, int firstIndex, double firstValue, String message) {
            findings.add(new Finding(check, count, firstIndex, firstValue, message));
        }

        void clearedElevations(SpikeReport.Finding f) {
            if (f.found()) {
                add(
                        Check.IMPLAUSIBLE_ELEVATIONS,
                        f.count(),
                        f.firstIndex(),
                        f.firstAmount(),
                        String.format(
                                Locale.ROOT,
                                "%d elevation%s outside [%.0f, %.0f] m treated as missing (first at point %d: %s m)",
                                f.count(),
                                f.count() == 1 ? "" : "s",
                                GpsSpikeFilter.MIN_ELEVATION_M,
                                GpsSpikeFilter.MAX_ELEVATION_M,
                                f.firstIndex(),
                                Double.toString(f.firstAmount())));
            }
        }

        void spikes(SpikeReport r) {
            spikesDropped = r.droppedPoints();
            List<String> lines = r.describe();
            int line = 0;
            // describe() gives one line per finding in the order: spikes, missing, time, jumps
            if (r.spikeCount() > 0) {
                SpikeReport.Finding first = r.spikes().found() ? r.spikes() : r.missingPositions();
                StringBuilder m = new StringBuilder(lines.get(line++));
                if (r.spikes().found() && r.missingPositions().found()) {
                    m.append("; ").append(lines.get(line++));
                }
                add(Check.SPIKES, r.spikeCount(), first.firstIndex(), first.firstAmount(), m.toString());
            }
            if (r.timeGlitches().found()) {
                add(
                        Check.TIME_GLITCHES,
                        r.timeGlitches().count(),
                        r.timeGlitches().firstIndex(),
                        r.timeGlitches().firstAmount(),
                        lines.get(line++));
            }
            if (r.jumps().found()) {
                add(
                        Check.POSITION_JUMPS,
                        r.jumps().count(),
                        r.jumps().firstIndex(),
                        r.jumps().firstAmount(),
                        lines.get(line));
            }
        }

        void powerSpikes(PowerSpikeFilter.Report r) {
            if (!r.isClean()) {
                add(
                        Check.POWER_SPIKES,
                        r.spikes().count(),
                        r.spikes().firstIndex(),
                        r.spikes().firstAmount(),
                        r.describe().get(0));
            }
        }

        void pauses(PowerProviderFromData.Pauses p) {
            pauses = p;
            if (p.count() > 0 || p.droppedPoints() > 0) {
                add(
                        Check.PAUSES,
                        Math.max(1, p.count()),
                        p.firstIndex(),
                        p.pausedS(),
                        String.format(
                                Locale.ROOT,
                                "%d stop%s and %d recording gap%s not ridden (%.0f s, %.0f m of the recording; %d points"
                                        + " dropped)",
                                p.stops(),
                                p.stops() == 1 ? "" : "s",
                                p.gaps(),
                                p.gaps() == 1 ? "" : "s",
                                p.pausedS(),
                                p.pausedM(),
                                p.droppedPoints()));
            }
        }

        void zeroDropouts(PowerProviderFromData.ZeroDropouts z) {
            if (z.runs() > 0) {
                add(
                        Check.POWER_DROPOUTS,
                        z.runs(),
                        z.firstIndex(),
                        z.seconds(),
                        String.format(
                                Locale.ROOT,
                                "%d run%s of recorded 0 W (%.0f s, first at point %d) while the recorded motion needs"
                                        + " pedalling: power dropouts, treated as missing",
                                z.runs(),
                                z.runs() == 1 ? "" : "s",
                                z.seconds(),
                                z.firstIndex()));
            }
        }

        void power(PowerProviderFromData.Dropouts d, double maxBridgeS, boolean timed) {
            if (d.bridged() > 0) {
                add(
                        Check.POWER_BRIDGED,
                        d.bridgedPoints(),
                        -1,
                        Double.NaN,
                        String.format(
                                Locale.ROOT,
                                "%d power dropout%s of at most %.0f s (%d points) bridged by interpolation",
                                d.bridged(),
                                d.bridged() == 1 ? "" : "s",
                                maxBridgeS,
                                d.bridgedPoints()));
            }
            if (d.fallbackPoints() > 0) {
                add(
                        Check.POWER_FALLBACK,
                        d.fallbackPoints(),
                        d.firstFallbackIndex(),
                        Double.NaN,
                        String.format(
                                Locale.ROOT,
                                "%d point%s without recorded power (first at point %d) ridden %s",
                                d.fallbackPoints(),
                                d.fallbackPoints() == 1 ? "" : "s",
                                d.firstFallbackIndex(),
                                timed ? "at the recorded speed" : "by the configured rider"));
            }
        }

        /** Whether the value at point {@code i} fails a check. */
        private interface Offence {
            boolean test(int i, double value);
        }

        /** The message of a failed check, from its count and its first offending point. */
        private interface Message {
            String of(int count, int first, double value);
        }

        /**
         * Counts the points {@code from ≤ i < n} whose value fails a check and, when there are any,
         * adds one finding with the count and the first of them.
         */
        private void scan(Check check, int from, int n, IntToDoubleFunction valueAt, Offence bad, Message message) {
            int count = 0;
            int first = -1;
            double value = Double.NaN;
            for (int i = from; i < n; i++) {
                double v = valueAt.applyAsDouble(i);
                if (bad.test(i, v) && count++ == 0) {
                    first = i;
                    value = v;
                }
            }
            if (count > 0) {
                add(check, count, first, value, message.of(count, first, value));
            }
        }

        private static String plural(int count) {
            return count == 1 ? "" : "s";
        }

        void pointSpacing(GPXPath path, double stepM) {
            double[] dist = path.rawColumn(PropertyKeys.dist);
            double limit = stepM + 1e-3;
            scan(
                    Check.POINT_SPACING,
                    1,
                    path.size(),
                    i -> dist[i] - dist[i - 1],
                    (i, d) -> d > limit,
                    (count, first, value) -> String.format(
                            Locale.ROOT,
                            "point spacing: %d step%s longer than %.0f m after resampling (first at point %d:"
                                    + " %.2f m)",
                            count,
                            plural(count),
                            stepM,
                            first,
                            value));
        }

        void elevations(GPXPath path) {
            double[] ele = path.rawColumn(PropertyKeys.ele);
            if (ele == null) {
                return;
            }
            scan(
                    Check.ELEVATION_BOUNDS,
                    0,
                    path.size(),
                    i -> ele[i],
                    (i, e) -> !Double.isNaN(e) && !GpsSpikeFilter.isPlausibleElevation(e),
                    (count, first, value) -> String.format(
                            Locale.ROOT,
                            "elevation bounds: %d elevation%s outside [%.0f, %.0f] m after the elevation step"
                                    + " (first at point %d: %s m)",
                            count,
                            plural(count),
                            GpsSpikeFilter.MIN_ELEVATION_M,
                            GpsSpikeFilter.MAX_ELEVATION_M,
                            first,
                            Double.toString(value)));
        }

        void speeds(GPXPath path, double cyclistMaxMs) {
            double[] speed = path.rawColumn(PropertyKeys.speed);
            double[] max = path.rawColumn(PropertyKeys.speedMax);
            if (speed == null) {
                return;
            }
            scan(
                    Check.SPEED_LIMIT,
                    0,
                    path.size(),
                    i -> speed[i],
                    (i, v) -> {
                        double limit =
                                Math.min(cyclistMaxMs, max == null || Double.isNaN(max[i]) ? cyclistMaxMs : max[i]);
                        return !(v <= limit + 1e-3);
                    },
                    (count, first, value) -> String.format(
                            Locale.ROOT,
                            "speed limit: %d simulated speed%s above the max-speed limits (first at point %d:"
                                    + " %.2f km/h)",
                            count,
                            plural(count),
                            first,
                            value * 3.6));
        }

        void powers(GPXPath path, double maxPedalW) {
            double[] power = path.rawColumn(PropertyKeys.power);
            if (power == null) {
                return;
            }
            double limit = maxPedalW * 1.02 + 1;
            scan(
                    Check.POWER_RANGE,
                    0,
                    path.size(),
                    i -> power[i],
                    (i, p) -> !(p >= 0 && p <= limit),
                    (count, first, value) -> String.format(
                            Locale.ROOT,
                            "power range: %d simulated power%s outside [0, %.0f] W, what the provider can give"
                                    + " (first at point %d: %.1f W)",
                            count,
                            plural(count),
                            maxPedalW,
                            first,
                            value));
        }

        void heartRates(GPXPath path) {
            double[] hr = path.rawColumn(PropertyKeys.heartRate);
            if (hr == null) {
                return;
            }
            scan(
                    Check.HEART_RATE_BOUNDS,
                    0,
                    path.size(),
                    i -> hr[i],
                    (i, h) -> !Double.isNaN(h) && !(h >= MIN_HR_BPM && h <= MAX_HR_BPM),
                    (count, first, value) -> String.format(
                            Locale.ROOT,
                            "heart rate bounds: %d heart rate%s outside [%.0f, %.0f] bpm (first at point %d:"
                                    + " %.1f bpm)",
                            count,
                            plural(count),
                            MIN_HR_BPM,
                            MAX_HR_BPM,
                            first,
                            value));
        }

        QualityReport build() {
            return new QualityReport(pathIndex, pathName, spikesDropped, findings, pauses);
        }
    }
}
