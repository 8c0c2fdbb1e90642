/**
 * Batch conversion: one {@link io.github.glandais.gpx.batch.BatchOperation} applied to many GPX/FIT
 * files on a bounded thread pool by a {@link io.github.glandais.gpx.batch.BatchRunner}, with per-file
 * failures collected, a progress callback and a {@link io.github.glandais.gpx.batch.BatchSummary}.
 * Outputs are named after their inputs and written atomically.
 *
 * <pre>{@code
 * BatchRunner runner = new BatchRunner(); // one thread per core
 * BatchSummary summary = runner.run(
 *         List.of(Path.of("rides")), Path.of("out"), BatchOperations.simplify(3.0));
 * for (BatchFailure f : summary.failures()) {
 *     System.err.println(f.file() + ": " + f.message());
 * }
 * }</pre>
 *
 * <p>Every class here is immutable or thread-safe; a runner can be shared.
 */
package io.github.glandais.gpx.batch;
