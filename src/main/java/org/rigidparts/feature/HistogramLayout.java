package org.rigidparts.feature;

/**
 * How the FPFH angle features are binned (thesis 4.1.3). In 2D, with z = 0,
 * the Darboux frame's v axis is the z axis, so alpha = v . n_j is always 0 and
 * carries nothing: only phi and theta are binned.
 */
public enum HistogramLayout {
    /** One bin per combination of the q intervals of phi and theta: q^2 bins (thesis eq. 4.7). */
    JOINT,
    /** Separate q-bin histograms of phi and theta, concatenated: 2q bins (PCL uses 11 per feature). */
    SEPARATE;

    public int bins(int q) {
        return this == JOINT ? q * q : 2 * q;
    }
}
