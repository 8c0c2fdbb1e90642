package io.github.glandais.gpx.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.LimitExceededException;
import io.github.glandais.gpx.data.Limits;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.SmoothService;
import io.github.glandais.gpx.filter.GPXFilter;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.filter.GPXPerSecond;
import io.github.glandais.gpx.io.TrackFiles;
import io.github.glandais.gpx.io.fit.FitFileReader;
import io.github.glandais.gpx.io.fit.FitFormatException;
import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.io.read.GPXParseException;
import io.github.glandais.gpx.io.read.TcxFileReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Test;

/**
 * Fuzzing as a test (see docs/fuzzing.md): the GPX, TCX and FIT readers, strict and lenient, and reader
 * then analytics (resampling every 10 m, smoothing, climbs, Douglas-Peucker, one point per second),
 * on mutated corpus files. Allowed outcomes: the readers' {@link GPXParseException} and {@link
 * FitFormatException}, and the documented {@link LimitExceededException}; nothing else, no
 * execution over 10 s, nothing printed.
 */
class ReadersFuzzTest {

    /** The analyses run with smaller limits than the defaults so that one execution stays short. */
    static final Limits FUZZ_LIMITS = new Limits(50_000, 2 * 86_400.0);

    private static final GPXPerDistance PER_DISTANCE = new GPXPerDistance(FUZZ_LIMITS);
    private static final GPXPerSecond PER_SECOND = new GPXPerSecond(FUZZ_LIMITS);
    private static final SmoothService SMOOTH = new SmoothService();
    private static final ClimbDetector CLIMBS = new ClimbDetector();

    private static final int SEED_BYTES = 16 * 1024;
    private static final List<FuzzHarness.Report> REPORTS = new ArrayList<>();

    /**
     * The readers' own exceptions, the documented size limits of the analyses, and the climb
     * detector's documented refusal of non-terrain elevations.
     */
    static final Predicate<Throwable> ALLOWED = t -> t instanceof GPXParseException
            || t instanceof FitFormatException
            || t instanceof LimitExceededException
            || (t instanceof IllegalArgumentException
                    && t.getMessage() != null
                    && t.getMessage().contains("m is not a terrain elevation"));

    /** Reader then the analyses, on a copy of every path. */
    static void analyse(GPX gpx) {
        for (GPXPath p : gpx.getPaths()) {
            GPXPath c = p.copy();
            PER_DISTANCE.computeOnePointPerDistance(c, 10.0);
            SMOOTH.smoothEle(c);
            CLIMBS.getClimbs(c);
            SMOOTH.getTotalElevation(c);
            GPXFilter.filterPointsDouglasPeucker(c, 3.0);
            if (p.count(PropertyKeys.time) > 0) {
                PER_SECOND.computeOnePointPerSecond(p.copy());
            }
        }
    }

    private static void fuzz(FuzzHarness.Target target, List<byte[]> seeds) {
        FuzzHarness.Report report = FuzzHarness.run(
                target, seeds, FuzzHarness.executions(target.name()), FuzzHarness.budget(), FuzzHarness.seed());
        synchronized (REPORTS) {
            REPORTS.add(report);
        }
        List<String> problems = FuzzHarness.problems(List.of(report));
        assertEquals(List.of(), problems, report.toString());
        assertTrue(report.executions() > 0, report.toString());
    }

    @AfterAll
    static void writeReport() throws IOException {
        FuzzHarness.writeReport(REPORTS);
    }

    /**
     * One mutated GPX file through the strict reader, the lenient reader, then the analyses of what
     * the lenient reader kept.
     */
    static void gpxPipeline(byte[] b) throws IOException {
        try {
            new GPXFileReader().readDetailed(new ByteArrayInputStream(b), "f.gpx");
        } catch (GPXParseException allowed) {
            // the strict reader refuses it: the lenient one may still read it
        }
        analyse(GPXFileReader.lenient().read(new ByteArrayInputStream(b), "f.gpx"));
    }

    /**
     * One mutated TCX file: the format chosen by content as every command chooses it ({@link
     * TrackFiles#readDetailed(byte[], String, GPXFileReader)}, which may read it as GPX or FIT once
     * mutated), the strict TCX reader, the lenient one, then the analyses of what it kept.
     */
    static void tcxPipeline(byte[] b) throws IOException {
        if (b.length > 0) {
            try {
                TrackFiles.readDetailed(b, "f.tcx", GPXFileReader.lenient());
            } catch (GPXParseException | FitFormatException allowed) {
                // what the content says it is may be unreadable: the TCX readers below still run
            }
        }
        try {
            new TcxFileReader().readDetailed(new ByteArrayInputStream(b), "f.tcx");
        } catch (GPXParseException allowed) {
            // the strict reader refuses it: the lenient one may still read it
        }
        analyse(TcxFileReader.lenient().read(new ByteArrayInputStream(b), "f.tcx"));
    }

    /** One mutated FIT file through the strict reader, the lenient reader, then the analyses. */
    static void fitPipeline(byte[] b) throws IOException {
        try {
            new FitFileReader().readDetailed(new ByteArrayInputStream(b), "f.fit");
        } catch (FitFormatException allowed) {
            // the strict reader refuses it: the lenient one may still read it
        }
        analyse(FitFileReader.lenient().read(new ByteArrayInputStream(b), "f.fit"));
    }

    @Test
    void gpxReadersThenAnalytics() {
        fuzz(new FuzzHarness.Target("gpx", false, ReadersFuzzTest::gpxPipeline, ALLOWED), FuzzCorpus.gpx(SEED_BYTES));
    }

    @Test
    void tcxReadersThenAnalytics() {
        fuzz(new FuzzHarness.Target("tcx", false, ReadersFuzzTest::tcxPipeline, ALLOWED), FuzzCorpus.tcx(SEED_BYTES));
    }

    @Test
    void fitReadersThenAnalytics() {
        fuzz(new FuzzHarness.Target("fit", true, ReadersFuzzTest::fitPipeline, ALLOWED), FuzzCorpus.fit(SEED_BYTES));
    }

    @Test
    void theBudgetIsSmallByDefault() {
        // the normal build keeps the fuzz run to about a minute in all
        assertTrue(FuzzHarness.DEFAULT_SECONDS <= 30);
        assertTrue(Duration.ofSeconds(1).compareTo(Duration.ofMillis(FuzzHarness.SLOW_MS)) < 0);
    }
}
