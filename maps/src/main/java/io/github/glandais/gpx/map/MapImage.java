package io.github.glandais.gpx.map;

import io.github.glandais.gpx.map.mercator.MapFrame;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.Objects;
import javax.imageio.ImageIO;

/**
 * A rendered map: the image, the frame it shows (to place more things on it) and the tiles that
 * could not be drawn.
 *
 * @param image the picture
 * @param frame its window on the Web-Mercator world; {@code null} for pictures that are not maps
 *     (the elevation profile)
 * @param failedTiles the tiles drawn as neutral background because they failed, in no particular
 *     order; empty when the map is complete
 */
public record MapImage(BufferedImage image, MapFrame frame, List<FailedTile> failedTiles) {

    /** Validates and copies. */
    public MapImage {
        Objects.requireNonNull(image, "image");
        failedTiles = List.copyOf(failedTiles);
    }

    /** @return whether every tile was drawn */
    public boolean isComplete() {
        return failedTiles.isEmpty();
    }

    /**
     * Writes the image as PNG, atomically (a temporary file beside it, then a move).
     *
     * @param file the target file; its folder must exist
     * @throws IOException when it cannot be written
     */
    public void writePng(Path file) throws IOException {
        Path abs = file.toAbsolutePath();
        Path tmp = Files.createTempFile(abs.getParent(), abs.getFileName().toString(), ".tmp");
        try {
            try (OutputStream out = Files.newOutputStream(tmp)) {
                writePng(out);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(tmp);
        }
    }

    /**
     * @param out where to write the PNG bytes (not closed)
     * @throws IOException when writing fails
     */
    public void writePng(OutputStream out) throws IOException {
        if (!ImageIO.write(image, "png", out)) {
            throw new IOException("no PNG writer available in ImageIO");
        }
    }

    /**
     * @return the PNG bytes
     */
    public byte[] toPng() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            writePng(out);
        } catch (IOException e) {
            throw new IllegalStateException("writing a PNG in memory failed", e);
        }
        return out.toByteArray();
    }
}
