package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;

class PottsLabellingTest {
    /** A random graph on n nodes with about half of all pairs joined. */
    private static NeighbourGraph graph(int n, Random rng) {
        org.rigidparts.core.IntList a = new org.rigidparts.core.IntList(), b = new org.rigidparts.core.IntList();
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                if (rng.nextBoolean()) {
                    a.add(i);
                    b.add(j);
                }
            }
        }
        double[] w = new double[a.size()];
        for (int m = 0; m < w.length; m++) {
            w[m] = rng.nextDouble() * 2;
        }
        return new NeighbourGraph(n, a.toArray(), b.toArray(), w);
    }

    private static double optimum(NeighbourGraph g, int labels, double[] cost) {
        int n = g.nodes;
        int[] l = new int[n];
        double best = Double.POSITIVE_INFINITY;
        int total = (int) Math.pow(labels, n);
        for (int code = 0; code < total; code++) {
            int c = code;
            for (int i = 0; i < n; i++) {
                l[i] = c % labels;
                c /= labels;
            }
            best = Math.min(best, new PottsLabelling(g, labels, cost, l).energy());
        }
        return best;
    }

    private static double[] costs(int n, int labels, Random rng) {
        double[] c = new double[n * labels];
        for (int k = 0; k < c.length; k++) {
            c[k] = rng.nextDouble() * 4;
        }
        return c;
    }

    /** Expansion from all nodes on label 0, until a cycle changes nothing. */
    private static PottsLabelling expanded(NeighbourGraph g, int labels, double[] cost) {
        PottsLabelling l = new PottsLabelling(g, labels, cost, new int[g.nodes]);
        l.expandAll(10, 0, org.rigidparts.core.Deadline.NONE);
        return l;
    }

    @Test
    void withTwoLabelsExpansionFindsTheExactOptimum() {
        Random rng = new Random(3);
        for (int trial = 0; trial < 100; trial++) {
            int n = 2 + rng.nextInt(8);
            NeighbourGraph g = graph(n, rng);
            double[] cost = costs(n, 2, rng);
            PottsLabelling l = expanded(g, 2, cost);
            assertEquals(optimum(g, 2, cost), l.energy(), 1e-9, "trial " + trial);
        }
    }

    /** Boykov, Veksler and Zabih's bound for the Potts model: at most twice the optimum, and usually on it. */
    @Test
    void withFourLabelsExpansionStaysWithinTwiceTheOptimumAndMostlyReachesIt() {
        Random rng = new Random(5);
        int exact = 0, trials = 60;
        for (int trial = 0; trial < trials; trial++) {
            int n = 2 + rng.nextInt(6);
            NeighbourGraph g = graph(n, rng);
            double[] cost = costs(n, 4, rng);
            PottsLabelling l = expanded(g, 4, cost);
            double opt = optimum(g, 4, cost);
            assertTrue(l.energy() <= 2 * opt + 1e-9, "trial " + trial);
            exact += l.energy() <= opt + 1e-9 ? 1 : 0;
        }
        assertTrue(exact >= 0.9 * trials, exact + " of " + trials + " exact");
    }

    @Test
    void aStrongSmoothingGivesAChainOneLabel() {
        int n = 10;
        int[] a = new int[n - 1], b = new int[n - 1];
        double[] w = new double[n - 1];
        for (int i = 0; i + 1 < n; i++) {
            a[i] = i;
            b[i] = i + 1;
            w[i] = 10;
        }
        double[] cost = new double[2 * n];
        for (int i = 0; i < n; i++) {
            // label 1 is a little cheaper on most nodes, label 0 on two of them
            cost[2 * i] = i == 3 || i == 7 ? 0 : 1;
            cost[2 * i + 1] = i == 3 || i == 7 ? 1 : 0;
        }
        PottsLabelling l = expanded(new NeighbourGraph(n, a, b, w), 2, cost);
        int[] ones = new int[n];
        Arrays.fill(ones, 1);
        assertEquals(Arrays.toString(ones), Arrays.toString(l.label));
    }
}
