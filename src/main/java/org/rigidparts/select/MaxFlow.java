package org.rigidparts.select;

import java.util.Arrays;

/**
 * Maximum flow, hence minimum s-t cut, by growing two search trees, one from
 * the source and one from the sink, and reusing them from one augmenting
 * path to the next (Boykov and Kolmogorov, PAMI 2004). Made for the binary
 * graphs of an expansion move: one node per point, two arcs per neighbour
 * pair, a terminal capacity per node. On such graphs, chains along a hull,
 * the trees save the breadth-first search over the whole graph that every
 * phase of a level-graph method would repeat. The source side it reports is
 * the source's tree at the end: the nodes the source still reaches through
 * unsaturated arcs, the smallest minimum cut, which is the same for every
 * maximum flow. Capacities are doubles; an arc with at most {@link #EPS}
 * left counts as saturated.
 */
final class MaxFlow {
    static final double EPS = 1e-9;

    private static final byte FREE = 0;
    private static final byte SOURCE_TREE = 1;
    private static final byte SINK_TREE = 2;
    /** Parent marks: a tree's root hangs off its terminal; an orphan has lost its parent. */
    private static final int TERMINAL = -2;
    private static final int ORPHAN = -3;
    private static final int NONE = -1;

    private final int nodes;
    private int[] head;
    private int[] next;
    private int[] to;
    private double[] cap;
    private int arcs;
    /** Residual terminal capacity: from the source when positive, to the sink when negative. */
    private final double[] terminal;
    private double flow;

    private final byte[] tree;
    /** The arc joining a node to its parent (parent to node in the source tree, node to parent in the sink tree). */
    private final int[] parentArc;
    /** When a node's path to its terminal was last confirmed, and its length then. */
    private final int[] stamp;
    private final int[] depth;
    private int time;
    private final int[] active;
    private final boolean[] queued;
    private int activeHead;
    private int activeTail;
    private int activeCount;
    private final int[] orphans;
    private int orphanCount;

    /** A graph of {@code n} nodes 0..n-1, plus a source and a sink. */
    MaxFlow(int n, int expectedPairs) {
        nodes = n;
        head = new int[n];
        Arrays.fill(head, -1);
        int capacity = Math.max(16, 2 * expectedPairs);
        next = new int[capacity];
        to = new int[capacity];
        cap = new double[capacity];
        terminal = new double[n];
        tree = new byte[n];
        parentArc = new int[n];
        stamp = new int[n];
        depth = new int[n];
        active = new int[n];
        queued = new boolean[n];
        orphans = new int[n];
    }

    /** Capacity {@code toSink} is paid when node i ends on the source side, {@code fromSource} on the sink side. */
    void terminal(int i, double fromSource, double toSink) {
        // what both terminal arcs carry at once is flow whatever the cut
        flow += Math.min(fromSource, toSink);
        terminal[i] += fromSource - toSink;
    }

    /** Capacity {@code ab} is paid when a ends on the source side and b on the sink side; {@code ba} the other way. */
    void edge(int a, int b, double ab, double ba) {
        if (ab > 0 || ba > 0) {
            arcPair(a, b, ab, ba);
        }
    }

    private void arcPair(int a, int b, double ab, double ba) {
        if (arcs + 2 > to.length) {
            int m = 2 * to.length;
            next = Arrays.copyOf(next, m);
            to = Arrays.copyOf(to, m);
            cap = Arrays.copyOf(cap, m);
        }
        to[arcs] = b;
        cap[arcs] = ab;
        next[arcs] = head[a];
        head[a] = arcs++;
        to[arcs] = a;
        cap[arcs] = ba;
        next[arcs] = head[b];
        head[b] = arcs++;
    }

    /** Runs to the maximum flow and returns its value. */
    double solve() {
        for (int v = 0; v < nodes; v++) {
            parentArc[v] = NONE;
            if (terminal[v] > EPS || terminal[v] < -EPS) {
                tree[v] = terminal[v] > 0 ? SOURCE_TREE : SINK_TREE;
                parentArc[v] = TERMINAL;
                depth[v] = 1;
                activate(v);
            }
        }
        while (true) {
            int bridge = grow();
            if (bridge < 0) {
                return flow;
            }
            time++;
            augment(bridge);
            adopt();
        }
    }

    /** After {@link #solve}: whether node i ends on the source side of the minimum cut. */
    boolean sourceSide(int i) {
        return tree[i] == SOURCE_TREE;
    }

    private void activate(int v) {
        if (!queued[v]) {
            queued[v] = true;
            active[activeTail] = v;
            activeTail = activeTail + 1 == nodes ? 0 : activeTail + 1;
            activeCount++;
        }
    }

