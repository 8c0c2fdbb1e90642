package io.github.glandais.gpx.cli;

import java.nio.file.Path;
import picocli.CommandLine.Parameters;

/**
 * The positional {@code IN OUT.png} of the commands that draw a picture per file ({@code map},
 * {@code elevation-map}, {@code profile}), declared once ({@code @Mixin}).
 */
final class PngInOut {

    @Parameters(index = "0", paramLabel = "IN", description = "a GPX, TCX or FIT file, or a folder")
    Path input;

    @Parameters(
            index = "1",
            paramLabel = "OUT.png",
            description = "the PNG file to write; with a folder IN (or an existing folder OUT): the output folder,"
                    + " one <name>.png per file")
    Path output;

    /**
     * Checks that a single output is a PNG file (folder mode writes {@code <name>.png} files).
     *
     * @throws IllegalArgumentException when OUT is a single file not named .png
     */
    void check() {
        if (!CliFiles.isFolderMode(input, output)) {
            MapOutputs.checkPng(output);
        }
    }
}
