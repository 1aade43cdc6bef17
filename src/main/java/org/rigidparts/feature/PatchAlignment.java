package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.Icp;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Select;

/**
 * Motion hypotheses for the largest rigid part that need no descriptor match
 * (our addition). In 2D one point with its tangent fixes a rigid motion up to
 * the tangent's sign, so every pairing of a pose-1 seed with a pose-2 point
 * gives two hypotheses. Each is scored on the seed's neighbourhood alone,
 * the hull patch within {@code patchRadius}; the best few per seed are
 * polished by ICP on the patch and handed to RANSAC's scoring, where they
 * compete with the hypotheses from feature matches. On hulls traced every
 * 7-10 px, where few FPFH matches are right, this still finds the torso:
 * the patch test looks at shape, not at a histogram of it.
 */
final class PatchAlignment {
    /** Seeds spread over pose 1 by farthest-point sampling. */
    static final int SEEDS = 48;
    /** Patch points a hypothesis is scored on, at most. */
    static final int PATCH_POINTS = 24;
    /** Best hypotheses kept per seed. */
    static final int PER_SEED = 2;
    /** Hypotheses the feature pipeline's searches are handed, at most. */
    static final int KEPT = 48;
    /** Every seed's best hypotheses: what the energy's proposals take, since its selection does the choosing. */
    static final int EVERY_SEED = SEEDS * PER_SEED;
    /**
     * Patch points whose bounds are summed between two looks at the budget.
     * Each bound is two dependent reads; within a block the reads of several
     * points overlap. Bounds are never negative, so the running sum only
     * grows, and a look that comes a few points late gives the same verdict.
     * Against a look after every point: 0.91-0.93 of the time on the
     * hypotheses of animal-hard-1-dense and ArticulatedBody3 (2 and 4: less
     * gain; 24, no look until the end: slower).
     */
    static final int BLOCK = 8;

    private final double patchRadius;
    private final double tau;
    private final double targetSpacing;
    private final int kept;

    /**
     * @param patchRadius radius of the neighbourhood a hypothesis is scored on, px
     * @param tau distance within which a moved patch point counts as matched, px
     * @param targetSpacing pose-2 points closer than this are tried as one, px
     */
    PatchAlignment(double patchRadius, double tau, double targetSpacing) {
        this(patchRadius, tau, targetSpacing, KEPT);
    }

    /** @param kept hypotheses handed on, at most */
    PatchAlignment(double patchRadius, double tau, double targetSpacing, int kept) {
        this.patchRadius = patchRadius;
        this.tau = tau;
        this.targetSpacing = targetSpacing;
        this.kept = kept;
    }

    /**
     * @param tangent1 tangent angle of each pose-1 candidate (slots of src), radians
     * @param tangent2 tangent angle of each pose-2 candidate (slots of dst)
     */
    List<RigidTransform> hypotheses(Subset src, double[] tangent1, Subset dst, double[] tangent2) {
        int[] seeds = spread(src.points, Math.min(SEEDS, src.size()));
        int[] targets = thinned(dst.points, targetSpacing);
        int slots = seeds.length * PER_SEED;
        double[] cost = new double[slots];
        RigidTransform[] hyp = new RigidTransform[slots];
        int[][] patches = new int[seeds.length][];
        Arrays.fill(cost, Double.POSITIVE_INFINITY);
        double tau2 = tau * tau;
        org.rigidparts.core.DistanceBound bound = dst.bound(tau);
        // Only the kept cheapest slots are handed on, and the kept-th cheapest cost of the slots
        // never rises: a hypothesis dearer than it cannot be handed on, nor can its place in its
        // seed's slots change which are, so its score ends there.
        double handedOn = handedOnBound(cost);
        for (int s = 0; s < seeds.length; s++) {
            int i = seeds[s];
            int[] patch = patch(src, i);
            patches[s] = patch;
            double px = src.points.x(i), py = src.points.y(i);
            double[] patchX = new double[patch.length], patchY = new double[patch.length];
            for (int k = 0; k < patch.length; k++) {
                patchX[k] = src.points.x(patch[k]);
                patchY[k] = src.points.y(patch[k]);
            }
            for (int j : targets) {
                for (int flip = 0; flip < 2; flip++) {
                    double angle = tangent2[j] - tangent1[i] + flip * Math.PI;
                    double c = Math.cos(angle), sn = Math.sin(angle);
                    double tx = dst.points.x(j) - (c * px - sn * py), ty = dst.points.y(j) - (sn * px + c * py);
                    double worst = cost[s * PER_SEED + PER_SEED - 1];
                    // the bounds first: a hypothesis they already price out costs no query; nor does
                    // a point that they show to lie beyond tau of every target point. The bounds are
                    // looked at in blocks, so the verdict is the one a look after each would give.
                    double lower = 0;
                    for (int k = 0; k < patch.length && lower < worst && lower <= handedOn;) {
                        for (int end = Math.min(patch.length, k + BLOCK); k < end; k++) {
                            double x = patchX[k], y = patchY[k];
                            lower += bound.at(c * x - sn * y + tx, sn * x + c * y + ty);
                        }
                    }
                    if (!(lower < worst && lower <= handedOn)) {
                        continue;
                    }
                    double sum = 0;
                    for (int k = 0; k < patch.length && sum < worst && sum <= handedOn; k++) {
                        double x = patchX[k], y = patchY[k];
                        double mx = c * x - sn * y + tx, my = sn * x + c * y + ty;
                        int q = bound.within(mx, my) == 0 ? -1 : dst.index.nearestWithin(mx, my, tau);
                        double dx = q < 0 ? 0 : dst.points.x(q) - mx, dy = q < 0 ? 0 : dst.points.y(q) - my;
                        sum += q < 0 ? tau2 : Math.min(dx * dx + dy * dy, tau2);
                    }
                    if (sum < worst && sum <= handedOn) {
                        insert(cost, hyp, s * PER_SEED, sum, new RigidTransform(angle, tx, ty));
                        handedOn = handedOnBound(cost);
                    }
                }
            }
        }
        Integer[] order = new Integer[slots];
        for (int k = 0; k < slots; k++) {
            order[k] = k;
        }
        Arrays.sort(order, (a, b) -> Double.compare(cost[a], cost[b]));
        Icp icp = new Icp(10);
        List<RigidTransform> out = new ArrayList<>();
        for (int k = 0; k < slots && out.size() < kept; k++) {
            int slot = order[k];
            if (hyp[slot] == null) {
                break;
            }
            PointSet patch = src.points.subset(patches[slot / PER_SEED]);
            out.add(icp.align(patch, dst.index, hyp[slot]));
        }
        return out;
    }

