package org.rigidparts.plugin;

import ij.IJ;
import ij.ImagePlus;
import ij.WindowManager;
import ij.gui.GenericDialog;
import ij.io.FileInfo;
import ij.measure.ResultsTable;
import ij.plugin.PlugIn;
import java.io.File;
import org.rigidparts.Method;
import org.rigidparts.core.InputException;
import org.rigidparts.eval.Benchmark;
import org.rigidparts.eval.Score;
import org.rigidparts.imagej.CaseFiles;

/**
 * Plugins > Rigid Parts > Evaluate Against Ground Truth...: segments the
 * current image, which must be a case file with {@code <name>-truth.tif} and
 * {@code <name>-truth.csv} beside it, and scores the result as the CLI's
 * {@code evaluate} does.
 */
public class EvaluateAgainstGroundTruth implements PlugIn {
    public static final String TITLE = "Rigid Parts Evaluation";

    @Override
    public void run(String arg) {
        ImagePlus imp = WindowManager.getCurrentImage();
        if (imp == null) {
            IJ.error("Rigid Parts", "No image is open.");
            return;
        }
        GenericDialog gd = new GenericDialog("Evaluate Against Ground Truth");
        gd.addChoice("Method", PluginOptions.METHODS, PluginOptions.METHODS[0]);
        gd.showDialog();
        if (gd.wasCanceled()) {
            return;
        }
        try {
            ResultsTable table = evaluate(imp, PluginOptions.parse("method=" + gd.getNextChoice()));
            table.show(TITLE);
        } catch (InputException e) {
            IJ.error("Rigid Parts", e.getMessage());
        }
    }

    /** One row per method: accuracy, adjusted Rand index, part counts, joint error. */
    static ResultsTable evaluate(ImagePlus imp, PluginOptions o) {
        FileInfo fi = imp.getOriginalFileInfo();
        if (fi == null || fi.directory == null || fi.fileName == null) {
            throw new InputException("The image was not opened from a file, so its ground truth cannot be found.");
        }
        File file = new File(fi.directory, fi.fileName);
        CaseFiles c = CaseFiles.read(file);
        ResultsTable t = new ResultsTable();
        for (Method m : new Method[] {Method.FEATURE, Method.LINEAR}) {
            if (!o.method.equals("both") && !o.method.equals(m.key())) {
                continue;
            }
            Score s = Benchmark.score(c.name(), c.points(1), c.points(2), c.truth(), m, o.options);
            t.incrementCounter();
            t.addValue("Case", c.name());
            t.addValue("Method", m.key());
            t.addValue("Accuracy", s.accuracy());
            t.addValue("ARI", s.adjustedRand());
            t.addValue("Parts", s.predictedParts());
            t.addValue("True parts", s.trueParts());
            t.addValue("Joint error (px)", s.jointError());
        }
        return t;
    }
}
