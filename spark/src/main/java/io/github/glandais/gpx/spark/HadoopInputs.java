package io.github.glandais.gpx.spark;

import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.Serializable;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FileStatus;
import org.apache.hadoop.fs.FileSystem;
import org.apache.hadoop.fs.LocalFileSystem;
import org.apache.hadoop.fs.LocatedFileStatus;
import org.apache.hadoop.fs.Path;
import org.apache.hadoop.fs.RemoteIterator;

/**
 * Files and folders on any Hadoop file system expanded into named inputs, by the rules of {@link
 * io.github.glandais.gpx.batch.BatchInput#expand} (which the command line uses): a file is taken as
 * given and its outputs go to the top of the output folder; a folder is listed recursively for
 * {@code .gpx} and {@code .fit} files (case-insensitive, sorted), whose outputs keep their
 * sub-folder; files under the output folder are skipped; when two inputs would get the same name the
 * later ones are named {@code <name>-<ext>}, then {@code <name>-<ext>-2}, … (ignoring case).
 */
public final class HadoopInputs {

    private HadoopInputs() {}

    /**
     * One input file and the name of its outputs.
     *
     * @param file the file, a fully qualified Hadoop path ({@code file:/…}, {@code s3a://…})
     * @param outputBase its outputs' path relative to the output folder, without extension, {@code
     *     '/'}-separated
     */
    public record Input(String file, String outputBase) implements Serializable {
        private static final long serialVersionUID = 1L;

        /** Validates the record. */
        public Input {
            Objects.requireNonNull(file, "file");
            Objects.requireNonNull(outputBase, "outputBase");
        }
    }

    /**
     * @param inputs files and folders (Hadoop paths or URIs; a path that does not exist is kept as a
     *     file, so that it is reported as failed)
     * @param output the output folder, whose files are never inputs; {@code null} for none
     * @param conf the Hadoop configuration
     * @return the inputs, in order
     * @throws IOException when a folder cannot be listed
     */
    public static List<Input> expand(List<String> inputs, String output, Configuration conf) throws IOException {
        String excluded = null;
        if (output != null) {
            Path out = new Path(output);
            excluded = fileSystem(out, conf).makeQualified(out).toString();
        }
        List<Input> result = new ArrayList<>();
        Set<String> taken = new HashSet<>();
        for (String input : inputs) {
            Path path = new Path(input);
            FileSystem fs = fileSystem(path, conf);
            Path qualified = fs.makeQualified(path);
            FileStatus status;
            try {
                status = fs.getFileStatus(qualified);
            } catch (FileNotFoundException e) {
                status = null;
            }
            if (status != null && status.isDirectory()) {
                String root = qualified.toString();
                List<String> files = new ArrayList<>();
                RemoteIterator<LocatedFileStatus> it = fs.listFiles(qualified, true);
                while (it.hasNext()) {
                    LocatedFileStatus f = it.next();
                    String name = f.getPath().getName();
                    String file = f.getPath().toString();
                    if (f.isFile() && isTrackFileName(name) && !under(file, excluded)) {
                        files.add(file);
                    }
                }
                files.sort(null);
                for (String file : files) {
                    String rel = file.substring(root.length()).replaceAll("^/+", "");
                    int slash = rel.lastIndexOf('/');
                    String dir = slash < 0 ? "" : rel.substring(0, slash + 1);
                    result.add(new Input(file, unique(dir, rel.substring(slash + 1), taken)));
                }
            } else {
                result.add(new Input(qualified.toString(), unique("", qualified.getName(), taken)));
            }
        }
        return result;
    }

    /**
     * @param path a path
     * @param conf the configuration
     * @return its file system; the raw local file system for local paths (no {@code .crc} files)
     * @throws IOException when the file system cannot be had
     */
    static FileSystem fileSystem(Path path, Configuration conf) throws IOException {
        FileSystem fs = path.getFileSystem(conf);
        if (fs instanceof LocalFileSystem local) {
            return local.getRawFileSystem();
        }
        return fs;
    }

    private static boolean under(String file, String folder) {
        return folder != null && (file.equals(folder) || file.startsWith(folder.endsWith("/") ? folder : folder + "/"));
    }

    /**
     * @param name a file name
     * @return whether it ends with {@code .gpx}, {@code .tcx} or {@code .fit}, ignoring case
     */
    static boolean isTrackFileName(String name) {
        String s = name.toLowerCase(Locale.ROOT);
        return s.endsWith(".gpx") || s.endsWith(".tcx") || s.endsWith(".fit");
    }

    /**
     * @param name a file name
     * @return the name without its last extension (a leading dot is not one)
     */
    static String baseName(String name) {
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }

    private static String unique(String dir, String fileName, Set<String> taken) {
        String base = baseName(fileName);
        if (base.isEmpty() || base.equals(".") || base.equals("..")) {
            base = "output";
        }
        String candidate = dir + base;
        if (taken.add(candidate.toLowerCase(Locale.ROOT))) {
            return candidate;
        }
        int dot = fileName.lastIndexOf('.');
        String ext = dot > 0 ? fileName.substring(dot + 1) : "";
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
