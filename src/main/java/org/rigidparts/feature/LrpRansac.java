package org.rigidparts.feature;

import java.util.Random;
import org.rigidparts.core.Icp;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Procrustes;
import org.rigidparts.core.RigidTransform;

/**
 * RANSAC for the largest rigid part (thesis 4.2.5, 4.3.3). Each sample of
 * two correspondences gives a rigid motion (the thesis solved an affine one
 * from two pairs, which is underdetermined); a sample is skipped when its two
 * points are too close for a stable angle, or when the two pairs' distances
 * disagree by more than a rigid motion allows. A hypothesis scores the size
 * of the largest pose-1 cluster it overlaps. The number of draws follows
 * N = log(1 - p) / log(1 - w^2), with w the best hypothesis's share of
 * inlier correspondences, up to a cap; the thesis's eq. 4.12 is not that
 * formula. The winner is refined on all its inlier correspondences and by
 * ICP on its cluster. The thesis scores the largest overlapping cluster; we
 * score all overlapping clusters of a part's size (see Overlap.meaningful).
 */
final class LrpRansac {
    /** Outcome: the motion, the two clusters (slots into the subsets) and the inlier correspondences. */
    static final class Result {
        final RigidTransform transform;
        final Overlap overlap;
        final int[] inliers;
        final int iterations;
        /** Runner-up motions, best first, whose pose-1 clusters differ from the winner's and each other's. */
        final java.util.List<RigidTransform> alternatives;

        Result(RigidTransform transform, Overlap overlap, int[] inliers, int iterations,
                java.util.List<RigidTransform> alternatives) {
            this.transform = transform;
            this.overlap = overlap;
            this.inliers = inliers;
            this.iterations = iterations;
            this.alternatives = alternatives;
        }
    }

    private final double tau;
    private final double growRadius;
    private final double inlierDistance;
    private final double minBaseline;
    private final double confidence;
    private final int maxIterations;
    private final double resolution;

    private final int min1;
    private final int min2;

    /**
     * @param min1 smallest overlapping cluster that counts in pose 1 ({@code min2}: pose 2);
     *        {@code Integer.MAX_VALUE} keeps the thesis's largest cluster only
     */
    LrpRansac(double tau, double growRadius, double minBaseline, double confidence, int maxIterations,
            double resolution, int min1, int min2) {
        this.min1 = min1;
        this.min2 = min2;
        this.tau = tau;
        this.growRadius = growRadius;
        this.inlierDistance = 2 * tau;
        this.minBaseline = minBaseline;
        this.confidence = confidence;
        this.maxIterations = maxIterations;
        this.resolution = resolution;
    }

    /**
     * @param src the pose-1 candidates, {@code dst} the pose-2 candidates
     * @param cs correspondences as slots into src and dst
     * @return null when no valid sample exists
     */
    Result run(Subset src, Subset dst, Correspondences cs, Random rng) {
        return run(src, dst, cs, rng, java.util.Collections.<RigidTransform>emptyList());
    }

    /**
     * As {@link #run(Subset, Subset, Correspondences, Random)}, with further
     * hypotheses from elsewhere (see PatchAlignment) scored first on the same
     * terms.
     */
    Result run(Subset src, Subset dst, Correspondences cs, Random rng, java.util.List<RigidTransform> extra) {
        int m = cs.size();
        RigidTransform best = null;
        int bestScore = -1;
        Leaders leaders = new Leaders(LEADERS, src.points, DISTINCT * tau);
        for (RigidTransform t : extra) {
            int score = score(src, dst, t);
            leaders.offer(score, t);
            if (score > bestScore) {
                bestScore = score;
                best = t;
            }
        }
        if (m < 2 && best == null) {
            return null;
        }
        int bestInliers = 0;
        long needed = m < 2 ? 0 : maxIterations;
        int it = 0;
        int draws = 0;
        PairOrder order = PairOrder.of(m, 20L * maxIterations, rng);
        // Degenerate samples do not count as iterations, but draws are capped too, so this ends.
        while (it < needed && draws < 20L * maxIterations && (order == null || draws < order.size())) {
            int a, b;
            if (order != null) {
                a = order.first[draws];
                b = order.second[draws];
            } else {
                a = rng.nextInt(m);
                b = rng.nextInt(m - 1);
                if (b >= a) {
                    b++;
                }
            }
            draws++;
            RigidTransform t = sample(src.points, dst.points, cs, a, b);
            if (t == null) {
                continue;
            }
            it++;
            // A hypothesis scoring below half the best can neither win nor be returned as an
            // alternative, which needs half the final best; offered, it would only move leaders
            // below that half. Its overlapping points bound its score from above.
            double half = 0.5 * bestScore;
            boolean[] overlapping = null;
            if (bestScore > 0) {
                // on few points the estimate looks at every one: it is then the count made below
                if (quickStride(src.size()) > 1 && quickOverlapBelow(src, dst, t, half)) {
                    continue;
                }
                overlapping = Overlap.within(src.points, t, dst, tau, half);
                if (overlapping == null) { // fewer than half the best overlap
                    continue;
                }
            }
            int score = overlapping == null ? score(src, dst, t) : score(src, overlapping);
            leaders.offer(score, t);
            if (score > bestScore) {
                bestScore = score;
                best = t;
                bestInliers = inliers(src.points, dst.points, cs, t).length;
                double w = bestInliers / (double) m;
                needed = Math.min(maxIterations, requiredIterations(w));
            }
        }
        if (best == null) {
            return null;
        }
        RigidTransform refined = refine(src, dst, cs, best);
        Overlap o = overlap(src, dst, refined);
        if (o.cluster1.length < bestScore) {
            refined = best; // refinement must not lose support
            o = overlap(src, dst, best);
        }
        return new Result(refined, o, inliers(src.points, dst.points, cs, refined), it,
                alternatives(src, dst, refined, leaders, bestScore));
    }

