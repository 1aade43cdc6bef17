package org.rigidparts.cli;

import ij.ImagePlus;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.imagej.CaseFiles;
import org.rigidparts.imagej.ImagePoints;
import org.rigidparts.imagej.ResultFiles;
import org.rigidparts.imagej.Sample;
import org.rigidparts.imagej.StackFiles;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.feature.FeaturePipeline;
import org.rigidparts.feature.FeatureResult;
import org.rigidparts.render.DebugPictures;

/** {@code segment}: label stacks, CSV tables and overlay pictures for each input stack. */
final class SegmentCommand extends Command {
    static final String SAMPLE_NAME = Sample.NAME;

    SegmentCommand(PrintStream out, PrintStream err) {
        super(out, err);
    }

    @Override
    int execute(String[] argv) {
        Args a = Args.parse(argv, 1, OptionFlags.with("method", "out", "threads"),
                new HashSet<>(Arrays.asList("verbose", "debug", "profile")));
        Method method = Method.parse(a.get("method", "feature"));
        SegmentationOptions options = OptionFlags.parse(a);
        File outDir = new File(a.get("out", "rigid-parts-out"));
        Report report = new Report(a.has("verbose"), a.has("profile"), a.has("debug"), outDir);
        int threads = EvaluateCommand.threads(a);
        int failures = 0;
        // Stacks are read one after the other (ImageJ's readers share state), segmented in
        // parallel, one stack per thread, and written and reported in the input order.
        List<Job> jobs = new ArrayList<>();
        if (a.positional.isEmpty()) {
            jobs.add(new Job("sample " + SAMPLE_NAME + ".tif", SAMPLE_NAME, Sample.open()));
        }
        for (String path : a.positional) {
            File f = new File(path);
            try {
                jobs.add(new Job(path, CaseFiles.stem(f), StackFiles.open(f)));
            } catch (InputException e) {
                err.println("rigid-parts: " + e.getMessage());
                failures++;
            }
        }
        // a single stack gets the threads for its own runs from RANSAC's runners-up instead
        SegmentationOptions perJob = jobs.size() == 1 ? options.toBuilder().threads(threads).build() : options;
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, Math.max(1, jobs.size())));
        try {
            List<Future<Outcome>> pending = new ArrayList<>();
            for (Job job : jobs) {
                pending.add(pool.submit(() -> segment(job, method, perJob)));
            }
            for (int k = 0; k < jobs.size(); k++) {
                failures += report(jobs.get(k), await(pending.get(k)), options, report) ? 0 : 1;
            }
        } finally {
            pool.shutdownNow();
        }
        return failures == 0 ? 0 : 1;
    }

    /** One input stack. */
    private static final class Job {
        final String label;
        final String stem;
        final ImagePlus imp;

        Job(String label, String stem, ImagePlus imp) {
            this.label = label;
            this.stem = stem;
            this.imp = imp;
        }
    }

    /** What segmenting one stack gave: a result or the one-sentence reason it failed. */
    private static final class Outcome {
        Segmentation segmentation;
        FeatureResult feature;
        long millis;
        String failure;
    }

    private static final class Report {
        final boolean verbose;
        final boolean profile;
        final boolean debug;
        final File outDir;

        Report(boolean verbose, boolean profile, boolean debug, File outDir) {
            this.verbose = verbose;
            this.profile = profile;
            this.debug = debug;
            this.outDir = outDir;
        }
    }

    private static Outcome segment(Job job, Method method, SegmentationOptions options) {
        Outcome o = new Outcome();
        try {
            long t0 = System.nanoTime();
            PointSet[] poses = ImagePoints.fromStack(job.imp);
            if (method == Method.FEATURE) {
                o.feature = FeaturePipeline.analyse(poses[0], poses[1], options, ProgressListener.NONE);
                o.segmentation = o.feature.segmentation();
            } else {
                o.segmentation = RigidParts.segment(poses[0], poses[1], method, options);
            }
            o.millis = (System.nanoTime() - t0) / 1_000_000;
        } catch (InputException e) {
            o.failure = e.getMessage();
        } catch (OutOfMemoryError e) {
            o.failure = "too large for memory; give Java more with -Xmx.";
        }
        return o;
    }

    private static Outcome await(Future<Outcome> f) {
        try {
            return f.get();
        } catch (ExecutionException e) {
            throw new IllegalStateException(e.getCause());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }

    private boolean report(Job job, Outcome o, SegmentationOptions options, Report report) {
        if (o.failure != null) {
            err.println("rigid-parts: " + job.label + ": " + o.failure);
            return false;
        }
        Segmentation s = o.segmentation;
        try {
            if (report.verbose) {
                out.println("  " + options.describe(s.resolution(), s.scale()));
            }
            if (report.verbose || report.profile) {
                for (java.util.Map.Entry<String, Double> e : s.stageMillis().entrySet()) {
                    out.printf(Locale.ROOT, "  %-24s %9.1f ms%n", e.getKey(), e.getValue());
                }
            }
            ResultFiles.write(s, job.stem, job.imp.getWidth(), job.imp.getHeight(), report.outDir);
            if (report.debug && o.feature != null) {
                DebugPictures.write(o.feature, job.imp.getWidth(), job.imp.getHeight(),
                        new File(report.outDir, job.stem + "-matches.png"),
                        new File(report.outDir, job.stem + "-aligned.png"));
            }
        } catch (IOException e) {
            err.println("rigid-parts: " + job.label + ": cannot write the results: " + e.getMessage() + ".");
            return false;
        }
        out.printf(Locale.ROOT, "%s: %d parts, %d joints%s, %d ms -> %s%n", job.label, s.parts().size(),
                s.joints().size(), s.confidenceNote(), o.millis, new File(report.outDir, job.stem + "-*"));
        return true;
    }
}
