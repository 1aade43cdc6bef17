package org.rigidparts.plugin;

import ij.IJ;
import ij.ImagePlus;
import ij.ImageStack;
import ij.WindowManager;
import ij.gui.Overlay;
import ij.measure.ResultsTable;
import ij.process.LUT;
import java.io.File;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.InputException;
import org.rigidparts.core.InputReading;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.Segmentation;
import org.rigidparts.feature.FeaturePipeline;
import org.rigidparts.feature.FeatureResult;
import org.rigidparts.linear.LinearPipeline;
import org.rigidparts.linear.LinearResult;
import org.rigidparts.imagej.CaseFiles;
import org.rigidparts.imagej.ImagePoints;
import org.rigidparts.imagej.ResultFiles;
import org.rigidparts.imagej.StackFiles;
import org.rigidparts.io.FailureReport;
import org.rigidparts.render.PartColours;

/**
 * The GUI-free entry point for macros and scripts: segment an image with the
 * options of the Segment dialog and get the results, or show them.
 * From a macro: {@code call("org.rigidparts.plugin.RigidPartsMacro.run", "method=feature")}
 * segments the current image and returns a one-line summary.
 */
public final class RigidPartsMacro {
    private RigidPartsMacro() {
    }

    /**
     * Segments a two-slice image; "both" gives the feature result, then the
     * linear one. Never changes the image.
     */
    public static List<Segmentation> segment(ImagePlus imp, PluginOptions o, ProgressListener progress) {
        return segmentations(analyse(imp, o, progress));
    }

    /** As {@link #segment}, with what each pipeline saw: a FeatureResult or a LinearResult per method. */
    static List<Object> analyse(ImagePlus imp, PluginOptions o, ProgressListener progress) {
        return analyse(ImagePoints.read(imp), o, progress);
    }

    /** As {@link #analyse(ImagePlus, PluginOptions, ProgressListener)}, on a stack already read. */
    static List<Object> analyse(ImagePoints.Reading reading, PluginOptions o, ProgressListener progress) {
        PointSet[] poses = reading.poses();
        InputReading input = reading.input();
        List<Object> out = new ArrayList<>();
        if (o.method.equals("energy")) {
            // issue 40's method in progress: it has no stages of its own to draw
            out.add(RigidParts.segment(poses[0], poses[1], Method.ENERGY, o.options, progress).withInput(input));
            return out;
        }
        if (!o.method.equals("linear")) {
            out.add(FeaturePipeline.analyse(poses[0], poses[1], o.options, progress).withInput(input));
        }
        if (!o.method.equals("feature")) {
            out.add(LinearPipeline.analyse(poses[0], poses[1], o.options, progress).withInput(input));
        }
        return out;
    }

    /** The overlay of one result, with the debug overlays when asked for. */
    static Overlay overlay(Object result, PluginOptions o) {
        Overlay overlay = PartOverlay.of(segmentation(result));
        if (o.debug && !(result instanceof Segmentation)) {
            if (result instanceof FeatureResult) {
                DebugOverlay.addFeature(overlay, (FeatureResult) result);
            } else {
                DebugOverlay.addLinear(overlay, (LinearResult) result);
            }
        }
        return overlay;
    }

    /** For macro {@code call()}: segments the current image and shows the results; returns a summary. */
    public static String run(String options) {
        ImagePlus imp = WindowManager.getCurrentImage();
        try {
            if (imp == null) {
                throw new InputException("No image is open.");
            }
            PluginOptions o = PluginOptions.parse(options);
            List<Object> results = analyse(imp, o, IjProgress.INSTANCE);
            show(imp, results, o);
            save(imp, results, o);
            return summary(imp, segmentations(results));
        } catch (RuntimeException | OutOfMemoryError | StackOverflowError e) {
            return "error: " + failed(imp, options, e);
        }
    }

    /**
     * For a folder macro's {@code call()}: opens the stack at {@code path},
     * segments it and, with {@code save_to} in the options, writes its files;
     * shows nothing. Returns the summary, or "error: " and the sentence that
     * says why (see {@link #recorded}), which the macro prints: a failing
     * file, unreadable ones too, never stops the macro.
     */
    public static String segmentFile(String path, String options) {
        ImagePlus imp = null;
        try {
            imp = StackFiles.open(new File(path));
            PluginOptions o = PluginOptions.parse(options);
            List<Object> results = analyse(imp, o, IjProgress.INSTANCE);
            save(imp, results, o);
            return summary(imp, segmentations(results));
        } catch (RuntimeException | OutOfMemoryError | StackOverflowError e) {
            File f = new File(path);
            return "error: " + recorded(f.getName(), imp != null ? fileStem(imp) : CaseFiles.stem(f), options, e);
        }
    }

    static final String MEMORY_HINT = "give ImageJ more in Edit > Options > Memory & Threads";

    /**
     * A failure on one image, told in one sentence, which it returns: with
     * {@code save_to} in the options (a folder macro) in the Log, so that the
     * macro goes on with its next image, otherwise as an {@code IJ.error}.
     */
    static String failed(ImagePlus imp, String macroOptions, Throwable t) {
        String title = imp == null ? "no image" : imp.getTitle();
        String sentence = recorded(title, imp == null ? "image" : fileStem(imp), macroOptions, t);
        if (!PluginOptions.saveTo(macroOptions).isEmpty()) {
            IJ.log("Rigid Parts: " + title + ": " + sentence);
        } else {
            IJ.error("Rigid Parts", sentence);
        }
        return sentence;
    }

