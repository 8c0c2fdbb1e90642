package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.function.Function;

/**
 * Measures heart-rate models free-running after minute 20 of rides with heart rate and power: the
 * population model, the population model plus its mean error over minutes 5–20 ({@link
 * PersonalHRCalibrator#populationOffsetBpm}), the personal model calibrated on minutes 0–20 of the same
 * ride, and the personal model calibrated on a whole earlier ride of the same rider. Every simulation
 * starts from the ride's first recorded heart rate and is smoothed as the command line's; errors are
 * mean absolute errors over the 5 s samples after {@value #SCORED_FROM_S} s of recorded time (see {@link
 * PersonalHRCalibrator} for the samples). Stateless and thread-safe.
 */
public final class PersonalHREvaluation {

    /**
     * Errors are scored on the samples after this much recorded time from the first heart rate (the
     * end of the default calibration window), s.
     */
    public static final double SCORED_FROM_S = 1200;

    /** A stateless evaluation. */
    public PersonalHREvaluation() {}

    /**
     * The errors on one ride, mean absolute errors after minute 20, bpm (NaN when not measured).
     *
     * @param ride the ride's label
     * @param durationS its elapsed duration, s
     * @param samples the number of scored samples
     * @param populationMaeBpm the population model
     * @param offsetMaeBpm the population model plus the minutes 5–20 offset
     * @param offsetBpm that offset, bpm
     * @param personalMaeBpm the personal model calibrated on minutes 0–20 of this ride
     * @param personal that model, {@code null} when the calibration was refused
     * @param previousRide the label of the earlier ride of the same rider, {@code null} when none
     * @param previousMaeBpm the personal model calibrated on that whole earlier ride
     * @param note why a figure is missing, {@code null} when none is
     */
    public record RideErrors(
            String ride,
            double durationS,
            int samples,
            double populationMaeBpm,
            double offsetMaeBpm,
            double offsetBpm,
            double personalMaeBpm,
            PersonalHRModel personal,
            String previousRide,
            double previousMaeBpm,
            String note) {}

    /**
     * The per-ride figures and their summaries.
     *
     * @param rides per ride, in input order (rides too short to score are left out)
     * @param skipped one line per ride left out, with the reason
     */
    public record Report(List<RideErrors> rides, List<String> skipped) {
        /** Copies the lists. */
        public Report {
            rides = List.copyOf(rides);
            skipped = List.copyOf(skipped);
        }

        /**
         * @param figure which figure of a ride
         * @return the mean over the rides where it is measured, NaN when none
         */
        public double mean(Function<RideErrors, Double> figure) {
            double s = 0;
            int n = 0;
            for (RideErrors r : rides) {
                double v = figure.apply(r);
                if (!Double.isNaN(v)) {
                    s += v;
                    n++;
                }
            }
            return n == 0 ? Double.NaN : s / n;
        }

        /**
         * @param figure which figure of a ride
         * @return the median over the rides where it is measured, NaN when none
         */
        public double median(Function<RideErrors, Double> figure) {
            double[] v = rides.stream()
                    .mapToDouble(figure::apply)
                    .filter(d -> !Double.isNaN(d))
                    .sorted()
                    .toArray();
            if (v.length == 0) {
                return Double.NaN;
            }
            return v.length % 2 == 1 ? v[v.length / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
        }
    }

    /**
     * @param rides rides with heart rate and power
     * @param populationFor the population model to use for a ride (e.g. one that was not trained on it)
     * @param previousOf for a ride's label, the earlier ride of the same rider among {@code rides}
     *     (by label), when there is one
     * @return the figures
     */
    public Report evaluate(
            List<HRModelTrainer.Ride> rides,
            Function<HRModelTrainer.Ride, HRModel> populationFor,
            Map<String, String> previousOf) {
        List<RideErrors> out = new ArrayList<>();
        List<String> skipped = new ArrayList<>();
        PersonalHRCalibrator calibrator = new PersonalHRCalibrator();
        for (HRModelTrainer.Ride ride : rides) {
            RideSeries rec = RideSeries.of(ride.path().copy(), ride.label());
            int[] scored = scoredSamples(rec);
            if (scored.length == 0) {
                skipped.add(String.format(
                        java.util.Locale.ROOT,
                        "%s: %.1f min, nothing to score after minute 20",
                        ride.label(),
                        rec.lastS / 60));
                continue;
            }
            HRModel population = populationFor.apply(ride);
            GPXPath pop = ride.path().copy();
            new HRSimulator(population).simulateHeartRate(pop);
            double popMae = mae(pop, rec, scored, 0);
            double offset = PersonalHRCalibrator.populationOffsetBpm(population, ride.path());
            double offMae = Double.isNaN(offset) ? Double.NaN : mae(pop, rec, scored, offset);
            List<String> notes = new ArrayList<>();
            PersonalHRModel personal = null;
            double personalMae = Double.NaN;
            try {
                personal = calibrator.calibrate(ride.path(), ride.label(), PersonalHRCalibrator.DEFAULT_WINDOW_S);
                personalMae = personalMae(personal, ride, rec, scored);
            } catch (IllegalArgumentException e) {
                notes.add(e.getMessage());
            }
            String prevLabel = previousOf.get(ride.label());
            double prevMae = Double.NaN;
            if (prevLabel != null) {
                HRModelTrainer.Ride prev = rides.stream()
                        .filter(r -> r.label().equals(prevLabel))
                        .findFirst()
                        .orElse(null);
                if (prev == null) {
                    notes.add("earlier ride " + prevLabel + " not found");
                } else {
                    try {
                        PersonalHRModel whole =
                                calibrator.calibrate(prev.path(), prev.label(), Double.POSITIVE_INFINITY);
                        prevMae = personalMae(whole, ride, rec, scored);
                    } catch (IllegalArgumentException e) {
                        notes.add(e.getMessage());
                    }
                }
            }
            out.add(new RideErrors(
                    ride.label(),
                    rec.lastS,
                    scored.length,
                    popMae,
                    offMae,
                    offset,
                    personalMae,
                    personal,
                    prevLabel,
                    prevMae,
                    notes.isEmpty() ? null : String.join("; ", notes)));
        }
        return new Report(out, skipped);
    }

