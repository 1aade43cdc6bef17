package org.rigidparts.linear;

import org.rigidparts.core.Icp;

/**
 * Two associated clusters, one per pose, as indices into the object points
 * of each pose: a node of the cluster tree (thesis 3.5.5).
 */
final class ClusterPair {
    final int[] pose1;
    final int[] pose2;
    /** Registration of pose1 onto pose2, filled in by the matcher. */
    Icp.Result registration;
    boolean matched;

    ClusterPair(int[] pose1, int[] pose2) {
        this.pose1 = pose1;
        this.pose2 = pose2;
    }

    static int[] concat(int[] a, int[] b) {
        int[] c = new int[a.length + b.length];
        System.arraycopy(a, 0, c, 0, a.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        java.util.Arrays.sort(c);
        return c;
    }

    ClusterPair mergedWith(ClusterPair other) {
        return new ClusterPair(concat(pose1, other.pose1), concat(pose2, other.pose2));
    }
}
