package org.rigidparts;

import java.util.Locale;
import org.rigidparts.core.InputException;

/** The segmentation pipelines. */
public enum Method {
    /** Thesis chapter 3: PCA split, cluster tree, ICP/Procrustes matching, merging. */
    LINEAR("linear"),
    /** Thesis chapter 4: normals, FPFH, reciprocal matching, RANSAC, joint rotation. */
    FEATURE("feature"),
    /** One energy over proposed motions (select package), proposals from the feature stages. */
    ENERGY("energy");

    private final String key;

    Method(String key) {
        this.key = key;
    }

    public String key() {
        return key;
    }

    public static Method parse(String s) {
        for (Method m : values()) {
            if (m.key.equals(s.toLowerCase(Locale.ROOT))) {
                return m;
            }
        }
        throw new InputException("Unknown method \"" + s + "\"; use linear, feature or energy.");
    }
}
