package io.github.glandais.gpx.map.tile;

import io.github.glandais.gpx.tile.HttpTileFetcher;
import io.github.glandais.gpx.util.Checks;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Objects;

/**
 * Settings of a raster tile server and of the way it is used.
 *
 * <p>The URL template holds {@code {z}}, {@code {x}} and {@code {y}}, and optionally {@code {s}},
 * replaced by one of the subdomains (chosen from the tile coordinates, so a tile always comes from
 * the same host). Tile servers run by volunteers have usage policies: send a User-Agent that names
 * your application, keep the parallelism low, keep the disk cache, and draw the attribution they
 * require (see the OpenStreetMap tile usage policy).
 *
 * @param urlTemplate tile URL, e.g. {@code https://tile.openstreetmap.org/{z}/{x}/{y}.png}
 * @param subdomains values for {@code {s}}; required non-empty when the template has {@code {s}}
 * @param userAgent the User-Agent header, non-blank
 * @param attribution the text drawn on the map, e.g. "© OpenStreetMap contributors"; empty for none
 * @param minZoom the smallest zoom the server has
 * @param maxZoom the largest zoom the server has
 * @param connectTimeout the connection timeout, positive
 * @param requestTimeout the timeout of each request, positive: with {@code connectTimeout} it bounds
 *     the whole exchange, body included ({@code connectTimeout + requestTimeout})
 * @param parallelism the number of tiles fetched at once, in [1, 16]
 * @param cacheDir the disk cache root ({@code <cacheDir>/tiles/<hash of the template>/z/x/y}), or
 *     {@code null} for no disk cache
 * @param offline whether to use the disk cache only, never the network
 * @param maxTileBytes the largest accepted tile body or cached file, bytes (default {@value
 *     io.github.glandais.gpx.tile.HttpTileFetcher#DEFAULT_MAX_TILE_BYTES}, 4 MiB); a tile image must
 *     also declare at most {@value io.github.glandais.gpx.tile.TileImages#MAX_SIDE_PX} px a side
 * @param mapDeadline the longest time getting all the tiles of one map may take, positive (default
 *     60 s): each tile has its own timeout, this bounds the map, so a server that drips bytes cannot
 *     hold it for minutes; the tiles not obtained by then are missing tiles of the map
 */
