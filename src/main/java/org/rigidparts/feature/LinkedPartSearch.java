package org.rigidparts.feature;

import org.rigidparts.core.RigidTransform;

/**
 * Our default search for a linked part's motion (thesis 4.2.7 extended). A
 * child turns about a joint that is fixed in its parent, so its motion is
 * fixed by a pivot c and an angle: c goes where the parent's motion takes it
 * and the rest turns about it. The contact estimate lies on the hull, up to
 * a ball joint's radius from the true pivot, so pivots on a grid around it
 * are tried with every angle of the circle, coarse to fine. A pivot must lie
 * near points of both the parent and the cluster: elsewhere a symmetric part
 * could fit turned end over end about its own middle.
 *
 * <p>Each candidate is scored by the thesis's joint weights (eq. 4.13, points
 * near the joint count most, below W not at all) on a truncated squared
 * distance, min(d^2, c^2): points of the part that follows the child, which
 * can never align, then cost a bounded amount instead of pulling the answer
 * away, so the score behaves like a weighted count of aligned points. The
 * truncation c shrinks with the grid, from three times the overlap distance
 * to the overlap distance itself. The weights are taken about the contact
 * estimate for every candidate, so that all candidates are compared alike.
 */
final class LinkedPartSearch {
    /** Best motion and its pivot in pose 1. */
    static final class Result {
        final RigidTransform transform;
        final double pivotX;
        final double pivotY;
        final double angle;
        final double cost;

        Result(RigidTransform transform, double pivotX, double pivotY, double angle, double cost) {
            this.transform = transform;
            this.pivotX = pivotX;
            this.pivotY = pivotY;
            this.angle = angle;
            this.cost = cost;
        }
    }

    private final double tau;
    private final double minWeight;

    LinkedPartSearch(double tau, double minWeight) {
        this.tau = tau;
        this.minWeight = minWeight;
    }

    /**
     * @param parentPoints the parent's points in pose 1: a pivot must lie near both the parent and
     *        the cluster, within {@code near}
     */
    Result run(Subset full, Subset dst, double gx, double gy, RigidTransform parent, Subset parentPoints,
            double reach, double near) {
        Subset src = sample(full);
        int n = src.size();
        double[] w = weights(src, gx, gy);
        double[] cut = {3 * tau, 2 * tau, 1.5 * tau, tau};
        // the first level scores up to 3,528 candidates at this cut; the finer levels read it too
        org.rigidparts.core.DistanceBound wide = dst.bound(cut[0]);
        // Level 0: 7 x 7 pivots, 72 angles. The best few distinct angles are refined separately,
        // since the loose cut-off of the first level can rank the right answer second.
        double step0 = reach / 3;
        double[][] seeds = new double[SEEDS][];
        for (int iy = -3; iy <= 3; iy++) {
            for (int ix = -3; ix <= 3; ix++) {
                double px = gx + ix * step0, py = gy + iy * step0;
                if (!plausible(px, py, src, parentPoints, near)) {
                    continue;
                }
                for (int k = 0; k < 72; k++) {
                    double a = -Math.PI + k * Math.toRadians(5);
                    double limit = limit(seeds, a);
                    double c = cost(src, dst, about(px, py, parent, a), w, cut[0], limit, wide);
                    if (c < limit) {
                        offer(seeds, new double[] {px, py, a, c});
                    }
                }
            }
        }
        double[] best = null;
        for (double[] seed : seeds) {
            if (seed == null) {
                continue;
            }
            double[] b = seed.clone();
            double step = step0 / 2, angleStep = Math.toRadians(2);
            for (int level = 1; level < cut.length; level++) {
                double cx = b[0], cy = b[1], ca = b[2];
                b[3] = Double.POSITIVE_INFINITY; // costs of different levels do not compare
                // On the last level a candidate must also beat the earlier seeds' best, or this
                // seed cannot win: its dearer candidates may stop early without changing the answer.
                double rival = level == cut.length - 1 && best != null ? best[3] : Double.POSITIVE_INFINITY;
                for (int iy = -1; iy <= 1; iy++) {
                    for (int ix = -1; ix <= 1; ix++) {
                        double px = cx + ix * step, py = cy + iy * step;
                        if (!plausible(px, py, src, parentPoints, near)) {
                            continue; // a pivot's place, not its angle, makes it plausible
                        }
                        for (int k = -2; k <= 2; k++) {
                            double a = ca + k * angleStep;
                            double c = cost(src, dst, about(px, py, parent, a), w, cut[level],
                                    Math.min(b[3], rival), wide);
                            if (c < b[3]) {
                                b = new double[] {px, py, a, c};
                            }
                        }
                    }
                }
                step /= 2;
                angleStep /= 2.5;
            }
            if (best == null || b[3] < best[3]) {
                best = b;
            }
        }
        if (best == null) {
            best = new double[] {gx, gy, 0, Double.POSITIVE_INFINITY};
        }
        RigidTransform t0 = about(best[0], best[1], parent, best[2]);
        RigidTransform t = RobustAlign.refine(full, dst, t0, weights(full, gx, gy), tau);
        return new Result(t, best[0], best[1], best[2], best[3]);
    }

