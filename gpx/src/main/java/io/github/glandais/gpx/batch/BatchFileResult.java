package io.github.glandais.gpx.batch;

import io.github.glandais.gpx.util.Checks;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Objects;

/**
 * A file the batch processed.
 *
 * @param file the input file
 * @param outputs the output files written for it, in the order the operation wrote them
 * @param points the number of points the operation reported, {@code >= 0}
 * @param duration the time spent on this file
 * @param warnings what the operation changed or could not keep ({@link BatchOutputs#warn}), in order
 */
public record BatchFileResult(Path file, List<Path> outputs, long points, Duration duration, List<String> warnings) {

    /** Validates the record and copies the lists. */
    public BatchFileResult {
        Objects.requireNonNull(file, "file");
        outputs = List.copyOf(outputs);
        Objects.requireNonNull(duration, "duration");
        Checks.atLeast("points", points, 0);
        warnings = List.copyOf(warnings);
    }

    /**
     * A result without warnings.
     *
     * @param file the input file
     * @param outputs the output files written for it
     * @param points the number of points the operation reported
     * @param duration the time spent on this file
     */
    public BatchFileResult(Path file, List<Path> outputs, long points, Duration duration) {
        this(file, outputs, points, duration, List.of());
    }
}
