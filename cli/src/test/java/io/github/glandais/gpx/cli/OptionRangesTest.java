package io.github.glandais.gpx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.lang.reflect.Field;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

class OptionRangesTest {

    @TempDir
    Path dir;

    private static final List<Class<?>> NUMERIC = List.of(
            int.class,
            Integer.class,
            long.class,
            Long.class,
            double.class,
            Double.class,
            float.class,
            Float.class,
            short.class,
            Short.class);

    /** Every option of every command, with the command's qualified name. */
    private static Map<OptionSpec, String> allOptions() {
        Map<OptionSpec, String> all = new LinkedHashMap<>();
        collect(Gpx2Web.commandLine(), "gpx2web", all);
        return all;
    }

    private static void collect(CommandLine cl, String name, Map<OptionSpec, String> all) {
        for (OptionSpec o : cl.getCommandSpec().options()) {
            all.put(o, name);
        }
        for (Map.Entry<String, CommandLine> sub : cl.getSubcommands().entrySet()) {
            if (!sub.getKey().equals("help")) {
                collect(sub.getValue(), name + " " + sub.getKey(), all);
            }
        }
    }

    @Test
    void everyNumericOptionHasARange() {
        List<String> missing = new ArrayList<>();
        int ranged = 0;
        for (Map.Entry<OptionSpec, String> e : allOptions().entrySet()) {
            OptionSpec o = e.getKey();
            if (NUMERIC.contains(o.type())) {
                assertTrue(o.userObject() instanceof Field, o.longestName());
                if (OptionRanges.rangeOf(o) == null) {
                    missing.add(e.getValue() + " " + o.longestName());
                } else {
                    ranged++;
                    // the default is inside its range
                    Object def = o.initialValue();
                    if (def instanceof Number n) {
                        assertTrue(OptionRanges.contains(OptionRanges.rangeOf(o), n.doubleValue()), o.longestName());
                    }
                }
            }
        }
        assertEquals(List.of(), missing);
        assertTrue(ranged >= 25, "ranged options: " + ranged);
    }

    @Test
    void theReadmeTableListsEveryRange() throws IOException {
        List<String> readme = Files.readAllLines(Path.of("../README.md"));
        List<String> missing = new ArrayList<>();
        for (Map.Entry<OptionSpec, String> e : allOptions().entrySet()) {
            OptionRange r = OptionRanges.rangeOf(e.getKey());
            if (r == null) {
                continue;
            }
            String name = "`" + e.getKey().longestName() + "`";
            String range = OptionRanges.text(r);
            if (readme.stream().noneMatch(l -> l.startsWith("| ") && l.contains(name) && l.contains(range))) {
                missing.add(e.getValue() + " " + name + " " + range);
            }
        }
        assertEquals(List.of(), missing);
    }

    @Test
    void rangesReadAsTheyArePrinted() throws Exception {
        OptionRange mass = RiderOptions.class.getDeclaredField("massKg").getAnnotation(OptionRange.class);
        assertNotNull(mass);
        assertEquals("[20, 400] kg", OptionRanges.text(mass));
        OptionRange cd = RiderOptions.class.getDeclaredField("cd").getAnnotation(OptionRange.class);
        assertEquals("(0, 2]", OptionRanges.text(cd));
        assertFalse(OptionRanges.contains(cd, 0));
        assertFalse(OptionRanges.contains(cd, Double.NaN));
        assertTrue(OptionRanges.contains(cd, 2));
        OptionRange crr = RiderOptions.class.getDeclaredField("crr").getAnnotation(OptionRange.class);
        assertEquals("[0, 0.05]", OptionRanges.text(crr));
    }