    /** Most points scored per candidate; the search only has to come close, the refinement uses all. */
    static final int MAX_SEARCH_POINTS = 200;

    /** Every k-th point, so that at most {@link #MAX_SEARCH_POINTS} remain; deterministic. */
    private static Subset sample(Subset s) {
        int n = s.size();
        if (n <= MAX_SEARCH_POINTS) {
            return s;
        }
        int[] keep = new int[MAX_SEARCH_POINTS];
        for (int k = 0; k < keep.length; k++) {
            keep[k] = (int) ((long) k * n / keep.length);
        }
        int[] members = new int[keep.length];
        for (int k = 0; k < keep.length; k++) {
            members[k] = s.members[keep[k]];
        }
        return Subset.ofPoints(s.points.subset(keep), members, s.index.cellSize());
    }

    /** Thesis eq. 4.13 about the joint estimate, squared as in eq. 4.14; all 1 if none would count. */
    private double[] weights(Subset src, double gx, double gy) {
        int n = src.size();
        double[] w = new double[n];
        double dmax = 0;
        for (int i = 0; i < n; i++) {
            dmax = Math.max(dmax, Math.hypot(src.points.x(i) - gx, src.points.y(i) - gy));
        }
        double wsum = 0;
        for (int i = 0; i < n; i++) {
            double v = dmax == 0 ? 1 : 1 - Math.hypot(src.points.x(i) - gx, src.points.y(i) - gy) / dmax;
            w[i] = v < minWeight ? 0 : v * v;
            wsum += w[i];
        }
        if (wsum == 0) {
            java.util.Arrays.fill(w, 1);
        }
        return w;
    }

    /** A joint joins two parts: its pivot lies near points of both. */
    private static boolean plausible(double px, double py, Subset a, Subset b, double near) {
        return distance(a, px, py) <= near && distance(b, px, py) <= near;
    }

    private static double distance(Subset s, double x, double y) {
        int i = s.index.nearest(x, y);
        return Math.hypot(s.points.x(i) - x, s.points.y(i) - y);
    }

    /** Candidates of the first level that are refined. */
    static final int SEEDS = 4;

    /** Keeps the lowest-cost candidates whose angles lie at least 15 degrees apart. */
    private static void offer(double[][] seeds, double[] c) {
        double sep = Math.toRadians(15);
        for (int i = 0; i < seeds.length; i++) {
            if (seeds[i] != null && angleGap(seeds[i][2], c[2]) < sep) {
                if (c[3] < seeds[i][3]) {
                    seeds[i] = c;
                    java.util.Arrays.sort(seeds, LinkedPartSearch::byCost);
                }
                return;
            }
        }
        if (seeds[seeds.length - 1] == null || c[3] < seeds[seeds.length - 1][3]) {
            seeds[seeds.length - 1] = c;
            java.util.Arrays.sort(seeds, LinkedPartSearch::byCost);
        }
    }

