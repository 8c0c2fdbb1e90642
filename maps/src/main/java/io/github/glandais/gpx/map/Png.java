package io.github.glandais.gpx.map;

import io.github.glandais.gpx.util.AtomicFiles;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;
import java.util.Iterator;
import javax.imageio.IIOException;
import javax.imageio.ImageIO;
import javax.imageio.ImageWriter;
import javax.imageio.stream.MemoryCacheImageOutputStream;

/**
 * PNG output of the producers' images: ImageIO's PNG writer on an in-memory cache of the target stream
 * (never ImageIO's disk cache, whose global switch {@code ImageIO.setUseCache} is left alone), so a
 * failing disk gives one {@link IOException} with the system's message ("No space left on device").
 */
public final class Png {

    private Png() {}

    /**
     * Writes an image as PNG, atomically: a temporary file beside the target, then a move, so a
     * reader never sees half a picture.
     *
     * @param image the picture
     * @param file the target file; its folder must exist
     * @throws IOException when it cannot be written
     */
    public static void write(BufferedImage image, Path file) throws IOException {
        AtomicFiles.write(file, out -> write(image, out));
    }

    /**
     * @param image the picture
     * @param out where to write the PNG bytes (not closed)
     * @throws IOException when writing fails
     */
    public static void write(BufferedImage image, OutputStream out) throws IOException {
        Iterator<ImageWriter> writers = ImageIO.getImageWritersByFormatName("png");
        if (!writers.hasNext()) {
            throw new IOException("no PNG writer available in ImageIO");
        }
        ImageWriter writer = writers.next();
        // an in-memory cache on the target stream: ImageIO's default file cache (a temporary file and
        // its "StreamCloser" shutdown hook) is never used, and a write error reaches the caller as is
        try (MemoryCacheImageOutputStream stream = new MemoryCacheImageOutputStream(out)) {
            writer.setOutput(stream);
            writer.write(image);
            stream.flush();
        } catch (IIOException e) {
            Throwable cause = e.getCause();
            while (cause instanceof IIOException && cause.getCause() != null) {
                cause = cause.getCause();
            }
            if (cause instanceof IOException && cause != e) {
                throw (IOException) cause;
            }
            throw e;
        } finally {
            writer.dispose();
        }
        out.flush();
    }

    /**
     * @param image the picture
     * @return its PNG bytes
     */
    public static byte[] bytes(BufferedImage image) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            write(image, out);
        } catch (IOException e) {
            throw new IllegalStateException("writing a PNG in memory failed", e);
        }
        return out.toByteArray();
    }
}
