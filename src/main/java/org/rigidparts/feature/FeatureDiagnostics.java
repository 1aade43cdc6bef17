package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * What the feature pipeline saw on the way, for the debug pictures and the
 * parameter study: the first feature correspondences and the RANSAC inliers
 * among them, as object-point indices of each pose, and each joint rotation.
 */
public final class FeatureDiagnostics {
    /** One joint rotation: the joint in both poses, the angles scored and the angle chosen. */
    public static final class Rotation {
        public final int parent;
        public final int child;
        public final double j1x;
        public final double j1y;
        public final double j2x;
        public final double j2y;
        public final double[] angles;
        public final double[] errors;
        public final double chosen;
        /** The parent's angle: the child turned by chosen - parentAngle against it. */
        public final double parentAngle;

        Rotation(int parent, int child, double j1x, double j1y, double j2x, double j2y, double[] angles,
                double[] errors, double chosen, double parentAngle) {
            this.parent = parent;
            this.child = child;
            this.j1x = j1x;
            this.j1y = j1y;
            this.j2x = j2x;
            this.j2y = j2y;
            this.angles = angles;
            this.errors = errors;
            this.chosen = chosen;
            this.parentAngle = parentAngle;
        }
    }

    int[] matchSource = new int[0];
    int[] matchTarget = new int[0];
    int[] inlierSource = new int[0];
    int[] inlierTarget = new int[0];
    int ransacIterations;
    final List<Rotation> rotations = new ArrayList<>();

    /** Object-point indices (pose 1) of the first reciprocal matches. */
    public int[] matchSource() {
        return matchSource.clone();
    }

    /** Object-point indices (pose 2) of the first reciprocal matches, pairwise with {@link #matchSource()}. */
    public int[] matchTarget() {
        return matchTarget.clone();
    }

    public int[] inlierSource() {
        return inlierSource.clone();
    }

    public int[] inlierTarget() {
        return inlierTarget.clone();
    }

    public int ransacIterations() {
        return ransacIterations;
    }

    public List<Rotation> rotations() {
        return Collections.unmodifiableList(rotations);
    }
}
