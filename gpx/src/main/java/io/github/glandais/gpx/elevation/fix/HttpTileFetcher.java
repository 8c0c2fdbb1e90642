package io.github.glandais.gpx.elevation.fix;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Locale;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * {@link TileFetcher} over the JDK {@link HttpClient}: sends the configured User-Agent, follows
 * redirects, fails on any status other than 2xx, and bounds each request by {@code connectTimeout +
 * readTimeout} in total (the body included, so a server that stalls mid-body times out too). {@code
 * file:} URLs are read from the file system (a local mirror).
 */
final class HttpTileFetcher implements TileFetcher {

    private final HttpClient client;
    private final String userAgent;
    private final Duration readTimeout;
    private final long deadlineMs;

    HttpTileFetcher(MapterhornConfig config) {
        this.client = HttpClient.newBuilder()
                .connectTimeout(config.connectTimeout())
                .followRedirects(HttpClient.Redirect.NORMAL)
                .build();
        this.userAgent = config.userAgent();
        this.readTimeout = config.readTimeout();
        this.deadlineMs = config.connectTimeout().plus(config.readTimeout()).toMillis();
    }

    @Override
    public byte[] fetch(String url) throws IOException {
        URI uri;
        try {
            uri = new URI(url);
        } catch (URISyntaxException e) {
            throw new IOException("invalid tile URL: " + e.getMessage(), e);
        }
        String scheme = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(Locale.ROOT);
        if (scheme.equals("file")) {
            return Files.readAllBytes(Path.of(uri));
        }
        HttpRequest request = HttpRequest.newBuilder(uri)
                .timeout(readTimeout)
                .header("User-Agent", userAgent)
                .header("Accept", "image/webp,image/png;q=0.9,*/*;q=0.1")
                .GET()
                .build();
        CompletableFuture<HttpResponse<byte[]>> future =
                client.sendAsync(request, HttpResponse.BodyHandlers.ofByteArray());
        HttpResponse<byte[]> response;
        try {
            response = future.get(deadlineMs, TimeUnit.MILLISECONDS);
        } catch (TimeoutException e) {
            future.cancel(true);
            throw new HttpTimeoutException("timed out: no complete response within " + deadlineMs + " ms");
        } catch (InterruptedException e) {
            future.cancel(true);
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while fetching");
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof HttpTimeoutException) {
                throw new HttpTimeoutException("timed out: " + cause.getMessage());
            }
            throw new IOException(describe(cause), cause);
        }
        int status = response.statusCode();
        if (status < 200 || status > 299) {
            throw new IOException("HTTP status " + status);
        }
        return response.body();
    }

    /** A readable one-line description of a failure whose message may be null (ConnectException). */
    static String describe(Throwable t) {
        String msg = t.getMessage();
        String name = t.getClass().getSimpleName();
        return msg == null || msg.isBlank() ? name : name + ": " + msg;
    }
}
