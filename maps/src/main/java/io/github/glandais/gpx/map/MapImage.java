package io.github.glandais.gpx.map;

import io.github.glandais.gpx.map.mercator.MapFrame;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;

/**
 * A rendered map: the image, the frame it shows (to place more things on it) and the tiles that
 * could not be drawn.
 *
 * @param image the picture
 * @param frame its window on the Web-Mercator world
 * @param failedTiles the tiles drawn as neutral background because they failed, in no particular
 *     order; empty when the map is complete
 */
public record MapImage(BufferedImage image, MapFrame frame, List<FailedTile> failedTiles) {

    /** Validates and copies. */
    public MapImage {
        Objects.requireNonNull(image, "image");
        Objects.requireNonNull(frame, "frame");
        failedTiles = List.copyOf(failedTiles);
    }

    /** @return whether every tile was drawn */
    public boolean isComplete() {
        return failedTiles.isEmpty();
    }

    /**
     * Writes the image as PNG, atomically ({@link Png#write(BufferedImage, Path)}).
     *
     * @param file the target file; its folder must exist
     * @throws IOException when it cannot be written
     */
    public void writePng(Path file) throws IOException {
        Png.write(image, file);
    }

    /** @return the PNG bytes of the image */
    public byte[] toPng() {
        return Png.bytes(image);
    }
}
