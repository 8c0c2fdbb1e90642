package io.github.glandais.gpx.hr;

import java.io.IOException;

/** A heart-rate model file that cannot be read: not JSON, wrong format, missing or invalid values. */
public class HRModelFormatException extends IOException {

    private final String sourceName;

    /**
     * @param sourceName the file or resource, as shown in the message
     * @param message what is wrong, and where when known
     * @param cause the parser's exception, may be {@code null}
     */
    public HRModelFormatException(String sourceName, String message, Throwable cause) {
        super(sourceName + ": " + message, cause);
        this.sourceName = sourceName;
    }

    /** @return the file or resource that could not be read */
    public String getSourceName() {
        return sourceName;
    }
}
