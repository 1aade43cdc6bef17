package org.rigidparts.core;

import java.util.LinkedHashMap;
import java.util.Map;

/** Wall time per pipeline stage, for --verbose and --profile; also reports progress and checks for cancel. */
public final class StageTimer {
    private final Map<String, Double> millis = new LinkedHashMap<>();
    private final ProgressListener progress;
    private String current;
    private long start;

    public StageTimer(ProgressListener progress) {
        this.progress = progress;
    }

    /** Ends the running stage, if any, and starts the next. */
    public void begin(String stage, double fraction) {
        end();
        if (progress.isCancelled()) {
            throw new CancelledException();
        }
        progress.progress(stage, fraction);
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

    /** The listener's cancel flag without its progress: for work running beside the main thread. */
    public ProgressListener cancelOnly() {
        return new ProgressListener() {
            @Override
            public void progress(String stage, double fraction) {
            }

            @Override
            public boolean isCancelled() {
                return progress.isCancelled();
            }
        };
    }

    public Map<String, Double> millis() {
        end();
        return millis;
    }
}
