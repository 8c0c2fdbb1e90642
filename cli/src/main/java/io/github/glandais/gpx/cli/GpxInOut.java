package io.github.glandais.gpx.cli;

import java.nio.file.Path;
import picocli.CommandLine.Parameters;

/**
 * The positional {@code IN OUT} of the commands that rewrite a file into a GPX file or a folder into
 * a folder ({@code fix-elevation}, {@code simplify}), declared once ({@code @Mixin}).
 */
final class GpxInOut {

    @Parameters(index = "0", paramLabel = "IN", description = "a GPX, TCX or FIT file, or a folder")
    Path input;

    @Parameters(index = "1", paramLabel = "OUT", description = "the GPX file to write, or the output folder")
    Path output;
}
