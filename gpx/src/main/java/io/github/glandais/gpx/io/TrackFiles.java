package io.github.glandais.gpx.io;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.ReadLimits;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.read.GPXFileReader;
import java.io.IOException;
import java.io.InputStream;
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
 * Reads a track file whatever its format (GPX or FIT, recognised by content, not by name) and lists
 * the track files of folders.
 *
 * <p>Content decides: {@link #detect} reads at most {@value #SNIFF_BYTES} bytes. A FIT file carries
 * {@code .FIT} at bytes 8–11 of its header; anything else is read as XML (the GPX reader names the
 * root element when it is not {@code <gpx>}). A 0-byte file is an {@link EmptyTrackFileException}
 * ("empty file") whatever its name. A name whose extension says the other format ({@code ride.gpx}
 * holding FIT bytes) is only a warning ({@link #extensionWarning}), logged by {@link #read}.
 */
public final class TrackFiles {

    private static final Logger LOG = LoggerFactory.getLogger(TrackFiles.class);

    /** How many bytes {@link #detect} reads at most to decide the format. */
    public static final int SNIFF_BYTES = 12;

    /** A track file format recognised by content. */
    public enum Format {
        /** GPX 1.0/1.1 (any XML that is not FIT; the GPX reader checks the root). */
        GPX,
        /** Garmin FIT ({@code .FIT} signature at bytes 8–11). */
        FIT
    }

    private TrackFiles() {}

    /**
     * Decides a file's format from its first {@value #SNIFF_BYTES} bytes (never more), not its name.
     *
     * @param file the file
     * @return {@link Format#FIT} when the header carries the FIT signature, {@link Format#GPX}
     *     otherwise
     * @throws EmptyTrackFileException when the file has no byte
     * @throws IOException when it cannot be read
     */
    public static Format detect(Path file) throws IOException {
        byte[] header = new byte[SNIFF_BYTES];
        int n;
        try (InputStream in = Files.newInputStream(file)) {
            n = in.readNBytes(header, 0, header.length);
        }
        if (n == 0) {
            throw new EmptyTrackFileException(file.toString());
        }
        boolean fit = n == 12 && header[8] == '.' && header[9] == 'F' && header[10] == 'I' && header[11] == 'T';
        return fit ? Format.FIT : Format.GPX;
    }

    /**
     * @param file a file
     * @param format its format by content ({@link #detect})
     * @return a warning when the file's extension names the other format ({@code .gpx} holding FIT,
     *     {@code .fit} holding XML), {@code null} when the name agrees or says nothing
     */
    public static String extensionWarning(Path file, Format format) {
        String name =
                file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (format == Format.FIT && name.endsWith(".gpx")) {
            return "named .gpx but its content is FIT: read as FIT";
        }
        if (format == Format.GPX && name.endsWith(".fit")) {
            return "named .fit but its content is not FIT (no .FIT header signature): read as GPX";
        }
        return null;
    }

    /**
     * Reads a GPX or FIT file; FIT is recognised by the {@code .FIT} signature of its header, not by
     * the name (a misleading extension is logged as a warning).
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
     * Reads a GPX (strict) or FIT file within limits.
     *
     * @param file the file
     * @param limits the bounds of the document, GPX or FIT ({@link ReadLimits})
     * @return the document
     * @throws LimitExceededException when the document passes one of the limits (the message names
     *     the file, the limit and where)
     * @throws IOException when the file cannot be read or is malformed
     */
    public static GPX read(Path file, ReadLimits limits) throws IOException {
        return read(file, new GPXFileReader().withReadLimits(limits));
    }

    /**
     * Reads a GPX (with the given reader) or FIT file; a FIT file is read with the GPX reader's
     * {@linkplain GPXFileReader#getReadLimits() limits}.
     *
     * @param file the file
     * @param gpxReader the reader used when the file is GPX (strict or lenient)
     * @return the document
     * @throws EmptyTrackFileException when the file has no byte
     * @throws LimitExceededException when the document passes one of the reader's limits
     * @throws IOException when the file cannot be read or is malformed
     */
    public static GPX read(Path file, GPXFileReader gpxReader) throws IOException {
        if (!Files.isRegularFile(file)) {
            throw new NoSuchFileException(file.toString(), null, "not a readable file");
        }
        Format format = detect(file);
        String warning = extensionWarning(file, format);
        if (warning != null) {
            LOG.warn("{}: {}", file, warning);
        }
        if (format == Format.FIT) {
            return new FitFileReader().withReadLimits(gpxReader.getReadLimits()).read(file);
        }
        return gpxReader.read(file);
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
     * @return whether its extension is {@code .gpx} or {@code .fit} (case-insensitive)
     */
    public static boolean isTrackFileName(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".gpx") || name.endsWith(".fit");
    }

    /**
     * Expands inputs: files are kept as given, folders are walked recursively for {@code .gpx} and
     * {@code .fit} files (sorted by path).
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
