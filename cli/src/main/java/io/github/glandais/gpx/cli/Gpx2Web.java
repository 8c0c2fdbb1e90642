package io.github.glandais.gpx.cli;

import java.io.PrintWriter;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.ScopeType;

/**
 * Entry point of {@code java -jar gpx2web.jar}.
 *
 * <p>Failures: a file that cannot be processed, for any reason (malformed, refused by a {@link
 * io.github.glandais.gpx.data.Limits limit}, a bug, even {@link OutOfMemoryError} or {@link
 * StackOverflowError}), is one line {@code gpx2web COMMAND: FILE: cause} on stderr and a non-zero
 * exit code; in a folder run the other files go on. No stack trace unless {@code --debug} (accepted
 * before or after the command name) is given.
 */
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
            FitDiffCommand.class,
            MapCommand.class,
            ElevationMapCommand.class,
            ProfileCommand.class,
            CalibrateCommand.class,
            HrCommand.class
        })
public final class Gpx2Web {

    /**
     * {@code --debug}: print the stack trace after a failure's line.
     *
     * @param debug whether the option was given
     */
    @Option(
            names = "--debug",
            scope = ScopeType.INHERIT,
            description = "after a failure's one-line message, print its stack trace (for bug reports)")
    void setDebug(boolean debug) {
        Cli.setDebug(debug);
    }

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
        return execute(commandLine(), args);
    }

    /**
     * Executes a configured command line: as {@link CommandLine#execute}, and any failure that
     * escapes a command, even an {@link Error}, is one line on the command line's stderr (exit code
     * 2), with its stack trace only under {@code --debug}.
     *
     * @param cl a command line from {@link #commandLine()} (its out/err may have been replaced)
     * @param args command-line arguments
     * @return the exit code
     */
    public static int execute(CommandLine cl, String... args) {
        Cli.setDebug(false);
        try {
            return cl.execute(args);
        } catch (Exception | Error e) {
            // an Error (OutOfMemoryError, StackOverflowError...) escapes picocli's exception handler
            Cli.report(cl.getErr(), cl.getParseResult(), e);
            return 2;
        } finally {
            Cli.setDebug(false);
        }
    }

    /** @return the configured command line (error handling included), not yet executed */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new Gpx2Web());
        cl.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            PrintWriter err = commandLine.getErr();
            Cli.report(err, parseResult, e);
            return 2;
        });
        // option ranges and parse errors: one line and a hint, exit code 2
        OptionRanges.install(cl);
        return cl;
    }
}
