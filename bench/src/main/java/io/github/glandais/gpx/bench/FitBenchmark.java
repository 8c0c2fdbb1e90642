package io.github.glandais.gpx.bench;

import com.garmin.fit.Decode;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitFileType;
import io.github.glandais.gpx.io.fit.FitFileWriter;
import io.github.glandais.gpx.io.fit.FitReadResult;
import io.github.glandais.gpx.io.fit.FitWriteOptions;
import io.github.glandais.gpx.io.fit.PositionlessRecords;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.concurrent.TimeUnit;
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
 * FIT on the BWR ride (the recorded 1.5 MB, 32 k-record file of the corpus), from and to memory.
 * {@code readOurs}: {@link FitFileReader} into a {@code GPX}; {@code decodeGarminSdk}: the Garmin SDK
 * decoder alone with a listener that only counts messages — the floor of any reader built on the SDK,
 * ours included ({@code Decode} as it comes, component expansion on: what an SDK user gets). {@code
 * decodeGarminSdkNoExpansion}: the same with the SDK's {@code enableSkipExpandComponents(true)}, the
 * decoder our reader runs (it turns the expansion on only for the messages that need it): the floor
 * of our reader. {@code writeActivity}/{@code writeCourse}: {@link FitFileWriter} of the path read.
 * {@code fitToFitEdit}: FIT → FIT as the CLI does it now (read keeping the {@link
 * io.github.glandais.gpx.io.fit.FitDocument}, encode its messages back with the SDK);
 * {@code fitToFitRebuild}: the former way (read with the held positions, rebuild an activity from the
 * path with the source's {@link FitWriteOptions#withSource timer events and devices}). {@code
 * readKeepingDocument}: the reader when it keeps the document. The {@code bytes} counter gives
 * bytes/s of FIT read or written.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 3, time = 2)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
public class FitBenchmark {

    byte[] fit;
    GPXPath path;
    private final FitFileReader reader = new FitFileReader();
    private final FitFileWriter writer = new FitFileWriter();
    private final FitFileReader documentReader = new FitFileReader().keepingDocument();
    private final FitFileReader heldReader =
            new FitFileReader().withPositionlessRecords(PositionlessRecords.HOLD_LAST_POSITION);

    @Setup
    public void setup() throws IOException {
        fit = BenchData.bytes(BenchData.bwrFit());
        path = reader.read(new ByteArrayInputStream(fit), "bwr.fit").getPaths().get(0);
        System.out.printf(
                java.util.Locale.ROOT,
                "%nBWR FIT: %d bytes, %d points; written activity %d bytes%n",
                fit.length,
                path.size(),
                writer.toBytes(path, FitFileType.ACTIVITY).length);
    }

    @Benchmark
    public Object readOurs(Counters.Bytes b) throws IOException {
        b.bytes += fit.length;
        return reader.read(new ByteArrayInputStream(fit), "bwr.fit");
    }

    @Benchmark
    public Object readKeepingDocument(Counters.Bytes b) throws IOException {
        b.bytes += fit.length;
        return documentReader.readDetailed(new ByteArrayInputStream(fit), "bwr.fit");
    }

    @Benchmark
    public byte[] fitToFitEdit(Counters.Bytes b) throws IOException {
        b.bytes += fit.length;
        FitReadResult r = documentReader.readDetailed(new ByteArrayInputStream(fit), "bwr.fit");
        return r.document().orElseThrow().toBytes();
    }

    @Benchmark
    public byte[] fitToFitRebuild(Counters.Bytes b) throws IOException {
        b.bytes += fit.length;
        FitReadResult r = heldReader.readDetailed(new ByteArrayInputStream(fit), "bwr.fit");
        return writer.toBytes(
                r.gpx().getPaths().get(0),
                FitFileType.ACTIVITY,
                FitWriteOptions.defaults().withSource(r.source(0).orElseThrow()));
    }

    @Benchmark
    public int decodeGarminSdk(Counters.Bytes b) {
        b.bytes += fit.length;
        int[] count = new int[1];
        new Decode().read(new ByteArrayInputStream(fit), m -> count[0]++);
        return count[0];
    }

    @Benchmark
    public int decodeGarminSdkNoExpansion(Counters.Bytes b) {
        b.bytes += fit.length;
        int[] count = new int[1];
        Decode decode = new Decode();
        decode.enableSkipExpandComponents(true);
        decode.read(new ByteArrayInputStream(fit), m -> count[0]++);
        return count[0];
    }

    @Benchmark
    public byte[] writeActivity(Counters.Bytes b) {
        byte[] out = writer.toBytes(path, FitFileType.ACTIVITY);
        b.bytes += out.length;
        return out;
    }

    @Benchmark
    public byte[] writeCourse(Counters.Bytes b) {
        byte[] out = writer.toBytes(path, FitFileType.COURSE);
        b.bytes += out.length;
        return out;
    }
}
