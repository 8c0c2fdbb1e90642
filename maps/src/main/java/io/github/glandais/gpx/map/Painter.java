package io.github.glandais.gpx.map;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.map.mercator.MapFrame;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.font.FontRenderContext;
import java.awt.font.TextLayout;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;

/** Drawing shared by the map producers: anti-aliased lines, markers, labels, attribution. */
final class Painter {

    static final Color START_COLOR = new Color(46, 158, 68);
    static final Color WAYPOINT_COLOR = new Color(21, 101, 192);
    static final Color TEXT_COLOR = new Color(34, 34, 34);
    static final Font LABEL_FONT = new Font(Font.SANS_SERIF, Font.BOLD, 12);
    static final Font SMALL_FONT = new Font(Font.SANS_SERIF, Font.PLAIN, 11);

    private Painter() {}

    /** @return a graphics context with anti-aliasing and pure stroke geometry */
    static Graphics2D graphics(BufferedImage image) {
        Graphics2D g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_RENDERING, RenderingHints.VALUE_RENDER_QUALITY);
        g.setRenderingHint(RenderingHints.KEY_FRACTIONALMETRICS, RenderingHints.VALUE_FRACTIONALMETRICS_ON);
        return g;
    }

    /**
     * A path projected to image pixels and thinned: a point closer than half a pixel to the last
     * kept one is dropped (the last point is always kept), segment starts are kept.
     */
    static final class Projected {
        final double[] x;
        final double[] y;
        /** Index of each kept point in the path. */
        final int[] index;
        /** Whether the kept point starts a new track segment. */
        final boolean[] segmentStart;

        final int n;

        private Projected(double[] x, double[] y, int[] index, boolean[] segmentStart, int n) {
            this.x = x;
            this.y = y;
            this.index = index;
            this.segmentStart = segmentStart;
            this.n = n;
        }

        static Projected of(GPXPath path, MapFrame frame) {
            int size = path.size();
            double[] lat = path.rawColumn(PropertyKeys.lat);
            double[] lon = path.rawColumn(PropertyKeys.lon);
            double[] x = new double[size];
            double[] y = new double[size];
            int[] index = new int[size];
            boolean[] start = new boolean[size];
            int n = 0;
            int lastSegment = -1;
            for (int i = 0; i < size; i++) {
                double px = frame.xPx(lon[i]);
                double py = frame.yPx(lat[i]);
                int seg = path.getSegment(i);
                boolean newSegment = seg != lastSegment;
                boolean last = i == size - 1;
                if (n > 0 && !newSegment && !last) {
                    double dx = px - x[n - 1];
                    double dy = py - y[n - 1];
                    if (dx * dx + dy * dy < 0.25) {
                        continue;
                    }
                }
                x[n] = px;
                y[n] = py;
                index[n] = i;
                start[n] = newSegment;
                lastSegment = seg;
                n++;
            }
            return new Projected(x, y, index, start, n);
        }

        Path2D toShape() {
            Path2D.Double p = new Path2D.Double(Path2D.WIND_NON_ZERO, Math.max(2, n));
            for (int k = 0; k < n; k++) {
                if (k == 0 || segmentStart[k]) {
                    p.moveTo(x[k], y[k]);
                    // a lone point still shows as a dot with round caps
                    p.lineTo(x[k], y[k]);
                } else {
                    p.lineTo(x[k], y[k]);
                }
            }
            return p;
        }
    }

    static BasicStroke roundStroke(float widthPx) {
        return new BasicStroke(widthPx, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
    }

    /** Draws a projected path in one colour, over a white casing when asked. */
    static void strokePath(Graphics2D g, Projected p, Color color, float widthPx, boolean casing) {
        Shape shape = p.toShape();
        if (casing) {
            g.setStroke(roundStroke(widthPx + 3f));
            g.setColor(new Color(255, 255, 255, 230));
            g.draw(shape);
        }
        g.setStroke(roundStroke(widthPx));
        g.setColor(color);
        g.draw(shape);
    }

    /**
     * The start and finish markers of a path; on a loop (both within 12 px) they are drawn side by
     * side so both show.
     */
    static void startAndFinish(Graphics2D g, Projected p) {
        double sx = p.x[0];
        double sy = p.y[0];
        double fx = p.x[p.n - 1];
        double fy = p.y[p.n - 1];
        if (Math.hypot(fx - sx, fy - sy) < 12) {
            double cx = (sx + fx) / 2;
            double cy = (sy + fy) / 2;
            finishMarker(g, cx + 8, cy);
            startMarker(g, cx - 8, cy);
        } else {
            finishMarker(g, fx, fy);
            startMarker(g, sx, sy);
        }
    }

    /** Start marker: a green disc with a white ring. */
    static void startMarker(Graphics2D g, double x, double y) {
        disc(g, x, y, 7, START_COLOR);
    }

    /** Finish marker: a chequered disc with a black ring. */
    static void finishMarker(Graphics2D g, double x, double y) {
        double r = 7;
        Ellipse2D.Double outer = new Ellipse2D.Double(x - r - 2, y - r - 2, 2 * r + 4, 2 * r + 4);
        g.setColor(Color.WHITE);
        g.fill(outer);
        Ellipse2D.Double inner = new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r);
        Shape oldClip = g.getClip();
        g.clip(inner);
        double cell = r / 2;
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                g.setColor((i + j) % 2 == 0 ? Color.BLACK : Color.WHITE);
                g.fill(new Rectangle2D.Double(x - r + i * cell, y - r + j * cell, cell, cell));
            }
        }
        g.setClip(oldClip);
        g.setStroke(new BasicStroke(1.5f));
        g.setColor(Color.BLACK);
        g.draw(inner);
    }

    /** A coloured disc of radius {@code r} with a 2 px white ring. */
    static void disc(Graphics2D g, double x, double y, double r, Color color) {
        g.setColor(Color.WHITE);
        g.fill(new Ellipse2D.Double(x - r - 2, y - r - 2, 2 * r + 4, 2 * r + 4));
        g.setColor(color);
        g.fill(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r));
    }

    /** A waypoint: a blue dot and its name beside it, kept inside the image. */
    static void waypoint(Graphics2D g, double x, double y, String name, int imageWidthPx) {
        disc(g, x, y, 4.5, WAYPOINT_COLOR);
        if (name == null || name.isBlank()) {
            return;
        }
        g.setFont(LABEL_FONT);
        TextLayout layout = new TextLayout(name.strip(), LABEL_FONT, g.getFontRenderContext());
        double w = layout.getAdvance();
        double tx = x + 9;
        if (tx + w > imageWidthPx - 2) {
            tx = x - 9 - w;
        }
        double ty = y + layout.getAscent() / 2 - 1;
        haloText(g, layout, tx, ty, TEXT_COLOR);
    }

    /** Text with a white halo, readable on any background. */
    static void haloText(Graphics2D g, TextLayout layout, double x, double y, Color color) {
        Shape outline = layout.getOutline(AffineTransform.getTranslateInstance(x, y));
        g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(new Color(255, 255, 255, 220));
        g.draw(outline);
        g.setColor(color);
        g.fill(outline);
    }

    /** The attribution in the bottom-right corner, on a translucent white box. */
    static void attribution(Graphics2D g, String text, int widthPx, int heightPx) {
        if (text == null || text.isBlank()) {
            return;
        }
        FontRenderContext frc = g.getFontRenderContext();
        TextLayout layout = new TextLayout(text.strip(), SMALL_FONT, frc);
        double w = layout.getAdvance() + 8;
        double h = layout.getAscent() + layout.getDescent() + 4;
        double bx = widthPx - w;
        double by = heightPx - h;
        g.setColor(new Color(255, 255, 255, 200));
        g.fill(new Rectangle2D.Double(bx, by, w, h));
        g.setColor(TEXT_COLOR);
        layout.draw(g, (float) (bx + 4), (float) (by + 2 + layout.getAscent()));
    }

    /**
     * The corner box of a given size that covers the fewest track points (the bottom-left one on a
     * tie), kept clear of the attribution line at the bottom.
     */
    static Rectangle2D.Double emptiestCorner(
            int widthPx, int heightPx, double boxW, double boxH, java.util.List<Projected> tracks) {
        double pad = 6;
        double bottom = heightPx - boxH - 22;
        double[][] corners = {{pad, bottom}, {pad, pad}, {widthPx - boxW - pad, pad}, {widthPx - boxW - pad, bottom}};
        Rectangle2D.Double best = null;
        int bestCount = Integer.MAX_VALUE;
        for (double[] c : corners) {
            Rectangle2D.Double r = new Rectangle2D.Double(c[0], c[1], boxW, boxH);
            Rectangle2D.Double grown = new Rectangle2D.Double(c[0] - 10, c[1] - 10, boxW + 20, boxH + 20);
            int count = 0;
            for (Projected p : tracks) {
                for (int k = 0; k < p.n; k++) {
                    if (grown.contains(p.x[k], p.y[k])) {
                        count++;
                    }
                }
            }
            if (count < bestCount) {
                best = r;
                bestCount = count;
            }
        }
        return best;
    }
}
