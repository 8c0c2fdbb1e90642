package io.github.glandais.gpx.tile;

import java.io.IOException;

/** A tile server answered with a status other than 2xx; its body was not read. */
public final class TileFetchException extends IOException {

    private static final long serialVersionUID = 1L;

    private final String url;
    private final int statusCode;

    /**
     * @param url the requested URL
     * @param statusCode the HTTP status received
     */
    public TileFetchException(String url, int statusCode) {
        this(url, statusCode, null);
    }

    /**
     * @param url the requested URL
     * @param statusCode the HTTP status received
     * @param detail what was tried (retries, a refused redirect), or {@code null}
     */
    public TileFetchException(String url, int statusCode, String detail) {
        super("HTTP status " + statusCode + (detail == null ? "" : " (" + detail + ")"));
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
