package org.rigidparts.cli;

import ij.ImagePlus;
import ij.ImageStack;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicLongArray;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.generate.FuzzCase;
import org.rigidparts.generate.FuzzCases;
import org.rigidparts.imagej.FuzzImages;
import org.rigidparts.imagej.ImagePoints;

/**
 * Runs fuzz cases through the pipelines, side by side, and watches them: a
 * run that has not returned long after its time limit is a hang, anything
 * thrown but an InputException is a crash, and a stack whose pixels changed
 * is a broken promise. Used by {@code fuzz} and by the fuzz test.
 */
final class FuzzRunner {
    /** A run counts as hung this long after its time limit, seconds. */
    static final double HANG_GRACE = 30;
    private static final long SAMPLE_MILLIS = 25;

    /** What one method did on one case. */
    static final class Run {
        final Method method;
        /** "ok", "refused", "crash", "hang" or "changed input". */
        String outcome;
        /** The refusal's sentence, or the crash's exception and first frame. */
        String detail = "";
        Throwable thrown;
        int parts;
        boolean stopped;
        long millis;

        Run(Method method) {
            this.method = method;
        }
    }

    /** One case and its runs. */
    static final class Result {
        final int index;
        final FuzzCase fuzzCase;
        final List<Run> runs = new ArrayList<>();
        /** Object points of both slices, as loaded; 0 when loading refused. */
        long points;
        /** The most heap in use seen while the case ran (with others beside it), bytes. */
        long heap;

        Result(int index, FuzzCase fuzzCase) {
            this.index = index;
            this.fuzzCase = fuzzCase;
        }
    }

    private final long seed;
    private final List<Method> methods;
    private final SegmentationOptions options;
    private final int threads;

    FuzzRunner(long seed, List<Method> methods, SegmentationOptions options, int threads) {
        this.seed = seed;
        this.methods = methods;
        this.options = options;
        this.threads = threads;
    }

    /** Listener for each finished case, in index order. */
    interface Sink {
        void accept(Result r);
    }

    /** Runs cases {@code first} to {@code first + count - 1}. */
    void run(int first, int count, Sink sink) {
        ThreadFactory daemons = r -> {
            Thread t = new Thread(r, "fuzz");
            t.setDaemon(true); // a hung run must not keep the JVM alive
            return t;
        };
        // more threads than runs side by side: a hung run keeps its thread
        ExecutorService pool = Executors.newCachedThreadPool(daemons);
        MemoryMXBean memory = ManagementFactory.getMemoryMXBean();
        long hangNanos = (long) ((options.timeLimitSeconds() + HANG_GRACE) * 1e9);
        try {
            List<Result> results = new ArrayList<>();
            List<Future<?>> pending = new ArrayList<>();
            AtomicLongArray started = new AtomicLongArray(count);
            int next = 0, hung = 0;
            for (int k = 0; k < count; k++) {
                // keep {@code threads} cases running, not counting hung ones
                while (next < count && next - k < threads + hung) {
                    int index = first + next;
                    Result r = new Result(index, FuzzCases.draw(seed, index));
                    results.add(r);
                    final int slot = next;
                    pending.add(pool.submit(() -> {
                        started.set(slot, System.nanoTime());
                        runCase(r);
                    }));
                    next++;
                }
                Result r = results.get(k);
                Future<?> f = pending.get(k);
                while (!f.isDone()) {
                    long used = memory.getHeapMemoryUsage().getUsed();
                    for (int j = k; j < next; j++) {
                        results.get(j).heap = Math.max(results.get(j).heap, used);
                    }
                    long since = started.get(k);
                    if (since != 0 && System.nanoTime() - since > hangNanos) {
                        markHung(r);
                        hung++;
                        break;
                    }
                    sleep();
                }
                sink.accept(r);
                results.set(k, null);
            }
        } finally {
            pool.shutdownNow();
        }
    }

    private void markHung(Result r) {
        synchronized (r) {
            Run last = r.runs.isEmpty() ? null : r.runs.get(r.runs.size() - 1);
            if (last == null || last.outcome != null) {
                last = new Run(methods.get(Math.min(r.runs.size(), methods.size() - 1)));
                r.runs.add(last);
            }
            last.outcome = "hang";
            last.detail = "no result " + (int) HANG_GRACE + " s after its time limit";
        }
    }

    private static void sleep() {
        try {
            Thread.sleep(SAMPLE_MILLIS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void runCase(Result r) {
        ImagePlus imp = FuzzImages.image(r.fuzzCase);
        long before = pixelHash(imp);
        for (Method m : methods) {
            Run run = new Run(m);
            synchronized (r) {
                r.runs.add(run);
            }
            long t0 = System.nanoTime();
            try {
                PointSet[] poses = ImagePoints.fromStack(imp);
                r.points = poses[0].size() + poses[1].size();
                Segmentation s = RigidParts.segment(poses[0], poses[1], m, options);
                run.parts = s.parts().size();
                run.stopped = s.stoppedAtTimeLimit();
                run.outcome = "ok";
            } catch (InputException e) {
                run.outcome = "refused";
                run.detail = e.getMessage();
            } catch (Throwable e) { // everything else is what the campaign looks for
                run.outcome = "crash";
                run.thrown = e;
                StackTraceElement[] at = e.getStackTrace();
                run.detail = e + (at.length > 0 ? " at " + at[0] : "");
            }
            run.millis = (System.nanoTime() - t0) / 1_000_000;
        }
        if (pixelHash(imp) != before) {
            Run changed = new Run(methods.get(0));
            changed.outcome = "changed input";
            changed.detail = "the stack's pixels differ after the runs";
            synchronized (r) {
                r.runs.add(changed);
            }
        }
    }

    /** A hash of every pixel of every slice, to tell that the runs left the image as it was. */
    static long pixelHash(ImagePlus imp) {
        ImageStack s = imp.getStack();
        long h = 1125899906842597L;
        for (int slice = 1; slice <= s.getSize(); slice++) {
            Object pixels = s.getPixels(slice);
            if (pixels instanceof byte[]) {
                for (byte v : (byte[]) pixels) {
                    h = 31 * h + v;
                }
            } else if (pixels instanceof short[]) {
                for (short v : (short[]) pixels) {
                    h = 31 * h + v;
                }
            } else {
                for (int v : (int[]) pixels) {
                    h = 31 * h + v;
                }
            }
        }
        return h;
    }
}
