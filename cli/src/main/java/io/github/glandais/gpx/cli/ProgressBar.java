package io.github.glandais.gpx.cli;

import io.github.glandais.gpx.batch.BatchProgress;
import io.github.glandais.gpx.batch.BatchProgressListener;
import io.github.glandais.gpx.batch.BatchSummary;
import java.io.PrintWriter;
import java.time.Duration;
import java.util.Locale;

/**
 * The progress of a multi-file command on stderr. On a terminal, one line redrawn in place:
 * {@code [########            ] 12/40  30%  ETA 0:42  rides/ride.gpx}; otherwise (redirected to a
 * file or a pipe) one plain line per finished file: {@code [12/40] ok rides/ride.gpx (ETA 0:42)}.
 * Failures are always printed on their own line, {@code gpx2web COMMAND: FILE: MESSAGE}, as every
 * command reports its errors.
 */
final class ProgressBar implements BatchProgressListener {

    private static final int BAR_WIDTH = 20;

    private final PrintWriter err;
    private final boolean terminal;
    private final int width;
    private final String prefix;
    private int drawn;

    /**
     * @param err where to print
     * @param terminal whether to redraw one line in place (a terminal) or print plain lines
     * @param width the terminal width in characters (lines are cut to it)
     * @param prefix the start of error lines, e.g. {@code "gpx2web convert"}
     */
    ProgressBar(PrintWriter err, boolean terminal, int width, String prefix) {
        this.err = err;
        this.terminal = terminal;
        this.width = Math.max(40, width);
        this.prefix = prefix;
    }

    /**
     * @param err the command's stderr
     * @param prefix the start of error lines, e.g. {@code "gpx2web convert"}
     * @return a bar drawn in place when the JVM has a console (stderr is then a terminal), plain lines
     *     otherwise
     */
    static ProgressBar forStderr(PrintWriter err, String prefix) {
        int columns = 100;
        String env = System.getenv("COLUMNS");
        if (env != null) {
            try {
                columns = Integer.parseInt(env.trim());
            } catch (NumberFormatException ignored) {
                // keep the default width
            }
        }
        return new ProgressBar(err, System.console() != null, columns - 1, prefix);
    }

    @Override
    public void onProgress(BatchProgress p) {
        if (p.stage() == BatchProgress.Stage.FAILED) {
            clear();
            err.println(prefix + ": " + p.file() + ": " + p.failure().message());
        }
        if (terminal) {
            draw(p);
        } else if (p.stage() == BatchProgress.Stage.SUCCEEDED) {
            String eta = p.filesDone() < p.filesTotal()
                    ? p.estimatedRemaining()
                            .map(d -> " (ETA " + format(d) + ")")
                            .orElse("")
                    : "";
            err.println(counter(p) + " ok " + p.file() + eta);
        }
        err.flush();
    }

    /**
     * Ends the bar and prints the summary line.
     *
     * @param summary the batch's summary
     */
    void finish(BatchSummary summary) {
        clear();
        err.println(summary);
        err.flush();
    }

    private static String counter(BatchProgress p) {
        return "[" + p.filesDone() + "/" + p.filesTotal() + "]";
    }

    private void draw(BatchProgress p) {
        int total = Math.max(1, p.filesTotal());
        int filled = (int) ((long) BAR_WIDTH * p.filesDone() / total);
        StringBuilder line = new StringBuilder("[");
        line.append("#".repeat(filled)).append(" ".repeat(BAR_WIDTH - filled)).append("] ");
        line.append(p.filesDone()).append('/').append(p.filesTotal());
        line.append(String.format(Locale.ROOT, " %3d%%", 100L * p.filesDone() / total));
        line.append("  ETA ")
                .append(p.estimatedRemaining().map(ProgressBar::format).orElse("--:--"));
        line.append("  ").append(p.file());
        String s = line.length() > width ? line.substring(0, width) : line.toString();
        StringBuilder out = new StringBuilder("\r").append(s);
        if (drawn > s.length()) {
            out.append(" ".repeat(drawn - s.length()));
        }
        drawn = s.length();
        err.print(out);
    }

    private void clear() {
        if (terminal && drawn > 0) {
            err.print("\r" + " ".repeat(drawn) + "\r");
            drawn = 0;
        }
    }

    /**
     * @param d a duration
     * @return {@code m:ss}, or {@code h:mm:ss} from one hour
     */
    static String format(Duration d) {
        long s = Math.max(0, Math.round(d.toMillis() / 1000.0));
        if (s >= 3600) {
            return String.format(Locale.ROOT, "%d:%02d:%02d", s / 3600, (s / 60) % 60, s % 60);
        }
        return String.format(Locale.ROOT, "%d:%02d", s / 60, s % 60);
    }
}
