package org.rigidparts.linear;

import java.util.ArrayList;
import java.util.List;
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

    private final PointSet pose1;
    private final PointSet pose2;
    private final ClusterMatcher matcher;
    private final int maxDepth;
    private final ProgressListener progress;
    private int nodesVisited;

    ClusterTree(PointSet pose1, PointSet pose2, ClusterMatcher matcher, int maxDepth, ProgressListener progress) {
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.matcher = matcher;
        this.maxDepth = maxDepth;
        this.progress = progress;
    }

    int nodesVisited() {
        return nodesVisited;
    }

    List<ClusterPair> leaves(ClusterPair root) {
        List<ClusterPair> out = new ArrayList<>();
        subdivide(root, 0, out);
        return out;
    }

    private void subdivide(ClusterPair node, int depth, List<ClusterPair> out) {
        if (progress.isCancelled()) {
            throw new CancelledException();
        }
        nodesVisited++;
        if (matcher.match(node) || depth >= maxDepth) {
            out.add(node);
            return;
        }
        int[][] a = AxisDivider.split(pose1, node.pose1);
        int[][] b = AxisDivider.split(pose2, node.pose2);
        if (tooSmall(a[0]) || tooSmall(a[1]) || tooSmall(b[0]) || tooSmall(b[1])) {
            out.add(node); // cannot be divided further: keep as an unmatched leaf
            return;
        }
        boolean crossed = halvesCrossed(a, b, node.registration.transform());
        ClusterPair left = new ClusterPair(a[0], crossed ? b[1] : b[0]);
        ClusterPair right = new ClusterPair(a[1], crossed ? b[0] : b[1]);
        subdivide(left, depth + 1, out);
        subdivide(right, depth + 1, out);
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
