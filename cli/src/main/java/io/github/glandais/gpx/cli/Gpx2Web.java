package io.github.glandais.gpx.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** Entry point of {@code java -jar gpx2web.jar}. */
@Command(
        name = "gpx2web",
        mixinStandardHelpOptions = true,
        version = "gpx2web 1.0.0-SNAPSHOT",
        description = "GPX cycling tools: inspect, convert, analyse and virtually ride GPX/FIT files.",
        subcommands = {
            CommandLine.HelpCommand.class,
            InfoCommand.class,
            ConvertCommand.class,
            VirtualizeCommand.class,
            ClimbsCommand.class,
            SimplifyCommand.class,
            FixElevationCommand.class,
            MapCommand.class,
            ElevationMapCommand.class,
            ProfileCommand.class,
            HrCommand.class
        })
public final class Gpx2Web {

    /**
     * @param args command-line arguments
     */
    public static void main(String[] args) {
        System.exit(run(args));
    }

    /**
     * Runs the command line without exiting the JVM (for tests and embedding).
     *
     * @param args command-line arguments
     * @return the exit code
     */
    public static int run(String... args) {
        return commandLine().execute(args);
    }

    /** @return the configured command line (error handling included), not yet executed */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new Gpx2Web());
        cl.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            commandLine.getErr().println("gpx2web " + commandLine.getCommandName() + ": " + Cli.message(e));
            return 2;
        });
        return cl;
    }
}
