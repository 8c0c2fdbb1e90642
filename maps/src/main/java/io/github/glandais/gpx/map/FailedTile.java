package io.github.glandais.gpx.map;

import java.util.Objects;

/**
 * A tile that could not be drawn; its area shows the neutral background.
 *
 * @param zoom the tile's zoom level
 * @param x the tile column
 * @param y the tile row
 * @param reason why it failed (HTTP status and URL, timeout, undecodable body, offline miss)
 */
public record FailedTile(int zoom, int x, int y, String reason) {

    /** Validates the fields. */
    public FailedTile {
        Objects.requireNonNull(reason, "reason");
    }

    @Override
    public String toString() {
        return zoom + "/" + x + "/" + y + ": " + reason;
    }
}
