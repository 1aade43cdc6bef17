package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RegionGrowing;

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

    /**
     * The places where a cluster touches a part, one estimate each: the
     * contact midpoints grouped by single linkage at {@code link}. A cluster
     * that holds several limbs (limbs overlapping in one pose) touches its
     * parent at each limb's joint; their common mean lies at none of them.
     * Returns {x, y, contacts} per place, largest first; empty when none.
     */
    static java.util.List<double[]> sites(PointSet cluster, PointSet part, GridIndex partIndex, double radius,
            double link) {
        IntList near = new IntList();
        IntList partner = new IntList();
        for (int i = 0; i < cluster.size(); i++) {
            int j = partIndex.nearestWithin(cluster.x(i), cluster.y(i), radius);
            if (j >= 0) {
                near.add(i);
                partner.add(j);
            }
        }
        java.util.List<double[]> out = new java.util.ArrayList<>();
        if (near.size() == 0) {
            return out;
        }
        double[] mx = new double[near.size()], my = new double[near.size()];
        for (int k = 0; k < mx.length; k++) {
            mx[k] = 0.5 * (part.x(partner.get(k)) + cluster.x(near.get(k)));
            my[k] = 0.5 * (part.y(partner.get(k)) + cluster.y(near.get(k)));
        }
        RegionGrowing.Components c = RegionGrowing.grow(new PointSet(mx, my), link);
        double[][] sum = new double[c.count()][3];
        for (int k = 0; k < mx.length; k++) {
            double[] s = sum[c.componentOf(k)];
            s[0] += mx[k];
            s[1] += my[k];
            s[2]++;
        }
        for (double[] s : sum) {
            out.add(new double[] {s[0] / s[2], s[1] / s[2], s[2]});
        }
        out.sort((a, b) -> Double.compare(b[2], a[2]));
        return out;
    }

    /**
     * The part that most pose-1 points within {@code radius} of a new part's
     * points belong to, as {x, y, label}: the mean of those points, and the
     * label; null when the new part touches no other.
     */
    static double[] withNeighbour(PointSet o1, int[] labels1, int[] members, int self,
            double radius) {
        PointSet part = o1.subset(members);
        GridIndex index = new GridIndex(part, Math.max(1.0, radius));
        java.util.Map<Integer, double[]> sums = new java.util.TreeMap<>();
        for (int i = 0; i < o1.size(); i++) {
            int l = labels1[i];
            if (l > 0 && l != self && index.anyWithin(o1.x(i), o1.y(i), radius)) {
                double[] sum = sums.computeIfAbsent(l, k -> new double[3]);
                sum[0] += o1.x(i);
                sum[1] += o1.y(i);
                sum[2]++;
            }
        }
        double[] best = null;
        int label = 0;
        for (java.util.Map.Entry<Integer, double[]> e : sums.entrySet()) {
            if (best == null || e.getValue()[2] > best[2]) {
                best = e.getValue();
                label = e.getKey();
            }
        }
        return best == null ? null : new double[] {best[0] / best[2], best[1] / best[2], label};
    }
}
