package io.github.glandais.gpx.batch;

/**
 * Receives the progress of a batch. The runner calls it from its worker threads but never
 * concurrently (calls are serialized), so an implementation needs no locking; it should return
 * quickly. An exception thrown here is ignored by the batch.
 */
@FunctionalInterface
public interface BatchProgressListener {

    /** A listener that ignores every event. */
    BatchProgressListener NONE = progress -> {};

    /** @param progress the event */
    void onProgress(BatchProgress progress);
}
