package org.rigidparts.core;

/** Thrown when a {@link ProgressListener} asked a pipeline to stop. */
public final class CancelledException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public CancelledException() {
        super("cancelled by the user");
    }
}