    /**
     * The population model as it would be on a ride it never saw: the shipped model for rides outside
     * its training set, and for a ride of its training set the same variant refitted (OLS, Smile) on
     * the other training rides found among {@code rides} (leave-one-ride-out).
     *
     * @param shipped the shipped model, with its {@link HRModel#training()}
     * @param rides the rides at hand (those of the training set are matched by file and track)
     * @return the model to use per ride
     * @throws IllegalStateException when a refit needs Smile's natives and they are missing
     */
    public static Function<HRModelTrainer.Ride, HRModel> populationLeaveOneOut(
            HRModel shipped, List<HRModelTrainer.Ride> rides) {
        List<HRModelTrainer.Ride> training = new ArrayList<>();
        for (HRModelTrainer.Ride r : rides) {
            if (inTraining(shipped, r)) {
                training.add(r);
            }
        }
        HRModelTrainer.Variant variant = HRModelTrainer.Variant.byName(shipped.name());
        return ride -> {
            if (!inTraining(shipped, ride) || training.size() < 2) {
                return shipped;
            }
            List<HRModelTrainer.Ride> others = new ArrayList<>(training);
            others.removeIf(r -> r.label().equals(ride.label()));
            return new HRModelTrainer().fit(others, variant);
        };
    }

    private static boolean inTraining(HRModel model, HRModelTrainer.Ride ride) {
        if (model.training() == null) {
            return false;
        }
        for (TrainingSet.Ride t : model.training().rides()) {
            if (t.file().equals(ride.file()) && java.util.Objects.equals(t.track(), ride.track())) {
                return true;
            }
        }
        return false;
    }

    /**
     * @param report the figures
     * @return a Markdown table: one row per ride, then the mean and the median of each column
     */
    public static String table(Report report) {
        StringBuilder sb = new StringBuilder();
        sb.append(
                "| ride | h | population | + offset 5–20 | personal 0–20 | previous ride | personal model (a, b, τ↑, τ↓, w) |\n");
        sb.append("|---|---|---|---|---|---|---|\n");
        for (RideErrors r : report.rides()) {
            PersonalHRModel m = r.personal();
            sb.append(String.format(
                    java.util.Locale.ROOT,
                    "| %s | %.1f | %s | %s | %s | %s | %s |\n",
                    r.ride(),
                    r.durationS() / 3600,
                    fmt(r.populationMaeBpm()),
                    fmt(r.offsetMaeBpm()),
                    fmt(r.personalMaeBpm()),
                    Double.isNaN(r.previousMaeBpm())
                            ? ""
                            : fmt(r.previousMaeBpm()) + " (from " + r.previousRide() + ")",
                    m == null
                            ? (r.note() == null ? "" : r.note())
                            : String.format(
                                    java.util.Locale.ROOT,
                                    "%.0f, %.3f, %.0f, %.0f, %.2f%s",
                                    m.restBpm(),
                                    m.bpmPerW(),
                                    m.tauUpS(),
                                    m.tauDownS(),
                                    m.slowWeight(),
                                    m.calibration().populationFallback()
                                            ? " (window not trusted: population fallback)"
                                            : m.calibration().slopeFixed() ? " (slope fixed)" : "")));
        }
        sb.append(String.format(
                java.util.Locale.ROOT,
                "| **mean** | | %s | %s | %s | %s | |\n",
                fmt(report.mean(RideErrors::populationMaeBpm)),
                fmt(report.mean(RideErrors::offsetMaeBpm)),
                fmt(report.mean(RideErrors::personalMaeBpm)),
                fmt(report.mean(RideErrors::previousMaeBpm))));
        sb.append(String.format(
                java.util.Locale.ROOT,
                "| **median** | | %s | %s | %s | %s | |\n",
                fmt(report.median(RideErrors::populationMaeBpm)),
                fmt(report.median(RideErrors::offsetMaeBpm)),
                fmt(report.median(RideErrors::personalMaeBpm)),
                fmt(report.median(RideErrors::previousMaeBpm))));
        return sb.toString();
    }

    private static String fmt(double v) {
        return Double.isNaN(v) ? "–" : String.format(java.util.Locale.ROOT, "%.1f", v);
    }

    private static double personalMae(PersonalHRModel model, HRModelTrainer.Ride ride, RideSeries rec, int[] scored) {
        GPXPath sim = ride.path().copy();
        model.simulateHeartRate(sim);
        return mae(sim, rec, scored, 0);
    }

    private static int[] scoredSamples(RideSeries rec) {
        double from = rec.elapsedAtRecorded(SCORED_FROM_S);
        int[] idx = new int[rec.sampleS.length];
        int n = 0;
        for (int i = 0; i < rec.sampleS.length; i++) {
            if (rec.sampleS[i] > from) {
                idx[n++] = i;
            }
        }
        return Arrays.copyOf(idx, n);
    }

    private static double mae(GPXPath simulated, RideSeries rec, int[] scored, double offset) {
        double s = 0;
        for (int i : scored) {
            double t = rec.sampleS[i];
            s += Math.abs(simulated.getAverage(t, t, PropertyKeys.heartRate) + offset - rec.sampleHr[i]);
        }
        return s / scored.length;
    }
}
