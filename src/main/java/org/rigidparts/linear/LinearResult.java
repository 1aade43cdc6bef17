package org.rigidparts.linear;

import org.rigidparts.core.InputReading;
import org.rigidparts.core.Segmentation;

/** A linear-pipeline run: the result, and the leaf of the cluster tree of every input point (0 = noise). */
public final class LinearResult {
    private final Segmentation segmentation;
    private final int[] leaves1;
    private final int[] leaves2;

    LinearResult(Segmentation segmentation, int[] leaves1, int[] leaves2) {
        this.segmentation = segmentation;
        this.leaves1 = leaves1;
        this.leaves2 = leaves2;
    }

    public Segmentation segmentation() {
        return segmentation;
    }

    /** This run, its result saying how the points were read from an image. */
    public LinearResult withInput(InputReading input) {
        return new LinearResult(segmentation.withInput(input), leaves1, leaves2);
    }

    /** Leaf (sub cluster, 1-based) of each input point of pose 1 or 2, in the order of Algorithm 3.2. */
    public int[] leaves(int pose) {
        return pose == 1 ? leaves1.clone() : leaves2.clone();
    }
}
