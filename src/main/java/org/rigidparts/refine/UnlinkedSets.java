package org.rigidparts.refine;

import java.util.Arrays;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * The joint test of the energy (see GlobalRefinement): how many sets of parts
 * no joint links, and the limbs' thickness it measures contacts by.
 */
final class UnlinkedSets {
    private UnlinkedSets() {
    }

    /**
     * How many sets of parts, beyond one, no joint links to each other. Two
     * parts that touch along the hull in either pose count as linked when
     * their motions could share a joint there: some point of their contact
     * lies within a limb's thickness of the point the two motions move alike
     * (or the motions agree there within {@code agreement}, px). Touching
     * limbs need no joint between them; but every part of an articulated
     * object is linked to the rest, and a limb matched to its mirror-image
     * twin (a left arm to the right one) moves its contact with the body to
     * the far side of the body. Refined from the ground truth, 88 of the 90
     * benchmark pairs come out as one set.
     *
     * @param neighbours each point's hull neighbours, per pose
     * @param thickness typical thickness of the object's limbs, px; 0 when unknown, which links every part
     */
    static int count(int[][] labels, RigidTransform[] t, boolean[] alive, int parts, PointSet[] poses,
            int[][][] neighbours, double thickness, double agreement) {
        if (thickness <= 0) {
            // no chord across the inside: no measure of how far a contact may lie from its joint
            return 0;
        }
        int stride = parts + 1;
        double[] least = new double[stride * stride];
        Arrays.fill(least, Double.NaN);
        for (int pose = 0; pose < 2; pose++) {
            int[][] nb = neighbours[pose];
            PointSet p = poses[pose];
            for (int i = 0; i < labels[pose].length; i++) {
                int a = labels[pose][i];
                for (int j : nb[i]) {
                    int b = labels[pose][j];
                    if (a == b || a <= 0 || b <= 0 || !alive[a] || !alive[b]) {
                        continue;
                    }
                    double x = p.x(i), y = p.y(i), d;
                    if (pose == 0) {
                        d = Math.hypot(t[a].applyX(x, y) - t[b].applyX(x, y), t[a].applyY(x, y) - t[b].applyY(x, y));
                    } else {
                        RigidTransform ia = t[a].inverse(), ib = t[b].inverse();
                        d = Math.hypot(ia.applyX(x, y) - ib.applyX(x, y), ia.applyY(x, y) - ib.applyY(x, y));
                    }
                    int lo = Math.min(a, b), hi = Math.max(a, b);
                    double old = least[lo * stride + hi];
                    if (Double.isNaN(old) || d < old) {
                        least[lo * stride + hi] = d;
                    }
                }
            }
        }
        // the parts that joints link, as sets (union-find over the parts)
        int[] root = new int[stride];
        for (int k = 0; k < stride; k++) {
            root[k] = k;
        }
        for (int a = 1; a <= parts; a++) {
            for (int b = a + 1; b <= parts; b++) {
                double d = least[a * stride + b];
                if (Double.isNaN(d)) {
                    continue;
                }
                double turn = Math.abs(t[b].inverse().after(t[a]).angle());
                // a point at distance e from the joint moves by 2 e sin(turn / 2) between the two motions
                double allowed = Math.max(agreement, 2 * Math.sin(turn / 2) * thickness);
                if (d <= allowed) {
                    root[find(root, a)] = find(root, b);
                }
            }
        }
        int sets = 0;
        for (int k = 1; k <= parts; k++) {
            sets += alive[k] && find(root, k) == k ? 1 : 0;
        }
        return Math.max(0, sets - 1);
    }

    private static int find(int[] root, int k) {
        while (root[k] != k) {
            root[k] = root[root[k]];
            k = root[k];
        }
        return k;
    }

    /** Median length of the chords between opposite points in both poses, px; 0 when there are none. */
    static double medianChord(PointSet[] poses, int[][] opposite) {
        int count = 0;
        for (int pose = 0; pose < 2; pose++) {
            count += poses[pose].size();
        }
        double[] c = new double[count];
        int n = 0;
        for (int pose = 0; pose < 2; pose++) {
            if (opposite[pose] == null) {
                continue;
            }
            PointSet p = poses[pose];
            for (int i = 0; i < p.size(); i++) {
                int j = opposite[pose][i];
                if (j >= 0) {
                    c[n++] = Math.hypot(p.x(i) - p.x(j), p.y(i) - p.y(j));
                }
            }
        }
        if (n == 0) {
            return 0;
        }
        Arrays.sort(c, 0, n);
        return c[n / 2];
    }
}
