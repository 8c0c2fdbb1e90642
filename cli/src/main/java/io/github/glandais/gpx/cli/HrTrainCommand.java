package io.github.glandais.gpx.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.hr.ErrorMetrics;
import io.github.glandais.gpx.hr.HRModel;
import io.github.glandais.gpx.hr.HRModelTrainer;
import io.github.glandais.gpx.hr.HRTraining;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code hr train FILE/DIR… -o MODEL}: fits a heart-rate model and measures it. */
@Command(
        name = "train",
        mixinStandardHelpOptions = true,
        description = {
            "Fits a heart-rate model by OLS on the rides with time, heart rate and power found in the files and"
                    + " folders (GPX, TCX or FIT, folders recursively), measures it by leave-one-ride-out"
                    + " cross-validation and writes it as JSON.",
            "The shipped model was made with: hr train ../shared/testdata/fit/hr_power ../shared/testdata/gpx/cycling"
                    + " -o hr/src/main/resources/io/github/glandais/gpx/hr/hr-model.json"
        })
final class HrTrainCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "GPX, TCX or FIT rides, or folders")
    private List<Path> inputs;

    @Option(
            names = {"-o", "--output"},
            required = true,
            paramLabel = "MODEL",
            description = "model file to write")
    private Path output;

    @Option(
            names = "--variant",
            paramLabel = "NAME",
            defaultValue = "ols-power-history",
            description = "model variant: ols-power-history (default, shipped), ols-spec (the specification's"
                    + " features), ols-first-order")
    private String variant;

    @Option(names = "--no-cv", description = "skip the leave-one-ride-out cross-validation")
    private boolean noCrossValidation;

    @Option(names = "--json", description = "print the report as one JSON document on stdout")
    private boolean json;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        HRModelTrainer.Variant v = HRModelTrainer.Variant.byName(variant);
        HRTraining.Report report = new HRTraining().train(inputs, v, !noCrossValidation, line -> err.println(line));
        HRModel model = report.model();
        model.write(output);
        if (json) {
            Map<String, Object> doc = new LinkedHashMap<>();
            doc.put("model", output.toString());
            doc.put("name", model.name());
            doc.put("samples", model.training().samples());
            doc.put("rides", model.training().rides());
            doc.put("skipped", report.data().skipped());
            doc.put("metrics", model.metrics());
            if (report.crossValidation() != null) {
                doc.put("crossValidation", HrEvaluateCommand.toJson(report.crossValidation()));
            }
            out.println(new ObjectMapper()
                    .enable(SerializationFeature.INDENT_OUTPUT)
                    .writeValueAsString(doc));
        } else {
            out.printf(
                    Locale.ROOT,
                    "%s: %d samples of %d rides%n",
                    model.name(),
                    model.training().samples(),
                    model.training().rides().size());
            out.printf(Locale.ROOT, "  hr = %.4f", model.intercept());
            double[] c = model.coefficients();
            for (int k = 0; k < c.length; k++) {
                out.printf(
                        Locale.ROOT, " %+.6f·%s", c[k], model.features().get(k).name());
            }
            out.println();
            for (Map.Entry<String, ErrorMetrics> e : model.metrics().entrySet()) {
                ErrorMetrics m = e.getValue();
                out.printf(
                        Locale.ROOT,
                        "  %-28s MAE %6.2f  RMSE %6.2f  bias %+6.2f bpm (%d samples)%n",
                        e.getKey(),
                        m.maeBpm(),
                        m.rmseBpm(),
                        m.biasBpm(),
                        m.samples());
            }
            if (report.crossValidation() != null) {
                out.println("leave-one-ride-out cross-validation of " + model.name() + ":");
                out.print(HRTraining.table(report.crossValidation()));
            }
            out.println("wrote " + output);
        }
        out.flush();
        return 0;
    }
}
