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
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.feature.FeaturePipeline;
import org.rigidparts.feature.FeatureResult;
import org.rigidparts.imagej.CaseFiles;
import org.rigidparts.imagej.ImagePoints;
import org.rigidparts.imagej.ResultFiles;
import org.rigidparts.imagej.Sample;
import org.rigidparts.imagej.StackFiles;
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
        SegmentationOptions parsed = OptionFlags.parse(a);
        SegmentationOptions options = a.options.containsKey("time-limit") ? parsed
                : parsed.toBuilder().timeLimitSeconds(SegmentationOptions.BATCH_TIME_LIMIT).build();
        File outDir = new File(a.get("out", "rigid-parts-out"));
        int threads = EvaluateCommand.threads(a);
        List<String> inputs = a.positional;
        boolean debug = a.has("debug");
        // a single stack gets the threads for its own runs from RANSAC's runners-up instead
        SegmentationOptions perJob = inputs.size() <= 1 ? options.toBuilder().threads(threads).build() : options;
        Batch batch = new Batch(err, a.has("verbose"), outDir, String.join(" ", argv));
        List<Batch.Item<Outcome>> items = new ArrayList<>();
        if (inputs.isEmpty()) {
            items.add(new Batch.Item<>("sample " + SAMPLE_NAME + ".tif", SAMPLE_NAME,
                    () -> segment(Batch.read(Sample::open), method, perJob, debug)));
        }
        for (String path : inputs) {
            File f = new File(path);
            items.add(new Batch.Item<>(path, CaseFiles.stem(f),
                    () -> segment(Batch.read(() -> StackFiles.open(f)), method, perJob, debug)));
        }
        Report report = new Report(a.has("verbose"), a.has("profile"), debug, outDir);
        batch.run(items, threads, (item, outcome) -> report(item, outcome, options, report));
        return batch.finish(items.size());
    }

    /** What segmenting one stack gave. */
    private static final class Outcome {
        final Segmentation segmentation;
        /** What the feature method saw, for --debug; null for the linear method. */
        final FeatureResult feature;
        final int width;
        final int height;
        final long millis;

        Outcome(Segmentation segmentation, FeatureResult feature, int width, int height, long millis) {
            this.segmentation = segmentation;
            this.feature = feature;
            this.width = width;
            this.height = height;
            this.millis = millis;
        }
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

    /** @param debug whether to keep what the feature method saw, for its debug pictures */
    private static Outcome segment(ImagePlus imp, Method method, SegmentationOptions options, boolean debug) {
        long t0 = System.nanoTime();
        ImagePoints.Reading reading = ImagePoints.read(imp);
        PointSet[] poses = reading.poses();
        FeatureResult feature = null;
        Segmentation s;
        if (method == Method.FEATURE) {
            feature = FeaturePipeline.analyse(poses[0], poses[1], options, ProgressListener.NONE);
            s = feature.segmentation();
        } else {
            s = RigidParts.segment(poses[0], poses[1], method, options);
        }
        s = s.withInput(reading.input());
        return new Outcome(s, debug ? feature : null, imp.getWidth(), imp.getHeight(),
                (System.nanoTime() - t0) / 1_000_000);
    }

    /** Writes one input's files and prints its line; a file that cannot be written is that input's failure. */
    private void report(Batch.Item<Outcome> item, Outcome o, SegmentationOptions options, Report report) {
        Segmentation s = o.segmentation;
        if (report.verbose || !s.input().note().isEmpty()) {
            out.println("  " + s.input().describe());
        }
        if (report.verbose) {
            out.println("  " + options.describe(s.resolution(), s.scale()));
        }
        if (report.verbose || report.profile) {
            for (java.util.Map.Entry<String, Double> e : s.stageMillis().entrySet()) {
                out.printf(Locale.ROOT, "  %-24s %9.1f ms%n", e.getKey(), e.getValue());
            }
        }
        try {
            ResultFiles.write(s, item.stem, o.width, o.height, report.outDir);
            if (report.debug && o.feature != null) {
                DebugPictures.write(o.feature, o.width, o.height, new File(report.outDir, item.stem + "-matches.png"),
                        new File(report.outDir, item.stem + "-aligned.png"));
            }
        } catch (IOException e) {
            throw new InputException("Cannot write the results into " + report.outDir + ": " + e.getMessage() + ".");
        }
        out.printf(Locale.ROOT, "%s: %d parts, %d joints%s%s, %d ms -> %s%n", item.label, s.parts().size(),
                s.joints().size(), s.input().note(), s.confidenceNote(), o.millis,
                new File(report.outDir, item.stem + "-*"));
    }
}
