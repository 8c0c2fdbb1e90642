package io.github.glandais.gpx.elevation.fix;

import java.io.IOException;

/**
 * Fetches the bytes of one tile: the only I/O boundary of {@link MapterhornTileSource}. The default
 * implementation uses the JDK {@link java.net.http.HttpClient} (and reads {@code file:} URLs from
 * disk); tests and embedders can supply their own.
 *
 * <p>Implementations must be thread-safe and must throw rather than return a partial or error body.
 */
@FunctionalInterface
public interface TileFetcher {

    /**
     * @param url the tile's URL, the configuration's template with {@code {z}/{x}/{y}} replaced
     * @return the complete body of a successful (2xx) response, never {@code null}
     * @throws IOException on any failure: status other than 2xx, timeout, connection refused or reset,
     *     truncated body, unreadable file
     */
    byte[] fetch(String url) throws IOException;
}
