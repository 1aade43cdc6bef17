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
     * towards an error far above tau. On one thread, each direction's
     * backward error is measured only where the choice between them needs
     * it (see below). Side by side, the second direction of a large pair runs
     * beside the first, and both measure theirs, which changes no choice.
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
        // Both directions' forward errors first, the backward errors only where the choice needs
        // them: a symmetric error is at least its forward error, so when the second direction's
        // symmetric error is below the first's forward error, the first loses unmeasured. Otherwise
        // the same errors are measured as when the first measured its own at once, and the same
        // direction wins (ties to the first).
        Icp.Result first = icp.register(pa, pb, tree, start(turn, ma, mb), NONE, threshold);
        Icp.Result second = icp.register(pa, pb, tree, start(turn + Math.PI, ma, mb), NONE, threshold);
        if (second.forwardError() < first.forwardError()) {
            second = icp.withBackward(second, pa, pb);
            if (second.symmetricError() < first.forwardError()) {
                return second;
            }
            first = icp.withBackward(first, pa, pb);
            return second.symmetricError() < first.symmetricError() ? second : first;
        }
        first = icp.withBackward(first, pa, pb);
        if (second.forwardError() < first.symmetricError()) {
            second = icp.withBackward(second, pa, pb);
            return second.symmetricError() < first.symmetricError() ? second : first;
        }
        return first;
    }

    /** A mustBeat no forward error passes: the registration leaves its backward error unmeasured. */
    private static final double NONE = Double.NEGATIVE_INFINITY;

    /** Thesis 3.5.6: turn by {@code angle} about the source centroid, then move it onto the target's. */
    private static RigidTransform start(double angle, Moments ma, Moments mb) {
        RigidTransform rot = RigidTransform.rotationAbout(angle, ma.centroidX(), ma.centroidY());
        return new RigidTransform(angle, rot.tx() + mb.centroidX() - ma.centroidX(),
                rot.ty() + mb.centroidY() - ma.centroidY());
    }
}
