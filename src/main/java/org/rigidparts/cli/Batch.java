package org.rigidparts.cli;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import org.rigidparts.io.FailureReport;

/**
 * The inputs of one command run on a pool, one input per thread, each on its
 * own: whatever one input throws is caught and reported on its own line, and
 * the others still run and are reported, in the order given. Inputs are read
 * inside their task, one at a time (see {@link #read}), so a folder of large
 * stacks is never all in memory at once.
 */
final class Batch {
    private static final Object READ_LOCK = new Object();
    static final String MEMORY_HINT = "give it more with java -Xmx";

    private final PrintStream err;
    private final boolean verbose;
    /** Where {@code <stem>-error.txt} goes for an internal error. */
    private final File errorDir;
    private final String options;
    private int failed;

    /**
     * @param errorDir where a bug's {@code <stem>-error.txt} is written
     * @param options the options in words, for that file
     */
    Batch(PrintStream err, boolean verbose, File errorDir, String options) {
        this.err = err;
        this.verbose = verbose;
        this.errorDir = errorDir;
        this.options = options;
    }

    /** Reads an input with ImageJ, whose readers share state: one at a time. */
    static <T> T read(Callable<T> reader) throws Exception {
        synchronized (READ_LOCK) {
            return reader.call();
        }
    }

    /** One input: its name for messages, the stem of its files, and the work. */
    static final class Item<T> {
        final String label;
        final String stem;
        final Callable<T> work;

        Item(String label, String stem, Callable<T> work) {
            this.label = label;
            this.stem = stem;
            this.work = work;
        }
    }

    /** What to do with each input's result, in input order, as soon as it and those before it are done. */
    interface Report<T> {
        void accept(Item<T> item, T result) throws Exception;
    }

    /**
     * Runs every item on {@code threads} threads and hands each result to
     * {@code report} in input order; an item that fails, or whose report
     * fails, gets its line instead. With more than one item, a line on the
     * error stream says when each starts, so a slow input shows as the one
     * still running.
     */
    <T> void run(List<Item<T>> items, int threads, Report<T> report) {
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, Math.min(threads, items.size())));
        AtomicInteger started = new AtomicInteger();
        try {
            List<Future<T>> pending = new ArrayList<>();
            for (Item<T> item : items) {
                pending.add(pool.submit(() -> {
                    int k = started.incrementAndGet();
                    if (items.size() > 1) {
                        err.println("rigid-parts: [" + k + "/" + items.size() + "] " + item.label);
                    }
                    return item.work.call();
                }));
            }
            for (int k = 0; k < items.size(); k++) {
                Item<T> item = items.get(k);
                T result = await(item, pending.get(k));
                pending.set(k, null); // its result is reported: let it go
                if (result != null) {
                    try {
                        report.accept(item, result);
                    } catch (Exception | OutOfMemoryError | StackOverflowError e) {
                        fail(item.label, item.stem, e);
                    }
                }
            }
        } finally {
            pool.shutdownNow();
        }
    }

    private <T> T await(Item<T> item, Future<T> f) {
        try {
            return f.get();
        } catch (ExecutionException e) {
            fail(item.label, item.stem, e.getCause());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            fail(item.label, item.stem, e);
        }
        return null;
    }

    /**
     * Reports one input's failure on one line; a bug also gets its trace in
     * {@code <stem>-error.txt} (and on the error stream with --verbose).
     */
    void fail(String label, String stem, Throwable t) {
        failed++;
        FailureReport r = FailureReport.of(t);
        String sentence = r.sentence(MEMORY_HINT);
        // a reader's sentence names the file already
        String line = "rigid-parts: " + (sentence.contains(label) ? "" : label + ": ") + sentence;
        if (r.kind() == FailureReport.Kind.INTERNAL) {
            try {
                File f = r.write(errorDir, stem, label, options);
                line += "; the details are in " + f + ": please report it with the input file.";
            } catch (IOException e) {
                line += "; its details could not be written (" + e.getMessage() + ").";
            }
        }
        err.println(line);
        if (verbose && r.kind() != FailureReport.Kind.INPUT) {
            err.print(r.trace());
        }
    }

    int failures() {
        return failed;
    }

    /** With several inputs, a last line where some failed; returns the exit status. */
    int finish(int inputs) {
        if (failed > 0 && inputs > 1) {
            err.println("rigid-parts: " + failed + " of " + inputs + (inputs == 1 ? " input" : " inputs")
                    + " failed.");
        }
        return failed == 0 ? 0 : 1;
    }
}