    /** The absurd values of issue 19, and the boundaries. */
    @ParameterizedTest
    @CsvSource({
        "--mass, 1e308, '[20, 400] kg'",
        "--mass, NaN, '[20, 400] kg'",
        "--cd, 1e300, '(0, 2]'",
        "--cd, 0, '(0, 2]'",
        "--area, 1e300, '(0, 2] m²'",
        "--wind-speed, 1e6, '[0, 40] m/s'",
        "--wind-direction, -90, '[0, 360] °'",
        "--power, 1e9, '[0, 2500] W'",
        "--max-speed-kmh, 1e9, '(0, 150] km/h'",
        "--wheel-radius, 1e9, '[0.1, 1] m'",
        "--max-brake-g, 1e9, '(0, 1.5] g'",
        "--crr, 10, '[0, 0.05]'",
        "--efficiency, 0.1, '[0.5, 1]'",
        "--max-lean-deg, 89, '(0, 60] °'",
        "--pause-threshold, 1e300, '(0, 86400] s'",
        "--course-speed, 0, '(0, 100] km/h'",
        "--max-paths, 0, '[1, 10000]'"
    })
    void virtualizeRefusesAValueOutsideItsRangeInOneLineBeforeAnyWork(String option, String value, String range) {
        Path out = dir.resolve("out");
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                out.toString(),
                "--no-hr",
                "--no-elevation-fix",
                option,
                value);
        assertEquals(2, run.exitCode(), run.err());
        assertEquals(
                "gpx2web virtualize: " + option + " " + value + ": out of range, must be in " + range
                        + " (see gpx2web virtualize --help)",
                run.err().strip());
        assertFalse(Files.exists(out), "nothing is written");
        assertEquals("", run.out());
    }

    @ParameterizedTest
    @CsvSource({
        "simplify, --tolerance, -1, '[0, 1000] m'",
        "profile, --width, 100000, '[300, 16384] px'",
        "profile, --height, 10, '[150, 16384] px'",
        "map, --width, 100000, '[1, 8192] px'",
        "map, --zoom, 30, '[0, 24]'",
        "map, --line-width, 0, '(0, 50] px'",
        "elevation-map, --max-size, 0, '[1, 8192] px'",
        "fix-elevation, --densify, -5, '[0, 1000] m'",
        "convert, --max-paths, 20000, '[1, 10000]'"
    })
    void otherCommandsRefuseAValueOutsideItsRange(String command, String option, String value, String range) {
        CliRun run = CliRun.of(
                command, InfoCommandTest.SAMPLE.toString(), dir.resolve("x.out").toString(), option, value);
        assertEquals(2, run.exitCode(), run.err());
        assertEquals(
                "gpx2web " + command + ": " + option + " " + value + ": out of range, must be in " + range
                        + " (see gpx2web " + command + " --help)",
                run.err().strip());
    }

    @Test
    void typeErrorsAreOneLineWithAHintNotTheUsage() {
        CliRun power = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                dir.resolve("o").toString(),
                "--power=abc");
        assertEquals(2, power.exitCode());
        assertEquals(1, power.err().strip().lines().count(), power.err());
        assertTrue(power.err().contains("--power") && power.err().contains("abc"), power.err());
        assertTrue(power.err().strip().endsWith("(see gpx2web virtualize --help)"), power.err());
        assertFalse(power.err().contains("Usage"), power.err());

        CliRun sep = CliRun.of(
                "convert",
                InfoCommandTest.SAMPLE.toString(),
                dir.resolve("a.csv").toString(),
                "--csv-separator=");
        assertEquals(2, sep.exitCode());
        assertEquals(1, sep.err().strip().lines().count(), sep.err());
        assertTrue(sep.err().contains("--csv-separator") && sep.err().contains("is not one character"), sep.err());
        assertFalse(sep.err().contains("Exception"), sep.err());
        assertTrue(sep.err().strip().endsWith("(see gpx2web convert --help)"), sep.err());

        CliRun unknown = CliRun.of("info", "--frobnicate", InfoCommandTest.SAMPLE.toString());
        assertEquals(2, unknown.exitCode());
        assertEquals(1, unknown.err().strip().lines().count(), unknown.err());
        assertTrue(unknown.err().contains("--frobnicate"), unknown.err());

        CliRun missing = CliRun.of("virtualize", InfoCommandTest.SAMPLE.toString());
        assertEquals(2, missing.exitCode());
        assertEquals(1, missing.err().strip().lines().count(), missing.err());
        assertTrue(missing.err().contains("--output"), missing.err());
    }

    @Test
    void valuesInsideTheirRangesRide() {
        Path out = dir.resolve("ok");
        CliRun run = CliRun.of(
                "virtualize",
                InfoCommandTest.SAMPLE.toString(),
                "-o",
                out.toString(),
                "--no-hr",
                "--no-elevation-fix",
                "--mass",
                "400",
                "--crr",
                "0",
                "--wind-speed",
                "40",
                "--wind-direction",
                "360",
                "--start",
                "2025-07-14T08:00:00Z");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(Files.exists(out.resolve("col-de-l-exemple.fit")));
    }
}
