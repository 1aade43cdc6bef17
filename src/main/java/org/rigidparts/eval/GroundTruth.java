package org.rigidparts.eval;

import java.util.Collections;
import java.util.List;

/** True part labels for every input point of both poses, and the true joints. */
public final class GroundTruth {
    private final int[] labels1;
    private final int[] labels2;
    private final List<TrueJoint> joints;

    public GroundTruth(int[] labels1, int[] labels2, List<TrueJoint> joints) {
        this.labels1 = labels1.clone();
        this.labels2 = labels2.clone();
        this.joints = Collections.unmodifiableList(new java.util.ArrayList<>(joints));
    }

    /** Label of point i of a pose: the true part, or 0 for noise. */
    public int label(int pose, int i) {
        return pose == 1 ? labels1[i] : labels2[i];
    }

    /** A copy of the labels of pose 1 or 2. */
    public int[] labels(int pose) {
        return (pose == 1 ? labels1 : labels2).clone();
    }

    public int size(int pose) {
        return pose == 1 ? labels1.length : labels2.length;
    }

    public List<TrueJoint> joints() {
        return joints;
    }
}
