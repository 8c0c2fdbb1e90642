package io.github.glandais.gpx.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.io.read.GPXFileReader;
import io.github.glandais.gpx.testsupport.TestData;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.junit.jupiter.api.Test;

/**
 * Our travel distance against gpxpy's {@code length_2d()} (which also sums inside segments) on
 * every corpus GPX that gpxpy reads. The reference numbers were computed by {@code
 * bench/gpxpy/length2d.py} with gpxpy 1.6.2 and committed beside this test; gpxpy measures on the
 * same sphere (6 378 137 m) but with an equirectangular formula for short legs, so a track within
 * 0.1 % (or 0.1 m for tracks of a few metres, where the formulas part most) is the same distance.
 * A track whose segments were joined would be far off: on this corpus the gaps add up to 603 km.
 */
class GpxTravelDistanceCorpusTest {

    @Test
    void travelDistanceMatchesGpxpyLength2dOnEveryCorpusTrack() throws IOException {
        Path root = TestData.corpus();
        List<String[]> rows = new ArrayList<>();
        try (InputStream in = Objects.requireNonNull(getClass().getResourceAsStream("gpxpy-length2d.tsv"));
                BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8))) {
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                if (!line.startsWith("#") && !line.isBlank()) {
                    rows.add(line.split("\t"));
                }
            }
        }
        assertTrue(rows.size() > 100, "reference rows: " + rows.size());
        int compared = 0;
        int multiSegment = 0;
        double gapsM = 0;
        GPXFileReader reader = new GPXFileReader();
        List<String> failures = new ArrayList<>();
        for (String[] row : rows) {
            Path file = root.resolve(row[0]);
            if (!Files.exists(file)) {
                continue;
            }
            GPX gpx;
            try {
                gpx = reader.read(file);
            } catch (IOException e) {
                continue; // refused by our strict reader (gpxpy is more permissive): nothing to compare
            }
            double ours = 0;
            for (GPXPath path : gpx.getPaths()) {
                if (path.getType() == PathType.TRACK) {
                    ours += path.getTotalDistanceM();
                    gapsM += path.getGapDistanceM();
                }
            }
            double reference = Double.parseDouble(row[3]);
            double tolerance = Math.max(1e-3 * reference, 0.1);
            if (!(Math.abs(ours - reference) <= tolerance)) {
                failures.add(row[0] + ": ours " + ours + " m, gpxpy " + reference + " m");
            }
            compared++;
            if (Integer.parseInt(row[2]) > 1) {
                multiSegment++;
            }
        }
        assertEquals(List.of(), failures);
        assertTrue(compared > 100, "compared " + compared);
        assertTrue(multiSegment > 20, "multi-segment files compared: " + multiSegment);
        assertTrue(gapsM > 500_000, "the gaps left out: " + gapsM + " m");
    }
}
