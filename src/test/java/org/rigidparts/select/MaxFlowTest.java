package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class MaxFlowTest {
    @Test
    void aTextbookNetworkHasItsKnownFlowAndCut() {
        // inner nodes 0..3; source feeds 0 and 1, 2 and 3 drain into the sink
        MaxFlow f = new MaxFlow(4, 4);
        f.terminal(0, 10, 0);
        f.terminal(1, 10, 0);
        f.edge(0, 1, 2, 0);
        f.edge(0, 2, 4, 0);
        f.edge(0, 3, 8, 0);
        f.edge(1, 3, 9, 0);
        f.edge(3, 2, 6, 0);
        f.terminal(2, 0, 10);
        f.terminal(3, 0, 10);
        assertEquals(19, f.solve(), 1e-9);
    }

    /** On random small graphs the flow equals the cheapest of all 2^n cuts, and the reported side is one. */
    @Test
    void theFlowEqualsTheMinimumCutFoundByTryingEveryCut() {
        Random rng = new Random(7);
        for (int trial = 0; trial < 200; trial++) {
            int n = 1 + rng.nextInt(8);
            double[] fromSource = new double[n], toSink = new double[n];
            double[][] cap = new double[n][n];
            MaxFlow f = new MaxFlow(n, n * n);
            for (int i = 0; i < n; i++) {
                fromSource[i] = rng.nextInt(3) == 0 ? 0 : rng.nextDouble() * 5;
                toSink[i] = rng.nextInt(3) == 0 ? 0 : rng.nextDouble() * 5;
                f.terminal(i, fromSource[i], toSink[i]);
            }
            for (int i = 0; i < n; i++) {
                for (int j = i + 1; j < n; j++) {
                    if (rng.nextBoolean()) {
                        cap[i][j] = rng.nextDouble() * 3;
                        cap[j][i] = rng.nextBoolean() ? rng.nextDouble() * 3 : 0;
                        f.edge(i, j, cap[i][j], cap[j][i]);
                    }
                }
            }
            double best = Double.POSITIVE_INFINITY;
            for (int mask = 0; mask < 1 << n; mask++) {
                best = Math.min(best, cut(mask, fromSource, toSink, cap));
            }
            double flow = f.solve();
            assertEquals(best, flow, 1e-7, "trial " + trial);
            int side = 0;
            for (int i = 0; i < n; i++) {
                side |= f.sourceSide(i) ? 1 << i : 0;
            }
            assertEquals(best, cut(side, fromSource, toSink, cap), 1e-7, "trial " + trial + ": the reported cut");
        }
    }

    /**
     * On long chains with shortcuts, as hulls give, the reported cut costs
     * exactly the flow: since no flow exceeds any cut, both are optimal.
     */
    @Test
    void onLongChainsTheReportedCutCostsTheFlow() {
        Random rng = new Random(11);
        for (int trial = 0; trial < 50; trial++) {
            int n = 50 + rng.nextInt(400);
            double[] fromSource = new double[n], toSink = new double[n];
            java.util.List<double[]> edges = new java.util.ArrayList<>();
            MaxFlow f = new MaxFlow(n, 3 * n);
            for (int i = 0; i < n; i++) {
                double d = rng.nextGaussian() * 4;
                fromSource[i] = Math.max(0, d);
                toSink[i] = Math.max(0, -d);
                f.terminal(i, fromSource[i], toSink[i]);
            }
            for (int i = 0; i < n; i++) {
                int[] others = {(i + 1) % n, (i + 2 + rng.nextInt(3)) % n};
                for (int j : others) {
                    double w = rng.nextDouble() * 2;
                    edges.add(new double[] {i, j, w});
                    edges.add(new double[] {j, i, w});
                    f.edge(i, j, w, w);
                }
            }
            double flow = f.solve();
            double cut = 0;
            for (int i = 0; i < n; i++) {
                cut += f.sourceSide(i) ? toSink[i] : fromSource[i];
            }
            for (double[] e : edges) {
                if (f.sourceSide((int) e[0]) && !f.sourceSide((int) e[1])) {
                    cut += e[2];
                }
            }
            assertEquals(cut, flow, 1e-7 * Math.max(1, flow), "trial " + trial);
        }
    }

    /** The cost of a cut whose source side is the set bits of mask. */
    private static double cut(int mask, double[] fromSource, double[] toSink, double[][] cap) {
        int n = fromSource.length;
        double c = 0;
        for (int i = 0; i < n; i++) {
            boolean s = (mask >> i & 1) == 1;
            c += s ? toSink[i] : fromSource[i];
            for (int j = 0; j < n; j++) {
                if (s && (mask >> j & 1) == 0) {
                    c += cap[i][j];
                }
            }
        }
        return c;
    }
}
