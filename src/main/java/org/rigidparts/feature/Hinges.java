package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.linear.JointEstimator;

/**
 * Which parts hang on a neighbour by a joint (our addition). Two parts of an
 * articulated object that touch turn against each other about a pivot, the
 * point both motions move alike, and that pivot lies near both parts. A piece
 * of hull that some motion merely happened to fit, e.g. where contact hides
 * the hull in one pose, has no such neighbour: its motion's pivot with every
 * part it touches lies far off.
 */
final class Hinges {
    private Hinges() {
    }

    /**
     * The parts, by label, that touch no part with a shared pivot within
     * {@code near} of both. Only parts with fewer pose-1 points than
     * {@code share} times the median part are judged, and never the largest:
     * an object of one part has no joint.
     *
     * @param touch parts with pose-1 points this close are neighbours
     * @return one flag per label, index 0 unused
     */
    static boolean[] unhinged(PointSet o1, int[] labels1, RigidTransform[] motions, double near, double touch,
            double share) {
        int parts = motions.length - 1;
        boolean[] drop = new boolean[parts + 1];
        if (parts < 2) {
            return drop;
        }
        int[] size = new int[parts + 1];
        for (int l : labels1) {
            size[l]++;
        }
        int largest = 1;
        for (int k = 2; k <= parts; k++) {
            largest = size[k] > size[largest] ? k : largest;
        }
        int[] sorted = java.util.Arrays.copyOfRange(size, 1, parts + 1);
        java.util.Arrays.sort(sorted);
        double small = share * sorted[sorted.length / 2];
        GridIndex[] index = new GridIndex[parts + 1];
        PointSet[] points = new PointSet[parts + 1];
        for (int k = 1; k <= parts; k++) {
            points[k] = o1.subset(IntList.indicesOf(labels1, k));
            index[k] = points[k].size() == 0 ? null : new GridIndex(points[k], Math.max(1.0, touch));
        }
        for (int k = 1; k <= parts; k++) {
            if (k == largest || index[k] == null || size[k] >= small) {
                continue;
            }
            boolean hinged = false;
            for (int j = 1; j <= parts && !hinged; j++) {
                if (j == k || index[j] == null || !touches(points[k], index[j], touch)) {
                    continue;
                }
                double[] q = RigidTransform.commonPoint(motions[k], motions[j], JointEstimator.MIN_PIVOT_ANGLE);
                // parts that barely turn against each other are the merge test's to judge
                hinged = q == null || (index[k].anyWithin(q[0], q[1], near) && index[j].anyWithin(q[0], q[1], near));
            }
            drop[k] = !hinged;
        }
        return drop;
    }

    private static boolean touches(PointSet a, GridIndex b, double radius) {
        for (int i = 0; i < a.size(); i++) {
            if (b.anyWithin(a.x(i), a.y(i), radius)) {
                return true;
            }
        }
        return false;
    }
}
