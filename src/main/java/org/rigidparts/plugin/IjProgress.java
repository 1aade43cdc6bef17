package org.rigidparts.plugin;

import ij.IJ;
import org.rigidparts.core.ProgressListener;

/** Stage progress in ImageJ's status bar and progress bar; Esc cancels between stages. */
final class IjProgress implements ProgressListener {
    static final IjProgress INSTANCE = new IjProgress();

    @Override
    public void progress(String stage, double fraction) {
        IJ.showStatus("Rigid Parts: " + stage);
        IJ.showProgress(fraction);
    }

    @Override
    public boolean isCancelled() {
        return IJ.escapePressed();
    }
}