    /** Hypotheses remembered as runners-up. */
    static final int LEADERS = 24;
    /** Alternatives returned at most. */
    static final int ALTERNATIVES = 6;

    /**
     * The best runners-up whose motions differ from the winner's and from
     * each other's on the points they explain, scoring at least half the
     * winner's. Motions are compared, not clusters: on a chain of alike links
     * a motion that slides the chain by one link overlaps more points than
     * the right one, and the right one's cluster lies inside the wrong one's.
     */
    private java.util.List<RigidTransform> alternatives(Subset src, Subset dst, RigidTransform winner, Leaders leaders,
            int bestScore) {
        java.util.List<RigidTransform> taken = new java.util.ArrayList<>();
        taken.add(winner);
        java.util.List<RigidTransform> out = new java.util.ArrayList<>();
        for (int k = 0; k < leaders.size && out.size() < ALTERNATIVES; k++) {
            if (leaders.score[k] < 0.5 * bestScore) {
                break;
            }
            RigidTransform t = leaders.motion[k];
            int[] c = overlapSource(src, dst, t);
            boolean fresh = true;
            for (RigidTransform u : taken) {
                fresh &= medianDisplacement(src.points, c, t, u) > DISTINCT * tau;
            }
            if (fresh) {
                taken.add(t);
                out.add(t);
            }
        }
        return out;
    }

    /** Two motions that move a cluster's points, by the median, less than this many taus apart are one. */
    static final double DISTINCT = 4.0;

    private static double medianDisplacement(PointSet p, int[] c, RigidTransform a, RigidTransform b) {
        if (c.length == 0) {
            return 0;
        }
        double[] d = new double[c.length];
        for (int k = 0; k < c.length; k++) {
            double x = p.x(c[k]), y = p.y(c[k]);
            d[k] = Math.hypot(a.applyX(x, y) - b.applyX(x, y), a.applyY(x, y) - b.applyY(x, y));
        }
        return org.rigidparts.core.Select.kth(d, d.length / 2);
    }

    /**
     * The highest-scoring distinct hypotheses seen, best first. RANSAC draws
     * the winner's motion again and again with small differences; a new
     * hypothesis that moves a handful of spread reference points like one
     * already held (median within {@code alike} px) replaces it only when it
     * scores higher, so the list keeps different motions.
     */
    private static final class Leaders {
        final int[] score;
        final RigidTransform[] motion;
        int size;
        private final double[] refX;
        private final double[] refY;
        private final double alike;

        Leaders(int capacity, PointSet points, double alike) {
            score = new int[capacity];
            motion = new RigidTransform[capacity];
            int[] ref = PatchAlignment.spread(points, REFERENCE_POINTS);
            refX = new double[ref.length];
            refY = new double[ref.length];
            for (int k = 0; k < ref.length; k++) {
                refX[k] = points.x(ref[k]);
                refY[k] = points.y(ref[k]);
            }
            this.alike = alike;
        }

        void offer(int s, RigidTransform t) {
            for (int k = 0; k < size; k++) {
                if (same(motion[k], t)) {
                    if (s > score[k]) {
                        remove(k);
                        break;
                    }
                    return;
                }
            }
            if (size == score.length && s <= score[size - 1]) {
                return;
            }
            int k = size < score.length ? size++ : size - 1;
            while (k > 0 && score[k - 1] < s) {
                score[k] = score[k - 1];
                motion[k] = motion[k - 1];
                k--;
            }
            score[k] = s;
            motion[k] = t;
        }

