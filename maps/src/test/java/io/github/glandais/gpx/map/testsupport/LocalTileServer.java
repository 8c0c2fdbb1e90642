package io.github.glandais.gpx.map.testsupport;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;

/**
 * A tile server on 127.0.0.1 (random port) serving generated PNG tiles at {@code
 * /[sub/]tiles/{z}/{x}/{y}.png}, with faults injectable per tile. It records the requests and their
 * User-Agent headers. Never touches the internet.
 */
public final class LocalTileServer implements AutoCloseable {

    /** What a tile request gets instead of its tile. */
    public enum Fault {
        /** HTTP 404 with an HTML body. */
        NOT_FOUND,
        /** HTTP 500 whose body is a valid PNG (an error body must still not be drawn). */
        SERVER_ERROR,
        /** An answer delayed by 10 s, longer than the tests' client timeout. */
        TIMEOUT,
        /** HTTP 200 with a body that is not an image. */
        GARBAGE
    }

    /** Generates the image of a tile. */
    @FunctionalInterface
    public interface TileGenerator {
        /**
         * @return the tile image
         */
        BufferedImage tile(int zoom, int x, int y);
    }

    private static final Pattern PATH = Pattern.compile("^/(?:([a-z0-9]+)/)?tiles/(\\d+)/(\\d+)/(\\d+)\\.png$");

    private final HttpServer server;
    private final ExecutorService executor;
    private final TileGenerator generator;
    private final Map<String, Fault> faults = new ConcurrentHashMap<>();
    private final Map<String, AtomicInteger> requests = new ConcurrentHashMap<>();
    private final List<String> userAgents = new CopyOnWriteArrayList<>();
    private final List<String> paths = new CopyOnWriteArrayList<>();

