package io.github.glandais.gpx.virtual.rider;

import java.io.IOException;

/**
 * A rider profile file that cannot be read: not JSON, another format or version, an unknown field,
 * a missing or out-of-range value. The message names the file and, for a JSON error, the line and
 * column.
 */
public class RiderProfileFormatException extends IOException {

    private final String sourceName;

    /**
     * @param sourceName the file, as shown in the message
     * @param message what is wrong, and where when known
     * @param cause the parser's or validation's exception, may be {@code null}
     */
    public RiderProfileFormatException(String sourceName, String message, Throwable cause) {
        super(sourceName + ": " + message, cause);
        this.sourceName = sourceName;
    }

    /** @return the file that could not be read */
    public String getSourceName() {
        return sourceName;
    }
}
