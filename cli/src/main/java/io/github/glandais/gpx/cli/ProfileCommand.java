package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.map.ElevationProfileProducer;
import io.github.glandais.gpx.map.Png;
import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code profile IN OUT.png [--width W] [--height H]}: the elevation profile chart with its climbs. */
@Command(
        name = "profile",
        mixinStandardHelpOptions = true,
        description = "Draws the elevation profile of a GPX, TCX or FIT file (its paths end to end, resampled at 10 m,"
                + " smoothed over 150 m) with its climbs shaded by grade, and writes a PNG.")
final class ProfileCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Mixin
    private SpikeOptions spikes;

    @Mixin
    private PngInOut files;

    @Option(names = "--width", paramLabel = "W", description = "image width, pixels (default: 1000)")
    @OptionRange(min = 300, max = 16_384, unit = "px")
    private int widthPx = ElevationProfileProducer.DEFAULT_WIDTH_PX;

    @Option(names = "--height", paramLabel = "H", description = "image height, pixels (default: 360)")
    @OptionRange(min = 150, max = 16_384, unit = "px")
    private int heightPx = ElevationProfileProducer.DEFAULT_HEIGHT_PX;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        String cmd = "gpx2web profile: ";
        ElevationProfileProducer producer;
        try {
            files.check();
            producer = new ElevationProfileProducer(widthPx, heightPx);
        } catch (IllegalArgumentException e) {
            err.println(cmd + e.getMessage());
            return 2;
        }
        return CliFiles.inOut(files.input, files.output, ".png", err, "gpx2web profile", (file, target) -> {
            GPX gpx = spikes.read(file, err, "gpx2web profile");
            Png.write(producer.produce(gpx), target);
            out.println(String.format(Locale.ROOT, "%s: %dx%d px -> %s", file, widthPx, heightPx, target));
            out.flush();
            return gpx.getPointCount();
        });
    }
}
