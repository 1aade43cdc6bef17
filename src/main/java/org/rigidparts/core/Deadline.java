package org.rigidparts.core;

import java.util.concurrent.atomic.AtomicBoolean;

/**
 * When a run should stop searching: the optional searches look at it before
 * each step and leave out what would start after it, so the result so far is
 * returned. It remembers whether any step was left out, so that the result
 * can say it stopped at the time limit. Shared by the runs of one
 * segmentation that go side by side.
 */
public final class Deadline {
    /** No time limit. */
    public static final Deadline NONE = new Deadline(Long.MAX_VALUE);

    private final long endNanos;
    private final AtomicBoolean reached = new AtomicBoolean();

    private Deadline(long endNanos) {
        this.endNanos = endNanos;
    }

    /** A limit of {@code seconds} from now; 0 for none. */
    public static Deadline in(double seconds) {
        if (!(seconds >= 0) || Double.isInfinite(seconds)) {
            throw new IllegalArgumentException("a time limit must be a number of seconds of at least 0: " + seconds);
        }
        return seconds == 0 ? new Deadline(Long.MAX_VALUE) : new Deadline(System.nanoTime() + (long) (seconds * 1e9));
    }

    /** Whether the time is up; once true, the run counts as stopped at the time limit. */
    public boolean passed() {
        if (endNanos == Long.MAX_VALUE) {
            return false;
        }
        if (System.nanoTime() - endNanos >= 0) {
            reached.set(true);
            return true;
        }
        return false;
    }

    /** Whether some step was left out because the time was up. */
    public boolean reached() {
        return reached.get();
    }
}
