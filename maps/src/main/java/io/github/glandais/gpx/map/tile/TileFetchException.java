package io.github.glandais.gpx.map.tile;

import java.io.IOException;

/** A tile server answered with a non-2xx HTTP status. */
public final class TileFetchException extends IOException {

    private final String url;
    private final int statusCode;

    /**
     * @param url the requested URL
     * @param statusCode the HTTP status received
     */
    public TileFetchException(String url, int statusCode) {
        super("HTTP " + statusCode + " for " + url);
        this.url = url;
        this.statusCode = statusCode;
    }

    /** @return the requested URL */
    public String getUrl() {
        return url;
    }

    /** @return the HTTP status received */
    public int getStatusCode() {
        return statusCode;
    }
}
