package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RegionGrowing;
import org.rigidparts.core.RigidTransform;

/**
 * Overlapping clusters under a motion (thesis 4.2.5, 4.3.4): pose-1 points
 * that land within tau of a pose-2 point, grown into clusters; then the pose-2
 * points within tau of the kept pose-1 clusters, grown likewise. Either the
 * largest cluster is kept (the thesis) or every cluster of a part's size.
 */
final class Overlap {
    /** Slots into each subset of the kept clusters; empty arrays when nothing overlaps. */
    final int[] cluster1;
    final int[] cluster2;

    private Overlap(int[] cluster1, int[] cluster2) {
        this.cluster1 = cluster1;
        this.cluster2 = cluster2;
    }

    /**
     * Every overlapping cluster of at least {@code min1} (pose 1) or
     * {@code min2} (pose 2) points and a quarter of the largest, together. The
     * thesis keeps only the largest cluster; but a hull is a thin outline, and
     * the two sides of a torso or a limb meet only where the next parts
     * attach, so one rigid part often overlaps as two or more clusters of
     * similar size. Specks, and the odd stretch of another part that happens
     * to lie in the same place, are smaller and stay out.
     */
    static Overlap meaningful(Subset s, Subset d, RigidTransform t, double tau, double growRadius, int min1,
            int min2) {
        int[] c1 = meaningfulSource(s, d, t, tau, growRadius, min1);
        boolean[] m2 = targetMask(s, c1, d, t, tau);
        return new Overlap(c1, m2 == null ? new int[0] : union(d, growRadius, m2, min2));
    }

    /** The pose-1 side of {@link #meaningful}: the RANSAC score. */
    static int[] meaningfulSource(Subset s, Subset d, RigidTransform t, double tau, double growRadius, int min1) {
        return union(s, growRadius, within(s.points, t, d, tau), min1);
    }

    /**
     * {@code meaningfulSource(...).length}, the RANSAC score, from the mask
     * of {@link #within} and the clusters' sizes alone: the points of every
     * cluster at the floor. It clears the mask.
     */
    static int meaningfulSourceSize(Subset s, double growRadius, boolean[] mask, int min1) {
        int[] sizes = s.componentSizes(growRadius, mask);
        int largest = 0;
        for (int z : sizes) {
            largest = Math.max(largest, z);
        }
        double floor = Math.max(min1, JOIN_SHARE * largest);
        int sum = 0;
        for (int z : sizes) {
            sum += z >= floor ? z : 0;
        }
        return sum;
    }

    /** {@code sourceCluster(...).length} from the mask of {@link #within}, which it clears. */
    static int sourceClusterSize(Subset s, double growRadius, boolean[] mask) {
        int largest = 0;
        for (int z : s.componentSizes(growRadius, mask)) {
            largest = Math.max(largest, z);
        }
        return largest;
    }

    /** The thesis's rule (4.2.5): the largest overlapping cluster in each pose. */
    static Overlap of(Subset s, Subset d, RigidTransform t, double tau, double growRadius) {
        int[] c1 = sourceCluster(s, d, t, tau, growRadius);
        boolean[] m2 = targetMask(s, c1, d, t, tau);
        return new Overlap(c1, m2 == null ? new int[0] : largest(d, growRadius, m2));
    }

    /** The pose-1 side of {@link #of}: the largest overlapping cluster. */
    static int[] sourceCluster(Subset s, Subset d, RigidTransform t, double tau, double growRadius) {
        return largest(s, growRadius, within(s.points, t, d, tau));
    }

    /** Pose-2 points within tau of the moved pose-1 cluster; null when the cluster is empty. */
    private static boolean[] targetMask(Subset s, int[] c1, Subset d, RigidTransform t, double tau) {
        if (c1.length == 0) {
            return null;
        }
        double[] mx = new double[c1.length], my = new double[c1.length];
        for (int k = 0; k < c1.length; k++) {
            mx[k] = t.applyX(s.points.x(c1[k]), s.points.y(c1[k]));
            my[k] = t.applyY(s.points.x(c1[k]), s.points.y(c1[k]));
        }
        PointSet moved = new PointSet(mx, my);
        GridIndex movedIndex = new GridIndex(moved, Math.max(1.0, tau));
        boolean[] mask = new boolean[d.size()];
        for (int j = 0; j < d.size(); j++) {
            mask[j] = movedIndex.anyWithin(d.points.x(j), d.points.y(j), tau);
        }
        return mask;
    }

