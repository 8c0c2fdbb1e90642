package io.github.glandais.gpx.map;

import io.github.glandais.gpx.climb.Climb;
import io.github.glandais.gpx.climb.ClimbAnalysis;
import io.github.glandais.gpx.climb.ClimbCategory;
import io.github.glandais.gpx.climb.ClimbDetector;
import io.github.glandais.gpx.climb.ClimbPart;
import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.ElevationProfile;
import io.github.glandais.gpx.filter.GPXPerDistance;
import io.github.glandais.gpx.util.Checks;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Shape;
import java.awt.font.TextLayout;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The elevation profile chart: elevation (m) over distance (km), the climbs shaded part by part
 * with the colour of their grade, each climb labelled with its category, length and grade, axes
 * with km and m labels, and a title with the distance and the ascent.
 *
 * <p>{@link #produce(GPX)} prepares the profile as the climb detector expects it: each path is
 * copied (the document is not changed) and prepared by {@link ClimbAnalysis} (resampled every
 * {@value ClimbAnalysis#STEP_M} m, its elevation smoothed over {@value
 * ClimbAnalysis#SMOOTH_HALF_WIDTH_M} m, its climbs detected by {@link ClimbDetector}); the paths
 * are drawn end to end with a dashed line between them, and so are a path's segments (the gap
 * between two segments is no distance: the profile steps there, under a dashed line, and no climb
 * spans it). The ascent in the title is the sum of the positive deltas of that smoothed profile
 * (never the step at a gap). Stateless and thread-safe.
 */
public final class ElevationProfileProducer {

    /** Sizes the resampling of every path before any is resampled (default limits). */
    private static final GPXPerDistance SIZES = new GPXPerDistance();

    /** Default image width, pixels. */
    public static final int DEFAULT_WIDTH_PX = 1000;

    /** Default image height, pixels. */
    public static final int DEFAULT_HEIGHT_PX = 360;

    /** Grade classes (percent) of {@link #gradeColor}: below 3, 3–6, 6–9, 9–12, 12 and more. */
    private static final double[] GRADE_LIMITS_PCT = {3, 6, 9, 12};

    private static final Color[] GRADE_COLORS = {
        new Color(0x8BC34A), new Color(0xFDD835), new Color(0xFB8C00), new Color(0xE53935), new Color(0x6A1B1A)
    };

    static final Color PROFILE_FILL = new Color(0xB0BEC5);
    private static final Color PROFILE_LINE = new Color(0x37474F);
    private static final Color GRID = new Color(0xE3E3E3);
    private static final Font TITLE_FONT = new Font(Font.SANS_SERIF, Font.BOLD, 13);

    static final int LEFT = 58;
    static final int RIGHT = 18;
    static final int TOP = 34;
    static final int BOTTOM = 36;

    private final int widthPx;
    private final int heightPx;

    /** A producer of {@value #DEFAULT_WIDTH_PX} × {@value #DEFAULT_HEIGHT_PX} px charts. */
    public ElevationProfileProducer() {
        this(DEFAULT_WIDTH_PX, DEFAULT_HEIGHT_PX);
    }

    /**
     * @param widthPx chart width, pixels, in [300, 16384]
     * @param heightPx chart height, pixels, in [150, 16384]
     * @throws io.github.glandais.gpx.data.LimitExceededException when {@code widthPx × heightPx} is more
     *     than {@link PixelBudget#PROFILE_MAX_PIXELS}
     */
    public ElevationProfileProducer(int widthPx, int heightPx) {
        Checks.inRange("profile width (px)", widthPx, 300, 16_384);
        Checks.inRange("profile height (px)", heightPx, 150, 16_384);
        PixelBudget.check("profile", widthPx, heightPx, PixelBudget.PROFILE_MAX_PIXELS, "PROFILE_MAX_PIXELS");
        this.widthPx = widthPx;
        this.heightPx = heightPx;
    }

    /**
     * The colour of a grade, as cyclists' profiles use: green below 3 %, yellow to 6 %, orange to
     * 9 %, red to 12 %, dark red beyond.
     *
     * @param gradePct the grade, percent
     * @return its colour
     */
    public static Color gradeColor(double gradePct) {
        int k = 0;
        while (k < GRADE_LIMITS_PCT.length && gradePct >= GRADE_LIMITS_PCT[k]) {
            k++;
        }
        return GRADE_COLORS[k];
    }

    /**
     * The profile of a document's paths, end to end, with their climbs.
     *
     * @param gpx the document (not modified)
     * @return the chart
     * @throws IllegalArgumentException when no path has at least two points with an elevation
     * @throws io.github.glandais.gpx.data.LimitExceededException when the paths resampled every
     *     {@value ClimbAnalysis#STEP_M} m would have more than {@link io.github.glandais.gpx.data.Limits#maxPoints()}
     *     points together (checked before each path is resampled)
     */
    public BufferedImage produce(GPX gpx) {
        List<double[]> dists = new ArrayList<>();
        List<double[]> eles = new ArrayList<>();
        List<Climb> climbs = new ArrayList<>();
        List<Double> joints = new ArrayList<>();
        double offset = 0;
        double points = 0;
        for (GPXPath original : gpx.getPaths()) {
            if (original.count(PropertyKeys.ele) < 2) {
                continue;
            }
            // the profile holds every path's points: bound their sum, before resampling this one
            points += SIZES.outputSize(original, ClimbAnalysis.STEP_M);
            SIZES.getLimits()
                    .checkPoints(
                            "the profile of the document (resampling every " + ClimbAnalysis.STEP_M + " m)",
                            gpx.getName() != null ? gpx.getName() : original.getName(),
                            points);
            ClimbAnalysis.Result analysis = ClimbAnalysis.analyse(original);
            double[] d = analysis.profile().distancesM();
            double[] e = analysis.profile().elevationsM();
            if (!dists.isEmpty()) {
                joints.add(offset);
            }
            for (Climb c : analysis.climbs()) {
                climbs.add(c.shiftDist(offset));
            }
            if (original.getGapCount() > 0) {
                // a gap between two segments: marked like a joint (the line does not bridge it)
                double[] travel = original.derivedValues(PropertyKeys.dist);
                for (int i = 1; i < original.size(); i++) {
                    if (original.isSegmentStart(i)) {
                        joints.add(offset + travel[i]);
                    }
                }
            }
            for (int i = 0; i < d.length; i++) {
                d[i] += offset;
            }
            dists.add(d);
            eles.add(e);
            offset += analysis.distanceM();
        }
        String name = gpx.getName() != null
                ? gpx.getName()
                : gpx.getPaths().isEmpty() ? null : gpx.getPaths().get(0).getName();
        return draw(name, concat(dists), concat(eles), climbs, joints);
    }

    /**
     * The chart of a profile given as arrays, with climbs found beforehand.
     *
     * @param title the title, may be {@code null}
     * @param distM distances along the way, metres, non-decreasing
     * @param eleM elevations, metres, NaN where missing (skipped)
     * @param climbs the climbs to shade (their parts' distances on the same scale)
     * @return the chart
     * @throws IllegalArgumentException when the arrays differ in length or fewer than two points
     *     have an elevation, or the profile has no length
     */
    public BufferedImage produce(String title, double[] distM, double[] eleM, List<Climb> climbs) {
        if (distM.length != eleM.length) {
            throw new IllegalArgumentException(
                    "expected as many distances as elevations, got " + distM.length + " and " + eleM.length);
        }
        return draw(title, distM, eleM, climbs, List.of());
    }

    private static double[] concat(List<double[]> parts) {
        int n = 0;
        for (double[] p : parts) {
            n += p.length;
        }
        double[] out = new double[n];
        int k = 0;
        for (double[] p : parts) {
            System.arraycopy(p, 0, out, k, p.length);
            k += p.length;
        }
        return out;
    }

    private BufferedImage draw(
            String title, double[] distAll, double[] eleAll, List<Climb> climbs, List<Double> joints) {
        // keep the points with an elevation and a distance, in order
        ElevationProfile profile = ElevationProfile.ofValid(distAll, eleAll);
        int n = profile.size();
        if (n < 2) {
            throw new IllegalArgumentException("no elevation profile to draw: fewer than two points have an elevation");
        }
        double[] d = profile.distancesM();
        double[] e = profile.elevationsM();
        double d0 = d[0];
        double d1 = d[n - 1];
        if (!(d1 > d0)) {
            throw new IllegalArgumentException("no elevation profile to draw: the path has no length");
        }
        double eMin = Double.POSITIVE_INFINITY;
        double eMax = Double.NEGATIVE_INFINITY;
        double ascent = 0;
        for (int i = 0; i < n; i++) {
            eMin = Math.min(eMin, e[i]);
            eMax = Math.max(eMax, e[i]);
            // a step at zero distance (the gap between two segments or paths) is not climbed
            if (i > 0 && e[i] > e[i - 1] && d[i] > d[i - 1]) {
                ascent += e[i] - e[i - 1];
            }
        }
        double range = Math.max(50, eMax - eMin);
        double yStep = niceStep(range * 1.25 / 5);
        double yLo = Math.floor((eMin - 0.05 * range) / yStep) * yStep;
        if (eMin >= 0 && yLo < 0) {
            yLo = 0;
        }
        double yHi = Math.ceil((eMax + 0.22 * range) / yStep) * yStep;
        double xStepKm = niceStep((d1 - d0) / 1000 / 9);

        BufferedImage image = new BufferedImage(widthPx, heightPx, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = Painter.graphics(image);
        try {
            Chart chart = new Chart(d0, d1, yLo, yHi);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, widthPx, heightPx);
            drawGrid(g, chart, xStepKm, yStep);

            Path2D.Double area = chart.area(d, e, 0, n - 1);
            g.setColor(PROFILE_FILL);
            g.fill(area);
            for (Climb c : climbs) {
                for (ClimbPart p : c.parts()) {
                    int from = floorIndex(d, p.startDistM());
                    int to = Math.min(n - 1, floorIndex(d, p.endDistM()) + 1);
                    if (to <= from) {
                        continue;
                    }
                    Shape clip = g.getClip();
                    g.clip(new Rectangle2D.Double(
                            chart.x(p.startDistM()),
                            TOP,
                            chart.x(p.endDistM()) - chart.x(p.startDistM()),
                            heightPx - TOP - BOTTOM));
                    g.setColor(gradeColor(p.gradePct()));
                    g.fill(chart.area(d, e, from, to));
                    g.setClip(clip);
                }
            }
            g.setColor(PROFILE_LINE);
            g.setStroke(new BasicStroke(1.6f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(chart.line(d, e));
            for (double j : joints) {
                g.setColor(new Color(0x78909C));
                g.setStroke(new BasicStroke(
                        1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {4f, 4f}, 0f));
                g.draw(new Line2D.Double(chart.x(j), TOP, chart.x(j), heightPx - BOTTOM));
            }
            drawClimbLabels(g, chart, climbs, d, e);
            drawAxes(g, chart, xStepKm, yStep);
            drawTitle(g, title, (d1 - d0), ascent, eMin, eMax);
            drawGradeLegend(g);
        } finally {
            g.dispose();
        }
        return image;
    }

    /** The plot area's scales. */
    private final class Chart {
        final double d0;
        final double d1;
        final double yLo;
        final double yHi;

        Chart(double d0, double d1, double yLo, double yHi) {
            this.d0 = d0;
            this.d1 = d1;
            this.yLo = yLo;
            this.yHi = yHi;
        }

        double x(double distM) {
            return LEFT + (distM - d0) / (d1 - d0) * (widthPx - LEFT - RIGHT);
        }

        double distAt(double xPx) {
            return d0 + (xPx - LEFT) / (widthPx - LEFT - RIGHT) * (d1 - d0);
        }

        double y(double eleM) {
            return TOP + (yHi - eleM) / (yHi - yLo) * (heightPx - TOP - BOTTOM);
        }

        double bottom() {
            return heightPx - BOTTOM;
        }

        Path2D.Double area(double[] d, double[] e, int from, int to) {
            Path2D.Double p = new Path2D.Double(Path2D.WIND_NON_ZERO, to - from + 4);
            p.moveTo(x(d[from]), bottom());
            for (int i = from; i <= to; i++) {
                p.lineTo(x(d[i]), y(e[i]));
            }
            p.lineTo(x(d[to]), bottom());
            p.closePath();
            return p;
        }

        Path2D.Double line(double[] d, double[] e) {
            Path2D.Double p = new Path2D.Double(Path2D.WIND_NON_ZERO, d.length);
            p.moveTo(x(d[0]), y(e[0]));
            double lastX = x(d[0]);
            for (int i = 1; i < d.length; i++) {
                double xi = x(d[i]);
                if (xi - lastX >= 0.25 || i == d.length - 1) {
                    p.lineTo(xi, y(e[i]));
                    lastX = xi;
                }
            }
            return p;
        }
    }

    /** Index of the last distance {@code <= x} (0 when all are larger). */
    private static int floorIndex(double[] d, double x) {
        int i = Arrays.binarySearch(d, x);
        if (i >= 0) {
            while (i > 0 && d[i - 1] == x) {
                i--;
            }
            return i;
        }
        return Math.max(0, -i - 2);
    }

    /** At most this many grid lines per axis, whatever the values. */
    private static final int MAX_LINES = 64;

    /**
     * How many grid lines from {@code from} to {@code to} every {@code step}: counted, never by
     * adding the step until the end (which never ends when the step is below the values' precision,
     * e.g. elevations around 1e20), and at most {@value #MAX_LINES}.
     */
    static int lines(double from, double to, double step) {
        double n = Math.floor((to - from) / step) + 1;
        if (!(n >= 0)) {
            return 0;
        }
        return (int) Math.min(MAX_LINES, n);
    }

    /** The smallest 1, 2 or 5 × 10^k at least {@code raw}. */
    static double niceStep(double raw) {
        double p = Math.pow(10, Math.floor(Math.log10(raw)));
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * p >= raw - 1e-9 * p) {
                return m * p;
            }
        }
        return 10 * p;
    }

    private void drawGrid(Graphics2D g, Chart c, double xStepKm, double yStep) {
        g.setColor(new Color(0xFAFAFA));
        g.fill(new Rectangle2D.Double(LEFT, TOP, widthPx - LEFT - RIGHT, heightPx - TOP - BOTTOM));
        g.setColor(GRID);
        g.setStroke(new BasicStroke(1f));
        for (int k = 0, rows = lines(c.yLo, c.yHi + 1e-9, yStep); k < rows; k++) {
            double y = c.yLo + k * yStep;
            g.draw(new Line2D.Double(LEFT, c.y(y), widthPx - RIGHT, c.y(y)));
        }
        double firstKm = Math.ceil(c.d0 / 1000 / xStepKm) * xStepKm;
        for (int k = 0, cols = lines(firstKm, (c.d1 + 1e-6) / 1000, xStepKm); k < cols; k++) {
            double km = firstKm + k * xStepKm;
            g.draw(new Line2D.Double(c.x(km * 1000), TOP, c.x(km * 1000), heightPx - BOTTOM));
        }
    }

    private void drawAxes(Graphics2D g, Chart c, double xStepKm, double yStep) {
        g.setColor(new Color(0x616161));
        g.setStroke(new BasicStroke(1f));
        g.draw(new Line2D.Double(LEFT, heightPx - BOTTOM, widthPx - RIGHT, heightPx - BOTTOM));
        g.draw(new Line2D.Double(LEFT, TOP, LEFT, heightPx - BOTTOM));
        g.setFont(Painter.SMALL_FONT);
        for (int k = 0, rows = lines(c.yLo, c.yHi + 1e-9, yStep); k < rows; k++) {
            double y = c.yLo + k * yStep;
            TextLayout t = new TextLayout(
                    String.format(Locale.ROOT, "%.0f m", y), Painter.SMALL_FONT, g.getFontRenderContext());
            t.draw(g, LEFT - 6 - t.getAdvance(), (float) (c.y(y) + t.getAscent() / 2 - 1));
        }
        double firstKm = Math.ceil(c.d0 / 1000 / xStepKm) * xStepKm;
        String fmt = xStepKm < 1 ? "%.1f km" : "%.0f km";
        for (int k = 0, cols = lines(firstKm, (c.d1 + 1e-6) / 1000, xStepKm); k < cols; k++) {
            double km = firstKm + k * xStepKm;
            double x = c.x(km * 1000);
            g.draw(new Line2D.Double(x, heightPx - BOTTOM, x, heightPx - BOTTOM + 4));
            TextLayout t =
                    new TextLayout(String.format(Locale.ROOT, fmt, km), Painter.SMALL_FONT, g.getFontRenderContext());
            double tx = Math.max(0, Math.min(widthPx - t.getAdvance() - 2, x - t.getAdvance() / 2));
            t.draw(g, (float) tx, heightPx - BOTTOM + 8 + t.getAscent());
        }
    }

    /**
     * Labels the climbs, the most important first (by category, then by length × grade), each
     * above the highest point of the profile under it; a label that would overlap another or leave
     * the chart is dropped.
     */
    private void drawClimbLabels(Graphics2D g, Chart c, List<Climb> climbs, double[] d, double[] e) {
        List<Climb> order = new ArrayList<>(climbs);
        order.sort((a, b) -> {
            int byCategory = b.category().compareTo(a.category());
            return byCategory != 0
                    ? byCategory
                    : Double.compare(b.lengthM() * b.gradePct(), a.lengthM() * a.gradePct());
        });
        List<Rectangle2D> taken = new ArrayList<>();
        for (Climb climb : order) {
            String cat = climb.category() == ClimbCategory.UNCATEGORIZED
                    ? ""
                    : climb.category().label() + " · ";
            String text =
                    String.format(Locale.ROOT, "%s%.1f km · %.1f %%", cat, climb.lengthM() / 1000, climb.gradePct());
            TextLayout t = new TextLayout(text, Painter.SMALL_FONT, g.getFontRenderContext());
            double topX = c.x(climb.endDistM());
            double topY = c.y(climb.endEleM());
            double w = t.getAdvance();
            double h = t.getAscent() + t.getDescent();
            double lx = Math.max(LEFT + 2, Math.min(widthPx - RIGHT - w - 2, topX - w / 2));
            // the highest profile point under the label
            double ceiling = topY;
            int i0 = floorIndex(d, c.distAt(lx - 2));
            int i1 = Math.min(d.length - 1, floorIndex(d, c.distAt(lx + w + 2)) + 1);
            for (int i = i0; i <= i1; i++) {
                ceiling = Math.min(ceiling, c.y(e[i]));
            }
            double ly = ceiling - 8 - t.getDescent();
            Rectangle2D box = new Rectangle2D.Double(lx - 2, ly - t.getAscent() - 1, w + 4, h + 2);
            if (box.getMinY() < TOP || taken.stream().anyMatch(r -> r.intersects(box))) {
                continue;
            }
            taken.add(box);
            g.setColor(new Color(0x424242));
            g.setStroke(new BasicStroke(1f));
            g.draw(new Line2D.Double(topX, topY - 2, topX, ly + t.getDescent() + 1));
            Painter.haloText(g, t, lx, ly, Painter.TEXT_COLOR);
        }
    }

    private void drawTitle(Graphics2D g, String title, double lengthM, double ascentM, double eMin, double eMax) {
        String stats = String.format(
                Locale.ROOT, "%.1f km · ascent %.0f m · %.0f–%.0f m", lengthM / 1000, ascentM, eMin, eMax);
        String text = title == null || title.isBlank() ? stats : title.strip() + " · " + stats;
        TextLayout t = new TextLayout(text, TITLE_FONT, g.getFontRenderContext());
        g.setColor(Painter.TEXT_COLOR);
        t.draw(g, LEFT, 8 + t.getAscent());
    }

    private void drawGradeLegend(Graphics2D g) {
        String[] labels = {"< 3 %", "3–6 %", "6–9 %", "9–12 %", "≥ 12 %"};
        double x = widthPx - RIGHT;
        double y = 10;
        for (int k = labels.length - 1; k >= 0; k--) {
            TextLayout t = new TextLayout(labels[k], Painter.SMALL_FONT, g.getFontRenderContext());
            x -= t.getAdvance();
            g.setColor(Painter.TEXT_COLOR);
            t.draw(g, (float) x, (float) (y + t.getAscent()));
            x -= 14;
            g.setColor(GRADE_COLORS[k]);
            g.fill(new Rectangle2D.Double(x, y + 2, 10, 10));
            x -= 10;
        }
    }
}
