package io.github.glandais.gpx.io;

import java.io.EOFException;

/**
 * A track file with no byte at all: neither GPX nor FIT can be read from it, whatever its name says.
 * The message reads {@code "<file>: empty file"}.
 */
public class EmptyTrackFileException extends EOFException {

    private static final long serialVersionUID = 1L;

    private final String sourceName;

    /**
     * @param sourceName the file name, may be {@code null} ({@code <input>})
     */
    public EmptyTrackFileException(String sourceName) {
        super((sourceName == null ? "<input>" : sourceName) + ": empty file");
        this.sourceName = sourceName;
    }

    /**
     * @return the file name given to the constructor, may be {@code null}
     */
    public String sourceName() {
        return sourceName;
    }
}