        private void remove(int k) {
            for (int j = k; j < size - 1; j++) {
                score[j] = score[j + 1];
                motion[j] = motion[j + 1];
            }
            size--;
        }

        /**
         * Whether the median displacement of the reference points is at most
         * {@code alike}: the (n/2)-th smallest of n is, exactly when more than
         * n/2 of them are. Counted, with the squared distance deciding where
         * it is clear of the limit and the hypot, as before, where it is not.
         */
        private boolean same(RigidTransform a, RigidTransform b) {
            int n = refX.length, need = n / 2 + 1, near = 0;
            double lo = alike * alike * (1 - 1e-9), hi = alike * alike * (1 + 1e-9);
            for (int k = 0; k < n; k++) {
                double dx = a.applyX(refX[k], refY[k]) - b.applyX(refX[k], refY[k]);
                double dy = a.applyY(refX[k], refY[k]) - b.applyY(refX[k], refY[k]);
                double d2 = dx * dx + dy * dy;
                if (d2 < lo || (d2 <= hi && Math.hypot(dx, dy) <= alike)) {
                    if (++near >= need) {
                        return true;
                    }
                } else if (near + (n - 1 - k) < need) {
                    return false; // too few points left to make a majority
                }
            }
            return false;
        }
    }

    /** Spread points on which two hypotheses are compared. */
    static final int REFERENCE_POINTS = 8;

    /**
     * The points a hypothesis overlaps, in clusters of a part's size (see
     * {@link Overlap#meaningful}); with no such floor, the thesis's largest cluster.
     */
    private int score(Subset src, Subset dst, RigidTransform t) {
        return score(src, Overlap.within(src.points, t, dst, tau));
    }

    /** {@link #score(Subset, Subset, RigidTransform)} from the hypothesis's {@link Overlap#within} mask, which it clears. */
    private int score(Subset src, boolean[] overlapping) {
        return min1 == Integer.MAX_VALUE ? Overlap.sourceClusterSize(src, growRadius, overlapping)
                : Overlap.meaningfulSourceSize(src, growRadius, overlapping, min1);
    }

    private int[] overlapSource(Subset src, Subset dst, RigidTransform t) {
        return min1 == Integer.MAX_VALUE ? Overlap.sourceCluster(src, dst, t, tau, growRadius)
                : Overlap.meaningfulSource(src, dst, t, tau, growRadius, min1);
    }

    private Overlap overlap(Subset src, Subset dst, RigidTransform t) {
        return min1 == Integer.MAX_VALUE ? Overlap.of(src, dst, t, tau, growRadius)
                : Overlap.meaningful(src, dst, t, tau, growRadius, min1, min2);
    }

    /** Every how many points {@link #quickOverlapBelow} looks at. */
    private static int quickStride(int n) {
        return Math.max(1, n / 200);
    }

    /**
     * Whether an estimate of how many pose-1 points a hypothesis overlaps,
     * from every k-th point (at most about 200 looked at), falls below
     * {@code half}. The full score counts only overlapping points, so a
     * hypothesis whose estimate is far below the best score can be dropped
     * without scoring it. The looking stops once even the points not yet
     * looked at could not lift the estimate to {@code half}.
     */
    private boolean quickOverlapBelow(Subset src, Subset dst, RigidTransform t, double half) {
        int n = src.size();
        int stride = quickStride(n);
        int samples = (n + stride - 1) / stride;
        int hits = 0;
        org.rigidparts.core.DistanceBound bound = dst.boundIfMade(tau);
        if (bound == null) {
            for (int i = 0, left = samples - 1; i < n; i += stride, left--) {
                double x = t.applyX(src.points.x(i), src.points.y(i)), y = t.applyY(src.points.x(i), src.points.y(i));
                hits += dst.index.anyWithin(x, y, tau) ? 1 : 0;
                if (estimate(hits + left, n, samples) < half) {
                    return true;
                }
            }
            return false;
        }
        // as in Overlap#within: the sure answers first without a branch, then the open ones
        int[] open = Overlap.scratch(samples);
        int opened = 0;
        for (int i = 0; i < n; i += stride) {
            int sure = bound.within(t.applyX(src.points.x(i), src.points.y(i)),
                    t.applyY(src.points.x(i), src.points.y(i)));
            hits += sure == 1 ? 1 : 0;
            open[opened] = i;
            opened += sure < 0 ? 1 : 0;
        }
        if (estimate(hits + opened, n, samples) < half) {
            return true;
        }
        for (int k = 0; k < opened; k++) {
            int i = open[k];
            double x = t.applyX(src.points.x(i), src.points.y(i)), y = t.applyY(src.points.x(i), src.points.y(i));
            hits += dst.index.anyWithin(x, y, tau) ? 1 : 0;
            if (estimate(hits + opened - 1 - k, n, samples) < half) {
                return true;
            }
        }
        return false;
    }

