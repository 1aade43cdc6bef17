package org.rigidparts.linear;

import java.util.concurrent.ForkJoinTask;
import org.rigidparts.core.Icp;
import org.rigidparts.core.KdTree;
import org.rigidparts.core.Moments;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Decides whether two associated clusters match (thesis 3.2, 3.5.6): align
 * their principal axes and centroids, refine by ICP, and compare the error
 * e_avg (eq. 3.3) with the threshold tau.
 */
final class ClusterMatcher {
    private final PointSet pose1;
    private final PointSet pose2;
    private final Icp icp;
    private final double threshold;
    private final boolean sideBySide;
    private static final double INF = Double.POSITIVE_INFINITY;

    /** @param sideBySide whether registrations run inside a ForkJoinPool and may use it */
    ClusterMatcher(PointSet pose1, PointSet pose2, Icp icp, double threshold, boolean sideBySide) {
        this.sideBySide = sideBySide;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.icp = icp;
        this.threshold = threshold;
    }

    double threshold() {
        return threshold;
    }

    /** Registers the pair, stores the result in it, and returns whether it matches. */
    boolean match(ClusterPair pair) {
        pair.registration = register(pair.pose1, pair.pose2);
        pair.matched = pair.registration.symmetricError() < threshold;
        return pair.matched;
    }

    /**
     * Best registration of two clusters. A principal axis has no sign, so the
     * initial alignment of thesis 3.5.6 is tried with both directions and the
     * lower error wins. Each direction gives up once it can no longer
     * reach tau within ICP's round limit (see {@link Icp}): most nodes of the
     * tree's upper levels span several parts and creep for dozens of rounds
     * towards an error far above tau. Side by side, the second direction of a
     * large pair runs beside the first; it then measures its backward error
     * even where it cannot win, which changes no choice (see below).
     */
    Icp.Result register(int[] a, int[] b) {
        PointSet pa = pose1.subset(a);
        PointSet pb = pose2.subset(b);
        Moments ma = Moments.of(pa);
        Moments mb = Moments.of(pb);
        double turn = mb.orientation() - ma.orientation();
        KdTree tree = new KdTree(pb); // both directions register onto the same points
        if (sideBySide && a.length + b.length >= ClusterTree.FORK_POINTS && ForkJoinTask.inForkJoinPool()) {
            ForkJoinTask<Icp.Result> other = ForkJoinTask.adapt(
                    () -> icp.register(pa, pb, tree, start(turn + Math.PI, ma, mb), INF, threshold)).fork();
            Icp.Result first = icp.register(pa, pb, tree, start(turn, ma, mb), INF, threshold);
            Icp.Result second = other.join();
            return second.symmetricError() < first.symmetricError() ? second : first;
        }
        Icp.Result best = null;
        for (int flip = 0; flip < 2; flip++) {
            // the second direction only counts if it beats the first: no backward error otherwise
            // (its symmetric error is at least its forward error, so a measured one would lose too)
            Icp.Result r = icp.register(pa, pb, tree, start(turn + flip * Math.PI, ma, mb),
                    best == null ? INF : best.symmetricError(), threshold);
            if (best == null || r.symmetricError() < best.symmetricError()) {
                best = r;
            }
        }
        return best;
    }

    /** Thesis 3.5.6: turn by {@code angle} about the source centroid, then move it onto the target's. */
    private static RigidTransform start(double angle, Moments ma, Moments mb) {
        RigidTransform rot = RigidTransform.rotationAbout(angle, ma.centroidX(), ma.centroidY());
        return new RigidTransform(angle, rot.tx() + mb.centroidX() - ma.centroidX(),
                rot.ty() + mb.centroidY() - ma.centroidY());
    }
}
