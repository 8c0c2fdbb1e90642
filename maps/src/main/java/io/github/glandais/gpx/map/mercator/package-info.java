/**
 * Web-Mercator geometry for static maps: {@link io.github.glandais.gpx.map.mercator.WebMercator}
 * (degrees ↔ world pixels ↔ tiles at a zoom), {@link io.github.glandais.gpx.map.mercator.GeoBounds}
 * (the box of a track, across the antimeridian when needed), {@link
 * io.github.glandais.gpx.map.mercator.Framing} (choosing the zoom and the image size) and {@link
 * io.github.glandais.gpx.map.mercator.MapFrame} (the resulting window, projecting points to image
 * pixels).
 *
 * <pre>{@code
 * GeoBounds bounds = GeoBounds.of(gpx);
 * MapFrame frame = Framing.fitWithin(1024).frame(bounds, 0, 18);
 * double x = frame.xPx(5.2783), y = frame.yPx(44.1739);   // image pixels
 * int tileX = WebMercator.tileX(5.2783, 11);                // 1054
 * }</pre>
 */
package io.github.glandais.gpx.map.mercator;
