package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.PositionlessRecords;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;
import java.util.stream.Stream;

/**
 * Finds the rides usable for training or evaluating a heart-rate model in files and folders: every
 * {@code .gpx} and {@code .fit} file (folders recursively, in name order), every track of it that has
 * times, a heart rate (≥ 30 bpm somewhere) and power. FIT records without a position keep the last
 * position ({@link PositionlessRecords#HOLD_LAST_POSITION}), so their heart rate and power are kept.
 *
 * <p>Stateless and thread-safe.
 */
public final class RideFiles {

    /** A stateless loader. */
    public RideFiles() {}

    /**
     * The rides found, and what was left out.
     *
     * @param rides the usable rides, in file order
     * @param skipped one line per file or track left out, with the reason
     */
    public record Found(List<HRModelTrainer.Ride> rides, List<String> skipped) {
        /** Copies the lists. */
        public Found {
            rides = List.copyOf(rides);
            skipped = List.copyOf(skipped);
        }
    }

    /**
     * @param inputs files and folders
     * @param progress receives one line per file read (may be a no-op)
     * @return the usable rides and the skipped ones
     * @throws NoSuchFileException if an input does not exist
     * @throws IOException if a file cannot be read or parsed (the message names it)
     */
    public Found find(List<Path> inputs, Consumer<String> progress) throws IOException {
        List<HRModelTrainer.Ride> rides = new ArrayList<>();
        List<String> skipped = new ArrayList<>();
        for (Path file : expand(inputs)) {
            progress.accept("reading " + file);
            GPX gpx = read(file);
            String name = file.getFileName().toString();
            if (gpx.getPaths().isEmpty()) {
                skipped.add(name + ": no track");
            }
            for (GPXPath path : gpx.getPaths()) {
                String track = path.getName();
                HRModelTrainer.Ride ride = new HRModelTrainer.Ride(name, track, path);
                String why = unusable(path);
                if (why == null) {
                    rides.add(ride);
                } else {
                    skipped.add(ride.label() + ": " + why);
                }
            }
        }
        return new Found(rides, skipped);
    }

    /**
     * @param inputs files and folders
     * @return the {@code .gpx}, {@code .tcx} and {@code .fit} files: the files given, then each folder's files
     *     recursively in path order
     * @throws NoSuchFileException if an input does not exist
     * @throws IOException if a folder cannot be listed
     */
    public static List<Path> expand(List<Path> inputs) throws IOException {
        List<Path> files = new ArrayList<>();
        for (Path in : inputs) {
            if (Files.isDirectory(in)) {
                try (Stream<Path> s = Files.walk(in)) {
                    s.filter(Files::isRegularFile)
                            .filter(RideFiles::isTrackFile)
                            .sorted()
                            .forEach(files::add);
                }
            } else if (Files.exists(in)) {
                files.add(in);
            } else {
                throw new NoSuchFileException(in.toString(), null, "no such file or folder");
            }
        }
        return files;
    }

    /**
     * Reads a GPX, TCX or FIT file, recognised by content ({@link TrackFiles#detect}), not by name.
     *
     * @param file the file
     * @return its tracks
     * @throws IOException if it cannot be read or parsed
     */
    public static GPX read(Path file) throws IOException {
        if (TrackFiles.isFit(file)) {
            return new FitFileReader()
                    .withPositionlessRecords(PositionlessRecords.HOLD_LAST_POSITION)
                    .read(file);
        }
        return TrackFiles.read(file); // GPX or TCX, by the XML root
    }

    /**
     * @param path a track
     * @return why it cannot be used to train or evaluate a heart-rate model, or {@code null} if it can
     */
    public static String unusable(GPXPath path) {
        if (path.count(PropertyKeys.time) == 0) {
            return "no time";
        }
        if (Samples.countValidHr(path) == 0) {
            return "no heart rate";
        }
        if (path.count(PropertyKeys.power) == 0) {
            return "no power";
        }
        Samples.requireTimed(path, "track");
        if (Samples.sampleTimesS(path).length == 0) {
            return "no time with both heart rate and power";
        }
        return null;
    }

    private static boolean isTrackFile(Path p) {
        String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
        return n.endsWith(".gpx") || n.endsWith(".tcx") || n.endsWith(".fit");
    }
}
