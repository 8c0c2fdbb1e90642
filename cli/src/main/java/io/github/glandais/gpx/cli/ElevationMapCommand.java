package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import io.github.glandais.gpx.map.ElevationMapProducer;
import io.github.glandais.gpx.map.mercator.Framing;
import java.io.PrintWriter;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/**
 * {@code elevation-map IN OUT.png [--tiles URL] [--cache DIR] [--offline] [--width W --height H |
 * --max-size PX] [--zoom Z]}: the track over its hillshaded terrain from Mapterhorn tiles.
 */
@Command(
        name = "elevation-map",
        mixinStandardHelpOptions = true,
        description = {
            "Draws the tracks of a GPX, TCX or FIT file over their terrain (elevation tint and hillshading from"
                    + " Mapterhorn tiles), each coloured by its relative elevation, and writes a PNG.",
            "Elevation data (c) Mapterhorn and its upstream sources, mostly CC BY 4.0: credit them when you publish."
        })
final class ElevationMapCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Mixin
    private SpikeOptions spikes;

    @Mixin
    private PngInOut files;

    @Mixin
    private MapterhornOptions tiles;

    @Mixin
    private MapFramingOptions frame;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        String cmd = "gpx2web elevation-map: ";
        ElevationMapProducer producer;
        Framing framing;
        try {
            files.check();
            framing = frame.framing(MapFramingOptions.DEFAULT_ELEVATION_MAX_SIZE_AT_ZOOM_PX);
            MapterhornTileSource source = new MapterhornTileSource(tiles.config());
            producer = new ElevationMapProducer(
                    source::getTile,
                    source.getConfig().tileSize(),
                    source.getConfig().zoom(),
                    ElevationMapProducer.MAPTERHORN_ATTRIBUTION,
                    4,
                    frame.mapDeadline());
        } catch (IllegalArgumentException | java.io.UncheckedIOException e) {
            err.println(cmd + Cli.message(e));
            return 2;
        }
        return CliFiles.inOut(files.input, files.output, ".png", err, "gpx2web elevation-map", (file, target) -> {
            GPX gpx = spikes.read(file, err, "gpx2web elevation-map");
            MapOutputs.write(producer.produce(gpx, framing), file, target, cmd, out, err);
            return gpx.getPointCount();
        });
    }
}
