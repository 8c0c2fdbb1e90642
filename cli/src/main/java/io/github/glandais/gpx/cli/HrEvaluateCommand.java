package io.github.glandais.gpx.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.hr.HREvaluator;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRModelTrainer;
import io.github.glandais.gpx.hr.HRTraining;
import io.github.glandais.gpx.hr.RideFiles;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code hr evaluate [--model M] FILE/DIR…}: errors of a heart-rate model on recorded rides. */
@Command(
        name = "evaluate",
        mixinStandardHelpOptions = true,
        description = {
            "Prints, per ride and pooled over all rides, the MAE, RMSE and bias (simulated - recorded, bpm) of the"
                    + " model's free-running simulation (only the first recorded heart rate is given) and of its"
                    + " one-step prediction (from the recorded heart rates), at one sample every 5 s where heart"
                    + " rate and power were recorded.",
            "Tracks without time, heart rate or power are skipped with a note on stderr."
        })
final class HrEvaluateCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "GPX, TCX or FIT rides, or folders")
    private List<Path> inputs;

    @Mixin
    private HrModelOptions model;

    @Mixin
    private JsonOption output;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        HRModel m = model.load();
        List<HRModelTrainer.Ride> rides = new ArrayList<>();
        // folders recursively, a progress bar on stderr for several files, errors per file
        int code = CliFiles.forEach(inputs, err, "gpx2web hr evaluate", file -> {
            RideFiles.Found found = new RideFiles().find(List.of(file), line -> {});
            rides.addAll(found.rides());
            for (String s : found.skipped()) {
                err.println("skipped " + s);
            }
            return found.rides().stream().mapToLong(r -> r.path().size()).sum();
        });
        if (rides.isEmpty()) {
            err.println("gpx2web hr evaluate: no ride with time, heart rate and power in " + inputs);
            return 1;
        }
        HREvaluator.Summary summary = new HREvaluator().evaluate(m, rides);
        if (output.json) {
            Map<String, Object> doc = new LinkedHashMap<>();
            doc.put("model", model.model == null ? "shipped:" + m.name() : model.model.toString());
            doc.putAll(toJson(summary));
            out.println(new ObjectMapper()
                    .enable(SerializationFeature.INDENT_OUTPUT)
                    .writeValueAsString(doc));
        } else {
            out.println("model " + (model.model == null ? "shipped " + m.name() : model.model + " (" + m.name() + ")"));
            out.print(HRTraining.table(summary));
        }
        out.flush();
        return code;
    }

    /** @return the summary as JSON-ready maps: rides (per ride) and overall */
    static Map<String, Object> toJson(HREvaluator.Summary summary) {
        Map<String, Object> doc = new LinkedHashMap<>();
        doc.put("rides", summary.rides());
        Map<String, Object> overall = new LinkedHashMap<>();
        overall.put("samples", summary.freeRunning().samples());
        overall.put("freeRunning", summary.freeRunning());
        overall.put("oneStep", summary.oneStep());
        doc.put("overall", overall);
        return doc;
    }
}
