package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.PointSet;

/**
 * Where a cluster touches a part, in one pose (thesis 4.2.6): the mean of the
 * midpoints between each cluster point within the adjacency radius of the
 * part and its closest part point. The thesis averaged the two closest
 * points and later (4.4) made sure they came from both sides of the limb;
 * taking every contact pair covers both sides of a hull by construction.
 */
final class ContactJoint {
    private ContactJoint() {
    }

    /** {x, y, contacts}, or null when no cluster point lies within {@code radius} of the part. */
    static double[] estimate(PointSet cluster, PointSet part, GridIndex partIndex, double radius) {
        double sx = 0, sy = 0;
        int count = 0;
        for (int i = 0; i < cluster.size(); i++) {
            int j = partIndex.nearestWithin(cluster.x(i), cluster.y(i), radius);
            if (j >= 0) {
                sx += 0.5 * (part.x(j) + cluster.x(i));
                sy += 0.5 * (part.y(j) + cluster.y(i));
                count++;
            }
        }
        return count == 0 ? null : new double[] {sx / count, sy / count, count};
    }
}
