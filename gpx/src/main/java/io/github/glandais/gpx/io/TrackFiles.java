package io.github.glandais.gpx.io;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.read.TcxFileReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Reads a track file whatever its format (GPX, TCX or FIT, recognised by content, not by name) and
 * lists the track files of folders.
 *
 * <p>Content decides: {@link #detect} reads at most {@value #SNIFF_BYTES} bytes. A FIT file carries
 * {@code .FIT} at bytes 8–11 of its header. Anything else is XML: after a byte-order mark (UTF-8 or
 * UTF-16), the XML declaration, comments, processing instructions and whitespace, a root element
 * whose local name is {@code TrainingCenterDatabase} (any prefix) is {@link Format#TCX}; any other
 * root, a DOCTYPE, or a prolog longer than the sniffed prefix is {@link Format#GPX} (the GPX reader
 * then names the root element, or refuses the DOCTYPE). A 0-byte file is an {@link
 * EmptyTrackFileException} ("empty file") whatever its name. A name whose extension ({@code .gpx},
 * {@code .tcx}, {@code .fit}) says another format is only a warning ({@link #extensionWarning}):
 * in {@link TrackReadResult#warnings()} first, logged by {@link #read}.
 */
public final class TrackFiles {

    private static final Logger LOG = LoggerFactory.getLogger(TrackFiles.class);

    /** How many bytes {@link #detect} reads at most to decide the format. */
    public static final int SNIFF_BYTES = 64 * 1024;

    private static final String TCX_ROOT = "TrainingCenterDatabase";

    /** A track file format recognised by content. */
    public enum Format {
        /** GPX 1.0/1.1 (any XML whose root is not a Training Center Database; the GPX reader checks it). */
        GPX,
        /** Garmin Training Center Database v2 (root {@code <TrainingCenterDatabase>}); read, not written. */
        TCX,
        /** Garmin FIT ({@code .FIT} signature at bytes 8–11). */
        FIT;

        /** @return the usual file extension, lower case, without the dot */
        public String extension() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    private TrackFiles() {}

    /**
     * Decides a file's format from its first {@value #SNIFF_BYTES} bytes (never more), not its name.
     *
     * @param file the file
     * @return {@link Format#FIT} when the header carries the FIT signature, {@link Format#TCX} when the
     *     XML root is {@code <TrainingCenterDatabase>}, {@link Format#GPX} otherwise
     * @throws EmptyTrackFileException when the file has no byte
     * @throws IOException when it cannot be read
     */
    public static Format detect(Path file) throws IOException {
        byte[] head;
        try (InputStream in = Files.newInputStream(file)) {
            head = in.readNBytes(SNIFF_BYTES);
        }
        if (head.length == 0) {
            throw new EmptyTrackFileException(file.toString());
        }
        return detect(head, head.length);
    }

    /**
     * Decides a format from the first bytes of a document (the rule of {@link #detect(Path)}).
     *
     * @param head the document's first bytes (only the first {@value #SNIFF_BYTES} are looked at)
     * @param length how many of them are valid, {@code >= 1}
     * @return the format
     * @throws IllegalArgumentException when {@code length} is not in [1, head.length]
     */
    public static Format detect(byte[] head, int length) {
        if (length < 1 || length > head.length) {
            throw new IllegalArgumentException("length must be in [1, " + head.length + "], got " + length);
        }
        int n = Math.min(length, SNIFF_BYTES);
        if (n >= 12 && head[8] == '.' && head[9] == 'F' && head[10] == 'I' && head[11] == 'T') {
            return Format.FIT;
        }
        String root = xmlRootName(head, n);
        return root != null && TCX_ROOT.equals(localName(root)) ? Format.TCX : Format.GPX;
    }

    /**
     * @return the qualified name of the root element of an XML prefix, or {@code null} when it is not
     *     found in it (a DOCTYPE, something not XML, a prolog longer than the prefix)
     */
    private static String xmlRootName(byte[] b, int n) {
        String text;
        if (n >= 2 && (b[0] & 0xFF) == 0xFE && (b[1] & 0xFF) == 0xFF) {
            text = new String(b, 2, (n - 2) & ~1, StandardCharsets.UTF_16BE);
        } else if (n >= 2 && (b[0] & 0xFF) == 0xFF && (b[1] & 0xFF) == 0xFE) {
            text = new String(b, 2, (n - 2) & ~1, StandardCharsets.UTF_16LE);
        } else {
            int off = n >= 3 && (b[0] & 0xFF) == 0xEF && (b[1] & 0xFF) == 0xBB && (b[2] & 0xFF) == 0xBF ? 3 : 0;
            // markup and element names of interest are ASCII in every ASCII-compatible encoding
            text = new String(b, off, n - off, StandardCharsets.ISO_8859_1);
        }
        int i = 0;
        int len = text.length();
        while (i < len) {
            char c = text.charAt(i);
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                i++;
            } else if (text.startsWith("<?", i)) {
                int end = text.indexOf("?>", i + 2);
                if (end < 0) {
                    return null;
                }
                i = end + 2;
            } else if (text.startsWith("<!--", i)) {
                int end = text.indexOf("-->", i + 4);
                if (end < 0) {
                    return null;
                }
                i = end + 3;
            } else if (c == '<') {
                int s = i + 1;
                int e = s;
                while (e < len && isNameChar(text.charAt(e))) {
                    e++;
                }
                return e > s && e < len ? text.substring(s, e) : null;
            } else {
                return null;
            }
        }
        return null;
    }

    private static boolean isNameChar(char c) {
        return Character.isLetterOrDigit(c) || c == ':' || c == '_' || c == '-' || c == '.';
    }

    private static String localName(String qname) {
        int colon = qname.indexOf(':');
        return colon < 0 ? qname : qname.substring(colon + 1);
    }

    /**
     * @param file a file
     * @param format its format by content ({@link #detect})
     * @return a warning when the file's extension ({@code .gpx}, {@code .tcx}, {@code .fit}) names
     *     another format ({@code .gpx} holding FIT, {@code .fit} holding XML, {@code .gpx} holding
     *     TCX…), {@code null} when the name agrees or says nothing
     */
    public static String extensionWarning(Path file, Format format) {
        String name =
                file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        for (Format named : Format.values()) {
            if (named == format || !name.endsWith("." + named.extension())) {
                continue;
            }
            String what;
            if (named == Format.FIT) {
                what = "not FIT (no .FIT header signature)";
            } else if (format == Format.FIT) {
                what = "FIT";
            } else if (format == Format.TCX) {
                what = "TCX (XML root <TrainingCenterDatabase>)";
            } else {
                what = "GPX (XML root not <TrainingCenterDatabase>)";
            }
            return "named ." + named.extension() + " but its content is " + what + ": read as " + format;
        }
        return null;
    }

    /**
     * Reads a GPX, TCX or FIT file; the format comes from the content, not the name (a misleading
     * extension is logged as a warning).
     *
     * @param file the file
     * @return the document
     * @throws IOException when the file cannot be read or is malformed (the message names the file and
     *     the place)
     */
    public static GPX read(Path file) throws IOException {
        return read(file, new GPXFileReader());
    }

    /**
     * Reads a GPX or TCX (strict) or FIT file within limits.
     *
     * @param file the file
     * @param limits the bounds of the document, GPX, TCX or FIT ({@link ReadLimits})
     * @return the document
     * @throws LimitExceededException when the document passes one of the limits (the message names
     *     the file, the limit and where)
     * @throws IOException when the file cannot be read or is malformed
     */
    public static GPX read(Path file, ReadLimits limits) throws IOException {
        return read(file, new GPXFileReader().withReadLimits(limits));
    }

    /**
     * Reads a GPX (with the given reader), TCX ({@linkplain TcxFileReader#like like} the given reader)
     * or FIT file (with the reader's {@linkplain GPXFileReader#getReadLimits() limits}).
     *
     * @param file the file
     * @param gpxReader the reader used when the file is GPX (strict or lenient)
     * @return the document
     * @throws EmptyTrackFileException when the file has no byte
     * @throws LimitExceededException when the document passes one of the reader's limits
     * @throws IOException when the file cannot be read or is malformed
     */
    public static GPX read(Path file, GPXFileReader gpxReader) throws IOException {
        TrackReadResult r = readDetailed(file, gpxReader);
        if (r.extensionWarning() != null) {
            LOG.warn("{}: {}", file, r.extensionWarning());
        }
        return r.gpx();
    }

    /**
     * Reads a GPX, TCX or FIT file chosen by content, with what the reader reported.
     *
     * @param file the file
     * @param gpxReader the reader used when the file is GPX; a TCX file is read {@linkplain
     *     TcxFileReader#like like it} (same mode and limits), a FIT file with its limits
     * @return the document, its format and the warnings (a wrong extension first)
     * @throws EmptyTrackFileException when the file has no byte
     * @throws LimitExceededException when the document passes one of the reader's limits
     * @throws IOException when the file cannot be read or is malformed
     */
    public static TrackReadResult readDetailed(Path file, GPXFileReader gpxReader) throws IOException {
        if (!Files.isRegularFile(file)) {
            throw new NoSuchFileException(file.toString(), null, "not a readable file");
        }
        Format format = detect(file);
        String warning = extensionWarning(file, format);
        return switch (format) {
            case FIT ->
                TrackReadResult.of(
                        warning,
                        new FitFileReader()
                                .withReadLimits(gpxReader.getReadLimits())
                                .readDetailed(file));
            case TCX ->
                TrackReadResult.of(
                        Format.TCX, warning, TcxFileReader.like(gpxReader).readDetailed(file));
            case GPX -> TrackReadResult.of(Format.GPX, warning, gpxReader.readDetailed(file));
        };
    }

    /**
     * Reads a GPX or TCX document held in memory, chosen by its XML root ({@link #detect(byte[],
     * int)}); a FIT one too.
     *
     * @param bytes the document
     * @param sourceName the name used in messages, may be {@code null}
     * @param gpxReader the reader used when the document is GPX (TCX is read like it, FIT with its
     *     limits)
     * @return the document and what the reader reported (no extension warning: there is no name)
     * @throws EmptyTrackFileException when there is no byte
     * @throws LimitExceededException when the document passes one of the reader's limits
     * @throws IOException when the document is malformed
     */
    public static TrackReadResult readDetailed(byte[] bytes, String sourceName, GPXFileReader gpxReader)
            throws IOException {
        if (bytes.length == 0) {
            throw new EmptyTrackFileException(sourceName);
        }
        Format format = detect(bytes, bytes.length);
        InputStream in = new ByteArrayInputStream(bytes);
        return switch (format) {
            case FIT ->
                TrackReadResult.of(
                        null,
                        new FitFileReader()
                                .withReadLimits(gpxReader.getReadLimits())
                                .readDetailed(in, sourceName));
            case TCX ->
                TrackReadResult.of(
                        Format.TCX, null, TcxFileReader.like(gpxReader).readDetailed(in, sourceName));
            case GPX -> TrackReadResult.of(Format.GPX, null, gpxReader.readDetailed(in, sourceName));
        };
    }

    /**
     * @param file a file
     * @return whether its header carries the FIT signature
     * @throws EmptyTrackFileException when the file has no byte
     * @throws IOException when it cannot be read
     */
    public static boolean isFit(Path file) throws IOException {
        return detect(file) == Format.FIT;
    }

    /**
     * @param file a file name
     * @return whether its extension is {@code .gpx}, {@code .tcx} or {@code .fit} (case-insensitive)
     */
    public static boolean isTrackFileName(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".gpx") || name.endsWith(".tcx") || name.endsWith(".fit");
    }

    /**
     * Expands inputs: files are kept as given, folders are walked recursively for {@code .gpx},
     * {@code .tcx} and {@code .fit} files (sorted by path).
     *
     * @param inputs files and folders
     * @return the files, in order
     * @throws IOException when a folder cannot be listed
     */
    public static List<Path> expand(List<Path> inputs) throws IOException {
        List<Path> files = new ArrayList<>();
        for (Path input : inputs) {
            if (Files.isDirectory(input)) {
                try (Stream<Path> s = Files.walk(input)) {
                    s.filter(Files::isRegularFile)
                            .filter(TrackFiles::isTrackFileName)
                            .sorted()
                            .forEach(files::add);
                }
            } else {
                files.add(input);
            }
        }
        return files;
    }

    /**
     * @param file a file name
     * @return the name without its extension
     */
    public static String baseName(Path file) {
        String name = file.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }
}