    /** The overlap of n points estimated from {@code hits} of {@code samples} looked at; it grows with hits. */
    private static double estimate(int hits, int n, int samples) {
        return hits * (double) n / samples;
    }

    /**
     * Every unordered pair of correspondences once, in a random order: when
     * there are few correspondences, drawing with replacement wastes most
     * draws on pairs already seen, and a pair and its reverse give the same
     * motion. Sampling without replacement ends when all pairs were tried.
     */
    static final class PairOrder {
        final int[] first;
        final int[] second;

        private PairOrder(int[] first, int[] second) {
            this.first = first;
            this.second = second;
        }

        int size() {
            return first.length;
        }

        /** Null when there are more than {@code most} pairs: then draw with replacement. */
        static PairOrder of(int m, long most, Random rng) {
            long pairs = (long) m * (m - 1) / 2;
            if (m < 2 || pairs > most) {
                return null;
            }
            int n = (int) pairs;
            int[] a = new int[n], b = new int[n];
            int k = 0;
            for (int i = 0; i < m; i++) {
                for (int j = i + 1; j < m; j++) {
                    a[k] = i;
                    b[k++] = j;
                }
            }
            for (int i = n - 1; i > 0; i--) {
                int j = rng.nextInt(i + 1);
                int t = a[i];
                a[i] = a[j];
                a[j] = t;
                t = b[i];
                b[i] = b[j];
                b[j] = t;
            }
            return new PairOrder(a, b);
        }
    }

    long requiredIterations(double w) {
        if (w <= 0) {
            return maxIterations;
        }
        double p2 = w * w;
        if (p2 >= 1) {
            return 1;
        }
        return (long) Math.ceil(Math.log(1 - confidence) / Math.log(1 - p2));
    }

    private RigidTransform sample(PointSet s, PointSet d, Correspondences cs, int a, int b) {
        int sa = cs.source(a), sb = cs.source(b), ta = cs.target(a), tb = cs.target(b);
        double ds = org.rigidparts.core.Lengths.of(s.x(sa) - s.x(sb), s.y(sa) - s.y(sb));
        double dd = org.rigidparts.core.Lengths.of(d.x(ta) - d.x(tb), d.y(ta) - d.y(tb));
        if (ds < minBaseline || dd < minBaseline || Math.abs(ds - dd) > 2 * inlierDistance) {
            return null;
        }
        return Procrustes.fit(s, new int[] {sa, sb}, d, new int[] {ta, tb});
    }

    private int[] inliers(PointSet s, PointSet d, Correspondences cs, RigidTransform t) {
        IntList in = new IntList();
        double lim = inlierDistance * inlierDistance;
        for (int k = 0; k < cs.size(); k++) {
            int i = cs.source(k), j = cs.target(k);
            double dx = t.applyX(s.x(i), s.y(i)) - d.x(j), dy = t.applyY(s.x(i), s.y(i)) - d.y(j);
            if (dx * dx + dy * dy <= lim) {
                in.add(k);
            }
        }
        return in.toArray();
    }

    /** Procrustes on all inlier correspondences, then ICP of the overlapping cluster onto the other pose. */
    private RigidTransform refine(Subset src, Subset dst, Correspondences cs, RigidTransform t) {
        int[] in = inliers(src.points, dst.points, cs, t);
        RigidTransform r = t;
        if (in.length >= 3) {
            int[] a = new int[in.length], b = new int[in.length];
            for (int k = 0; k < in.length; k++) {
                a[k] = cs.source(in[k]);
                b[k] = cs.target(in[k]);
            }
            RigidTransform fit = Procrustes.fit(src.points, a, dst.points, b);
            if (score(src, dst, fit) >= score(src, dst, t)) {
                r = fit;
            }
        }
        int[] cluster = overlapSource(src, dst, r);
        if (cluster.length >= 3) {
            RigidTransform fit = new Icp(30).align(src.points.subset(cluster), dst.index, r);
            if (score(src, dst, fit) >= cluster.length) {
                r = fit;
            }
        }
        return r;
    }
}
