package io.github.glandais.gpx.io.fit;

import java.util.List;
import java.util.Objects;

/**
 * What a FIT → FIT edit ({@link FitEdits}) gives: the edited document and what it changed.
 *
 * @param document the edited document (the source document is unchanged)
 * @param changes what the edit changed, one line per kind with its count (e.g. {@code "altitude of
 *     2 263 records replaced (altitude, enhanced_altitude)"}); empty when nothing changed
 */
public record FitEditResult(FitDocument document, List<String> changes) {

    /** Checks and copies. */
    public FitEditResult {
        Objects.requireNonNull(document, "document");
        changes = List.copyOf(changes);
    }
}
