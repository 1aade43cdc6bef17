package org.rigidparts.select;

import org.rigidparts.core.Deadline;

/**
 * A labelling of graph nodes that minimises the sum of per-node label costs
 * plus a Potts cost on every edge whose two ends differ. Minimised by
 * alpha-expansion (Boykov, Veksler and Zabih, PAMI 2001): each move lets any
 * set of nodes switch to one label, and the best such move is a minimum cut,
 * since the Potts cost is a metric. Label costs (one per label in use) are
 * the caller's: see {@link MotionSelection}.
 *
 * <p>Costs are stored node-major, {@code cost[i * labels + k]}.
 */
final class PottsLabelling {
    final int nodes;
    final int labels;
    final double[] cost;
    final int[] label;
    private final NeighbourGraph graph;

    PottsLabelling(NeighbourGraph graph, int labels, double[] cost, int[] start) {
        if (cost.length != graph.nodes * labels || start.length != graph.nodes) {
            throw new IllegalArgumentException("costs or labels do not fit the graph");
        }
        this.graph = graph;
        this.nodes = graph.nodes;
        this.labels = labels;
        this.cost = cost;
        this.label = start.clone();
    }

    double cost(int i, int k) {
        return cost[i * labels + k];
    }

    double dataEnergy() {
        double e = 0;
        for (int i = 0; i < nodes; i++) {
            e += cost[i * labels + label[i]];
        }
        return e;
    }

    double smoothEnergy() {
        double e = 0;
        for (int m = 0; m < graph.edges; m++) {
            if (label[graph.a[m]] != label[graph.b[m]]) {
                e += graph.w[m];
            }
        }
        return e;
    }

    double energy() {
        return dataEnergy() + smoothEnergy();
    }

    /**
     * The best move that lets nodes switch to {@code alpha}. Returns whether
     * a node changed.
     */
    boolean expand(int alpha) {
        // A node whose data cost rises by at least all its edges' weights on switching gains
        // nothing whatever its neighbours do, so some best move keeps it (weak persistency):
        // it stays out of the cut, and its edges to the others act on them as unary terms.
        // Most labels are one part's motion, so the cut is over a few hundred nodes.
        int[] slot = new int[nodes];
        int free = 0;
        for (int i = 0; i < nodes; i++) {
            boolean open = label[i] != alpha
                    && cost[i * labels + alpha] - cost[i * labels + label[i]] < graph.incident[i];
            slot[i] = open ? free++ : -1;
        }
        if (free == 0) {
            return false;
        }
        double[] cost0 = new double[free], cost1 = new double[free];
        for (int i = 0; i < nodes; i++) {
            if (slot[i] >= 0) {
                cost0[slot[i]] = cost[i * labels + label[i]];
                cost1[slot[i]] = cost[i * labels + alpha];
            }
        }
        MaxFlow flow = new MaxFlow(free, Math.min(graph.edges, 4 * free));
        // Potts term of an edge in the binary move, x = 1 meaning "switch to alpha":
        // E(0,0) = w[fp != fq], E(0,1) = w[fp != alpha], E(1,0) = w[alpha != fq], E(1,1) = 0,
        // written as A + (C - A) xp - C xq + (B + C - A) (1 - xp) xq (Kolmogorov and Zabih, PAMI 2004).
        for (int m = 0; m < graph.edges; m++) {
            int p = graph.a[m], q = graph.b[m], sp = slot[p], sq = slot[q];
            if (sp < 0 && sq < 0) {
                continue;
            }
            double w = graph.w[m];
            int fp = label[p], fq = label[q];
            if (sp >= 0 && sq >= 0) {
                double a = fp != fq ? w : 0, b = fp != alpha ? w : 0, c = alpha != fq ? w : 0;
                cost1[sp] += c - a;
                cost1[sq] -= c;
                flow.edge(sp, sq, b + c - a, 0);
            } else {
                // one end keeps its label g: the other pays w[own != g] or w[alpha != g]
                int open = sp >= 0 ? sp : sq, own = sp >= 0 ? fp : fq, g = sp >= 0 ? fq : fp;
                cost0[open] += own != g ? w : 0;
                cost1[open] += alpha != g ? w : 0;
            }
        }
        for (int k = 0; k < free; k++) {
            double d = cost1[k] - cost0[k];
            if (d > 0) {
                flow.terminal(k, d, 0);
            } else if (d < 0) {
                flow.terminal(k, 0, -d);
            }
        }
        flow.solve();
        boolean changed = false;
        for (int i = 0; i < nodes; i++) {
            if (slot[i] >= 0 && !flow.sourceSide(slot[i])) {
                label[i] = alpha;
                changed = true;
            }
        }
        return changed;
    }

    /**
     * Expansion moves over all labels, cycle after cycle, until a cycle
     * lowers the energy by less than {@code tolerance} or {@code maxCycles}
     * have run; or until {@code deadline}, checked between two moves.
     */
    void expandAll(int maxCycles, double tolerance, Deadline deadline) {
        double e = energy();
        for (int cycle = 0; cycle < maxCycles; cycle++) {
            for (int k = 0; k < labels; k++) {
                if (deadline.reached()) {
                    return;
                }
                int[] before = label.clone();
                double eb = energy();
                if (expand(k) && energy() > eb) {
                    // a minimum cut never raises the energy; rounding may
                    System.arraycopy(before, 0, label, 0, nodes);
                }
            }
            double now = energy();
            if (e - now < tolerance) {
                return;
            }
            e = now;
        }
    }

    /**
     * The label other than {@code excluded} that node i would pay least
     * for, its data cost plus its Potts cost against its neighbours' current
     * labels; ties go to the lower label.
     */
    int cheapestOtherThan(int i, int excluded) {
        int bestLabel = 0;
        double best = Double.POSITIVE_INFINITY;
        for (int g = 0; g < labels; g++) {
            if (g != excluded) {
                double c = cost(i, g) + smoothCost(i, g);
                if (c < best) {
                    best = c;
                    bestLabel = g;
                }
            }
        }
        return bestLabel;
    }

    /** The Potts cost node i pays with label k against its neighbours' current labels. */
    double smoothCost(int i, int k) {
        double s = 0;
        for (int m = graph.start[i]; m < graph.start[i + 1]; m++) {
            if (label[graph.other[m]] != k) {
                s += graph.otherWeight[m];
            }
        }
        return s;
    }
}
