/**
 * The virtual ride as a batch operation ({@link io.github.glandais.gpx.virtual.batch.VirtualizeOperation})
 * for the {@link io.github.glandais.gpx.batch.BatchRunner}: a folder of routes in, a folder of timed
 * rides (GPX and FIT) out.
 *
 * <pre>{@code
 * new BatchRunner().run(List.of(Path.of("routes")), Path.of("rides"),
 *         new VirtualizeOperation(enhancer, Instant.parse("2025-07-14T08:00:00Z")));
 * }</pre>
 */
package io.github.glandais.gpx.virtual.batch;
