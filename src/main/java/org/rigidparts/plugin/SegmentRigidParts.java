package org.rigidparts.plugin;

import ij.IJ;
import ij.ImagePlus;
import ij.ImageStack;
import ij.Macro;
import ij.WindowManager;
import ij.gui.GenericDialog;
import ij.plugin.PlugIn;
import java.util.List;
import org.rigidparts.core.CancelledException;
import org.rigidparts.core.InputException;
import org.rigidparts.imagej.ImagePoints;

/** Plugins > Rigid Parts > Segment Rigid Parts...: the dialog over {@link RigidPartsMacro}. */
public class SegmentRigidParts implements PlugIn {
    @Override
    public void run(String arg) {
        ImagePlus imp = WindowManager.getCurrentImage();
        if (imp == null) {
            IJ.error("Rigid Parts", "No image is open.");
            if (Macro.getOptions() != null) {
                Macro.abort();
            }
            return;
        }
        try {
            ImagePlus pair = twoSlices(imp);
            if (pair == null) {
                return;
            }
            // bad input (an empty slice, say) is told before the dialog, not after it
            ImagePoints.Reading reading = ImagePoints.read(pair);
            GenericDialog gd = new GenericDialog("Segment Rigid Parts");
            PluginOptions.addTo(gd);
            gd.showDialog();
            if (gd.wasCanceled()) {
                return;
            }
            PluginOptions o = PluginOptions.parse(PluginOptions.read(gd));
            IJ.resetEscape();
            List<Object> results = RigidPartsMacro.analyse(reading, o, IjProgress.INSTANCE);
            RigidPartsMacro.show(pair, results, o);
            ResultWindows.tile(pair);
            RigidPartsMacro.save(pair, results, o);
            IJ.showProgress(1.0);
            IJ.showStatus("Rigid Parts: done");
        } catch (CancelledException e) {
            IJ.showProgress(1.0);
            IJ.showStatus("Rigid Parts: cancelled");
        } catch (RuntimeException | OutOfMemoryError | StackOverflowError e) {
            IJ.showProgress(1.0);
            String options = Macro.getOptions();
            RigidPartsMacro.failed(imp, options, e);
            // a folder macro (save_to) goes on with its next image; any other macro stops here
            if (options != null && PluginOptions.saveTo(options).isEmpty()) {
                Macro.abort();
            }
        }
    }

    /**
     * The image itself when it has two slices; for more, a dialog picks two
     * into a new two-slice image, leaving the original untouched.
     */
    static ImagePlus twoSlices(ImagePlus imp) {
        int n = imp.getStackSize();
        if (n == 2) {
            return imp;
        }
        if (n < 2) {
            throw new InputException("The image has 1 slice; exactly 2 (one per pose) are needed.");
        }
        GenericDialog gd = new GenericDialog("Rigid Parts: pick two slices");
        gd.addMessage("The image has " + n + " slices; the method compares two poses.");
        gd.addNumericField("First_pose slice", 1, 0);
        gd.addNumericField("Second_pose slice", 2, 0);
        gd.showDialog();
        if (gd.wasCanceled()) {
            return null;
        }
        int a = (int) gd.getNextNumber(), b = (int) gd.getNextNumber();
        if (a < 1 || b < 1 || a > n || b > n || a == b) {
            throw new InputException("Pick two different slices between 1 and " + n + ".");
        }
        ImageStack s = new ImageStack(imp.getWidth(), imp.getHeight());
        s.addSlice(imp.getStack().getSliceLabel(a), imp.getStack().getProcessor(a).duplicate());
        s.addSlice(imp.getStack().getSliceLabel(b), imp.getStack().getProcessor(b).duplicate());
        ImagePlus pair = new ImagePlus(imp.getShortTitle() + " slices " + a + "+" + b, s);
        pair.setCalibration(imp.getCalibration());
        pair.show();
        return pair;
    }
}
