package io.github.glandais.gpx.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code hr train|evaluate|simulate|calibrate}: the heart-rate model. */
@Command(
        name = "hr",
        mixinStandardHelpOptions = true,
        description = "Heart-rate model: train it on rides with heart rate and power, measure it, or simulate a"
                + " heart rate from a ride's power, or calibrate a rider's own model.",
        subcommands = {HrTrainCommand.class, HrEvaluateCommand.class, HrSimulateCommand.class, HrCalibrateCommand.class
        })
final class HrCommand implements Runnable {

    @Spec
    private CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(
                spec.commandLine(), "missing subcommand: train, evaluate, simulate or calibrate");
    }
}