    /** Share of the largest overlapping cluster that another cluster needs to join it. */
    static final double JOIN_SHARE = 0.25;

    private static int[] union(Subset s, double radius, boolean[] mask, int min) {
        PointSet p = s.points;
        RegionGrowing.Components c = s.grow(radius, mask);
        if (c.count() == 0) {
            return new int[0];
        }
        // the second side of a part is about as large as the first; a stray partial overlap is not
        double floor = Math.max(min, JOIN_SHARE * c.size(c.largest()));
        IntList out = new IntList();
        for (int i = 0; i < p.size(); i++) {
            int k = c.componentOf(i);
            if (k >= 0 && c.size(k) >= floor) {
                out.add(i);
            }
        }
        return out.toArray();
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
        for (int k : kept) {
            if (!restIndex.anyWithin(s.points.x(k), s.points.y(k), delta)) {
                out.add(k);
            }
        }
        return out.toArray();
    }

    /**
     * The pose-1 points that the motion puts within tau of a pose-2 point.
     * Where a search made distance bounds for its targets (see
     * Subset#bound), they answer most points without a query.
     */
    static boolean[] within(PointSet src, RigidTransform t, Subset d, double tau) {
        return within(src, t, d, tau, 0);
    }

    /**
     * As {@link #within(PointSet, RigidTransform, Subset, double)}, or null
     * as soon as fewer than {@code needed} points can still be within: RANSAC
     * drops a hypothesis below half the best score unscored, and most of
     * them are clear after the sure answers (on ArticulatedBody3, 309 of the
     * 346 dropped), with the open points' queries left unasked.
     */
    static boolean[] within(PointSet src, RigidTransform t, Subset d, double tau, double needed) {
        int n = src.size();
        boolean[] mask = new boolean[n];
        org.rigidparts.core.DistanceBound bound = d.boundIfMade(tau);
        if (bound == null) {
            int hits = 0;
            for (int i = 0; i < n; i++) {
                mask[i] = d.index.anyWithin(t.applyX(src.x(i), src.y(i)), t.applyY(src.x(i), src.y(i)), tau);
                hits += mask[i] ? 1 : 0;
                if (hits + (n - 1 - i) < needed) {
                    return null;
                }
            }
            return mask;
        }
        // the sure answers first, with no branch on them, then a query for each point left open:
        // a branch per point on a mix of sure and open answers would be mispredicted often
        int[] open = scratch(n);
        int opened = 0;
        int hits = 0;
        for (int i = 0; i < n; i++) {
            int sure = bound.within(t.applyX(src.x(i), src.y(i)), t.applyY(src.x(i), src.y(i)));
            mask[i] = sure == 1;
            hits += sure == 1 ? 1 : 0;
            open[opened] = i;
            opened += sure < 0 ? 1 : 0;
        }
        if (hits + opened < needed) {
            return null;
        }
        for (int k = 0; k < opened; k++) {
            int i = open[k];
            mask[i] = d.index.anyWithin(t.applyX(src.x(i), src.y(i)), t.applyY(src.x(i), src.y(i)), tau);
            hits += mask[i] ? 1 : 0;
            if (hits + (opened - 1 - k) < needed) {
                return null;
            }
        }
        return mask;
    }

    /**
     * A buffer of at least n ints, this thread's own, which its caller
     * uses before it asks again: RANSAC tests thousands of motions one
     * after another, and a fresh buffer each time is kilobytes to clear and
     * collect per motion (1 % of puppet-arms-dense's time). Each thread keeps
     * one of at most {@link #KEPT_SCRATCH} ints; larger sets, which only a
     * search on all points gives ({@code --working-points all}, the thesis's
     * settings), get a fresh one.
     */
    static int[] scratch(int n) {
        if (n > KEPT_SCRATCH) {
            return new int[n];
        }
        int[] b = SCRATCH.get();
        if (b.length < n) {
            b = new int[KEPT_SCRATCH];
            SCRATCH.set(b);
        }
        return b;
    }

    /** Ints a thread keeps for {@link #scratch}, 16 KB: four times the default working set. */
    static final int KEPT_SCRATCH = 4096;

    private static final ThreadLocal<int[]> SCRATCH = ThreadLocal.withInitial(() -> new int[0]);

    private static int[] largest(Subset s, double radius, boolean[] mask) {
        PointSet p = s.points;
        RegionGrowing.Components c = s.grow(radius, mask);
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
