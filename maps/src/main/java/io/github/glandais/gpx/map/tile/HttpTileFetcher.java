package io.github.glandais.gpx.map.tile;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.util.Objects;

/**
 * Fetches tiles over HTTP(S) with the JDK's {@link HttpClient}: one GET per tile with the
 * configured User-Agent and timeouts, redirects followed, and the status checked — anything but
 * 2xx is a {@link TileFetchException}, so an error page is never taken for a tile. Thread-safe.
 */
public final class HttpTileFetcher implements TileFetcher {

    private final TileServerConfig config;
    private final HttpClient client;

    /**
     * @param config the server settings (template, User-Agent, timeouts)
     */
    public HttpTileFetcher(TileServerConfig config) {
        this.config = Objects.requireNonNull(config, "config");
        this.client = HttpClient.newBuilder()
                .connectTimeout(config.connectTimeout())
                .followRedirects(HttpClient.Redirect.NORMAL)
                .build();
    }

    /**
     * {@inheritDoc}
     *
     * @throws TileFetchException when the status is not 2xx
     * @throws IOException naming the URL when the connection fails or times out (the cause is the
     *     JDK's exception, e.g. {@link java.net.http.HttpTimeoutException})
     * @throws InterruptedIOException when the calling thread is interrupted (its flag is restored)
     */
    @Override
    public byte[] fetch(int zoom, int x, int y) throws IOException {
        String url = config.url(zoom, x, y);
        HttpRequest request = HttpRequest.newBuilder(URI.create(url))
                .timeout(config.requestTimeout())
                .header("User-Agent", config.userAgent())
                .header("Accept", "image/png,image/webp,image/jpeg,image/*;q=0.8")
                .GET()
                .build();
        HttpResponse<byte[]> response;
        try {
            response = client.send(request, HttpResponse.BodyHandlers.ofByteArray());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            InterruptedIOException ie = new InterruptedIOException("interrupted while fetching " + url);
            ie.initCause(e);
            throw ie;
        } catch (IOException e) {
            throw new IOException(
                    e.getClass().getSimpleName() + " for " + url
                            + (e.getMessage() == null ? "" : ": " + e.getMessage()),
                    e);
        }
        int status = response.statusCode();
        if (status < 200 || status > 299) {
            throw new TileFetchException(url, status);
        }
        return response.body();
    }
}
