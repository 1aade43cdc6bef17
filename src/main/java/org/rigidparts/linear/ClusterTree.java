package org.rigidparts.linear;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ForkJoinTask;
import java.util.concurrent.RecursiveTask;
import org.rigidparts.core.CancelledException;
import org.rigidparts.core.Moments;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RigidTransform;

/**
 * Depth-first subdivision of two clusters into matching sub clusters
 * (thesis Algorithm 3.2). The leaves come out left to right, so neighbours in
 * the list are neighbours in the tree.
 */
final class ClusterTree {
    /** Clusters smaller than this cannot be registered meaningfully and end the recursion. */
    static final int MIN_CLUSTER_POINTS = 3;
    /**
     * Subtrees whose clusters hold fewer points than this, both poses
     * together, are subdivided on the thread that reached them: their ICP is
     * too short to pay for handing the work to another thread.
     */
    static final int FORK_POINTS = 128;

    private final PointSet pose1;
    private final PointSet pose2;
    private final ClusterMatcher matcher;
    private final int maxDepth;
    private final ProgressListener progress;
    private final boolean sideBySide;

    /**
     * @param sideBySide whether {@link #leaves} runs inside a ForkJoinPool
     *        and may subdivide there side by side
     */
    ClusterTree(PointSet pose1, PointSet pose2, ClusterMatcher matcher, int maxDepth, ProgressListener progress,
            boolean sideBySide) {
        this.sideBySide = sideBySide;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.matcher = matcher;
        this.maxDepth = maxDepth;
        this.progress = progress;
    }

    /**
     * The leaves below {@code root}, left to right. Side by side, the two
     * subtrees of a large node are subdivided at once; each subtree's leaves
     * do not depend on the other's, so the list is the same as on one
     * thread.
     */
    List<ClusterPair> leaves(ClusterPair root) {
        if (sideBySide && ForkJoinTask.inForkJoinPool()) {
            return new Subtree(root, 0).compute();
        }
        List<ClusterPair> out = new ArrayList<>();
        subdivide(root, 0, out);
        return out;
    }

    private void subdivide(ClusterPair node, int depth, List<ClusterPair> out) {
        ClusterPair[] halves = halves(node, depth, out);
        if (halves != null) {
            subdivide(halves[0], depth + 1, out);
            subdivide(halves[1], depth + 1, out);
        }
    }

    /** A subtree's leaves, its halves side by side when they are large enough. */
    private final class Subtree extends RecursiveTask<List<ClusterPair>> {
        private static final long serialVersionUID = 1L;
        private final ClusterPair node;
        private final int depth;

        Subtree(ClusterPair node, int depth) {
            this.node = node;
            this.depth = depth;
        }

        @Override
        protected List<ClusterPair> compute() {
            List<ClusterPair> out = new ArrayList<>();
            ClusterPair[] halves = halves(node, depth, out);
            if (halves == null) {
                return out;
            }
            if (size(halves[0]) < FORK_POINTS || size(halves[1]) < FORK_POINTS) {
                subdivide(halves[0], depth + 1, out);
                subdivide(halves[1], depth + 1, out);
                return out;
            }
            Subtree left = new Subtree(halves[0], depth + 1);
            left.fork();
            List<ClusterPair> right = new Subtree(halves[1], depth + 1).compute();
            out = left.join();
            out.addAll(right);
            return out;
        }
    }

    private static int size(ClusterPair c) {
        return c.pose1.length + c.pose2.length;
    }

    /**
     * Matches the node; when it is a leaf, adds it to {@code out} and
     * returns null, else returns its {left, right} halves.
     */
    private ClusterPair[] halves(ClusterPair node, int depth, List<ClusterPair> out) {
        if (progress.isCancelled()) {
            throw new CancelledException();
        }
        if (matcher.match(node) || depth >= maxDepth) {
            out.add(node);
            return null;
        }
        int[][] a = AxisDivider.split(pose1, node.pose1);
        int[][] b = AxisDivider.split(pose2, node.pose2);
        if (tooSmall(a[0]) || tooSmall(a[1]) || tooSmall(b[0]) || tooSmall(b[1])) {
            out.add(node); // cannot be divided further: keep as an unmatched leaf
            return null;
        }
        boolean crossed = halvesCrossed(a, b, node.registration.transform());
        return new ClusterPair[] {new ClusterPair(a[0], crossed ? b[1] : b[0]),
                new ClusterPair(a[1], crossed ? b[0] : b[1])};
    }

    private static boolean tooSmall(int[] c) {
        return c.length < MIN_CLUSTER_POINTS;
    }

    /**
     * Whether pose 1's left half corresponds to pose 2's right half. The thesis
     * pairs left with left (3.2), which fails when the principal axis flips
     * direction between the poses; the parent's best registration tells which
     * pairing puts the halves on top of each other.
     */
    private boolean halvesCrossed(int[][] a, int[][] b, RigidTransform t) {
        Moments al = Moments.of(pose1, a[0]), ar = Moments.of(pose1, a[1]);
        Moments bl = Moments.of(pose2, b[0]), br = Moments.of(pose2, b[1]);
        double straight = distance(t, al, bl) + distance(t, ar, br);
        double crossed = distance(t, al, br) + distance(t, ar, bl);
        return crossed < straight;
    }

    private static double distance(RigidTransform t, Moments a, Moments b) {
        double x = t.applyX(a.centroidX(), a.centroidY());
        double y = t.applyY(a.centroidX(), a.centroidY());
        return Math.hypot(x - b.centroidX(), y - b.centroidY());
    }
}
