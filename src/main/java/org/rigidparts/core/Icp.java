package org.rigidparts.core;

/**
 * Iterative closest point registration of one cluster onto another
 * (thesis 3.5.6): nearest-neighbour association, then a closed-form rigid
 * {@link Procrustes} fit, repeated while the error falls. The error is the
 * mean squared distance per point, e_avg of thesis eq. 3.3.
 */
public final class Icp {
    private final int maxIterations;
    private final double trim;

    /** @param maxIterations upper bound on association/fit rounds */
    public Icp(int maxIterations) {
        this(maxIterations, 0.0);
    }

    /**
     * @param trim share of the largest residuals, in [0, 0.5), left out of the
     *        reported errors (0 = the plain mean of eq. 3.3)
     */
    public Icp(int maxIterations, double trim) {
        if (maxIterations < 1) {
            throw new IllegalArgumentException("maxIterations must be at least 1");
        }
        if (!(trim >= 0 && trim < 0.5)) {
            throw new IllegalArgumentException("trim must be in [0, 0.5): " + trim);
        }
        this.maxIterations = maxIterations;
        this.trim = trim;
    }

    /** Outcome of one registration. */
    public static final class Result {
        private final RigidTransform transform;
        private final double forwardError;
        private final double backwardError;
        private final int iterations;

        Result(RigidTransform transform, double forwardError, double backwardError, int iterations) {
            this.transform = transform;
            this.forwardError = forwardError;
            this.backwardError = backwardError;
            this.iterations = iterations;
        }

        /** Transform from the source cluster (pose 1) to the target cluster (pose 2). */
        public RigidTransform transform() {
            return transform;
        }

        /** e_avg from each transformed source point to its nearest target point (eq. 3.3). */
        public double forwardError() {
            return forwardError;
        }

        /** e_avg from each target point to its nearest transformed source point. */
        public double backwardError() {
            return backwardError;
        }

        /**
         * The larger of both directions, so that surplus points on either side
         * count (thesis 3.2 leaves surplus target points out).
         */
        public double symmetricError() {
            return Math.max(forwardError, backwardError);
        }

        public int iterations() {
            return iterations;
        }
    }

    /** Registers src onto dst, both given whole, starting from {@code initial}. */
    public Result register(PointSet src, PointSet dst, RigidTransform initial) {
        return register(src, dst, new KdTree(dst), initial);
    }

    /** Registers src onto dst, reusing an index already built over dst. */
    public Result register(PointSet src, PointSet dst, GridIndex dstIndex, RigidTransform initial) {
        return register(src, dst, dstIndex.tree(), initial);
    }

    /**
     * Registers src onto dst, reusing a tree already built over dst. ICP asks
     * only for nearest points however far, which a tree answers at a cost
     * that does not grow with the distance, unlike a grid's ring search.
     */
    public Result register(PointSet src, PointSet dst, KdTree dstIndex, RigidTransform initial) {
        return register(src, dst, dstIndex, initial, Double.POSITIVE_INFINITY);
    }

    /**
     * As {@link #register(PointSet, PointSet, KdTree, RigidTransform)} for a
     * registration that only counts if its {@link Result#symmetricError}
     * comes out below {@code mustBeat}: when the forward error alone is not,
     * the backward error is not measured and reads +infinity, which leaves
     * the symmetric error on the losing side as well.
     */
    public Result register(PointSet src, PointSet dst, KdTree dstIndex, RigidTransform initial, double mustBeat) {
        int n = src.size();
        if (n == 0 || dst.size() == 0) {
            return new Result(initial, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, 0);
        }
        int[] identity = new int[n];
        for (int i = 0; i < n; i++) {
            identity[i] = i;
        }
        int[] match = new int[n];
        RigidTransform current = initial;
        RigidTransform best = initial;
        double bestError = forward(src, dstIndex, current, null, match);
        int it = 0;
        while (it < maxIterations) {
            it++;
            RigidTransform next = Procrustes.fit(src, identity, dst, match, n);
            int[] nextMatch = new int[n];
            double err = forward(src, dstIndex, next, match, nextMatch);
            if (!(err < bestError * (1 - 1e-9))) {
                break; // no further gain: the association is stable
            }
            bestError = err;
            best = next;
            current = next;
            boolean settled = java.util.Arrays.equals(match, nextMatch);
            match = nextMatch;
            if (settled && it < maxIterations) {
                // The same association fits the same motion again, with no gain: the next round
                // would end the loop. Counted as done, without its queries.
                it++;
                break;
            }
        }
        // match is the association under best: the trimmed error needs no queries of its own
        double forward = trim > 0 ? trimmedForward(src, dst, best, match) : bestError;
        double backward = forward < mustBeat ? backward(src, dst, best) : Double.POSITIVE_INFINITY;
        return new Result(best, forward, backward, it);
    }

    /**
     * Mean squared nearest-neighbour distance of T(src) to dst; fills match.
     * Last round's match, when given, is where each query starts looking:
     * after a small step of the transform it is at or next to the answer.
     */
    private static double forward(PointSet src, KdTree dstIndex, RigidTransform t, int[] guess, int[] match) {
        PointSet dst = dstIndex.points();
        double sum = 0;
        for (int i = 0; i < src.size(); i++) {
            double x = t.applyX(src.x(i), src.y(i));
            double y = t.applyY(src.x(i), src.y(i));
            int j = dstIndex.nearestFrom(x, y, guess == null ? -1 : guess[i]);
            match[i] = j;
            double dx = dst.x(j) - x, dy = dst.y(j) - y;
            sum += dx * dx + dy * dy;
        }
        return sum / src.size();
    }

    private double trimmedForward(PointSet src, PointSet dst, RigidTransform t, int[] match) {
        double[] d2 = new double[src.size()];
        for (int i = 0; i < src.size(); i++) {
            double x = t.applyX(src.x(i), src.y(i));
            double y = t.applyY(src.x(i), src.y(i));
            int j = match[i];
            d2[i] = (dst.x(j) - x) * (dst.x(j) - x) + (dst.y(j) - y) * (dst.y(j) - y);
        }
        return trimmedMean(d2);
    }

    private double backward(PointSet src, PointSet dst, RigidTransform t) {
        PointSet moved = src.transformed(t);
        // only unbounded queries: a tree alone answers them, no grid needed
        KdTree movedIndex = new KdTree(moved);
        double[] d2 = new double[dst.size()];
        for (int j = 0; j < dst.size(); j++) {
            int i = movedIndex.nearest(dst.x(j), dst.y(j), -1, Double.POSITIVE_INFINITY);
            double dx = moved.x(i) - dst.x(j), dy = moved.y(i) - dst.y(j);
            d2[j] = dx * dx + dy * dy;
        }
        return trimmedMean(d2);
    }

    /** Mean of the values after leaving out the largest {@code trim} share. */
    private double trimmedMean(double[] values) {
        int keep = values.length;
        if (trim > 0) {
            java.util.Arrays.sort(values);
            keep = Math.max(1, (int) Math.ceil((1 - trim) * values.length));
        }
        double sum = 0;
        for (int i = 0; i < keep; i++) {
            sum += values[i];
        }
        return sum / keep;
    }
}
