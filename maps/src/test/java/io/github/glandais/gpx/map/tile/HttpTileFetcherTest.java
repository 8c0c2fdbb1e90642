package io.github.glandais.gpx.map.tile;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.glandais.gpx.map.testsupport.LocalTileServer;
import io.github.glandais.gpx.map.testsupport.LocalTileServer.Fault;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.time.Duration;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

class HttpTileFetcherTest {

    static TileServerConfig config(LocalTileServer server) {
        return TileServerConfig.openStreetMap()
                .withUrlTemplate(server.template(), List.of())
                .withUserAgent("fetcher-test/1")
                .withTimeouts(Duration.ofSeconds(5), Duration.ofMillis(2500));
    }

    @Test
    void fetchesTheTileWithTheUserAgent() throws IOException {
        try (LocalTileServer server = LocalTileServer.coded()) {
            byte[] png = new HttpTileFetcher(config(server)).fetch(11, 1054, 743);
            assertNotNull(ImageIO.read(new ByteArrayInputStream(png)));
            assertEquals(List.of("fetcher-test/1"), server.userAgents());
            assertEquals(List.of("/tiles/11/1054/743.png"), server.paths());
        }
    }

    @Test
    void nonSuccessStatusesAreErrorsNamingTheUrl() {
        try (LocalTileServer server = LocalTileServer.coded()) {
            server.fault(5, 1, 2, Fault.NOT_FOUND);
            server.fault(5, 1, 3, Fault.SERVER_ERROR);
            HttpTileFetcher fetcher = new HttpTileFetcher(config(server));
            TileFetchException e404 = assertThrows(TileFetchException.class, () -> fetcher.fetch(5, 1, 2));
            assertEquals(404, e404.getStatusCode());
            assertEquals(config(server).url(5, 1, 2), e404.getUrl());
            assertTrue(e404.getMessage().contains("/tiles/5/1/2.png"));
            assertEquals(
                    500,
                    assertThrows(TileFetchException.class, () -> fetcher.fetch(5, 1, 3))
                            .getStatusCode());
        }
    }

    @Test
    void aSlowServerTimesOut() {
        try (LocalTileServer server = LocalTileServer.coded()) {
            server.fault(5, 1, 2, Fault.TIMEOUT);
            IOException e = assertThrows(IOException.class, () -> new HttpTileFetcher(config(server)).fetch(5, 1, 2));
            assertTrue(
                    e.getMessage().contains("Timeout") && e.getMessage().contains("/tiles/5/1/2.png"), e.getMessage());
        }
    }
}
