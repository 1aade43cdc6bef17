package org.rigidparts.eval;

import java.util.Collections;
import java.util.List;
import org.rigidparts.core.RigidTransform;

/**
 * True part labels for every input point of both poses, the true joints
 * and, where the generator knows them, the true motions of the parts.
 */
public final class GroundTruth {
    private final int[] labels1;
    private final int[] labels2;
    private final List<TrueJoint> joints;
    private final RigidTransform[] motions;

    public GroundTruth(int[] labels1, int[] labels2, List<TrueJoint> joints) {
        this(labels1, labels2, joints, null);
    }

    /** @param motions per true label (index 0 unused) its motion pose 1 to pose 2; null when not known */
    public GroundTruth(int[] labels1, int[] labels2, List<TrueJoint> joints, RigidTransform[] motions) {
        this.labels1 = labels1.clone();
        this.labels2 = labels2.clone();
        this.joints = Collections.unmodifiableList(new java.util.ArrayList<>(joints));
        this.motions = motions == null ? null : motions.clone();
    }

    /** Whether the true motions are known (generated cases; not traced or thesis data). */
    public boolean hasMotions() {
        return motions != null;
    }

    /**
     * The true motion of label k + 1 at index k, for every label up to the
     * highest of either pose; null unless all of them are known.
     */
    public List<RigidTransform> motionsByLabel() {
        int top = 0;
        for (int l : labels1) {
            top = Math.max(top, l);
        }
        for (int l : labels2) {
            top = Math.max(top, l);
        }
        if (motions == null || motions.length <= top) {
            return null;
        }
        List<RigidTransform> out = new java.util.ArrayList<>();
        for (int k = 1; k <= top; k++) {
            if (motions[k] == null) {
                return null;
            }
            out.add(motions[k]);
        }
        return out;
    }

    /** The true motion of each part, by label from 1; empty when not known. */
    public List<RigidTransform> motions() {
        List<RigidTransform> out = new java.util.ArrayList<>();
        for (int k = 1; motions != null && k < motions.length; k++) {
            if (motions[k] != null) {
                out.add(motions[k]);
            }
        }
        return out;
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
