package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.elevation.fix.MapterhornConfig;
import io.github.glandais.gpx.map.TileMapProducer;
import io.github.glandais.gpx.map.TrackStyle;
import io.github.glandais.gpx.map.mercator.Framing;
import io.github.glandais.gpx.map.tile.TileServerConfig;
import java.awt.Color;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code map IN OUT.png [--tiles URL] [--cache DIR] [--width W --height H | --max-size PX] [--zoom Z]}:
 * the track over web map tiles.
 */
@Command(
        name = "map",
        mixinStandardHelpOptions = true,
        description = {
            "Draws the tracks, routes and waypoints of a GPX, TCX or FIT file over web map tiles and writes a PNG.",
            "Tiles are cached on disk. Respect the tile server's usage policy: identify yourself with"
                    + " --user-agent, keep the cache, and keep the attribution on the picture."
        })
final class MapCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Mixin
    private SpikeOptions spikes;

    @Mixin
    private PngInOut files;

    @Option(
            names = "--tiles",
            paramLabel = "URL",
            description = "tile URL template with {z}, {x}, {y} and optionally {s} (default: "
                    + TileServerConfig.OSM_URL_TEMPLATE + ")")
    private String tiles;

    @Option(
            names = "--subdomains",
            paramLabel = "LIST",
            split = ",",
            description = "values of {s} in the template, comma-separated (e.g. a,b,c)")
    private List<String> subdomains = List.of();

    @Option(
            names = "--cache",
            paramLabel = "DIR",
            description = "tile cache folder; tiles go to DIR/tiles/<hash of the template>/{z}/{x}/{y}"
                    + " (default: $XDG_CACHE_HOME/gpx2web or ~/.cache/gpx2web)")
    private Path cache;

    @Option(names = "--offline", description = "never download: use the tiles already in the cache folder")
    private boolean offline;

    @Option(
            names = "--user-agent",
            paramLabel = "UA",
            description = "User-Agent sent to the tile server (default: " + TileServerConfig.DEFAULT_USER_AGENT + ")")
    private String userAgent;

    @Option(
            names = "--attribution",
            paramLabel = "TEXT",
            description =
                    "credit drawn on the map (default: \"" + TileServerConfig.OSM_ATTRIBUTION + "\"; \"\" for none)")
    private String attribution;

    @Option(names = "--color", paramLabel = "#RRGGBB", description = "track colour (default: #DC143C)")
    private String color;

    @Option(names = "--line-width", paramLabel = "PX", description = "track width, pixels (default: 4)")
    @OptionRange(min = 0, minExclusive = true, max = 50, unit = "px")
    private Float lineWidthPx;

    @Mixin
    private MapFramingOptions frame;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        String cmd = "gpx2web map: ";
        TileMapProducer producer;
        Framing framing;
        TrackStyle style;
        try {
            files.check();
            framing = frame.framing();
            TileServerConfig config = TileServerConfig.openStreetMap()
                    .withCacheDir(cache == null ? MapterhornConfig.defaultCacheRoot() : cache);
            if (tiles != null) {
                config = config.withUrlTemplate(tiles, subdomains);
            }
            if (userAgent != null) {
                config = config.withUserAgent(userAgent);
            }
            if (attribution != null) {
                config = config.withAttribution(attribution);
            }
            producer = new TileMapProducer(config.withOffline(offline).withMapDeadline(frame.mapDeadline()));
            style = TrackStyle.defaults();
            if (color != null) {
                style = style.withColor(parseColor(color));
            }
            if (lineWidthPx != null) {
                style = style.withWidthPx(lineWidthPx);
            }
        } catch (IllegalArgumentException | java.io.UncheckedIOException e) {
            err.println(cmd + Cli.message(e));
            return 2;
        }
        TrackStyle trackStyle = style;
        return CliFiles.inOut(files.input, files.output, ".png", err, "gpx2web map", (file, target) -> {
            GPX gpx = spikes.read(file, err, "gpx2web map");
            MapOutputs.write(producer.produce(gpx, framing, trackStyle), file, target, cmd, out, err);
            return gpx.getPointCount();
        });
    }

    static Color parseColor(String text) {
        String t = text.startsWith("#") ? text.substring(1) : text;
        if (!t.matches("[0-9A-Fa-f]{6}")) {
            throw new IllegalArgumentException("--color must be #RRGGBB, got " + text);
        }
        return new Color(Integer.parseInt(t, 16));
    }
}
