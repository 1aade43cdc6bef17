package org.rigidparts.feature;

import org.rigidparts.core.RigidTransform;

/** A part found by RANSAC or joint rotation: its object points in each pose and its motion. */
final class DetectedPart {
    final int id;
    final int[] members1;
    final int[] members2;
    final RigidTransform motion;
    /** The part it was found from through a joint; 0 for a RANSAC part. */
    final int parent;
    /** The joint to the parent as estimated at detection, {x1, y1, x2, y2}; null for a RANSAC part. */
    final double[] joint;

    DetectedPart(int id, int[] members1, int[] members2, RigidTransform motion, int parent, double[] joint) {
        this.id = id;
        this.members1 = members1;
        this.members2 = members2;
        this.motion = motion;
        this.parent = parent;
        this.joint = joint;
    }
}