    /**
     * Starts a server.
     *
     * @param generator the tiles it serves
     */
    public LocalTileServer(TileGenerator generator) {
        this.generator = generator;
        try {
            server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        executor = Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, "local-tile-server");
            t.setDaemon(true);
            return t;
        });
        server.setExecutor(executor);
        server.createContext("/", this::handle);
        server.start();
    }

    /** @return a server of {@link #codedTile} tiles */
    public static LocalTileServer coded() {
        return new LocalTileServer(LocalTileServer::codedTile);
    }

    /** @return a server of {@link #gridTile} tiles (for looking at maps) */
    public static LocalTileServer grid() {
        return new LocalTileServer(LocalTileServer::gridTile);
    }

    /** @return the URL template of the tiles, {@code http://127.0.0.1:port/tiles/{z}/{x}/{y}.png} */
    public String template() {
        return "http://127.0.0.1:" + server.getAddress().getPort() + "/tiles/{z}/{x}/{y}.png";
    }

    /** @return a URL template with a {@code {s}} subdomain path element */
    public String templateWithSubdomains() {
        return "http://127.0.0.1:" + server.getAddress().getPort() + "/{s}/tiles/{z}/{x}/{y}.png";
    }

    /** Makes a tile fail. */
    public void fault(int zoom, int x, int y, Fault fault) {
        faults.put(key(zoom, x, y), fault);
    }

    /** Removes every fault. */
    public void clearFaults() {
        faults.clear();
    }

    /** @return how many times a tile was requested */
    public int requests(int zoom, int x, int y) {
        AtomicInteger n = requests.get(key(zoom, x, y));
        return n == null ? 0 : n.get();
    }

    /** @return the total number of tile requests */
    public int totalRequests() {
        return requests.values().stream().mapToInt(AtomicInteger::get).sum();
    }

    /** @return the User-Agent of every request, in order */
    public List<String> userAgents() {
        return List.copyOf(userAgents);
    }

    /** @return the path of every request, in order */
    public List<String> paths() {
        return List.copyOf(paths);
    }

    private static String key(int zoom, int x, int y) {
        return zoom + "/" + x + "/" + y;
    }

    private void handle(HttpExchange ex) throws IOException {
        try {
            String path = ex.getRequestURI().getPath();
            paths.add(path);
            userAgents.add(String.valueOf(ex.getRequestHeaders().getFirst("User-Agent")));
            Matcher m = PATH.matcher(path);
            if (!m.matches()) {
                send(ex, 400, "text/plain", "bad path".getBytes(StandardCharsets.UTF_8));
                return;
            }
            int z = Integer.parseInt(m.group(2));
            int x = Integer.parseInt(m.group(3));
            int y = Integer.parseInt(m.group(4));
            String key = key(z, x, y);
            requests.computeIfAbsent(key, k -> new AtomicInteger()).incrementAndGet();
            Fault fault = faults.get(key);
            if (fault == null) {
                send(ex, 200, "image/png", png(generator.tile(z, x, y)));
                return;
            }
            switch (fault) {
                case NOT_FOUND ->
                    send(ex, 404, "text/html", "<html>no such tile</html>".getBytes(StandardCharsets.UTF_8));
                case SERVER_ERROR -> send(ex, 500, "image/png", png(solid(Color.MAGENTA)));
                case GARBAGE ->
                    send(ex, 200, "image/png", "<html>rate limited</html>".getBytes(StandardCharsets.UTF_8));
                case TIMEOUT -> {
                    try {
                        Thread.sleep(10_000);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                        return;
                    }
                    send(ex, 200, "image/png", png(generator.tile(z, x, y)));
                }
                default -> throw new IllegalStateException(fault.toString());
            }
        } finally {
            ex.close();
        }
    }

    private static void send(HttpExchange ex, int status, String type, byte[] body) throws IOException {
        ex.getResponseHeaders().set("Content-Type", type);
        ex.sendResponseHeaders(status, body.length);
        try (OutputStream out = ex.getResponseBody()) {
            out.write(body);
        }
    }

    /** @return PNG bytes of an image */
    public static byte[] png(BufferedImage image) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(image, "png", out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }

    private static BufferedImage solid(Color c) {
        BufferedImage img = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(c);
        g.fillRect(0, 0, 256, 256);
        g.dispose();
        return img;
    }

    /**
     * The blue value identifying a tile among its neighbours: {@code (x mod 8) << 5 | (y mod 8) << 2
     * | (z mod 4)}.
     */
    public static int code(int zoom, int x, int y) {
        return ((x & 7) << 5) | ((y & 7) << 2) | (zoom & 3);
    }

    /**
     * A tile whose pixel (u, v) has red = u, green = v and blue = {@link #code}: any map pixel tells
     * which tile and which offset it came from.
     */
    public static BufferedImage codedTile(int zoom, int x, int y) {
        BufferedImage img = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        int b = code(zoom, x, y);
        for (int v = 0; v < 256; v++) {
            for (int u = 0; u < 256; u++) {
                img.setRGB(u, v, (u << 16) | (v << 8) | b);
            }
        }
        return img;
    }

    /** A pale paper tile with a 64 px grid, its border and its z/x/y written in it. */
    public static BufferedImage gridTile(int zoom, int x, int y) {
        BufferedImage img = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        boolean odd = ((x + y) & 1) == 1;
        g.setColor(odd ? new Color(242, 239, 233) : new Color(236, 233, 226));
        g.fillRect(0, 0, 256, 256);
        g.setColor(new Color(214, 210, 202));
        g.setStroke(new BasicStroke(1f));
        for (int k = 64; k < 256; k += 64) {
            g.drawLine(k, 0, k, 255);
            g.drawLine(0, k, 255, k);
        }
        g.setColor(new Color(180, 175, 165));
        g.drawRect(0, 0, 255, 255);
        g.setColor(new Color(160, 155, 145));
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        g.drawString(String.format(Locale.ROOT, "%d/%d/%d", zoom, x, y), 6, 16);
        g.dispose();
        return img;
    }

    @Override
    public void close() {
        server.stop(0);
        executor.shutdownNow();
    }
}
