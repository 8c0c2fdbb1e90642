package io.github.glandais.gpx.map.mercator;

/** The size and centre of a {@link GeoBounds} at one zoom, world pixels. */
final class Content {
    final double widthPx;
    final double heightPx;
    final double centerXPx;
    final double centerYPx;

    private Content(double widthPx, double heightPx, double centerXPx, double centerYPx) {
        this.widthPx = widthPx;
        this.heightPx = heightPx;
        this.centerXPx = centerXPx;
        this.centerYPx = centerYPx;
    }

    static Content of(GeoBounds b, int zoom) {
        double west = WebMercator.lonToX(b.westDeg(), zoom);
        double east = WebMercator.lonToX(b.eastDeg(), zoom);
        double north = WebMercator.latToY(b.northDeg(), zoom);
        double south = WebMercator.latToY(b.southDeg(), zoom);
        return new Content(east - west, south - north, (west + east) / 2, (north + south) / 2);
    }
}
