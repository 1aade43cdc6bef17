package org.rigidparts.core;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Wall time per pipeline stage, for --verbose and --profile; also reports
 * progress, checks for cancel and holds the run's deadline.
 */
public final class StageTimer {
    private final Map<String, Double> millis = new LinkedHashMap<>();
    private final ProgressListener progress;
    private final Deadline deadline;
    private String current;
    private long start;
    /** The furthest fraction reported: progress never runs back. */
    private double reached;

    public StageTimer(ProgressListener progress) {
        this(progress, Deadline.NONE);
    }

    public StageTimer(ProgressListener progress, Deadline deadline) {
        this.progress = progress;
        this.deadline = deadline;
    }

    /** Whether the run's time is up: optional searches then leave out what is left. */
    public boolean outOfTime() {
        return deadline.passed();
    }

    public Deadline deadline() {
        return deadline;
    }

    /**
     * Ends the running stage, if any, and starts the next. A later search that
     * runs the earlier stages again (on one thread) reports them by name at
     * the fraction already reached, so that a progress bar never moves back.
     */
    public void begin(String stage, double fraction) {
        end();
        if (progress.isCancelled()) {
            throw new CancelledException();
        }
        reached = Math.max(reached, fraction);
        progress.progress(stage, reached);
        current = stage;
        start = System.nanoTime();
    }

    public void end() {
        if (current != null) {
            double ms = (System.nanoTime() - start) / 1e6;
            millis.merge(current, ms, Double::sum);
            current = null;
        }
    }

    /**
     * A timer for work running beside the main thread: the same cancel flag
     * and deadline, no progress (the main thread reports it), stage times of
     * its own.
     */
    public StageTimer beside() {
        ProgressListener cancelOnly = new ProgressListener() {
            @Override
            public void progress(String stage, double fraction) {
            }

            @Override
            public boolean isCancelled() {
                return progress.isCancelled();
            }
        };
        return new StageTimer(cancelOnly, deadline);
    }

    public Map<String, Double> millis() {
        end();
        return millis;
    }
}
