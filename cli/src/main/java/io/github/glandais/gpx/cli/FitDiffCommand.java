package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.io.fit.FitDiff;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code fit-diff A.fit B.fit [--max N]}: what differs between two FIT files, field by field. */
@Command(
        name = "fit-diff",
        mixinStandardHelpOptions = true,
        description = {
            "Compares two FIT files as the Garmin SDK decodes them: message counts per type, then every field"
                    + " and developer field that differs, message by message (headers, CRCs and definitions"
                    + " aside). Exit status 0 when they hold the same messages, 1 when they differ, 2 when"
                    + " a file cannot be read."
        })
final class FitDiffCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "A", description = "a FIT file")
    private Path a;

    @Parameters(index = "1", paramLabel = "B", description = "the FIT file to compare it with")
    private Path b;

    @Option(
            names = "--max",
            paramLabel = "N",
            description = "print at most N differing fields (default: ${DEFAULT-VALUE}); the summary per field"
                    + " is always printed")
    @OptionRange(min = 0, max = 1_000_000)
    private int max = 50;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (max < 0) {
            err.println("gpx2web fit-diff: --max must be >= 0, got " + max);
            return 2;
        }
        FitDiff.Result result;
        try {
            result = FitDiff.compare(a, b);
        } catch (IOException | RuntimeException e) {
            Path file = e.getMessage() != null && e.getMessage().contains(b.toString()) ? b : a;
            err.println("gpx2web fit-diff: " + Cli.failure(file, e));
            return 2;
        }
        out.println("A: " + a);
        out.println("B: " + b);
        for (String line : result.lines(max)) {
            out.println(line);
        }
        out.flush();
        return result.equal() ? 0 : 1;
    }
}
