package org.rigidparts.imagej;

import ij.ImagePlus;
import ij.io.Opener;
import java.io.IOException;
import java.io.InputStream;
import org.rigidparts.core.InputException;

/** The bundled sample pose pair: a copy of one committed test case, inside both jars. */
public final class Sample {
    /** File name stem of the sample. */
    public static final String NAME = "puppet-arms-dense";
    static final String RESOURCE = "/org/rigidparts/sample/" + NAME + ".tif";

    private Sample() {
    }

    /** Opens the sample; an {@link InputException} if this build lacks it. */
    public static ImagePlus open() {
        try (InputStream in = Sample.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                throw new InputException("The bundled sample is missing from this build.");
            }
            ImagePlus imp = new Opener().openTiff(in, NAME + ".tif");
            if (imp == null) {
                throw new InputException("The bundled sample cannot be read.");
            }
            return imp;
        } catch (IOException e) {
            throw new InputException("The bundled sample cannot be read.");
        }
    }
}
