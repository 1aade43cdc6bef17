package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

/**
 * Runs a search's independent jobs (runs from RANSAC's runners-up, reseeding
 * runs) in their order, on this thread or side by side; either way each
 * job's result is the same, and the results come back in the jobs' order.
 */
final class Jobs {
    private Jobs() {
    }

    /** The results of the jobs, run one after the other on this thread. */
    static <T> List<T> inOrder(List<Callable<T>> jobs) {
        List<T> out = new ArrayList<>();
        for (Callable<T> job : jobs) {
            try {
                out.add(job.call());
            } catch (RuntimeException e) {
                throw e;
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        }
        return out;
    }

    /** The results of the jobs in their order, run on that many threads. */
    static <T> List<T> sideBySide(List<Callable<T>> jobs, int threads) {
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(threads, job -> {
            Thread t = new Thread(job, "rigid-parts search");
            t.setDaemon(true);
            return t;
        });
        try {
            List<java.util.concurrent.Future<T>> pending = new ArrayList<>();
            for (Callable<T> job : jobs) {
                pending.add(pool.submit(job));
            }
            List<T> out = new ArrayList<>();
            for (java.util.concurrent.Future<T> f : pending) {
                out.add(f.get());
            }
            return out;
        } catch (java.util.concurrent.ExecutionException e) {
            Throwable cause = e.getCause();
            throw cause instanceof RuntimeException ? (RuntimeException) cause : new IllegalStateException(cause);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new org.rigidparts.core.CancelledException();
        } finally {
            pool.shutdownNow();
        }
    }
}
