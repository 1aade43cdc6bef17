package org.rigidparts.plugin;

import ij.IJ;
import ij.plugin.PlugIn;
import org.rigidparts.core.InputException;
import org.rigidparts.imagej.Sample;

/** Plugins > Rigid Parts > Puppet Sample: opens the bundled sample pose pair, like File > Open Samples. */
public class PuppetSample implements PlugIn {
    @Override
    public void run(String arg) {
        try {
            Sample.open().show();
        } catch (InputException e) {
            IJ.error("Rigid Parts", e.getMessage());
        }
    }
}