    /** The kept-th cheapest cost among the slots, +infinity while fewer than kept slots hold one. */
    private double handedOnBound(double[] cost) {
        return cost.length <= kept ? Double.POSITIVE_INFINITY : Select.kth(cost.clone(), kept - 1);
    }

    /** Keeps the PER_SEED cheapest hypotheses of a seed in order. */
    private static void insert(double[] cost, RigidTransform[] hyp, int base, double c, RigidTransform t) {
        int k = base + PER_SEED - 1;
        while (k > base && cost[k - 1] > c) {
            cost[k] = cost[k - 1];
            hyp[k] = hyp[k - 1];
            k--;
        }
        cost[k] = c;
        hyp[k] = t;
    }

    /**
     * Up to PATCH_POINTS points within the patch radius of slot i, spread
     * evenly over the patch, farthest from the seed first: a wrong
     * hypothesis still maps the seed's close neighbours near the target, but
     * misses with the far ones, so the cost passes the worst kept one early.
     */
    private int[] patch(Subset src, int i) {
        IntList in = new IntList();
        src.index.forEachWithin(src.points.x(i), src.points.y(i), patchRadius, in::add);
        int[] all = in.toArray();
        Arrays.sort(all);
        int[] keep = all;
        if (all.length > PATCH_POINTS) {
            keep = new int[PATCH_POINTS];
            for (int k = 0; k < PATCH_POINTS; k++) {
                keep[k] = all[(int) ((long) k * all.length / PATCH_POINTS)];
            }
        }
        double sx = src.points.x(i), sy = src.points.y(i);
        int m = keep.length;
        int[] out = keep.clone();
        double[] far = new double[m];
        for (int k = 0; k < m; k++) {
            far[k] = Math.hypot(src.points.x(out[k]) - sx, src.points.y(out[k]) - sy);
        }
        // insertion sort of at most PATCH_POINTS: farthest first, the lower index first among equals
        for (int k = 1; k < m; k++) {
            int id = out[k];
            double d = far[k];
            int j = k - 1;
            while (j >= 0 && (far[j] < d || (far[j] == d && out[j] > id))) {
                out[j + 1] = out[j];
                far[j + 1] = far[j];
                j--;
            }
            out[j + 1] = id;
            far[j + 1] = d;
        }
        return out;
    }

    /** {@code count} indices spread over the set: farthest-point sampling from the point farthest from the centre. */
    static int[] spread(PointSet p, int count) {
        int n = p.size();
        if (count <= 0 || n == 0) {
            return new int[0];
        }
        double cx = 0, cy = 0;
        for (int i = 0; i < n; i++) {
            cx += p.x(i);
            cy += p.y(i);
        }
        cx /= n;
        cy /= n;
        double[] d = new double[n];
        int first = 0;
        for (int i = 0; i < n; i++) {
            d[i] = (p.x(i) - cx) * (p.x(i) - cx) + (p.y(i) - cy) * (p.y(i) - cy);
            if (d[i] > d[first]) {
                first = i;
            }
        }
        int[] out = new int[Math.min(count, n)];
        Arrays.fill(d, Double.POSITIVE_INFINITY);
        int next = first;
        for (int k = 0; k < out.length; k++) {
            out[k] = next;
            double fx = p.x(next), fy = p.y(next);
            int far = -1;
            for (int i = 0; i < n; i++) {
                double e = (p.x(i) - fx) * (p.x(i) - fx) + (p.y(i) - fy) * (p.y(i) - fy);
                if (e < d[i]) {
                    d[i] = e;
                }
                if (far < 0 || d[i] > d[far]) {
                    far = i;
                }
            }
            next = far;
        }
        return out;
    }

    /** One index per occupied cell of side {@code spacing}: the set thinned to about that spacing. */
    static int[] thinned(PointSet p, double spacing) {
        if (spacing <= 1.0) {
            return IntList.range(p.size());
        }
        java.util.Set<Long> taken = new java.util.HashSet<>();
        IntList out = new IntList();
        for (int i = 0; i < p.size(); i++) {
            long key = ((long) Math.floor(p.x(i) / spacing) << 32) ^ ((long) Math.floor(p.y(i) / spacing) & 0xffffffffL);
            if (taken.add(key)) {
                out.add(i);
            }
        }
        return out.toArray();
    }
}
