package io.github.glandais.gpx.batch;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import java.util.stream.Stream;

/**
 * One file of a batch and the name its outputs get, relative to the output folder.
 *
 * @param file the input file
 * @param outputBase the outputs' path relative to the output folder, without extension, using
 *     {@code '/'} as separator (e.g. {@code "2024/ride"}); never absolute, never containing {@code
 *     ".."}
 */
public record BatchInput(Path file, String outputBase) {

    /** Validates the record. */
    public BatchInput {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(outputBase, "outputBase");
        if (outputBase.isEmpty() || outputBase.startsWith("/") || outputBase.endsWith("/")) {
            throw new IllegalArgumentException("outputBase must be a relative file path, got '" + outputBase + "'");
        }
        for (String part : outputBase.split("/", -1)) {
            if (part.isEmpty() || part.equals(".") || part.equals("..") || part.contains("\\")) {
                throw new IllegalArgumentException(
                        "outputBase must not contain empty, '.', '..' or '\\' parts, got '" + outputBase + "'");
            }
        }
    }

    /**
     * @param file a file name
     * @return whether its extension is {@code .gpx}, {@code .tcx} or {@code .fit} (case-insensitive)
     */
    public static boolean isTrackFileName(Path file) {
        Path name = file.getFileName();
        if (name == null) {
            return false;
        }
        String s = name.toString().toLowerCase(Locale.ROOT);
        return s.endsWith(".gpx") || s.endsWith(".tcx") || s.endsWith(".fit");
    }

    /**
     * @param file a file
     * @return its name without the last extension ({@code "ride"} for {@code ride.gpx}; a leading dot
     *     is not an extension)
     */
    public static String baseName(Path file) {
        Path fileName = file.getFileName();
        String name = fileName == null ? file.toString() : fileName.toString();
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }

    /**
     * Expands files and folders into batch inputs. A file is taken as given (whatever its extension)
     * and its outputs go to the top of the output folder; a folder is walked recursively for {@code
     * .gpx} and {@code .fit} files (sorted by path), whose outputs keep their sub-folder relative to
     * it. Files under {@code exclude} (usually the output folder, when it lies inside an input folder)
     * are skipped; a folder that is {@code exclude} itself, or lies inside it, keeps all its files.
     *
     * <p>When two inputs would get the same output name ({@code ride.gpx} and {@code ride.fit} in one
     * folder, or two {@code ride.gpx} from different folders given as files), the later ones are
     * named {@code ride-fit}, then {@code ride-fit-2}, {@code ride-fit-3}, … (the comparison ignores
     * case, for case-insensitive file systems).
     *
     * @param inputs files and folders; a path that does not exist is kept as a file, so that the
     *     batch reports it as failed
     * @param exclude a folder whose files are never inputs, or {@code null}
     * @return the inputs, in order
     * @throws IOException when a folder cannot be listed
     */
    public static List<BatchInput> expand(List<Path> inputs, Path exclude) throws IOException {
        Path excluded = exclude == null ? null : exclude.toAbsolutePath().normalize();
        List<BatchInput> result = new ArrayList<>();
        Set<String> taken = new HashSet<>();
        for (Path input : inputs) {
            Objects.requireNonNull(input, "input");
            if (Files.isDirectory(input)) {
                // a folder inside the output folder (or the output folder itself) keeps all its files
                Path skip =
                        excluded != null && !input.toAbsolutePath().normalize().startsWith(excluded) ? excluded : null;
                List<Path> files;
                try (Stream<Path> s = Files.walk(input)) {
                    files = s.filter(Files::isRegularFile)
                            .filter(BatchInput::isTrackFileName)
                            .filter(p -> skip == null
                                    || !p.toAbsolutePath().normalize().startsWith(skip))
                            .sorted()
                            .toList();
                }
                for (Path f : files) {
                    Path rel = input.relativize(f);
                    Path parent = rel.getParent();
                    String dir = parent == null ? "" : toSlashes(parent) + "/";
                    result.add(new BatchInput(f, unique(dir, f, taken)));
                }
            } else {
                result.add(new BatchInput(input, unique("", input, taken)));
            }
        }
        return result;
    }

    private static String toSlashes(Path relative) {
        StringBuilder sb = new StringBuilder();
        for (Path part : relative) {
            if (sb.length() > 0) {
                sb.append('/');
            }
            sb.append(part.toString());
        }
        return sb.toString();
    }

    private static String unique(String dir, Path file, Set<String> taken) {
        String base = baseName(file);
        if (base.isEmpty() || base.equals(".") || base.equals("..")) {
            base = "output";
        }
        String candidate = dir + base;
        if (taken.add(candidate.toLowerCase(Locale.ROOT))) {
            return candidate;
        }
        Path fileName = file.getFileName();
        String name = fileName == null ? "" : fileName.toString();
        int dot = name.lastIndexOf('.');
        String ext = dot > 0 ? name.substring(dot + 1) : "";
        String withExt = ext.isEmpty() ? candidate : candidate + "-" + ext;
        if (taken.add(withExt.toLowerCase(Locale.ROOT))) {
            return withExt;
        }
        for (int i = 2; ; i++) {
            String numbered = withExt + "-" + i;
            if (taken.add(numbered.toLowerCase(Locale.ROOT))) {
                return numbered;
            }
        }
    }
}
