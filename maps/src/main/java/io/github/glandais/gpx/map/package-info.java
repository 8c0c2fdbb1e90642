/**
 * Static maps: a track drawn over web map tiles ({@code TileMapProducer}), an elevation map from
 * Mapterhorn tiles ({@code ElevationMapProducer}) and an elevation profile chart.
 */
package io.github.glandais.gpx.map;
