package io.github.glandais.gpx.io.read;

import java.io.IOException;

/**
 * A GPX or TCX document that cannot be read: malformed XML, a refused DTD, a root element other
 * than {@code <gpx>} (or {@code <TrainingCenterDatabase>} for {@link TcxFileReader}), or (in strict
 * mode) an unreadable point such as a latitude out of [-90, 90] or a longitude that is not a number.
 *
 * <p>The message reads {@code "<source>: line L, column C: <reason>"}; the parts are also available
 * on their own. Line and column are 1-based and point at (or just after) the offending markup;
 * they are -1 when unknown.
 */
public class GPXParseException extends IOException {

    private static final long serialVersionUID = 1L;

    private final String sourceName;
    private final int line;
    private final int column;
    private final String reason;

    /**
     * @param sourceName the file name or description of the input, may be {@code null}
     * @param line 1-based line, -1 when unknown
     * @param column 1-based column, -1 when unknown
     * @param reason what is wrong, without the location
     * @param cause the underlying parser error, may be {@code null}
     */
    public GPXParseException(String sourceName, int line, int column, String reason, Throwable cause) {
        super(format(sourceName, line, column, reason), cause);
        this.sourceName = sourceName;
        this.line = line;
        this.column = column;
        this.reason = reason;
    }

    private static String format(String sourceName, int line, int column, String reason) {
        StringBuilder sb = new StringBuilder();
        sb.append(sourceName == null ? "<input>" : sourceName);
        if (line > 0) {
            sb.append(": line ").append(line);
            if (column > 0) {
                sb.append(", column ").append(column);
            }
        }
        return sb.append(": ").append(reason).toString();
    }

    /** @return the file name or description of the input, may be {@code null} */
    public String getSourceName() {
        return sourceName;
    }

    /** @return the 1-based line of the error, -1 when unknown */
    public int getLine() {
        return line;
    }

    /** @return the 1-based column of the error, -1 when unknown */
    public int getColumn() {
        return column;
    }

    /** @return what is wrong, without the source name and location */
    public String getReason() {
        return reason;
    }
}
