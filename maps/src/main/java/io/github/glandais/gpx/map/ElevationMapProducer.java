package io.github.glandais.gpx.map;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.GPXWaypoint;
import io.github.glandais.gpx.data.PropertyKeys;
import io.github.glandais.gpx.elevation.fix.MapterhornTileSource;
import io.github.glandais.gpx.map.mercator.Framing;
import io.github.glandais.gpx.map.mercator.GeoBounds;
import io.github.glandais.gpx.map.mercator.MapFrame;
import io.github.glandais.gpx.map.mercator.WebMercator;
import io.github.glandais.gpx.map.terrain.ElevationColorRamp;
import io.github.glandais.gpx.map.terrain.HornHillshade;
import io.github.glandais.gpx.map.terrain.TerrainTileSource;
import io.github.glandais.gpx.map.tile.TileServerConfig;
import io.github.glandais.gpx.util.Checks;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.font.TextLayout;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * Draws a GPX over its terrain ("static map with elevation"): the same framing as {@link
 * TileMapProducer}, the ground coloured by a hypsometric ramp relative to the map's elevation range
 * and shaded by {@link HornHillshade} (light from the north-west), water at or below 0 m in blue,
 * the track coloured by its relative elevation (blue lowest, red highest) over a white casing,
 * start/finish markers, waypoints, a legend with the track's and the terrain's minimum and maximum
 * in metres, and the attribution.
 *
 * <p>Elevations come from a {@link TerrainTileSource} — in production the elevation fixer's
 * Mapterhorn tile client, so both share one client, one memory cache and one disk cache. Terrain
 * tiles are read at the zoom whose pixels match the map's ({@code mapZoom − log2(tileSize/256)}),
 * at most the source's zoom (beyond it the terrain is interpolated), and sampled bilinearly over
 * pixel centres. A tile that fails leaves the neutral background and is listed in {@link
 * MapImage#failedTiles()} (terrain tile coordinates), as on the tile map.
 *
 * <p>The track's elevation is its own {@code ele}; points without one take the terrain's.
 * Thread-safe.
 */
public final class ElevationMapProducer {

    /** The attribution Mapterhorn's data requires. */
    public static final String MAPTERHORN_ATTRIBUTION = "Elevation © Mapterhorn and its upstream sources";

    /** How many zoom levels a map may go beyond the terrain's resolution. */
    public static final int EXTRA_ZOOM = 2;

    private static final float TRACK_WIDTH_PX = 4f;

    private final TerrainTileSource source;
    private final int tileSizePx;
    private final int maxTerrainZoom;
    private final String attribution;
    private final int parallelism;
    private final Duration mapDeadline;
    private final HornHillshade light = HornHillshade.northWest();

    /**
     * @param source the terrain tiles, e.g. {@code mapterhornTileSource::getTile}
     * @param tileSizePx their size, a power of two in [64, 4096] (Mapterhorn: 512)
     * @param maxTerrainZoom the largest zoom the source has (Mapterhorn in the elevation fixer: 12)
     * @param attribution the credit drawn on the map, e.g. {@link #MAPTERHORN_ATTRIBUTION}; empty
     *     for none
     * @param parallelism how many tiles are loaded at once, in [1, 16]
     */
    public ElevationMapProducer(
            TerrainTileSource source, int tileSizePx, int maxTerrainZoom, String attribution, int parallelism) {
        this(source, tileSizePx, maxTerrainZoom, attribution, parallelism, TileServerConfig.DEFAULT_MAP_DEADLINE);
    }

    /**
     * @param source the terrain tiles, e.g. {@code mapterhornTileSource::getTile}
     * @param tileSizePx their size, a power of two in [64, 4096] (Mapterhorn: 512)
     * @param maxTerrainZoom the largest zoom the source has (Mapterhorn in the elevation fixer: 12)
     * @param attribution the credit drawn on the map; empty for none
     * @param parallelism how many tiles are loaded at once, in [1, 16]
     * @param mapDeadline the longest time loading the terrain tiles of one map may take, positive
     *     (default 60 s); the tiles not loaded by then are missing tiles of the map
     */
    public ElevationMapProducer(
            TerrainTileSource source,
            int tileSizePx,
            int maxTerrainZoom,
            String attribution,
            int parallelism,
            Duration mapDeadline) {
        this.mapDeadline = Objects.requireNonNull(mapDeadline, "mapDeadline");
        Checks.positive("mapDeadline", mapDeadline);
        this.source = Objects.requireNonNull(source, "source");
        Checks.check(
                tileSizePx >= 64 && tileSizePx <= 4096 && Integer.bitCount(tileSizePx) == 1,
                "terrain tile size",
                "a power of two in [64, 4096]",
                tileSizePx);
        WebMercator.checkZoom(maxTerrainZoom);
        Checks.inRange("parallelism", parallelism, 1, 16);
        this.tileSizePx = tileSizePx;
        this.maxTerrainZoom = maxTerrainZoom;
        this.attribution = attribution == null ? "" : attribution;
        this.parallelism = parallelism;
    }

    /**
     * An elevation map over the elevation fixer's Mapterhorn tiles, sharing its client and caches:
     * its tile size and zoom, the Mapterhorn attribution, 4 tiles loaded at once.
     *
     * @param source the Mapterhorn tile source (e.g. the one the elevation fixer uses)
     */
    public ElevationMapProducer(MapterhornTileSource source) {
        this(source::getTile, source.getConfig().tileSize(), source.getConfig().zoom(), MAPTERHORN_ATTRIBUTION, 4);
    }

    /** @return the largest zoom of a framed map: the terrain's native resolution plus {@link #EXTRA_ZOOM} */
    public int maxZoom() {
        int shift = Integer.numberOfTrailingZeros(tileSizePx) - 8;
        return Math.max(0, Math.min(WebMercator.MAX_ZOOM, maxTerrainZoom + shift + EXTRA_ZOOM));
    }

    /**
     * Renders an elevation map.
     *
     * @param gpx the document: its paths and waypoints are framed and drawn
     * @param framing how to choose the zoom and the size
     * @return the map and the terrain tiles that failed
     * @throws IllegalArgumentException when the document has no point and no waypoint
     */
    public MapImage produce(GPX gpx, Framing framing) {
        MapFrame frame = framing.frame(GeoBounds.of(gpx), 0, maxZoom());
        return render(gpx, frame);
    }

    /**
     * Renders an elevation map on a given frame.
     *
     * @param gpx the document to draw (may be empty: then only the terrain and its legend)
     * @param frame the window
     * @return the map and the terrain tiles that failed
     * @throws io.github.glandais.gpx.data.LimitExceededException when the frame has more than {@link
     *     PixelBudget#ELEVATION_MAP_MAX_PIXELS} pixels or needs more than {@link
     *     PixelBudget#ELEVATION_MAP_MAX_TERRAIN_PIXELS} terrain pixels (nothing fetched)
     */
    public MapImage render(GPX gpx, MapFrame frame) {
        int w = frame.widthPx();
        int h = frame.heightPx();
        PixelBudget.check("elevation map", w, h, PixelBudget.ELEVATION_MAP_MAX_PIXELS, "ELEVATION_MAP_MAX_PIXELS");
        TerrainGrid grid = TerrainGrid.load(source, tileSizePx, maxTerrainZoom, frame, parallelism, mapDeadline);
        double[] ele = grid.sampleWithBorder(w, h);
        double[] cell = new double[h];
        for (int r = 0; r < h; r++) {
            cell[r] = WebMercator.metresPerPx(frame.latDeg(r + 0.5), frame.zoom());
        }
        double[] shade = light.shade(ele, w, h, cell);

        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (int r = 0; r < h; r++) {
            for (int c = 0; c < w; c++) {
                double e = ele[(r + 1) * (w + 2) + c + 1];
                if (!Double.isNaN(e)) {
                    lo = Math.min(lo, e);
                    hi = Math.max(hi, e);
                }
            }
        }
        double groundLo = Math.max(0, lo);
        double groundSpan = Math.max(1, hi - groundLo);
        int background = TileMapProducer.BACKGROUND.getRGB() & 0xFFFFFF;
        int[] rgb = new int[w * h];
        for (int r = 0; r < h; r++) {
            for (int c = 0; c < w; c++) {
                double e = ele[(r + 1) * (w + 2) + c + 1];
                int color;
                if (Double.isNaN(e)) {
                    color = background;
                } else if (e <= 0) {
                    color = ElevationColorRamp.WATER_RGB;
                } else {
                    double s = shade[r * w + c];
                    color = ElevationColorRamp.scale(
                            ElevationColorRamp.ground((e - groundLo) / groundSpan), 0.3 + 0.85 * s);
                }
                rgb[r * w + c] = color;
            }
        }
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, w, h, rgb, 0, w);

        Graphics2D g = Painter.graphics(image);
        try {
            List<Painter.Projected> projected = new ArrayList<>();
            double[] trackRange = drawTracks(g, gpx, frame, grid, projected);
            for (GPXWaypoint wp : gpx.getWaypoints()) {
                Painter.waypoint(g, frame.xPx(wp.lonDeg()), frame.yPx(wp.latDeg()), wp.name(), w);
            }
            for (Painter.Projected p : projected) {
                Painter.startAndFinish(g, p);
            }
            drawLegend(g, trackRange, lo, hi, w, h, projected);
            Painter.attribution(g, attribution, w, h);
        } finally {
            g.dispose();
        }
        return new MapImage(image, frame, grid.failedTiles());
    }

    /** @return the track's {min, max} elevation, metres, NaN when it has none */
    private double[] drawTracks(
            Graphics2D g, GPX gpx, MapFrame frame, TerrainGrid grid, List<Painter.Projected> projected) {
        List<double[]> elevations = new ArrayList<>();
        double min = Double.POSITIVE_INFINITY;
        double max = Double.NEGATIVE_INFINITY;
        for (GPXPath path : gpx.getPaths()) {
            if (path.isEmpty()) {
                continue;
            }
            Painter.Projected p = Painter.Projected.of(path, frame);
            double[] fileEle = path.rawColumn(PropertyKeys.ele);
            double[] e = new double[p.n];
            for (int k = 0; k < p.n; k++) {
                double v = fileEle == null ? Double.NaN : fileEle[p.index[k]];
                if (Double.isNaN(v)) {
                    v = grid.eleAt(p.x[k], p.y[k]);
                }
                e[k] = v;
                if (!Double.isNaN(v)) {
                    min = Math.min(min, v);
                    max = Math.max(max, v);
                }
            }
            projected.add(p);
            elevations.add(e);
        }
        for (Painter.Projected p : projected) {
            g.setStroke(Painter.roundStroke(TRACK_WIDTH_PX + 3f));
            g.setColor(new Color(255, 255, 255, 230));
            g.draw(p.toShape());
        }
        double span = Math.max(1e-9, max - min);
        g.setStroke(Painter.roundStroke(TRACK_WIDTH_PX));
        for (int i = 0; i < projected.size(); i++) {
            Painter.Projected p = projected.get(i);
            double[] e = elevations.get(i);
            for (int k = 0; k < p.n; k++) {
                boolean segmentStart = k == 0 || p.segmentStart[k];
                int from = segmentStart ? k : k - 1;
                double mid = segmentStart ? e[k] : (e[k - 1] + e[k]) / 2;
                g.setColor(
                        Double.isNaN(mid) ? Color.DARK_GRAY : new Color(ElevationColorRamp.track((mid - min) / span)));
                g.draw(new Line2D.Double(p.x[from], p.y[from], p.x[k], p.y[k]));
            }
        }
        return min <= max ? new double[] {min, max} : new double[] {Double.NaN, Double.NaN};
    }

    private static void drawLegend(
            Graphics2D g,
            double[] track,
            double terrainMin,
            double terrainMax,
            int widthPx,
            int heightPx,
            List<Painter.Projected> projected) {
        boolean hasTrack = !Double.isNaN(track[0]);
        boolean hasTerrain = terrainMin <= terrainMax;
        if (!hasTrack && !hasTerrain) {
            return;
        }
        List<String[]> rows = new ArrayList<>();
        if (hasTrack) {
            rows.add(new String[] {"Track elevation", metres(track[0]), metres(track[1]), "track"});
        }
        if (hasTerrain) {
            rows.add(new String[] {"Terrain", metres(Math.max(0, terrainMin)), metres(terrainMax), "ground"});
        }
        g.setFont(Painter.SMALL_FONT);
        java.awt.font.FontRenderContext frc = g.getFontRenderContext();
        int barW = 90;
        double labelW = 0;
        double titleW = 0;
        for (String[] r : rows) {
            titleW = Math.max(titleW, new TextLayout(r[0], Painter.SMALL_FONT, frc).getAdvance());
            labelW = Math.max(labelW, new TextLayout(r[1], Painter.SMALL_FONT, frc).getAdvance());
            labelW = Math.max(labelW, new TextLayout(r[2], Painter.SMALL_FONT, frc).getAdvance());
        }
        double lineH = 14;
        double rowH = 2 * lineH + 4;
        double boxW = Math.max(titleW, 2 * labelW + barW + 12) + 12;
        double boxH = rows.size() * rowH + 6;
        Rectangle2D.Double box = Painter.emptiestCorner(widthPx, heightPx, boxW, boxH, projected);
        double bx = box.x;
        double by = box.y;
        g.setColor(new Color(255, 255, 255, 215));
        g.fill(new Rectangle2D.Double(bx, by, boxW, boxH));
        double y = by + 4;
        for (String[] r : rows) {
            TextLayout title = new TextLayout(r[0], Painter.SMALL_FONT, frc);
            TextLayout lo = new TextLayout(r[1], Painter.SMALL_FONT, frc);
            TextLayout hi = new TextLayout(r[2], Painter.SMALL_FONT, frc);
            double x = bx + 6;
            g.setColor(Painter.TEXT_COLOR);
            title.draw(g, (float) x, (float) (y + title.getAscent()));
            double line2 = y + lineH + lo.getAscent();
            lo.draw(g, (float) (x + labelW - lo.getAdvance()), (float) line2);
            double barX = x + labelW + 6;
            double barY = line2 - 8;
            boolean isTrack = r[3].equals("track");
            for (int i = 0; i < barW; i++) {
                double f = i / (double) (barW - 1);
                g.setColor(new Color(isTrack ? ElevationColorRamp.track(f) : ElevationColorRamp.ground(f)));
                g.fill(new Rectangle2D.Double(barX + i, barY, 1, 8));
            }
            g.setColor(new Color(0, 0, 0, 110));
            g.setStroke(new BasicStroke(1f));
            g.draw(new Rectangle2D.Double(barX, barY, barW, 8));
            g.setColor(Painter.TEXT_COLOR);
            hi.draw(g, (float) (barX + barW + 6), (float) line2);
            y += rowH;
        }
    }

    private static String metres(double m) {
        return String.format(Locale.ROOT, "%.0f m", m);
    }
}