    /**
     * Grows the trees from their active nodes until an arc joins them;
     * returns that arc, oriented from the source tree to the sink tree, or
     * -1 when no active node is left and the flow is maximal.
     */
    private int grow() {
        while (activeCount > 0) {
            int v = active[activeHead];
            if (tree[v] != FREE) {
                boolean fromSource = tree[v] == SOURCE_TREE;
                for (int a = head[v]; a >= 0; a = next[a]) {
                    // residual towards the sink: v to u in the source tree, u to v in the sink tree
                    if ((fromSource ? cap[a] : cap[a ^ 1]) <= EPS) {
                        continue;
                    }
                    int u = to[a];
                    if (tree[u] == FREE) {
                        tree[u] = tree[v];
                        parentArc[u] = fromSource ? a : a ^ 1;
                        stamp[u] = stamp[v];
                        depth[u] = depth[v] + 1;
                        activate(u);
                    } else if (tree[u] != tree[v]) {
                        // v stays active: its other arcs may still grow the tree
                        return fromSource ? a : a ^ 1;
                    }
                }
            }
            queued[v] = false;
            activeHead = activeHead + 1 == nodes ? 0 : activeHead + 1;
            activeCount--;
        }
        return -1;
    }

    /** Pushes the bottleneck along source, source tree, {@code bridge}, sink tree, sink; cut arcs make orphans. */
    private void augment(int bridge) {
        int s = to[bridge ^ 1], t = to[bridge];
        double f = cap[bridge];
        int sourceRoot = s;
        for (; parentArc[sourceRoot] != TERMINAL; sourceRoot = parent(sourceRoot, true)) {
            f = Math.min(f, cap[parentArc[sourceRoot]]);
        }
        f = Math.min(f, terminal[sourceRoot]);
        int sinkRoot = t;
        for (; parentArc[sinkRoot] != TERMINAL; sinkRoot = parent(sinkRoot, false)) {
            f = Math.min(f, cap[parentArc[sinkRoot]]);
        }
        f = Math.min(f, -terminal[sinkRoot]);
        cap[bridge] -= f;
        cap[bridge ^ 1] += f;
        for (int v = s; parentArc[v] != TERMINAL; ) {
            int a = parentArc[v], up = parent(v, true);
            cap[a] -= f;
            cap[a ^ 1] += f;
            if (cap[a] <= EPS) {
                orphan(v);
            }
            v = up;
        }
        terminal[sourceRoot] -= f;
        if (terminal[sourceRoot] <= EPS) {
            orphan(sourceRoot);
        }
        for (int v = t; parentArc[v] != TERMINAL; ) {
            int a = parentArc[v], up = parent(v, false);
            cap[a] -= f;
            cap[a ^ 1] += f;
            if (cap[a] <= EPS) {
                orphan(v);
            }
            v = up;
        }
        terminal[sinkRoot] += f;
        if (terminal[sinkRoot] >= -EPS) {
            orphan(sinkRoot);
        }
        flow += f;
    }

    private void orphan(int v) {
        parentArc[v] = ORPHAN;
        orphans[orphanCount++] = v;
    }

    /** Finds each orphan a new parent in its own tree, or frees it and orphans its children. */
    private void adopt() {
        while (orphanCount > 0) {
            int v = orphans[--orphanCount];
            boolean source = tree[v] == SOURCE_TREE;
            double own = terminal[v];
            if (source ? own > EPS : own < -EPS) {
                parentArc[v] = TERMINAL;
                stamp[v] = time;
                depth[v] = 1;
                continue;
            }
            int best = NONE, bestDepth = Integer.MAX_VALUE;
            for (int a = head[v]; a >= 0; a = next[a]) {
                int u = to[a];
                // u can be v's parent along the residual arc u to v (source tree) or v to u (sink tree)
                int arc = source ? a ^ 1 : a;
                if (tree[u] != tree[v] || cap[arc] <= EPS) {
                    continue;
                }
                int d = originDepth(u);
                if (d >= 0 && d < bestDepth) {
                    best = arc;
                    bestDepth = d;
                }
            }
            if (best != NONE) {
                parentArc[v] = best;
                stamp[v] = time;
                depth[v] = bestDepth + 1;
                continue;
            }
            tree[v] = FREE;
            parentArc[v] = NONE;
            for (int a = head[v]; a >= 0; a = next[a]) {
                int u = to[a];
                if (tree[u] != (source ? SOURCE_TREE : SINK_TREE)) {
                    continue;
                }
                if (cap[source ? a ^ 1 : a] > EPS) {
                    activate(u);
                }
                if (parentArc[u] >= 0 && parent(u, source) == v) {
                    orphan(u);
                }
            }
        }
    }

    /**
     * The length of u's path to its terminal, or -1 when it ends at an
     * orphan; paths confirmed at this augmentation are marked so that the
     * next walk stops on them.
     */
    private int originDepth(int u) {
        boolean source = tree[u] == SOURCE_TREE;
        int d = 0, v = u;
        while (true) {
            if (stamp[v] == time) {
                d += depth[v];
                break;
            }
            int pa = parentArc[v];
            if (pa == TERMINAL) {
                d += 1;
                break;
            }
            if (pa < 0) {
                return -1;
            }
            d++;
            v = parent(v, source);
        }
        // mark the walk with its depths
        int len = d;
        for (v = u; stamp[v] != time; ) {
            stamp[v] = time;
            depth[v] = len--;
            if (parentArc[v] == TERMINAL) {
                break;
            }
            v = parent(v, source);
        }
        return d;
    }

    /**
     * The parent of v (whose parent arc is an arc, not a mark) in the source
     * tree, where the arc runs parent to v, or the sink tree, where it runs v
     * to parent.
     */
    private int parent(int v, boolean sourceTree) {
        int pa = parentArc[v];
        return sourceTree ? to[pa ^ 1] : to[pa];
    }
}
