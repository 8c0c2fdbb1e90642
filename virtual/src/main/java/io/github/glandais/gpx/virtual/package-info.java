/**
 * The virtual cyclist: power providers, {@code PowerComputer}, {@code MaxSpeedComputer}, {@code
 * VirtualizeService} and the {@code GPXEnhancer} pipeline riding a route second by second.
 */
package io.github.glandais.gpx.virtual;
