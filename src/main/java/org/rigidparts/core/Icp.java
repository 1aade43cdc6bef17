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
        private final boolean gaveUp;

        Result(RigidTransform transform, double forwardError, double backwardError, int iterations) {
            this(transform, forwardError, backwardError, iterations, false);
        }

        Result(RigidTransform transform, double forwardError, double backwardError, int iterations,
                boolean gaveUp) {
            this.gaveUp = gaveUp;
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

        /** Association and fit rounds over the whole source cluster. */
        public int iterations() {
            return iterations;
        }

        /** Whether the rounds stopped because the error could no longer reach the give-up level. */
        public boolean gaveUp() {
            return gaveUp;
        }
    }

    /**
     * Only the motion of {@link #register(PointSet, PointSet, GridIndex, RigidTransform)}:
     * for callers that never read the errors, which spares the backward
     * error's tree and its query per target point (a patch of 24 points
     * registered onto a pose of 2,000 would ask 2,000 of them).
     */
    public RigidTransform align(PointSet src, GridIndex dstIndex, RigidTransform initial) {
        return align(src, dstIndex.tree(), initial);
    }

    /** Only the motion of {@link #register(PointSet, PointSet, KdTree, RigidTransform)}. */
    public RigidTransform align(PointSet src, KdTree dstIndex, RigidTransform initial) {
        if (src.size() == 0 || dstIndex.points().size() == 0) {
            return initial;
        }
        return rounds(src, dstIndex, initial, Double.POSITIVE_INFINITY).best;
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
        return register(src, dst, dstIndex, initial, mustBeat, Double.POSITIVE_INFINITY);
    }

    /**
     * As {@link #register(PointSet, PointSet, KdTree, RigidTransform, double)},
     * for a caller that only asks whether the match error comes out below
     * {@code giveUpAbove} (the linear method's tau): the rounds stop once the
     * trimmed forward error could not get there within the rounds left, were
     * it to keep falling at the pace of the last round. Its motion then
     * settles on an even sample of {@link #FINISH_POINTS} points, near where
     * the full rounds would slowly have crept, and the errors are those of
     * one more association of the whole cluster. (Thesis 3.5.6 stops on a
     * match or at the round limit; this stops, too, once neither is in
     * reach.) +infinity runs every round that gains.
     */
    public Result register(PointSet src, PointSet dst, KdTree dstIndex, RigidTransform initial, double mustBeat,
            double giveUpAbove) {
        int n = src.size();
        if (n == 0 || dst.size() == 0) {
            return new Result(initial, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, 0);
        }
        Rounds r = rounds(src, dstIndex, initial, giveUpAbove);
        if (r.gaveUp && n > FINISH_POINTS) {
            // the motion still creeps: let it settle on an even sample, whose rounds cost a
            // fraction of a full one, then associate the whole cluster once more. (Keeping
            // whichever of the two motions fits the whole cluster better was tried: lower
            // accuracy, CHANGELOG.md, "Performance work", the 27th stop.)
            Rounds settled = rounds(src.subset(everyKth(n, (n + FINISH_POINTS - 1) / FINISH_POINTS)), dstIndex,
                    r.best, Double.POSITIVE_INFINITY);
            int[] match = new int[n];
            double error = forward(src, dstIndex, settled.best, r.match, match, null);
            r.best = settled.best;
            r.match = match;
            r.bestError = error;
        }
        // match is the association under best: the trimmed error needs no queries of its own
        double forward = trim > 0 ? trimmedForward(src, dst, r.best, r.match) : r.bestError;
        double backward = forward < mustBeat ? backward(src, dst, r.best) : Double.POSITIVE_INFINITY;
        return new Result(r.best, forward, backward, r.iterations, r.gaveUp);
    }

    /**
     * {@code r} with its backward error measured: for a registration made
     * with a {@code mustBeat} its forward error did not pass, whose caller
     * finds out later that it needs the symmetric error after all. The same
     * number as a registration that measured it at once.
     */
    public Result withBackward(Result r, PointSet src, PointSet dst) {
        if (src.size() == 0 || dst.size() == 0) {
            return r;
        }
        return new Result(r.transform, r.forwardError, backward(src, dst, r.transform), r.iterations, r.gaveUp);
    }

    /**
     * Size of the sample on which a motion that gave up settles: enough
     * points for a three-parameter fit to be steady, few enough that its
     * rounds are cheap next to a large cluster's. Against stopping where the
     * registration gave up, settling keeps the later decisions closer to
     * those of a fully converged run (CHANGELOG.md, "Performance work", the 27th stop).
     */
    static final int FINISH_POINTS = 64;

    /** Where a run of rounds ended. */
    private static final class Rounds {
        /** The best motion, its association and its mean squared error. */
        RigidTransform best;
        int[] match;
        double bestError;
        int iterations;
        /** Whether the rounds stopped because the error could not reach the give-up level. */
        boolean gaveUp;
    }

    /**
     * Association and fit rounds from {@code initial} while the error falls
     * (thesis 3.5.6), stopping early as described at
     * {@link #register(PointSet, PointSet, KdTree, RigidTransform, double, double)}.
     */
    private Rounds rounds(PointSet src, KdTree dstIndex, RigidTransform initial, double giveUpAbove) {
        PointSet dst = dstIndex.points();
        int n = src.size();
        int[] identity = new int[n];
        for (int i = 0; i < n; i++) {
            identity[i] = i;
        }
        Rounds r = new Rounds();
        r.best = initial;
        r.match = new int[n];
        double[] d2 = giveUpAbove < Double.POSITIVE_INFINITY ? new double[n] : null;
        r.bestError = forward(src, dstIndex, initial, null, r.match, d2);
        double bestTrimmed = d2 == null ? 0 : smallestMean(d2);
        int it = 0;
        while (it < maxIterations) {
            it++;
            RigidTransform next = Procrustes.fit(src, identity, dst, r.match, n);
            int[] nextMatch = new int[n];
            double err = forward(src, dstIndex, next, r.match, nextMatch, d2);
            if (!(err < r.bestError * (1 - 1e-9))) {
                break; // no further gain: the association is stable
            }
            if (d2 != null) {
                double trimmed = smallestMean(d2);
                // the faster of the two errors' paces, so that a trimmed error that fell less
                // this round than the mean (or rose) does not give up too soon
                double pace = Math.max(r.bestError - err, bestTrimmed - trimmed);
                r.gaveUp = trimmed - (maxIterations - it) * pace > giveUpAbove;
                bestTrimmed = trimmed;
            }
            r.bestError = err;
            r.best = next;
            boolean settled = java.util.Arrays.equals(r.match, nextMatch);
            r.match = nextMatch;
            if (r.gaveUp) {
                break;
            }
            if (settled && it < maxIterations) {
                // The same association fits the same motion again, with no gain: the next round
                // would end the loop. Counted as done, without its queries.
                it++;
                break;
            }
        }
        r.iterations = it;
        return r;
    }

    /** Indices 0, k, 2k, ... below n. */
    private static int[] everyKth(int n, int k) {
        int[] out = new int[(n + k - 1) / k];
        for (int i = 0; i < out.length; i++) {
            out[i] = i * k;
        }
        return out;
    }

    /**
     * The reported trimmed error's value, by selection instead of a sort. It
     * reorders d2, which the next round's association fills anew.
     */
    private double smallestMean(double[] d2) {
        double[] v = d2;
        int keep = trim > 0 ? Math.max(1, (int) Math.ceil((1 - trim) * v.length)) : v.length;
        if (keep < v.length) {
            Select.kth(v, keep - 1);
        }
        double sum = 0;
        for (int i = 0; i < keep; i++) {
            sum += v[i];
        }
        return sum / keep;
    }

    private static double forward(PointSet src, KdTree dstIndex, RigidTransform t, int[] guess, int[] match,
            double[] d2) {
        PointSet dst = dstIndex.points();
        double sum = 0;
        KdTree.Query q = new KdTree.Query();
        for (int i = 0; i < src.size(); i++) {
            double x = t.applyX(src.x(i), src.y(i));
            double y = t.applyY(src.x(i), src.y(i));
            int j = dstIndex.nearestFrom(x, y, guess == null ? -1 : guess[i], q);
            match[i] = j;
            double dx = dst.x(j) - x, dy = dst.y(j) - y;
            double e = dx * dx + dy * dy;
            if (d2 != null) {
                d2[i] = e;
            }
            sum += e;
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
        KdTree.Query q = new KdTree.Query();
        for (int j = 0; j < dst.size(); j++) {
            int i = movedIndex.nearest(dst.x(j), dst.y(j), -1, Double.POSITIVE_INFINITY, q);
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