public record TileServerConfig(
        String urlTemplate,
        List<String> subdomains,
        String userAgent,
        String attribution,
        int minZoom,
        int maxZoom,
        Duration connectTimeout,
        Duration requestTimeout,
        int parallelism,
        Path cacheDir,
        boolean offline,
        int maxTileBytes,
        Duration mapDeadline) {

    /** Default {@link #mapDeadline()}: 60 s for all the tiles of one map. */
    public static final Duration DEFAULT_MAP_DEADLINE = Duration.ofSeconds(60);

    /** The OpenStreetMap standard tile layer. */
    public static final String OSM_URL_TEMPLATE = "https://tile.openstreetmap.org/{z}/{x}/{y}.png";

    /** The attribution the OpenStreetMap tiles require. */
    public static final String OSM_ATTRIBUTION = "© OpenStreetMap contributors";

    /** The default User-Agent. */
    public static final String DEFAULT_USER_AGENT = "gpx2web/1.0 (+https://github.com/glandais/gpx2web)";

    /** Validates the settings. */
    public TileServerConfig {
        Objects.requireNonNull(urlTemplate, "urlTemplate");
        for (String p : List.of("{z}", "{x}", "{y}")) {
            if (!urlTemplate.contains(p)) {
                throw new IllegalArgumentException("tile URL template must contain " + p + ": " + urlTemplate);
            }
        }
        subdomains = List.copyOf(Objects.requireNonNull(subdomains, "subdomains"));
        if (urlTemplate.contains("{s}") && subdomains.isEmpty()) {
            throw new IllegalArgumentException("tile URL template has {s} but no subdomains are given: " + urlTemplate);
        }
        if (userAgent == null || userAgent.isBlank()) {
            throw new IllegalArgumentException("a User-Agent is required by tile servers' usage policies");
        }
        attribution = attribution == null ? "" : attribution;
        Checks.check(
                minZoom >= 0 && maxZoom <= 24 && minZoom <= maxZoom,
                "the zoom range minZoom..maxZoom",
                "within 0..24 with minZoom <= maxZoom",
                minZoom + ".." + maxZoom);
        Checks.positive("connectTimeout", connectTimeout);
        Checks.positive("requestTimeout", requestTimeout);
        Checks.inRange("parallelism", parallelism, 1, 16);
        if (offline && cacheDir == null) {
            throw new IllegalArgumentException("offline mode needs a cache directory");
        }
        HttpTileFetcher.checkMaxBytes(maxTileBytes);
        Objects.requireNonNull(mapDeadline, "mapDeadline");
        Checks.positive("mapDeadline", mapDeadline);
    }

    /** The settings of earlier versions (before the map deadline): 60 s per map. */
    public TileServerConfig(
            String urlTemplate,
            List<String> subdomains,
            String userAgent,
            String attribution,
            int minZoom,
            int maxZoom,
            Duration connectTimeout,
            Duration requestTimeout,
            int parallelism,
            Path cacheDir,
            boolean offline,
            int maxTileBytes) {
        this(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                maxTileBytes,
                DEFAULT_MAP_DEADLINE);
    }

    /**
     * The settings of earlier versions (before the tile byte cap): 4 MiB per tile at most.
     */
    public TileServerConfig(
            String urlTemplate,
            List<String> subdomains,
            String userAgent,
            String attribution,
            int minZoom,
            int maxZoom,
            Duration connectTimeout,
            Duration requestTimeout,
            int parallelism,
            Path cacheDir,
            boolean offline) {
        this(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                HttpTileFetcher.DEFAULT_MAX_TILE_BYTES);
    }

    /**
     * The OpenStreetMap standard layer: zoom 0–19, two tiles at a time, 10 s to connect, 30 s per
     * tile, no disk cache (add one with {@link #withCacheDir}).
     *
     * @return the settings
     */
    public static TileServerConfig openStreetMap() {
        return new TileServerConfig(
                OSM_URL_TEMPLATE,
                List.of(),
                DEFAULT_USER_AGENT,
                OSM_ATTRIBUTION,
                0,
                19,
                Duration.ofSeconds(10),
                Duration.ofSeconds(30),
                2,
                null,
                false,
                HttpTileFetcher.DEFAULT_MAX_TILE_BYTES,
                DEFAULT_MAP_DEADLINE);
    }

    /**
     * The URL of one tile.
     *
     * @param zoom the zoom level
     * @param x the tile column
     * @param y the tile row
     * @return the URL
     */
    public String url(int zoom, int x, int y) {
        String u = urlTemplate
                .replace("{z}", Integer.toString(zoom))
                .replace("{x}", Integer.toString(x))
                .replace("{y}", Integer.toString(y));
        if (u.contains("{s}")) {
            u = u.replace("{s}", subdomains.get(Math.floorMod(x + y, subdomains.size())));
        }
        return u;
    }

    /**
     * @param template a new URL template
     * @param subdomainList the values for {@code {s}}, empty when the template has none
     * @return a copy with that template and subdomains (the attribution is kept: set it too)
     */
    public TileServerConfig withUrlTemplate(String template, List<String> subdomainList) {
        return new TileServerConfig(
                template,
                subdomainList,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy with that User-Agent */
    public TileServerConfig withUserAgent(String ua) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                ua,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy with that attribution text ({@code ""} for none) */
    public TileServerConfig withAttribution(String text) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                text,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy with that zoom range */
    public TileServerConfig withZoomRange(int min, int max) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                min,
                max,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy with those timeouts */
    public TileServerConfig withTimeouts(Duration connect, Duration request) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connect,
                request,
                parallelism,
                cacheDir,
                offline,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy fetching that many tiles at once */
    public TileServerConfig withParallelism(int threads) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                threads,
                cacheDir,
                offline,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy with that disk cache root ({@code null} for none) */
    public TileServerConfig withCacheDir(Path dir) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                dir,
                offline,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy in or out of offline mode */
    public TileServerConfig withOffline(boolean off) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                off,
                maxTileBytes,
                mapDeadline);
    }

    /** @return a copy refusing tile bodies and cached files larger than that many bytes */
    public TileServerConfig withMaxTileBytes(int bytes) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                bytes,
                mapDeadline);
    }

    /** @return a copy with another deadline for the tiles of one map, positive */
    public TileServerConfig withMapDeadline(Duration deadline) {
        return new TileServerConfig(
                urlTemplate,
                subdomains,
                userAgent,
                attribution,
                minZoom,
                maxZoom,
                connectTimeout,
                requestTimeout,
                parallelism,
                cacheDir,
                offline,
                maxTileBytes,
                deadline);
    }
}
