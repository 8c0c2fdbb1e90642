/** The {@code gpx2web} command line (picocli): one subcommand per capability. */
package io.github.glandais.gpx.cli;