    /**
     * The cost a candidate at angle {@code a} must stay under to change the
     * seeds (see {@link #offer}): the cost of the first seed within the
     * angle gap, else the worst seed's once all are taken.
     */
    private static double limit(double[][] seeds, double a) {
        double sep = Math.toRadians(15);
        for (double[] seed : seeds) {
            if (seed != null && angleGap(seed[2], a) < sep) {
                return seed[3];
            }
        }
        return seeds[seeds.length - 1] == null ? Double.POSITIVE_INFINITY : seeds[seeds.length - 1][3];
    }

    private static int byCost(double[] a, double[] b) {
        if (a == null || b == null) {
            return a == null ? (b == null ? 0 : 1) : -1;
        }
        return Double.compare(a[3], b[3]);
    }

    private static double angleGap(double a, double b) {
        double d = Math.abs(Math.IEEEremainder(a - b, 2 * Math.PI));
        return d;
    }

    /** The rigid motion turning by {@code a} about pivot p, which goes to parent(p). */
    static RigidTransform about(double px, double py, RigidTransform parent, double a) {
        double qx = parent.applyX(px, py), qy = parent.applyY(px, py);
        double c = Math.cos(a), s = Math.sin(a);
        return new RigidTransform(a, qx - (c * px - s * py), qy - (s * px + c * py));
    }

    /**
     * The candidate's score, or +infinity as soon as its partial sum reaches
     * {@code limit}: the terms are never negative, so such a candidate can
     * only lose to the one it is compared with, and most wrong turns are
     * given up after a few points.
     */
    private static double cost(Subset src, Subset dst, RigidTransform t, double[] w, double cut, double limit,
            org.rigidparts.core.DistanceBound wide) {
        org.rigidparts.core.DistanceBound bound = dst.boundIfMade(cut);
        // a raster of this cut or a wider one tells where no point lies within the cut
        org.rigidparts.core.DistanceBound beyond = bound != null ? bound
                : wide != null && wide.cap() >= cut ? wide : null;
        if (bound != null && limit < Double.POSITIVE_INFINITY) {
            // the bounds' sum first: each term is at most the true one, so reaching the limit here
            // means the true sum reaches it too, and the candidate costs no query
            double lower = 0;
            for (int i = 0; i < src.size() && lower < limit; i++) {
                if (w[i] != 0) {
                    double x = t.applyX(src.points.x(i), src.points.y(i));
                    double y = t.applyY(src.points.x(i), src.points.y(i));
                    lower += w[i] * bound.at(x, y);
                }
            }
            if (lower >= limit) {
                return Double.POSITIVE_INFINITY;
            }
        }
        double c2 = cut * cut, e = 0;
        for (int i = 0; i < src.size(); i++) {
            if (w[i] == 0) {
                continue;
            }
            double x = t.applyX(src.points.x(i), src.points.y(i));
            double y = t.applyY(src.points.x(i), src.points.y(i));
            // where the raster says no point lies within its cap, and so within the cut, a query
            // would find none: the term is the cut's, and most wrong turns carry many points there
            // (a finer level's cut is below the raster's cap: its bound tells where no point is within
            // the cut either, and the term is the cut's, as when the query finds none)
            int j = beyond != null && (beyond.within(x, y) == 0 || (cut < beyond.cap() && beyond.at(x, y) >= c2))
                    ? -1 : dst.index.nearestWithin(x, y, cut);
            double dx = j < 0 ? 0 : dst.points.x(j) - x, dy = j < 0 ? 0 : dst.points.y(j) - y;
            e += w[i] * (j < 0 ? c2 : Math.min(dx * dx + dy * dy, c2));
            if (e >= limit) {
                return Double.POSITIVE_INFINITY;
            }
        }
        return e;
    }
}
