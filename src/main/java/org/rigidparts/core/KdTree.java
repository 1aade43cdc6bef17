package org.rigidparts.core;

/**
 * A 2-d tree over a point set for nearest-point queries whose answer may lie
 * far away. A grid's ring search looks at every cell up to the answer's
 * distance, so its cost grows with the square of that distance; the tree's
 * grows with the logarithm of the points. ICP asks exactly such queries
 * while a cluster is still far from its match.
 *
 * <p>Each node splits its points at the median of the coordinate they spread
 * most along; a leaf holds at most {@link #LEAF} points, whose coordinates lie
 * side by side in memory. The answer is exact and, like {@link GridIndex}'s,
 * goes to the lower index among points at the same distance.
 */
public final class KdTree {
    /**
     * Most points in a leaf. A leaf's scan is one tight loop over adjacent
     * slots, cheaper per point than a node's descent: against 8, 32 made the
     * linear pipeline 0.80 of the time on puppet-arms-dense and 0.93 on
     * ArticulatedBody3 (24 alike, 48 slower; CHANGELOG.md, "Performance work",
     * the 25th stop).
     */
    static final int LEAF = 32;

    private final PointSet points;
    /** Coordinates and point index of each slot; a leaf's points are one span of slots. */
    private final double[] slotX;
    private final double[] slotY;
    private final int[] slotId;
    /** Per node: first and one-past-last slot, split axis (0 = x, 1 = y, -1 = leaf), split value, right child. */
    private final int[] lo;
    private final int[] hi;
    private final byte[] axis;
    private final double[] split;
    private final int[] right;
    private int nodes;

    public KdTree(PointSet points) {
        this.points = points;
        int n = points.size();
        slotX = new double[n];
        slotY = new double[n];
        slotId = new int[n];
        for (int i = 0; i < n; i++) {
            slotId[i] = i;
            slotX[i] = points.x(i);
            slotY[i] = points.y(i);
        }
        // a tree with leaves of at least LEAF / 2 points has fewer than 4n / LEAF + 1 nodes
        int capacity = Math.max(1, 4 * n / LEAF + 2);
        lo = new int[capacity];
        hi = new int[capacity];
        axis = new byte[capacity];
        split = new double[capacity];
        right = new int[capacity];
        if (n > 0) {
            build(0, n);
        }
    }

    /** Builds the subtree of slots [from, to) in preorder and returns its node. */
    private int build(int from, int to) {
        int node = nodes++;
        lo[node] = from;
        hi[node] = to;
        if (to - from <= LEAF) {
            axis[node] = -1;
            return node;
        }
        double minX = Double.POSITIVE_INFINITY, maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int s = from; s < to; s++) {
            minX = Math.min(minX, slotX[s]);
            maxX = Math.max(maxX, slotX[s]);
            minY = Math.min(minY, slotY[s]);
            maxY = Math.max(maxY, slotY[s]);
        }
        boolean alongX = maxX - minX >= maxY - minY;
        int mid = (from + to) >>> 1;
        select(from, to - 1, mid, alongX);
        axis[node] = (byte) (alongX ? 0 : 1);
        split[node] = alongX ? slotX[mid] : slotY[mid];
        build(from, mid); // the left child is node + 1
        right[node] = build(mid, to);
        return node;
    }

    /** Reorders slots [a, b] so that slot k holds the value it would hold sorted, smaller ones before it. */
    private void select(int a, int b, int k, boolean alongX) {
        double[] key = alongX ? slotX : slotY;
        while (b > a) {
            double pivot = key[(a + b) >>> 1];
            int i = a, j = b;
            while (i <= j) {
                while (key[i] < pivot) {
                    i++;
                }
                while (key[j] > pivot) {
                    j--;
                }
                if (i <= j) {
                    swap(i++, j--);
                }
            }
            if (k <= j) {
                b = j;
            } else if (k >= i) {
                a = i;
            } else {
                return;
            }
        }
    }

    private void swap(int i, int j) {
        double x = slotX[i], y = slotY[i];
        int id = slotId[i];
        slotX[i] = slotX[j];
        slotY[i] = slotY[j];
        slotId[i] = slotId[j];
        slotX[j] = x;
        slotY[j] = y;
        slotId[j] = id;
    }

    /**
     * The nearest point to (qx, qy) other than {@code exclude} within
     * {@code maxDistance} (inclusive; infinity for no bound), or -1 when none
     * is.
     */
    public int nearest(double qx, double qy, int exclude, double maxDistance) {
        return nearest(qx, qy, exclude, maxDistance, new Query());
    }

    /**
     * As {@link #nearest(double, double, int, double)}, with a query object
     * the caller reuses for its many queries: the recursive search keeps it
     * from being optimised away, and ICP asks tens of thousands of queries
     * per pose pair.
     */
    public int nearest(double qx, double qy, int exclude, double maxDistance, Query q) {
        if (nodes == 0) {
            return -1;
        }
        q.set(qx, qy, exclude, -1, maxDistance * maxDistance);
        search(0, q);
        return q.best;
    }

    /**
     * The nearest point to (qx, qy), the same answer as without a guess;
     * {@code guess}, a point that is likely near (last round's match in
     * ICP, say), or -1, only lets the search skip branches sooner.
     */
    public int nearestFrom(double qx, double qy, int guess) {
        return nearestFrom(qx, qy, guess, new Query());
    }

    /** As {@link #nearestFrom(double, double, int)}, with a reused query object (see {@link #nearest(double, double, int, double, Query)}). */
    public int nearestFrom(double qx, double qy, int guess, Query q) {
        if (nodes == 0) {
            return -1;
        }
        double bound = Double.POSITIVE_INFINITY;
        if (guess >= 0) {
            double dx = points.x(guess) - qx, dy = points.y(guess) - qy;
            bound = dx * dx + dy * dy;
        }
        q.set(qx, qy, -1, guess, bound);
        search(0, q);
        return q.best;
    }

    /**
     * One query's place and best answer so far (-1 with the bound as its
     * squared distance). One object serves one thread's queries in turn.
     */
    public static final class Query {
        double x;
        double y;
        int exclude;
        int best;
        double bestD2;

        void set(double x, double y, int exclude, int best, double bestD2) {
            this.x = x;
            this.y = y;
            this.exclude = exclude;
            this.best = best;
            this.bestD2 = bestD2;
        }
    }

    private void search(int node, Query q) {
        while (axis[node] >= 0) {
            double diff = (axis[node] == 0 ? q.x : q.y) - split[node];
            int near = diff <= 0 ? node + 1 : right[node];
            int far = diff <= 0 ? right[node] : node + 1;
            search(near, q);
            // every point on the far side is at least |diff| away; equal distances may still win a tie
            if (!(diff * diff <= q.bestD2)) {
                return;
            }
            node = far;
        }
        double bestD2 = q.bestD2, qx = q.x, qy = q.y;
        int best = q.best;
        for (int s = lo[node], end = hi[node]; s < end; s++) {
            double dx = slotX[s] - qx, dy = slotY[s] - qy;
            double d2 = dx * dx + dy * dy;
            if (d2 <= bestD2) {
                int id = slotId[s];
                if (id != q.exclude && (d2 < bestD2 || best < 0 || id < best)) {
                    bestD2 = d2;
                    best = id;
                }
            }
        }
        q.best = best;
        q.bestD2 = bestD2;
    }

    /** The points the tree was built over. */
    public PointSet points() {
        return points;
    }

}
