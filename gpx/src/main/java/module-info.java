/**
 * GPX cycling tools: the path model, GPX/FIT/JSON/CSV input and output, resampling, smoothing,
 * ascent, climbs, Douglas-Peucker, the Mapterhorn elevation fix and the batch runner.
 *
 * <p>Exports the API packages only; {@code io.github.glandais.gpx.util} (atomic writes, argument
 * checks) is shared with the other gpx2web modules and exported to them alone.
 */
module io.github.glandais.gpx2web.gpx {
    requires transitive java.desktop; // the tile layer returns BufferedImages
    requires java.net.http;
    requires java.xml;
    // the StAX parser of the GPX and TCX readers; without it they use the JDK's (same results)
    requires static com.fasterxml.aalto;
    requires com.fasterxml.jackson.core;
    requires com.github.benmanes.caffeine;
    requires com.twelvemonkeys.imageio.webp;
    requires fit;
    requires org.slf4j;

    // binds Aalto's XMLInputFactory on the module path, so that the reader finds it there
    uses javax.xml.stream.XMLInputFactory;

    exports io.github.glandais.gpx.analysis;
    exports io.github.glandais.gpx.batch;
    exports io.github.glandais.gpx.climb;
    exports io.github.glandais.gpx.data;
    exports io.github.glandais.gpx.elevation;
    exports io.github.glandais.gpx.elevation.fix;
    exports io.github.glandais.gpx.filter;
    exports io.github.glandais.gpx.io;
    exports io.github.glandais.gpx.io.fit;
    exports io.github.glandais.gpx.io.read;
    exports io.github.glandais.gpx.io.write;
    exports io.github.glandais.gpx.tile;
    exports io.github.glandais.gpx.util to
            io.github.glandais.gpx2web.hr,
            io.github.glandais.gpx2web.virtual,
            io.github.glandais.gpx2web.maps;
}
