package org.rigidparts.plugin;

import ij.IJ;
import org.rigidparts.core.ProgressListener;

/**
 * Stage progress in ImageJ's status bar and progress bar; Esc cancels between
 * stages. A pipeline's own end is not shown as text: with two methods it
 * would say "done" twice, so the command says it once, at the very end.
 */
final class IjProgress implements ProgressListener {
    static final IjProgress INSTANCE = new IjProgress();

    @Override
    public void progress(String stage, double fraction) {
        if (fraction < 1) {
            IJ.showStatus("Rigid Parts: " + stage);
        }
        IJ.showProgress(fraction);
    }

    @Override
    public boolean isCancelled() {
        return IJ.escapePressed();
    }
}
