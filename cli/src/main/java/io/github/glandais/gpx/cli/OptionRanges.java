package io.github.glandais.gpx.cli;

import java.io.PrintWriter;
import java.lang.reflect.Field;
import java.math.BigDecimal;
import java.util.List;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.ParseResult;

/**
 * The one place where option values are checked against their {@link OptionRange} and where bad
 * option values are reported: an execution strategy that refuses an out-of-range value before the
 * command runs, and a parameter exception handler that prints any parse error (a type error such
 * as {@code --power=abc}, a missing or unknown option) as one line ending with a hint, {@code
 * gpx2web virtualize: --mass 1e308: out of range, must be in [20, 400] kg (see gpx2web virtualize
 * --help)}, exit code 2, instead of the whole usage.
 */
final class OptionRanges {

    /** Exit code of a usage error. */
    static final int USAGE = 2;

    private OptionRanges() {}

    /**
     * Installs the checks on a command line (and its subcommands).
     *
     * @param cl the command line
     */
    static void install(CommandLine cl) {
        cl.registerConverter(Character.class, OptionRanges::oneCharacter);
        cl.registerConverter(char.class, OptionRanges::oneCharacter);
        cl.setParameterExceptionHandler(OptionRanges::handle);
        CommandLine.IExecutionStrategy run = new CommandLine.RunLast();
        cl.setExecutionStrategy(parseResult -> {
            String violation = violation(parseResult);
            if (violation != null) {
                CommandLine sub = deepest(parseResult).commandSpec().commandLine();
                throw new ParameterException(sub, violation);
            }
            return run.execute(parseResult);
        });
    }

    private static Character oneCharacter(String value) {
        if (value.length() != 1) {
            throw new CommandLine.TypeConversionException("'" + value + "' is not one character");
        }
        return value.charAt(0);
    }

    private static int handle(ParameterException e, String[] args) {
        CommandLine cl = e.getCommandLine();
        PrintWriter err = cl.getErr();
        String name = qualifiedName(cl);
        err.println(name + ": " + oneLine(e.getMessage()) + " (see " + name + " --help)");
        err.flush();
        return USAGE;
    }

    private static String oneLine(String message) {
        if (message == null) {
            return "invalid command line";
        }
        int nl = message.indexOf('\n');
        return (nl < 0 ? message : message.substring(0, nl)).strip();
    }

    private static ParseResult deepest(ParseResult pr) {
        ParseResult p = pr;
        while (p.subcommand() != null) {
            p = p.subcommand();
        }
        return p;
    }

    /**
     * @param parseResult the parsed command line
     * @return the first value out of its option's range, as a message, or {@code null}
     */
    static String violation(ParseResult parseResult) {
        for (ParseResult pr = parseResult; pr != null; pr = pr.subcommand()) {
            for (OptionSpec o : pr.matchedOptions()) {
                OptionRange range = rangeOf(o);
                if (range == null || !(o.getValue() instanceof Number n)) {
                    continue;
                }
                if (!contains(range, n.doubleValue())) {
                    List<String> given = o.originalStringValues();
                    String text = given.isEmpty() ? String.valueOf(n) : given.get(given.size() - 1);
                    return o.longestName() + " " + text + ": out of range, must be in " + text(range);
                }
            }
        }
        return null;
    }

    /**
     * @param o an option
     * @return its range, or {@code null} when it has none
     */
    static OptionRange rangeOf(OptionSpec o) {
        return o.userObject() instanceof Field f ? f.getAnnotation(OptionRange.class) : null;
    }

    /**
     * @param range a range
     * @param v a value
     * @return whether the value is in it (NaN never is)
     */
    static boolean contains(OptionRange range, double v) {
        boolean low = range.minExclusive() ? v > range.min() : v >= range.min();
        return low && v <= range.max();
    }

    /**
     * @param range a range
     * @return it as the messages and the README write it: {@code [20, 400] kg}, {@code (0, 2]}
     */
    static String text(OptionRange range) {
        String s = (range.minExclusive() ? "(" : "[") + number(range.min()) + ", " + number(range.max()) + "]";
        return range.unit().isEmpty() ? s : s + " " + range.unit();
    }

    private static String number(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return Long.toString((long) v);
        }
        return BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }

    private static String qualifiedName(CommandLine cl) {
        String name = cl.getCommandName();
        for (CommandLine p = cl.getParent(); p != null; p = p.getParent()) {
            name = p.getCommandName() + " " + name;
        }
        return name;
    }
}