    /**
     * The sentence for a failure on one image. With {@code save_to} in the
     * options it also goes into {@code <stem>-error.txt} in that folder; a
     * bug's trace goes into that file, or without save_to into one in
     * ImageJ's temporary folder, which the sentence names.
     */
    static String recorded(String title, String stem, String macroOptions, Throwable t) {
        FailureReport r = FailureReport.of(t);
        String saveTo = PluginOptions.saveTo(macroOptions);
        String sentence = r.sentence(MEMORY_HINT);
        if (r.kind() == FailureReport.Kind.INTERNAL || !saveTo.isEmpty()) {
            File dir = saveTo.isEmpty() ? new File(IJ.getDirectory("temp")) : new File(saveTo);
            try {
                File f = r.write(dir, stem, title, String.valueOf(macroOptions));
                if (r.kind() == FailureReport.Kind.INTERNAL) {
                    sentence += "; please report it with the image and " + f;
                }
            } catch (IOException e) {
                sentence += " (" + FailureReport.file(dir, stem) + " could not be written: " + e.getMessage() + ")";
            }
        }
        return sentence;
    }

    /** Overlays on the image (the first result) and on a copy per further result; tables; log; label stacks. */
    static void show(ImagePlus imp, List<Object> results, PluginOptions o) {
        ResultsTable parts = new ResultsTable();
        ResultsTable joints = new ResultsTable();
        List<Segmentation> segs = segmentations(results);
        for (int k = 0; k < results.size(); k++) {
            Segmentation s = segs.get(k);
            Overlay overlay = overlay(results.get(k), o);
            if (k == 0) {
                imp.setOverlay(overlay);
            } else {
                // the comparison view: the same pixels, the other method's overlay
                ImagePlus view = new ImagePlus(imp.getShortTitle() + " (" + s.method() + ")",
                        copy(imp.getStack()));
                view.setOverlay(overlay);
                view.show();
            }
            ResultTables.addParts(parts, s);
            ResultTables.addJoints(joints, s);
            if (k == 0 && !s.input().note().isEmpty()) {
                IJ.log("Rigid Parts: " + imp.getTitle() + ": " + s.input().describe());
            }
            IJ.log(summaryLine(imp, s));
            if (o.labelStack) {
                ImagePlus labels = StackFiles.labelStack(imp.getShortTitle() + "-labels-" + s.method(),
                        imp.getWidth(), imp.getHeight(), s);
                LUT lut = LabelLut.create(PartColours.of(s));
                labels.getProcessor().setLut(lut);
                labels.getStack().setColorModel(lut);
                labels.setDisplayRange(0, 255);
                labels.show();
            }
        }
        if (o.tables) {
            parts.show(ResultTables.PARTS_TITLE);
            joints.show(ResultTables.JOINTS_TITLE);
        }
    }

    /**
     * With {@code save_to}, each result's files in that folder (made if
     * missing), named as the CLI's {@code segment} names them after the
     * image's title: {@code <title>-labels.tif}, {@code -parts.csv},
     * {@code -joints.csv}, {@code -overlay.png} and {@code -overlay.svg}; with {@code method=both},
     * {@code <title>-feature-...} and {@code <title>-linear-...}. A headless
     * macro has no windows to save the tables from, so this is its way to
     * the results.
     */
    static void save(ImagePlus imp, List<Object> results, PluginOptions o) {
        if (o.saveTo.isEmpty()) {
            return;
        }
        File dir = new File(o.saveTo);
        if (!dir.isDirectory() && !dir.mkdirs()) {
            throw new InputException("Cannot create the folder " + dir + ".");
        }
        List<Segmentation> segs = segmentations(results);
        String base = fileStem(imp);
        // a failure of an earlier run on this image would otherwise still count as one
        FailureReport.file(dir, base).delete();
        for (Segmentation s : segs) {
            String stem = segs.size() > 1 ? base + "-" + s.method() : base;
            try {
                ResultFiles.write(s, stem, imp.getWidth(), imp.getHeight(), dir);
            } catch (IOException e) {
                throw new InputException("Cannot write the results into " + dir + ": " + e.getMessage() + ".");
            }
        }
    }

    /** The image's title without its extension, with the characters no file name may hold replaced. */
    static String fileStem(ImagePlus imp) {
        String t = imp.getShortTitle().replaceAll("[\\\\/:*?\"<>|]", "_").trim();
        return t.isEmpty() ? "image" : t;
    }

    private static List<Segmentation> segmentations(List<Object> results) {
        List<Segmentation> out = new ArrayList<>();
        for (Object r : results) {
            out.add(segmentation(r));
        }
        return out;
    }

    /** The segmentation of a FeatureResult, a LinearResult, or the energy method's own. */
    private static Segmentation segmentation(Object result) {
        if (result instanceof FeatureResult) {
            return ((FeatureResult) result).segmentation();
        }
        return result instanceof LinearResult ? ((LinearResult) result).segmentation() : (Segmentation) result;
    }

    private static ImageStack copy(ImageStack s) {
        ImageStack c = new ImageStack(s.getWidth(), s.getHeight());
        for (int i = 1; i <= s.getSize(); i++) {
            c.addSlice(s.getSliceLabel(i), s.getProcessor(i).duplicate());
        }
        return c;
    }

    static String summaryLine(ImagePlus imp, Segmentation s) {
        return String.format(Locale.ROOT, "Rigid Parts (%s) on %s: %d parts, %d joints, resolution %.2f px%s%s",
                s.method(), imp.getTitle(), s.parts().size(), s.joints().size(), s.resolution(), s.input().note(),
                s.confidenceNote());
    }

    private static String summary(ImagePlus imp, List<Segmentation> results) {
        StringBuilder b = new StringBuilder();
        for (Segmentation s : results) {
            if (b.length() > 0) {
                b.append("; ");
            }
            b.append(summaryLine(imp, s));
        }
        return b.toString();
    }
}
