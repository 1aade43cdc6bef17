package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RegionGrowing;
import org.rigidparts.core.RigidTransform;

/**
 * The largest overlapping clusters under a motion (thesis 4.2.5, 4.3.4):
 * pose-1 points that land within tau of a pose-2 point, grown into clusters,
 * the largest kept; then the pose-2 points within tau of that moved cluster,
 * grown likewise.
 */
final class Overlap {
    /** Slots into each subset of the two largest clusters; empty arrays when nothing overlaps. */
    final int[] cluster1;
    final int[] cluster2;

    private Overlap(int[] cluster1, int[] cluster2) {
        this.cluster1 = cluster1;
        this.cluster2 = cluster2;
    }

    /**
     * Every overlapping cluster of at least {@code min1} (pose 1) or
     * {@code min2} (pose 2) points, together. The thesis keeps only the
     * largest cluster; but a hull is a thin outline, and the two sides of a
     * torso or a limb meet only where the next parts attach, so one rigid part
     * often overlaps as two or more clusters. Specks that overlap by chance are
     * smaller than a part and stay out.
     */
    static Overlap meaningful(Subset s, Subset d, RigidTransform t, double tau, double growRadius, int min1,
            int min2) {
        int[] c1 = union(s.points, s.index, growRadius, within(s.points, t, d, tau), min1);
        if (c1.length == 0) {
            return new Overlap(c1, new int[0]);
        }
        double[] mx = new double[c1.length], my = new double[c1.length];
        for (int k = 0; k < c1.length; k++) {
            mx[k] = t.applyX(s.points.x(c1[k]), s.points.y(c1[k]));
            my[k] = t.applyY(s.points.x(c1[k]), s.points.y(c1[k]));
        }
        PointSet moved = new PointSet(mx, my);
        GridIndex movedIndex = new GridIndex(moved, Math.max(1.0, tau));
        boolean[] m2 = new boolean[d.size()];
        double tau2 = tau * tau;
        for (int j = 0; j < d.size(); j++) {
            int i = movedIndex.nearest(d.points.x(j), d.points.y(j));
            double dx = moved.x(i) - d.points.x(j), dy = moved.y(i) - d.points.y(j);
            m2[j] = dx * dx + dy * dy <= tau2;
        }
        return new Overlap(c1, union(d.points, d.index, growRadius, m2, min2));
    }

    /** The pose-1 side of {@link #meaningful}: the RANSAC score. */
    static int[] meaningfulSource(Subset s, Subset d, RigidTransform t, double tau, double growRadius, int min1) {
        return union(s.points, s.index, growRadius, within(s.points, t, d, tau), min1);
    }

    private static int[] union(PointSet p, GridIndex index, double radius, boolean[] mask, int min) {
        RegionGrowing.Components c = RegionGrowing.grow(p, index, radius, mask);
        IntList out = new IntList();
        for (int i = 0; i < p.size(); i++) {
            int k = c.componentOf(i);
            if (k >= 0 && c.size(k) >= min) {
                out.add(i);
            }
        }
        return out.toArray();
    }

    /** Only the pose-1 cluster: the RANSAC score, without the cost of the pose-2 side. */
    static int[] sourceCluster(Subset s, Subset d, RigidTransform t, double tau, double growRadius) {
        int n = s.size();
        boolean[] mask = new boolean[n];
        double tau2 = tau * tau;
        boolean any = false;
        for (int i = 0; i < n; i++) {
            double x = t.applyX(s.points.x(i), s.points.y(i));
            double y = t.applyY(s.points.x(i), s.points.y(i));
            int j = d.index.nearest(x, y);
            double dx = d.points.x(j) - x, dy = d.points.y(j) - y;
            mask[i] = dx * dx + dy * dy <= tau2;
            any |= mask[i];
        }
        return any ? largest(s.points, s.index, growRadius, mask) : new int[0];
    }

    static Overlap of(Subset s, Subset d, RigidTransform t, double tau, double growRadius) {
        int[] c1 = sourceCluster(s, d, t, tau, growRadius);
        if (c1.length == 0) {
            return new Overlap(c1, new int[0]);
        }
        double[] mx = new double[c1.length], my = new double[c1.length];
        for (int k = 0; k < c1.length; k++) {
            mx[k] = t.applyX(s.points.x(c1[k]), s.points.y(c1[k]));
            my[k] = t.applyY(s.points.x(c1[k]), s.points.y(c1[k]));
        }
        PointSet moved = new PointSet(mx, my);
        GridIndex movedIndex = new GridIndex(moved, Math.max(1.0, tau));
        boolean[] mask = new boolean[d.size()];
        double tau2 = tau * tau;
        boolean any = false;
        for (int j = 0; j < d.size(); j++) {
            int i = movedIndex.nearest(d.points.x(j), d.points.y(j));
            double dx = moved.x(i) - d.points.x(j), dy = moved.y(i) - d.points.y(j);
            mask[j] = dx * dx + dy * dy <= tau2;
            any |= mask[j];
        }
        int[] c2 = any ? largest(d.points, d.index, growRadius, mask) : new int[0];
        return new Overlap(c1, c2);
    }

    /**
     * The overlap without its points within {@code delta} of the rest of the
     * cluster. Near a joint the next part moves almost like this one and
     * overlaps too; left in, it would cut the next part short and mislead the
     * search for its joint. Those points stay unassigned instead.
     */
    Overlap eroded(Subset s, Subset d, double delta) {
        return new Overlap(erode(s, cluster1, delta), erode(d, cluster2, delta));
    }

    private static int[] erode(Subset s, int[] kept, double delta) {
        boolean[] in = new boolean[s.size()];
        for (int k : kept) {
            in[k] = true;
        }
        IntList rest = new IntList();
        for (int i = 0; i < s.size(); i++) {
            if (!in[i]) {
                rest.add(i);
            }
        }
        if (rest.isEmpty()) {
            return kept;
        }
        PointSet restPoints = s.points.subset(rest.toArray());
        GridIndex restIndex = new GridIndex(restPoints, Math.max(1.0, delta));
        IntList out = new IntList();
        double d2 = delta * delta;
        for (int k : kept) {
            int j = restIndex.nearest(s.points.x(k), s.points.y(k));
            double dx = restPoints.x(j) - s.points.x(k), dy = restPoints.y(j) - s.points.y(k);
            if (dx * dx + dy * dy > d2) {
                out.add(k);
            }
        }
        return out.toArray();
    }

    private static boolean[] within(PointSet src, RigidTransform t, Subset d, double tau) {
        boolean[] mask = new boolean[src.size()];
        double tau2 = tau * tau;
        for (int i = 0; i < src.size(); i++) {
            double x = t.applyX(src.x(i), src.y(i)), y = t.applyY(src.x(i), src.y(i));
            int j = d.index.nearest(x, y);
            double dx = d.points.x(j) - x, dy = d.points.y(j) - y;
            mask[i] = dx * dx + dy * dy <= tau2;
        }
        return mask;
    }

    private static int[] largest(PointSet p, GridIndex index, double radius, boolean[] mask) {
        RegionGrowing.Components c = RegionGrowing.grow(p, index, radius, mask);
        if (c.count() == 0) {
            return new int[0];
        }
        int big = c.largest();
        IntList out = new IntList(c.size(big));
        for (int i = 0; i < p.size(); i++) {
            if (c.componentOf(i) == big) {
                out.add(i);
            }
        }
        return out.toArray();
    }
}
