package org.rigidparts.cli;

import ij.ImagePlus;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Locale;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.imagej.CaseFiles;
import org.rigidparts.imagej.ImagePoints;
import org.rigidparts.imagej.Sample;
import org.rigidparts.imagej.StackFiles;
import org.rigidparts.io.CsvTables;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.feature.FeaturePipeline;
import org.rigidparts.feature.FeatureResult;
import org.rigidparts.render.DebugPictures;
import org.rigidparts.render.OverlayPicture;

/** {@code segment}: label stacks, CSV tables and overlay pictures for each input stack. */
final class SegmentCommand extends Command {
    static final String SAMPLE_NAME = Sample.NAME;

    SegmentCommand(PrintStream out, PrintStream err) {
        super(out, err);
    }

    @Override
    int execute(String[] argv) {
        Args a = Args.parse(argv, 1, OptionFlags.with("method", "out"), new HashSet<>(Arrays.asList("verbose", "debug")));
        Method method = Method.parse(a.get("method", "feature"));
        SegmentationOptions options = OptionFlags.parse(a);
        File outDir = new File(a.get("out", "rigid-parts-out"));
        boolean verbose = a.has("verbose");
        boolean debug = a.has("debug");
        int failures = 0;
        if (a.positional.isEmpty()) {
            failures += segmentOne("sample " + SAMPLE_NAME + ".tif", SAMPLE_NAME, Sample.open(), method, options,
                    outDir, verbose, debug) ? 0 : 1;
        }
        for (String path : a.positional) {
            File f = new File(path);
            ImagePlus imp;
            try {
                imp = StackFiles.open(f);
            } catch (InputException e) {
                err.println("rigid-parts: " + e.getMessage());
                failures++;
                continue;
            }
            failures += segmentOne(path, CaseFiles.stem(f), imp, method, options, outDir, verbose, debug) ? 0 : 1;
        }
        return failures == 0 ? 0 : 1;
    }

    private boolean segmentOne(String label, String stem, ImagePlus imp, Method method, SegmentationOptions options,
            File outDir, boolean verbose, boolean debug) {
        try {
            long t0 = System.nanoTime();
            PointSet[] poses = ImagePoints.fromStack(imp);
            Segmentation s;
            FeatureResult fr = null;
            if (method == Method.FEATURE) {
                fr = FeaturePipeline.analyse(poses[0], poses[1], options, ProgressListener.NONE);
                s = fr.segmentation();
            } else {
                s = RigidParts.segment(poses[0], poses[1], method, options);
            }
            long ms = (System.nanoTime() - t0) / 1_000_000;
            if (verbose) {
                out.println("  " + options.describe(s.resolution(), s.scale()));
                for (java.util.Map.Entry<String, Double> e : s.stageMillis().entrySet()) {
                    out.printf(Locale.ROOT, "  %-18s %8.1f ms%n", e.getKey(), e.getValue());
                }
            }
            write(s, stem, imp.getWidth(), imp.getHeight(), outDir);
            if (debug && fr != null) {
                DebugPictures.write(fr, imp.getWidth(), imp.getHeight(), new File(outDir, stem + "-matches.png"),
                        new File(outDir, stem + "-aligned.png"));
            }
            out.printf(Locale.ROOT, "%s: %d parts, %d joints%s, %d ms -> %s%n", label, s.parts().size(),
                    s.joints().size(), s.confidenceNote(), ms, new File(outDir, stem + "-*"));
            return true;
        } catch (InputException e) {
            err.println("rigid-parts: " + label + ": " + e.getMessage());
        } catch (OutOfMemoryError e) {
            err.println("rigid-parts: " + label + ": too large for memory; give Java more with -Xmx.");
        } catch (IOException e) {
            err.println("rigid-parts: " + label + ": cannot write the results: " + e.getMessage() + ".");
        }
        return false;
    }

    static void write(Segmentation s, String stem, int width, int height, File outDir) throws IOException {
        StackFiles.save(StackFiles.labelStack(stem + "-labels", width, height, s),
                new File(outDir, stem + "-labels.tif"));
        CsvTables.writeParts(new File(outDir, stem + "-parts.csv"), s);
        CsvTables.writeJoints(new File(outDir, stem + "-joints.csv"), s.joints());
        OverlayPicture.write(s, width, height, new File(outDir, stem + "-overlay.png"));
    }
}
