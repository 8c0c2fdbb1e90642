package io.github.glandais.gpx.cli;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;

/** Generated inputs of the map command tests: a small climb as GPX, and tiles as PNG. */
final class MapCommandsFixtures {

    private MapCommandsFixtures() {}

    /** A 41-point climb near the Mont Ventoux, 300 m to 1900 m, with a waypoint. */
    static Path climbGpx(Path dir) throws IOException {
        StringBuilder sb = new StringBuilder();
        sb.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
                .append("<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n")
                .append("<wpt lat=\"44.125\" lon=\"5.18\"><name>Bédoin</name></wpt>\n")
                .append("<trk><name>climb</name><trkseg>\n");
        for (int i = 0; i <= 40; i++) {
            sb.append(String.format(
                    Locale.ROOT,
                    "<trkpt lat=\"%.6f\" lon=\"%.6f\"><ele>%.1f</ele></trkpt>%n",
                    44.12 + 0.05 * i / 40,
                    5.18 + 0.10 * i / 40,
                    300 + 1600.0 * i / 40));
        }
        sb.append("</trkseg></trk>\n</gpx>\n");
        Path f = dir.resolve("climb.gpx");
        Files.writeString(f, sb.toString(), StandardCharsets.UTF_8);
        return f;
    }

    /** A GPX with a track but no point. */
    static Path emptyGpx(Path dir) throws IOException {
        Path f = dir.resolve("empty.gpx");
        Files.writeString(
                f,
                "<?xml version=\"1.0\"?><gpx version=\"1.1\" creator=\"t\""
                        + " xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg/></trk></gpx>",
                StandardCharsets.UTF_8);
        return f;
    }

    /** @return a 256 px PNG map tile of one colour */
    static byte[] tile(int rgb) {
        BufferedImage img = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 256; y++) {
            for (int x = 0; x < 256; x++) {
                img.setRGB(x, y, rgb);
            }
        }
        return png(img);
    }

    /** @return a 512 px Terrarium PNG tile, elevation {@code base + 0.5 m per pixel eastwards} */
    static byte[] terrarium(double baseM) {
        BufferedImage img = new BufferedImage(512, 512, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 512; y++) {
            for (int x = 0; x < 512; x++) {
                double v = baseM + 0.5 * x + 32768;
                int whole = (int) Math.floor(v);
                img.setRGB(x, y, ((whole >> 8) << 16) | ((whole & 0xFF) << 8) | (int) ((v - whole) * 256));
            }
        }
        return png(img);
    }

    static byte[] png(BufferedImage img) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(img, "png", out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }
}
