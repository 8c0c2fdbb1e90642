package io.github.glandais.gpx.bench;

import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Decoding one 512 × 512 lossless WebP Terrarium tile (target ≤ 20 ms). {@code imageIoRead}: the
 * TwelveMonkeys {@code imageio-webp} decoder alone, to a {@code BufferedImage}; {@code tileSource}:
 * the library's whole load of a tile not in memory — a fresh {@link MapterhornTileSource} reading the
 * file from its disk cache, decoding it and converting the pixels to elevations.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class WebpDecodeBenchmark {

    byte[] webp;
    Path root;
    int x;
    int y;

    @Setup
    public void setup() throws IOException {
        root = BenchTiles.sharedRoot();
        x = BenchTiles.tileX(5.0);
        y = BenchTiles.tileY(44.0);
        Path file = root.resolve("mapterhorn/" + BenchTiles.ZOOM + "/" + x + "/" + y + ".webp");
        BenchTiles.fill(root, 44.0, 44.0, 5.0, 5.0);
        webp = Files.readAllBytes(file);
        System.out.printf(java.util.Locale.ROOT, "%ntile %d/%d: %d bytes of lossless WebP%n", x, y, webp.length);
    }

    @Benchmark
    public BufferedImage imageIoRead() throws IOException {
        return ImageIO.read(new ByteArrayInputStream(webp));
    }

    @Benchmark
    public float[] tileSource() {
        return new MapterhornTileSource(BenchTiles.offline(root)).getTile(BenchTiles.ZOOM, x, y);
    }
}
