package org.rigidparts.linear;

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

    ClusterMatcher(PointSet pose1, PointSet pose2, Icp icp, double threshold) {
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
     * lower error wins.
     */
    Icp.Result register(int[] a, int[] b) {
        PointSet pa = pose1.subset(a);
        PointSet pb = pose2.subset(b);
        Moments ma = Moments.of(pa);
        Moments mb = Moments.of(pb);
        double turn = mb.orientation() - ma.orientation();
        Icp.Result best = null;
        KdTree tree = new KdTree(pb); // both directions register onto the same points
        for (int flip = 0; flip < 2; flip++) {
            double angle = turn + flip * Math.PI;
            RigidTransform rot = RigidTransform.rotationAbout(angle, ma.centroidX(), ma.centroidY());
            RigidTransform init = new RigidTransform(angle,
                    rot.tx() + mb.centroidX() - ma.centroidX(), rot.ty() + mb.centroidY() - ma.centroidY());
            // the second direction only counts if it beats the first: no backward error otherwise
            Icp.Result r = icp.register(pa, pb, tree, init,
                    best == null ? Double.POSITIVE_INFINITY : best.symmetricError());
            if (best == null || r.symmetricError() < best.symmetricError()) {
                best = r;
            }
        }
        return best;
    }
}
