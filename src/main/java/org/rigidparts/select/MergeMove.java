package org.rigidparts.select;

import org.rigidparts.core.RigidTransform;

/**
 * The merge move of {@link MotionSelection}: a merge gives two motions'
 * nodes one motion, refitted to all of them from either start. Pairs are
 * tried when their points lie within a limb's width of each other somewhere
 * ({@code nearby}), since the two sides of one limb may take motions far
 * apart that only a joint refit reconciles, or when one motion already
 * explains the union about as well as the two do (a rise of at most
 * {@link #MERGE_RISE} squared sigmas a node before any refit), as two pieces
 * of one part that something hides between do.
 */
final class MergeMove {
    private MergeMove() {
    }

    /**
     * Makes merges, best first, while one lowers the energy. A pair's
     * refitted merge is worked out once: a merge changes only the pairs of
     * the two motions it joins.
     */
    static void all(MotionSelection s) {
        int m = s.motions.size() + 1, n = s.labels.length;
        double[] delta = new double[m * m];
        RigidTransform[] fit = new RigidTransform[m * m];
        boolean[] known = new boolean[m * m];
        while (!s.deadline.reached()) {
            double[] between = new double[m * m];
            for (int e = 0; e < s.graph.edges; e++) {
                int fa = s.labels[s.graph.a[e]], fb = s.labels[s.graph.b[e]];
                if (fa != fb && fa > 0 && fb > 0) {
                    between[Math.min(fa, fb) * m + Math.max(fa, fb)] += s.graph.w[e];
                }
            }
            boolean[] near = new boolean[m * m];
            for (int e = 0; e < s.nearby.edges; e++) {
                int fa = s.labels[s.nearby.a[e]], fb = s.labels[s.nearby.b[e]];
                if (fa != fb && fa > 0 && fb > 0) {
                    near[Math.min(fa, fb) * m + Math.max(fa, fb)] = true;
                }
            }
            // under[f * m + k]: the cost of label f's nodes under motion k, against the whole hulls
            double[] under = new double[m * m];
            int[] size = new int[m];
            for (int i = 0; i < n; i++) {
                int f = s.labels[i];
                size[f]++;
                if (f == 0) {
                    continue;
                }
                for (int k = 1; k < m; k++) {
                    under[f * m + k] += s.wholes.get(k - 1)[i];
                }
            }
            // each label's extra pieces, counted once: a merge changes only the two it joins
            int[] ownPieces = new int[m];
            for (int f = 1; f < m && s.pieces != null; f++) {
                ownPieces[f] = size[f] > 0 ? s.pieces.extraOf(s.labels, f) : 0;
            }
            int bestA = -1, bestB = -1;
            double bestDelta = 0;
            for (int a = 1; a < m; a++) {
                for (int b = a + 1; b < m; b++) {
                    int ab = a * m + b;
                    if (size[a] == 0 || size[b] == 0) {
                        continue;
                    }
                    if (!known[ab]) {
                        known[ab] = true;
                        delta[ab] = Double.POSITIVE_INFINITY;
                        double before = under[a * m + a] + under[b * m + b];
                        double rise = Math.min(under[a * m + a] + under[b * m + a],
                                under[a * m + b] + under[b * m + b]) - before;
                        // one motion over pieces a limb apart still pays for each piece
                        int pieces = s.pieces == null ? 0
                                : s.pieces.extraOf(s.labels, a, b) - ownPieces[a] - ownPieces[b];
                        double saved = between[ab] + s.labelCost * (1 - pieces);
                        if (near[ab] || rise - saved <= MERGE_RISE * (size[a] + size[b])) {
                            evaluate(s, a, b, before, saved, ab, delta, fit);
                        }
                    }
                    if (delta[ab] < bestDelta) {
                        bestDelta = delta[ab];
                        bestA = a;
                        bestB = b;
                    }
                }
            }
            if (bestA < 0) {
                return;
            }
            RigidTransform t = fit[bestA * m + bestB];
            double[] c = s.data.column(t);
            s.motions.set(bestA - 1, t);
            s.columns.set(bestA - 1, c);
            s.wholes.set(bestA - 1, c);
            for (int i = 0; i < n; i++) {
                if (s.labels[i] == bestB) {
                    s.labels[i] = bestA;
                }
            }
            for (int k = 1; k < m; k++) {
                known[Math.min(k, bestA) * m + Math.max(k, bestA)] = false;
            }
        }
    }

    /**
     * The union of a and b refitted from either motion, against the whole
     * hulls: a part cut into three pieces has no two whose points hold each
     * other's images.
     */
    private static void evaluate(MotionSelection s, int a, int b, double before, double saved, int ab,
            double[] delta, RigidTransform[] fit) {
        int[] union = union(s.labels, a, b);
        MotionEnergy.Target target = s.data.wholeHulls();
        for (RigidTransform start : new RigidTransform[] {s.motions.get(a - 1), s.motions.get(b - 1)}) {
            RigidTransform t = s.data.refit(union, start, target);
            double d = s.data.cost(t, union, target) - before - saved;
            if (d < delta[ab]) {
                delta[ab] = d;
                fit[ab] = t;
            }
        }
    }

    /** Squared sigmas a node that a merge may cost, before its refit, for the merge to be tried. */
    static final double MERGE_RISE = 1.0;

    private static int[] union(int[] labels, int a, int b) {
        int c = 0;
        for (int f : labels) {
            c += f == a || f == b ? 1 : 0;
        }
        int[] out = new int[c];
        c = 0;
        for (int i = 0; i < labels.length; i++) {
            if (labels[i] == a || labels[i] == b) {
                out[c++] = i;
            }
        }
        return out;
    }
}
