package org.rigidparts.core;

/**
 * Receives progress from a pipeline. The ImageJ plugin maps it to
 * IJ.showStatus / IJ.showProgress; the CLI ignores it or logs it.
 */
public interface ProgressListener {
    ProgressListener NONE = (stage, fraction) -> { };

    /**
     * @param stage short human-readable name of the current stage
     * @param fraction overall progress in [0, 1]
     */
    void progress(String stage, double fraction);

    /** Polled between stages; a true answer makes the pipeline stop with {@link CancelledException}. */
    default boolean isCancelled() {
        return false;
    }
}
