package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.PersonalHRCalibrator;
import io.github.glandais.gpx.hr.PersonalHRModel;
import io.github.glandais.gpx.hr.RideFiles;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code hr calibrate RIDE [--minutes M | --whole] -o rider.json [--rider FILE]}: fits the personal
 * heart-rate model on a recorded ride and stores it in a rider profile.
 */
@Command(
        name = "calibrate",
        mixinStandardHelpOptions = true,
        description = "Fits a personal heart-rate model (first-order response to power) on a recorded ride with"
                + " heart rate and power, by default on its first 20 minutes, and writes it in a rider profile"
                + " (with the population model's minutes 5-20 offset as the fallback).")
final class HrCalibrateCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "RIDE", description = "GPX, TCX or FIT ride with time, heart rate and power")
    private Path input;

    @Option(
            names = {"-o", "--output"},
            required = true,
            paramLabel = "RIDER.json",
            description = "rider profile to write")
    private Path output;

    @Option(
            names = "--rider",
            paramLabel = "FILE",
            description = "existing rider profile to add the model to (default: a new profile with the defaults)")
    private Path riderFile;

    @ArgGroup(exclusive = true)
    private Window window = new Window();

    static final class Window {
        @Option(
                names = "--minutes",
                paramLabel = "M",
                description = "calibrate on the first M minutes of recording from the first heart rate (default:"
                        + " 20; pauses do not count)")
        @OptionRange(min = 20, max = 1440, unit = "min")
        Double minutes;

        @Option(names = "--whole", description = "calibrate on the whole ride")
        boolean whole;

        double windowS() {
            if (whole) {
                return Double.POSITIVE_INFINITY;
            }
            return minutes == null ? PersonalHRCalibrator.DEFAULT_WINDOW_S : minutes * 60;
        }
    }

    @Option(names = "--json", description = "print the personal model (JSON) on stdout")
    private boolean json;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        RiderProfile base = riderFile == null ? RiderProfile.defaults() : RiderProfile.read(riderFile);
        GPX gpx = RideFiles.read(input);
        GPXPath ride = null;
        String why = "no track";
        for (GPXPath p : gpx.getPaths()) {
            String u = RideFiles.unusable(p);
            if (u == null) {
                ride = p;
                break;
            }
            why = u;
        }
        if (ride == null) {
            throw new IllegalArgumentException(input + ": nothing to calibrate on (" + why + ")");
        }
        String name = input.getFileName().toString();
        String label = ride.getName() == null || ride.getName().isBlank() ? name : name + " [" + ride.getName() + "]";
        PersonalHRModel model;
        try {
            model = new PersonalHRCalibrator().calibrate(ride, label, window.windowS());
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(
                    input + ": " + e.getMessage().replaceFirst("^\\Q" + label + "\\E: ", ""), e);
        }
        String source = "hr calibrate on " + name;
        RiderProfile profile = base.withHeartRateModel(model.toJsonNode());
        PersonalHRModel.Calibration c = model.calibration();
        // the minutes 5-20 offset of an untrusted window would be measured on the same heart rate
        boolean untrusted = c.populationFallback();
        double offset = untrusted ? Double.NaN : PersonalHRCalibrator.populationOffsetBpm(HRModel.defaultModel(), ride);
        if (Double.isFinite(offset) && Math.abs(offset) <= RiderProfile.MAX_HR_OFFSET_BPM) {
            profile = profile.withHrOffsetBpm(
                    Math.round(offset * 10) / 10.0, source + " (population model, minutes 5-20)");
        }
        profile.write(output);
        for (String w : c.warnings()) {
            err.println("gpx2web hr calibrate: " + input + ": warning: " + w);
        }
        if (untrusted) {
            err.println("gpx2web hr calibrate: " + input + ": warning: the heart-rate offset is not measured on an"
                    + " untrusted window (hrOffsetBpm left at " + base.hrOffsetBpm() + ")");
        }
        if (json) {
            out.print(model.toJson());
        } else {
            out.printf(
                    Locale.ROOT,
                    "%s: %.0f min window, %d samples: a %.1f bpm, b %.3f bpm/W%s, tau up %.0f s, tau down %.0f s,"
                            + " w %.2f; own error MAE %.2f RMSE %.2f bpm%n",
                    label,
                    c.windowS() / 60,
                    c.samples(),
                    model.restBpm(),
                    model.bpmPerW(),
                    c.populationFallback() ? " (population fallback)" : c.slopeFixed() ? " (fixed)" : "",
                    model.tauUpS(),
                    model.tauDownS(),
                    model.slowWeight(),
                    c.error().maeBpm(),
                    c.error().rmseBpm());
            out.println("wrote " + output);
        }
        out.flush();
        return 0;
    }
}
