package io.github.glandais.gpx.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.virtual.Cyclist;
import io.github.glandais.gpx.virtual.rider.RiderCalibration;
import io.github.glandais.gpx.virtual.rider.RiderProfile;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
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
 * {@code calibrate RIDE -o rider.json [--mass KG] [--crr C] [--method timematch|ve] [--rider FILE]
 * [--json]}: a rider profile from a recorded ride with power ({@link RiderCalibration}).
 */
@Command(
        name = "calibrate",
        mixinStandardHelpOptions = true,
        description = "Makes a rider profile (JSON, for virtualize --rider) from a recorded ride with power:"
                + " timematch re-rides the ride with its own power and solves for the resistance factor that"
                + " matches its real moving time; ve (Chung's virtual elevation, Crr fixed) fits CdA. Mass and"
                + " Crr are inputs.")
final class CalibrateCommand implements Callable<Integer> {

    /** The method as the option spells it. */
    enum MethodName {
        timematch(RiderCalibration.Method.TIMEMATCH),
        ve(RiderCalibration.Method.VE);

        final RiderCalibration.Method method;

        MethodName(RiderCalibration.Method method) {
            this.method = method;
        }
    }

    @Spec
    private CommandSpec spec;

    @Parameters(
            index = "0",
            paramLabel = "RIDE",
            description = "a recorded ride with time, distance and power (FIT, GPX)")
    private Path ride;

    @Option(
            names = {"-o", "--output"},
            required = true,
            paramLabel = "FILE",
            description = "the rider profile to write (JSON)")
    private Path output;

    @Option(
            names = "--mass",
            paramLabel = "KG",
            description = "total mass, rider and bike, kg (default: the --rider profile's, else 80)")
    @OptionRange(min = Cyclist.MIN_MASS_KG, max = Cyclist.MAX_MASS_KG, unit = "kg")
    private Double massKg;

    @Option(
            names = "--crr",
            description = "rolling resistance coefficient, fixed (default: the --rider profile's, else 0.004)")
    @OptionRange(min = 0, max = RiderProfile.MAX_CRR)
    private Double crr;

    @Option(
            names = "--method",
            paramLabel = "METHOD",
            description = "timematch (resistance factor) or ve (CdA by virtual elevation); default: ${DEFAULT-VALUE}")
    private MethodName method = MethodName.timematch;

    @Option(
            names = "--rider",
            paramLabel = "FILE",
            description = "start from this profile (its other values and sources are kept)")
    private Path rider;

    @Mixin
    private JsonOption json;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        RiderProfile base;
        try {
            base = rider == null ? RiderProfile.defaults() : RiderProfile.read(rider);
            if (massKg != null) {
                base = base.withMassKg(massKg, "option --mass");
            }
            if (crr != null) {
                base = base.withCrr(crr, "option --crr");
            }
        } catch (IOException | IllegalArgumentException e) {
            err.println("gpx2web calibrate: " + Cli.message(e));
            return 2;
        }
        RiderProfile profile;
        try {
            GPX gpx = TrackFiles.read(ride);
            GPXPath path = gpx.getPaths().stream()
                    .filter(p -> !p.isEmpty())
                    .findFirst()
                    .orElseThrow(() -> new IllegalArgumentException("no track with points"));
            if (gpx.getPaths().stream().filter(p -> !p.isEmpty()).count() > 1) {
                err.println("gpx2web calibrate: " + ride + ": calibrating on its first track only");
            }
            String name = ride.getFileName().toString();
            profile = new RiderCalibration().calibrate(path, name, base, method.method);
            profile.write(output);
        } catch (IOException | RuntimeException e) {
            err.println("gpx2web calibrate: " + Cli.failure(ride, e));
            Cli.trace(err, e);
            return 1;
        }
        for (String w : profile.calibration().warnings()) {
            err.println("gpx2web calibrate: " + ride + ": " + w);
        }
        if (json.json) {
            ObjectMapper mapper = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
            Map<String, Object> doc = new LinkedHashMap<>();
            doc.put("file", ride.toString());
            doc.put("output", output.toString());
            doc.put("profile", mapper.readTree(profile.toJson()));
            out.println(mapper.writeValueAsString(doc));
        } else {
            out.println(output + ": " + method.name() + " on " + ride);
            for (String line : profile.describe()) {
                out.println("  " + line);
            }
            profile.calibration().figures().forEach((k, v) -> out.println(String.format(Locale.ROOT, "  %s %s", k, v)));
        }
        out.flush();
        return 0;
    }
}
