package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.map.FailedTile;
import io.github.glandais.gpx.map.MapImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;

/** Writing and reporting the pictures of {@code map}, {@code elevation-map} and {@code profile}. */
final class MapOutputs {

    private MapOutputs() {}

    /** @throws IllegalArgumentException when the output is not a .png file */
    static void checkPng(Path output) {
        if (!output.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            throw new IllegalArgumentException(output + ": the output must be a .png file");
        }
    }

    /**
     * Writes a map, warns about its missing tiles on stderr and prints a summary on stdout. A map
     * with missing tiles is still written (and is not a failure).
     *
     * @throws IOException naming the output when it cannot be written
     */
    static void write(MapImage map, Path input, Path output, String cmd, PrintWriter out, PrintWriter err)
            throws IOException {
        try {
            map.writePng(output);
        } catch (IOException | RuntimeException e) {
            throw new IOException(Cli.failure(output, e), e);
        }
        for (FailedTile t : map.failedTiles()) {
            err.println(cmd + "warning: tile " + t + " (drawn as background)");
        }
        out.println(String.format(
                Locale.ROOT,
                "%s: zoom %d, %dx%d px%s -> %s",
                input,
                map.frame().zoom(),
                map.frame().widthPx(),
                map.frame().heightPx(),
                map.isComplete() ? "" : ", " + map.failedTiles().size() + " tile(s) missing",
                output));
        out.flush();
    }
}
